// Detection: the coloured points grouped into payload-sized objects, each
// with its geon category, its pose fitted from metric depth, and what it
// stands on; and the end effector's tool tip.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "vision/cloud.h"
#include "vision/geon.h"
#include "vision/scene.h"

namespace pegaso::vision {

struct DetectOptions {
  double voxel = 0.005;             // clustering voxel (m)
  double rest_tolerance = 0.007;    // a bottom this near a surface rests on it (m)
  double height_tolerance = 0.006;  // a stack's height may miss its geons' sum by this, per geon
  double boundary_margin = 0.003;   // points this near a level boundary are left out of fits
  int min_points = 25;              // fewer points than this are noise
};

// What a detection stands on.
enum class Base { kPallet, kDetection, kNothing };

struct Detection {
  int color = 0;              // colour class (ColorClasses)
  int geometry = -1;          // best-fitting geometry (Detections::geometries)
  Shape shape = Shape::kBox;  // its geon category
  // Per geometry: the fit's cost (m), +inf for another colour or height.
  std::vector<double> cost;
  GeonFit fit;  // pose of the best geometry
  double bottom = 0, top = 0;
  Base base = Base::kNothing;
  int below = -1;   // with kDetection: the detection it stands on
  int cluster = 0;  // same-colour cluster it was cut from, and its level there
  int level = 0;
  bool top_seen = false;       // most of its top face seen: nothing stands on it
  bool bottom_hidden = false;  // its base inferred from its top: the bottom is not in view
  int points = 0;
  std::vector<int> point_ids;
};

// The tool tip, from the points of the effector's colour.
struct Effector {
  bool seen = false;
  cv::Vec3d tip{0, 0, 0};
  int points = 0;
  std::vector<int> point_ids;
};

struct Detections {
  std::vector<Geon> geometries;  // distinct payload geometries of the scene
  std::vector<Detection> objects;
  Effector effector;
};

// The views are those the cloud was built from (for what they see through).
Detections detect(const Cloud& cloud, const std::vector<View>& views, const SceneSpec& spec,
                  const ColorClasses& classes, const DetectOptions& options = {});

}  // namespace pegaso::vision
