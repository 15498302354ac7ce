#include "bench/physics/arrange_scene.h"

#include <random>
#include <stdexcept>

#include "bench/physics/acting.h"
#include "sim/arrange.h"
#include "sim/realise_ground.h"

namespace pegaso::physics {

std::vector<double> armConfigurationFor(sim::World& w, const Scenario& s, const Towers& t,
                                        uint64_t seed) {
  const Domain& d = w.domain();
  const State state = State::fromTowers(d, t);
  planner::PlannerOptions options = planner::plannerOptionsFor(w);
  planner::Planner planner(w.model(), s, options);
  planner::PlanningScene scene = planner::planningScene(w);
  const Eigen::VectorXd home = planner.home();
  planner.arm().writeArm(home, scene.qpos.data());
  const PlaceId ee = state.ee();
  auto fail = [&] {
    return std::runtime_error("arrange: no arm configuration puts the end effector at " +
                              d.name(ee));
  };
  auto toStd = [](const Eigen::VectorXd& q) {
    return std::vector<double>(q.data(), q.data() + q.size());
  };
  if (ee == d.l0()) return toStd(home);
  const int held = state.holding();
  if (held == State::kNone && ee != d.lost()) {
    auto q = planner.solveIk(planner.placePose(ee, scene), home);
    if (!q) throw fail();
    return toStd(*q);
  }
  if (held != State::kNone) {
    // Over the held payload's ground spot: lifted as a grasp lifts it, or
    // high enough to be at no place.
    sim::PayloadExtent e = w.payloadExtent(held);
    double above = ee == held ? options.places.lift : options.places.at_above + 0.05;
    Eigen::Vector3d tip(e.centre[0], e.centre[1], e.top + sim::kHeldGap + above);
    auto q = planner.solveIk({tip, planner::toolDownRotation(planner.naturalYaw(tip))}, home);
    if (!q) throw fail();
    return toStd(*q);
  }
  // Lost, holding nothing: a slip away from home.
  std::mt19937_64 rng(seed ^ 0x5eed105751ull);
  auto path = planner.findLostPath(state, scene, 0.02, rng);
  if (!path) throw fail();
  return toStd(path->keys.back().back());
}

void arrangeScene(sim::World& w, const Scenario& s, const Towers& t, uint64_t seed) {
  sim::placePayloads(w, t, seed);
  sim::arrange(w, t, armConfigurationFor(w, s, t, seed), seed);
}

}  // namespace pegaso::physics
