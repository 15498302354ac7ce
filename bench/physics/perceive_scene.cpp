#include "bench/physics/perceive_scene.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <string>

#include "sim/model_query.h"
#include "sim/truth.h"
#include "vision/noise.h"

namespace pegaso::physics {

vision::View toView(const sim::Frame& f) {
  vision::View v;
  v.name = f.camera.name;
  cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<uint8_t*>(f.rgb.data()));
  cv::cvtColor(rgb, v.bgr, cv::COLOR_RGB2BGR);
  cv::Mat(f.height, f.width, CV_32F, const_cast<float*>(f.depth.data())).copyTo(v.depth);
  vision::CameraModel& c = v.camera;
  c.width = f.camera.width;
  c.height = f.camera.height;
  c.fx = f.camera.fx;
  c.fy = f.camera.fy;
  c.cx = f.camera.cx;
  c.cy = f.camera.cy;
  for (int i = 0; i < 9; ++i) c.rotation.val[i] = f.camera.rotation[i];
  for (int i = 0; i < 3; ++i) c.position[i] = f.camera.position[i];
  return v;
}

vision::SceneSpec visionScene(const Scenario& s, const sim::World& w) {
  const mjModel* m = w.model();
  vision::EffectorSpec e;
  e.color = sim::materialRgb(m, "arm_ee");
  e.tip_radius = sim::geomSize(m, "pad")[0];
  const sim::Places& places = w.index().places;
  e.home_tip = {places.home_ee[0], places.home_ee[1], places.home_ee[2]};
  e.home_radius = sim::kHomeRadius;
  e.at_radius = sim::kAtRadius;
  e.at_below = sim::kAtBelow;
  e.at_above = sim::kAtAbove;
  std::vector<Rgb> background;
  for (const char* name : {"arm_link", "pallet", "slot", "floor"})
    background.push_back(sim::materialRgb(m, name));
  vision::SceneSpec spec = vision::SceneSpec::fromScenario(s, e, std::move(background));
  spec.pallet_top = places.pallet_top;
  return spec;
}

sim::RenderOptions viewRendering(const ScenarioFile& s) {
  return {.width = s.vision.width, .height = s.vision.height};
}

std::vector<vision::View> renderViews(sim::Renderer& r, sim::World& w, const ScenarioFile& s,
                                      std::mt19937_64* rng) {
  std::vector<vision::View> views;
  for (const std::string& cam : s.vision.cameras) {
    views.push_back(toView(r.render(w, cam, s.vision.width, s.vision.height)));
    if (rng) vision::addNoise(views.back(), s.vision.noise, *rng);
  }
  return views;
}

}  // namespace pegaso::physics
