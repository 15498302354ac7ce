// Dropping the states that cannot matter to a diagnosis under soft percepts
// (docs/theory.md, "Percept likelihoods"). Soft percepts prune nothing
// exactly, but a payload that no later step can move keeps its support, so
// at depth t the leaves below a state s weigh at most
// mass(s) * bound(s, t): the factors of its settled payloads, times the
// largest factors of everything else. States whose bound is under 1e-20 of
// the heaviest bound of their depth are dropped and their bounds summed;
// diagnosis keeps the result only when that sum is too small to change the
// preferred explanation, the alternatives or a posterior by 1e-13 of the
// evidence, and otherwise diagnoses again without dropping.
#pragma once

#include <vector>

#include "reasoning/action.h"
#include "reasoning/internal/state_layer.h"
#include "reasoning/sensor_model.h"

namespace pegaso {

class SoftBound {
 public:
  // The table is borrowed.
  SoftBound(const Domain& d, const Plan& plan, const LikelihoodTable& table);
  // The largest P(soft | leaf) of the leaves below s at `depth`.
  double bound(const State& s, size_t depth) const;
  // Sets drop[i] for the states i of `layer` (at `depth`, with their
  // masses) to drop, and adds their bounds to dropped().
  void mark(const StateLayer& layer, const std::vector<double>& mass, size_t depth,
            std::vector<char>* drop);
  // The sum of the bounds of the dropped states: an upper bound on the
  // weight of every leaf they held together.
  double dropped() const { return dropped_; }
  // Whether a result whose weakest leaf kept among those it reports weighs
  // `weakest`, of total evidence `evidence`, is that of the full pass.
  bool certifies(double weakest, double evidence) const {
    return dropped_ == 0 || (dropped_ <= 1e-13 * evidence && weakest > dropped_ * (1 + 1e-8));
  }

 private:
  const LikelihoodTable& table_;
  std::vector<std::vector<int>> settled_;
  std::vector<double> rest_;  // per depth: the largest factors of what may still move
  std::vector<double> bound_;
  double dropped_ = 0;
};

}  // namespace pegaso
