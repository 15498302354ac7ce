// Sensor noise: zero-mean Gaussian noise on colour and depth, drawn from
// the caller's seeded stream (never from a global one).
#pragma once

#include <random>

#include "vision/camera.h"
#include "vision/settings.h"

namespace pegaso::vision {

// Adds noise to a view: rgb_sigma is in units of full scale (a colour
// channel runs 0..1, as colours do in a scenario), depth_sigma in metres
// (pixels that saw nothing stay so). One draw of `rng` seeds the image's
// noise, so a view's noise depends only on the stream's state. The noisy
// images are new: views that share pixels with `view` keep theirs.
void addNoise(View& view, const NoiseSpec& noise, std::mt19937_64& rng);

}  // namespace pegaso::vision
