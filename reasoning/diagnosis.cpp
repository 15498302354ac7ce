#include "reasoning/diagnosis.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <utility>

#include "reasoning/expected_probability.h"
#include "reasoning/internal/forward_pass.h"
#include "reasoning/internal/scratch.h"

namespace pegaso {

namespace {

using viterbi::Forward;
using viterbi::Track;

// The event of a path: the world's state driven by the chosen outcomes.
Event replay(const Domain& d, const FailureModel& m, const State& s0, const Plan& plan,
             const std::vector<int>& outcomes) {
  Event e;
  State s = s0;
  std::vector<Outcome> outs;
  for (size_t i = 0; i < plan.size(); ++i) {
    m.outcomes(d, s, plan[i], &outs);
    const Outcome& o = outs.at(outcomes[i]);
    e.push_back(o.success ? Step::ok(plan[i]) : Step::failed(plan[i]));
    if (o.exogenous.type != ExogenousType::kNone) e.push_back(Step::nature(o.exogenous));
    applyOutcome(d, s, plan[i], o);
  }
  return e;
}

// The tables of one diagnosis (scratch.h).
struct DiagnosisTables {
  Forward forward;
  std::vector<std::vector<int32_t>> slot_of;  // per depth (usefulStates)
  std::vector<int> useful;
  std::vector<double> likelihood;  // of each agreeing state after the plan
  std::vector<Track> tracks;
  size_t capacityBytes() const {
    size_t bytes = forward.capacityBytes();
    for (auto& depth : slot_of) bytes += depth.capacity() * sizeof(int32_t);
    bytes += likelihood.capacity() * sizeof(double);
    for (auto& tr : tracks) bytes += tr.capacityBytes();
    return bytes;
  }
};

// Literals that only s satisfies: every On atom, Holding and EEAt.
Percepts stateLiterals(const Domain& d, const State& s) {
  Percepts literals = idealGoalLiterals(d, s);
  literals.push_back(Percept::isEEAt(s.ee(), PerceptValue::kTrue));
  return literals;
}

// P(soft | s) for each state of the last depth (1 with no soft percepts,
// `likelihood` null: the hard percepts alone decided which states agree). A
// lumped node stands for its class, whose states the percepts cannot tell
// apart (lumping.h).
void finalLikelihoods(const LikelihoodTable* likelihood, const StateLayer& last,
                      std::vector<double>* out) {
  out->assign(last.size(), 1.0);
  if (!likelihood) return;
  State s = last.shape();
  for (int i = 0; i < last.size(); ++i) {
    last.load(i, &s);
    (*out)[i] = (*likelihood)(s);
  }
}

}  // namespace

Diagnosis diagnose(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
                   const Percepts& percepts, const SensorModel& sensor, Preference preference,
                   int k_alternatives, bool posterior) {
  return diagnoseLumping(d, m, b, plan, percepts, preference, k_alternatives, kLumpFromStates,
                         sensor, true, posterior);
}

Diagnosis diagnose(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
                   const Percepts& percepts, Preference preference, int k_alternatives) {
  return diagnoseLumping(d, m, b, plan, percepts, preference, k_alternatives, kLumpFromStates);
}

namespace {

// What one pass of diagnoseLumping diagnoses: the percepts and their split,
// with the soft ones' likelihood table (null when there are none).
struct Query {
  const Domain& d;
  const FailureModel& m;
  const Belief& b;
  const Plan& plan;
  const Percepts& percepts;
  const SplitPercepts& split;
  const LikelihoodTable* soft;
  Preference preference;
  int k;  // the alternatives asked for, in [0, kMaxAlternatives]
  int lump_from;
  bool posterior;  // whether to give the posterior over the states after the plan
};

// Whether the alternatives need a table of their own: under `paper`, the
// most probable leaves are not those the preference ranks first.
bool separateAlternatives(const Query& q) { return q.preference == Preference::kPaper && q.k > 0; }

// The Viterbi over the useful states: the preferred leaf in the first
// table, and the k+1 most probable ones for the alternatives in the last
// (one table when the preference is map).
void runTracks(const Query& q, DiagnosisTables& tables) {
  const Forward& f = tables.forward;
  const auto& slot_of = tables.slot_of;
  const bool two = separateAlternatives(q);
  std::vector<Track>& tracks = tables.tracks;
  tracks.resize(std::max<size_t>(tracks.size(), two ? 2 : 1));
  tracks[0].reset(q.preference, q.preference == Preference::kMap ? q.k + 1 : 1);
  if (two) tracks[1].reset(Preference::kMap, q.k + 1);
  for (size_t i = 0; i < (two ? 2u : 1u); ++i) {
    Track& tr = tracks[i];
    tr.begin(tables.useful[0]);
    for (auto& e : f.worlds)
      if (slot_of[0][e.node] >= 0) tr.offer(e, slot_of[0][e.node]);
    tr.end();
    for (size_t t = 0; t < q.plan.size(); ++t)
      tr.step(f.moves[t], f.probs, slot_of[t + 1], tables.useful[t + 1]);
    if (q.soft) tr.weigh(tables.likelihood);
  }
}

// From the tables runTracks filled: the preferred leaf, its state and the
// state's posterior, and the alternatives, into *out (whose evidence is
// set); *weakest as diagnoseSplit sets it.
void explain(const Query& q, const DiagnosisTables& tables, Diagnosis* out, double* weakest) {
  const Forward& f = tables.forward;
  const Track& front = tables.tracks.front();
  const Track& alt = tables.tracks[separateAlternatives(q) ? 1 : 0];
  auto explanation = [&](const Track& tr, int r) {
    auto [world, outcomes] = tr.path(r);
    const double p = tr.final(r).p;
    return Explanation{world, replay(q.d, q.m, q.b.worlds[world].first, q.plan, outcomes), p,
                       p / out->evidence};
  };
  const int best = front.best(1).at(0);
  out->consistent = true;
  out->perceived.reset();
  out->best = explanation(front, best);
  out->explained = explainedSituation(q.b.worlds[out->best.world].first, out->best.event);
  // The concrete state (the layer holds its class's representative), and
  // its own mass by a separate pass when relabeled histories, maybe of
  // other states of the class, reached its node (the literals of a whole
  // state prune that pass to almost nothing).
  out->state = out->explained.state(q.d);
  const int node = front.final(best).node;
  const double mass =
      f.mixed[node] ? literalGoalProbability(q.d, q.m, q.b, q.plan, stateLiterals(q.d, out->state))
                    : f.mass[node];
  out->state_posterior = mass * tables.likelihood[node] / out->evidence;
  const std::vector<int> top = alt.best(static_cast<size_t>(q.k) + 1);
  if (static_cast<int>(top.size()) == q.k + 1) *weakest = alt.final(top.back()).p;
  for (int r : top) {
    Explanation x = explanation(alt, r);
    if (x.world == out->best.world && x.event == out->best.event) continue;
    if (static_cast<int>(out->alternatives.size()) < q.k) out->alternatives.push_back(std::move(x));
  }
}

// The weighted states after the plan (mass times likelihood) from the
// tables of a pass over f. A lumped node stands for its class, so when one
// of them merged relabeled histories the states come from a pass of their
// own that lumps nothing.
std::vector<std::pair<State, double>> finalStates(const Query& q, const PerceptMatcher& matcher,
                                                  const DeadPayloads& dead, const Forward& f,
                                                  const std::vector<double>& likelihood) {
  std::vector<std::pair<State, double>> out;
  State s = f.last.shape();
  for (int i = 0; i < f.last.size(); ++i) {
    const double w = f.mass[i] * likelihood[i];
    if (!(w > 0)) continue;
    if (f.mixed[i]) {
      Scratch<DiagnosisTables> whole;
      viterbi::forwardPass(q.d, q.m, q.b, q.plan, matcher, dead, INT32_MAX, nullptr,
                           whole->forward);
      finalLikelihoods(q.soft, whole->forward.last, &whole->likelihood);
      return finalStates(q, matcher, dead, whole->forward, whole->likelihood);
    }
    f.last.load(i, &s);
    out.emplace_back(s, w);
  }
  return out;
}

// One pass of diagnoseLumping, dropping states by `bound` if set; *weakest:
// the weight of the (k+1)-th best leaf kept (0 if fewer).
Diagnosis diagnoseSplit(const Query& q, SoftBound* bound, double* weakest) {
  Diagnosis out;
  out.perceived = stateFromPercepts(q.d, q.percepts);
  *weakest = 0;
  if (q.b.worlds.empty()) return out;
  const PerceptMatcher matcher(q.d, q.split.hard);
  const DeadPayloads dead(q.d, q.b, q.plan, q.percepts);
  Scratch<DiagnosisTables> tables;
  const Forward& f = tables->forward;
  viterbi::forwardPass(q.d, q.m, q.b, q.plan, matcher, dead, q.lump_from, bound, tables->forward);
  if (f.last.size() == 0) return out;  // unexplained
  std::vector<double>& likelihood = tables->likelihood;
  finalLikelihoods(q.soft, f.last, &likelihood);
  for (size_t i = 0; i < f.mass.size(); ++i) out.evidence += f.mass[i] * likelihood[i];
  if (!(out.evidence > 0)) {
    out.evidence = 0;
    return out;  // unexplained: no leaf has a positive likelihood
  }
  viterbi::usefulStates(f, likelihood, tables->slot_of, &tables->useful);
  runTracks(q, *tables);
  explain(q, *tables, &out, weakest);
  if (!q.posterior) return out;
  PrunedBelief posterior = pruneBelief(finalStates(q, matcher, dead, f, likelihood), &out.state);
  out.posterior = std::move(posterior.belief);
  out.posterior_dropped = posterior.dropped;
  return out;
}

}  // namespace

Diagnosis diagnoseLumping(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
                          const Percepts& percepts, Preference preference, int k_alternatives,
                          int lump_from, const SensorModel& sensor, bool drop_states,
                          bool posterior) {
  const SplitPercepts split = splitPercepts(sensor, percepts);
  std::optional<LikelihoodTable> table;
  if (!split.soft.empty()) table.emplace(d, sensor, split.soft);
  const Query q{d,
                m,
                b,
                plan,
                percepts,
                split,
                table ? &*table : nullptr,
                preference,
                std::clamp(k_alternatives, 0, kMaxAlternatives),
                lump_from,
                posterior};
  double weakest = 0;
  // Dropping states needs the preference to rank by weight alone.
  if (drop_states && q.soft && preference == Preference::kMap && !b.worlds.empty()) {
    SoftBound bound(d, plan, *q.soft);
    Diagnosis g = diagnoseSplit(q, &bound, &weakest);
    g.dropped = bound.dropped();
    if (g.consistent && posterior) g.posterior_dropped += g.dropped / g.evidence;
    if (bound.certifies(weakest, g.evidence)) return g;
  }
  return diagnoseSplit(q, nullptr, &weakest);
}

}  // namespace pegaso
