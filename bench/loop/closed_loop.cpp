#include "bench/loop/closed_loop.h"

#include <utility>

#include "controller/golog/parser.h"
#include "controller/monitor/model_world.h"

namespace pegaso::loop {

WorldFactory modelWorlds(const ScenarioFile& s) {
  return [&s](const Domain& d, uint64_t seed) -> std::unique_ptr<monitor::World> {
    return std::make_unique<monitor::ModelWorld>(d, FailureModel::fromSpec(d, s.injected()),
                                                 State::initial(d, s), seed);
  };
}

monitor::MonitorSettings monitorSettings(const ScenarioFile& s) {
  monitor::MonitorSettings settings = monitor::MonitorSettings::fromSpec(s.controller, s.model);
  settings.sensor = s.vision.sensor_model;
  return settings;
}

ClosedLoop::ClosedLoop(const ScenarioFile& scenario, WorldFactory worlds)
    : s(scenario),
      d(Domain::fromScenario(s)),
      lib(golog::loadLibrary(s.tasks_path, d)),
      goal(golog::Goal::fromScenario(d, s)),
      model(FailureModel::fromSpec(d, s.model)),
      injection(FailureModel::fromSpec(d, s.injected())),
      injects_model(s.injected() == s.model),
      initial(State::initial(d, s)),
      settings(monitorSettings(s)),
      worlds_(std::move(worlds)) {}

monitor::Monitor ClosedLoop::monitor() const {
  return monitor::Monitor(d, lib, goal, model, settings);
}

monitor::RunResult ClosedLoop::run(
    monitor::World& w, const std::function<void(const monitor::TaskRecord&)>& after_task) const {
  return monitor().run(w, initial, after_task);
}

}  // namespace pegaso::loop
