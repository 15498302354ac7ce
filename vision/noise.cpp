#include "vision/noise.h"

#include <cmath>

namespace pegaso::vision {

void addNoise(View& view, const NoiseSpec& noise, std::mt19937_64& rng) {
  cv::RNG gen(rng());
  if (noise.rgb_sigma > 0) {
    cv::Mat f, n(view.bgr.size(), CV_32FC3);
    view.bgr.convertTo(f, CV_32FC3);
    gen.fill(n, cv::RNG::NORMAL, 0.0, noise.rgb_sigma * 255.0);
    f += n;
    cv::Mat noisy;
    f.convertTo(noisy, CV_8UC3);  // rounds and saturates to 0..255
    view.bgr = noisy;
  }
  if (noise.depth_sigma > 0) {
    cv::Mat n(view.depth.size(), CV_32F);
    gen.fill(n, cv::RNG::NORMAL, 0.0, noise.depth_sigma);
    view.depth = view.depth.clone();
    for (int r = 0; r < n.rows; ++r) {
      float* d = view.depth.ptr<float>(r);
      const float* e = n.ptr<float>(r);
      for (int c = 0; c < n.cols; ++c)
        if (std::isfinite(d[c]) && d[c] > 0) d[c] += e[c];
    }
  }
}

}  // namespace pegaso::vision
