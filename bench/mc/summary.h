// The statistics of a Monte Carlo (docs/scenario-format.md, "Outputs of
// mc and merge"), accumulated from its run records in index order: every figure the
// same whether the runs came from one process, a resumed one or merged shards.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/mc/calibration.h"
#include "bench/mc/interval.h"
#include "bench/mc/params.h"
#include "bench/mc/record.h"

namespace pegaso::mc {

// The timing figures of a summary, which vary between runs of one MC.
struct Timing {
  double wall_seconds = 0;     // the process's (merge: the shards' sum)
  double runs_per_second = 0;  // runs made over wall seconds (merge: the shards' sum)
  int jobs = 0;                // worker threads (merge: 0)
};

class Summary {
 public:
  void add(const RunRecord& r);

  int64_t runs() const { return goal_.n; }
  Interval goalRate() const { return goal_.interval(); }
  Interval stateAccuracy() const { return all_.state.interval(); }
  Interval historyAccuracy() const { return all_.history.interval(); }
  // The most consecutive tasks of one run whose belief after them was wrong,
  // and the first run (index) with that many; -1 while no belief was wrong.
  int64_t longestWrongStreak() const { return longest_wrong_; }
  int64_t longestWrongRun() const { return longest_wrong_run_; }

  // summary.json: the parameters, the figures, and last "timing" (the only
  // key whose content varies between runs of one MC).
  nlohmann::ordered_json toJson(const McParams& p, const Timing& t) const;

 private:
  struct Accuracy {
    Proportion state, history, optimal, optimal_true;
    void add(const TaskResult& t);
    void into(nlohmann::ordered_json& j) const;
  };
  nlohmann::ordered_json injectedJson() const;
  nlohmann::ordered_json faultsJson() const;

  Proportion goal_, goal_true_;
  Accuracy all_;
  Proportion unexplained_;
  std::map<std::string, Accuracy> by_task_;
  std::map<std::string, int64_t> stops_;
  Calibration calibration_;
  Tallies injected_{};
  int64_t mismatches_ = 0, mismatch_runs_ = 0;
  int64_t longest_wrong_ = 0, longest_wrong_run_ = -1;
  std::map<std::string, int64_t> faults_;
  RunSeconds seconds_;
};

// A threshold on the lower bound of a summary's interval.
struct Gate {
  std::string name;  // "state_accuracy", "history_accuracy" or "goal_rate"
  double min = 0;
};

// One line per failed gate: "gate failed: goal_rate: lower bound 0.961234 < 1.01".
std::vector<std::string> failedGates(const Summary& s, const std::vector<Gate>& gates);

}  // namespace pegaso::mc
