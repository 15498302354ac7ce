#include "vision/color_classes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace pegaso::vision {
namespace {

SceneSpec spec(const std::vector<Rgb>& colors) {
  SceneSpec s;
  for (size_t i = 0; i < colors.size(); ++i) {
    PayloadSpec p;
    p.name = std::to_string(i + 1);
    p.name.insert(0, 1, 'p');
    p.color = colors[i];
    s.payloads.push_back(p);
  }
  s.effector.color = {0.06, 0.06, 0.06};
  s.background = {{0.42, 0.44, 0.48}, {0.58, 0.49, 0.37}, {0.27, 0.23, 0.19}, {0.33, 0.34, 0.36}};
  return s;
}

// The class of colour c shaded by k, as 8-bit BGR.
uint8_t shaded(const ColorClasses& cc, const Rgb& c, double k) {
  auto byte = [&](double v) {
    return static_cast<uint8_t>(std::lround(std::min(1.0, k * v) * 255));
  };
  return cc.classify(byte(c.b), byte(c.g), byte(c.r));
}

TEST(ColorClasses, PayloadsOfOneColourShareAClassInOrderOfFirstUse) {
  ColorClasses cc(spec({{1, 0, 0}, {0, 0, 1}, {1, 0, 0}}));
  EXPECT_EQ(cc.numColors(), 2);
  EXPECT_EQ(cc.ofPayload(0), 0);
  EXPECT_EQ(cc.ofPayload(1), 1);
  EXPECT_EQ(cc.ofPayload(2), 0);
  EXPECT_EQ(cc.effector(), 2);
}

TEST(ColorClasses, EveryNamedColourUnderEveryShadingIsItsOwnClass) {
  const std::vector<Rgb> named = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1},   {1, 1, 0},
                                  {0, 1, 1}, {1, 0, 1}, {1, 0.5, 0}, {1, 1, 1}};
  ColorClasses cc(spec(named));
  for (size_t i = 0; i < named.size(); ++i)
    for (double k : {0.25, 0.4, 0.6, 0.8, 1.0})
      EXPECT_EQ(shaded(cc, named[i], k), i) << "colour " << i << " shaded " << k;
  for (double k : {0.3, 0.6, 1.0}) EXPECT_EQ(shaded(cc, {0.06, 0.06, 0.06}, k), cc.effector());
}

TEST(ColorClasses, BackgroundColoursAndStrangersBelongToNoClass) {
  ColorClasses cc(spec({{1, 0, 0}, {0, 0, 1}}));
  for (const Rgb& b : spec({}).background)
    for (double k : {0.25, 0.5, 1.0}) EXPECT_EQ(shaded(cc, b, k), ColorClasses::kNone);
  EXPECT_EQ(shaded(cc, {0, 1, 0}, 1.0), ColorClasses::kNone);  // green is no payload's here
}

TEST(ColorClasses, ClassifyLabelsEveryPixel) {
  ColorClasses cc(spec({{1, 0, 0}}));
  cv::Mat img(2, 2, CV_8UC3, cv::Scalar(0, 0, 255)), labels;  // red, in BGR
  img.at<cv::Vec3b>(1, 1) = {120, 112, 107};                  // the arm, lit
  cc.classify(img, labels);
  EXPECT_EQ(labels.at<uint8_t>(0, 0), 0);
  EXPECT_EQ(labels.at<uint8_t>(1, 1), ColorClasses::kNone);
}

}  // namespace
}  // namespace pegaso::vision
