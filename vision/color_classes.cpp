#include "vision/color_classes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace pegaso::vision {
namespace {

// A colour (RGB in 0..1) as a point of the HSV cone.
cv::Vec3d conePoint(float h_degrees, float s, float v) {
  double h = h_degrees * CV_PI / 180;
  return {s * v * std::cos(h), s * v * std::sin(h), v};
}

cv::Vec3d coneOf(const Rgb& c) {
  cv::Mat px(1, 1, CV_32FC3, cv::Scalar(c.b, c.g, c.r)), hsv;
  cv::cvtColor(px, hsv, cv::COLOR_BGR2HSV);
  auto q = hsv.at<cv::Vec3f>(0, 0);
  return conePoint(q[0], q[1], q[2]);
}

// Distance from p to the segment {k a : k in [lo, hi]}.
double rayDistance(const cv::Vec3d& p, const cv::Vec3d& a, double lo, double hi) {
  double aa = a.dot(a);
  double k = aa > 0 ? std::clamp(p.dot(a) / aa, lo, hi) : 0;
  return cv::norm(p - k * a);
}

}  // namespace

ColorClasses::ColorClasses(const SceneSpec& spec, ColorOptions options) {
  for (const auto& p : spec.payloads) {
    auto it = std::find(colors_.begin(), colors_.end(), p.color);
    payload_class_.push_back(static_cast<int>(it - colors_.begin()));
    if (it == colors_.end()) colors_.push_back(p.color);
  }
  // Reference rays: payload colours, the effector, then the background.
  std::vector<cv::Vec3d> refs;
  for (const Rgb& c : colors_) refs.push_back(coneOf(c));
  refs.push_back(coneOf(spec.effector.color));
  const size_t foreground = refs.size();
  for (const Rgb& c : spec.background) refs.push_back(coneOf(c));

  // Every quantised colour at its bin's centre, through OpenCV's HSV.
  cv::Mat bins(1, 1 << 18, CV_32FC3);
  for (int i = 0; i < (1 << 18); ++i)
    bins.at<cv::Vec3f>(0, i) = {((i >> 12) * 4 + 2) / 255.0f, (((i >> 6) & 63) * 4 + 2) / 255.0f,
                                ((i & 63) * 4 + 2) / 255.0f};
  cv::Mat hsv;
  cv::cvtColor(bins, hsv, cv::COLOR_BGR2HSV);
  lut_.assign(1 << 18, kNone);
  for (int i = 0; i < (1 << 18); ++i) {
    auto q = hsv.at<cv::Vec3f>(0, i);
    cv::Vec3d p = conePoint(q[0], q[1], q[2]);
    double best = options.max_distance;
    size_t arg = refs.size();
    for (size_t r = 0; r < refs.size(); ++r) {
      double d = rayDistance(p, refs[r], options.min_shade, options.max_shade);
      if (d < best) best = d, arg = r;
    }
    if (arg < foreground) lut_[i] = static_cast<uint8_t>(arg);
  }
}

void ColorClasses::classify(const cv::Mat& bgr, cv::Mat& labels) const {
  CV_Assert(bgr.type() == CV_8UC3);
  labels.create(bgr.size(), CV_8U);
  for (int r = 0; r < bgr.rows; ++r) {
    const uint8_t* in = bgr.ptr<uint8_t>(r);
    uint8_t* out = labels.ptr<uint8_t>(r);
    for (int c = 0; c < bgr.cols; ++c, in += 3) out[c] = classify(in[0], in[1], in[2]);
  }
}

}  // namespace pegaso::vision
