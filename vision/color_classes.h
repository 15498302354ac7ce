// Segmentation by colour: every pixel to the payload colour or the end
// effector it shows, or to nothing (pallet, arm, floor, unknown).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "vision/scene.h"

namespace pegaso::vision {

struct ColorOptions {
  // The range of shading a lit surface shows: its rendered colour is its
  // albedo times a factor in [min_shade, max_shade].
  double min_shade = 0.18, max_shade = 1.05;
  // Largest distance in the HSV cone (value units) from a reference's
  // shading ray at which a pixel still belongs to it.
  double max_distance = 0.09;
};

// The classes: one per distinct payload colour (0..numColors()-1, in order
// of first use), then the end effector. A pixel's colour is placed in the
// HSV cone (S V cos H, S V sin H, V), where a surface of albedo a under
// white light of intensity k lies on the ray k * cone(a); the pixel goes to
// the nearest ray segment among the payload colours, the effector and the
// background colours, if near enough, and to no class when background wins.
class ColorClasses {
 public:
  static constexpr uint8_t kNone = 255;

  explicit ColorClasses(const SceneSpec& spec, ColorOptions options = {});

  int numColors() const { return static_cast<int>(colors_.size()); }
  uint8_t effector() const { return static_cast<uint8_t>(colors_.size()); }
  const Rgb& color(int c) const { return colors_[c]; }
  // The colour class of payload x (Domain order).
  int ofPayload(int x) const { return payload_class_[x]; }

  uint8_t classify(uint8_t b, uint8_t g, uint8_t r) const {
    return lut_[(static_cast<size_t>(b >> 2) << 12) | (static_cast<size_t>(g >> 2) << 6) |
                (r >> 2)];
  }
  // One label a pixel (CV_8U) for an 8-bit BGR image.
  void classify(const cv::Mat& bgr, cv::Mat& labels) const;

 private:
  std::vector<Rgb> colors_;
  std::vector<int> payload_class_;
  std::vector<uint8_t> lut_;  // 64^3 quantised BGR colours
};

}  // namespace pegaso::vision
