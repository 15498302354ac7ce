// Worlds for the Monte Carlo's tests: the model world, faulting or throwing
// where a test wants it.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "bench/mc/trial.h"
#include "bench/scenario/yaml.h"
#include "controller/monitor/model_world.h"
#include "tests/fixtures/paths.h"

namespace pegaso::mc::testing {

// The model world, throwing `T(message)` at its `at`-th execute (0-based)
// or, with at < 0, at its first observe.
template <class T>
class ThrowingWorld : public monitor::World {
 public:
  ThrowingWorld(const Domain& d, const ScenarioFile& s, uint64_t seed, int at, std::string message)
      : inner_(d, FailureModel::fromSpec(d, s.injected()), State::initial(d, s), seed),
        at_(at),
        message_(std::move(message)) {}
  void execute(const Action& a) override {
    if (executed_++ == at_) throw T(message_);
    inner_.execute(a);
  }
  monitor::Observation observe() override {
    if (at_ < 0) throw T(message_);
    return inner_.observe();
  }
  monitor::Truth truth() const override { return inner_.truth(); }

 private:
  monitor::ModelWorld inner_;
  int at_, executed_ = 0;
  std::string message_;
};

inline const ScenarioFile& pallet() {
  static const ScenarioFile s = loadScenario(fixtures::shippedScenarioPath("express_pallet.yaml"));
  return s;
}

// A line of runs.jsonl without its "seconds", the one key that varies.
inline std::string withoutSeconds(const std::string& line) {
  return line.substr(0, line.find(",\"seconds\":"));
}

}  // namespace pegaso::mc::testing
