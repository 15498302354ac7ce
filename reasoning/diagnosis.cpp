#include "reasoning/diagnosis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

#include "reasoning/error.h"
#include "reasoning/expected_probability.h"
#include "reasoning/lumping.h"
#include "reasoning/scratch.h"
#include "reasoning/soft_bound.h"
#include "reasoning/state_layer.h"
#include "reasoning/viterbi.h"

namespace pegaso {

Preference parsePreference(const std::string& name) {
  if (name == "map") return Preference::kMap;
  if (name == "paper") return Preference::kPaper;
  throw InputError("preference '" + name + "' is neither map nor paper");
}

const char* preferenceName(Preference p) { return p == Preference::kMap ? "map" : "paper"; }

namespace {

using viterbi::Branch;
using viterbi::Entry;
using viterbi::Probabilities;
using viterbi::Track;
using viterbi::Transitions;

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

// The forward pass of diagnosis: the distinct states of each depth, up to
// a permutation of their dead payloads (lumping.h), with their mass and the
// branches between them (the states themselves are not kept: a history is
// replayed from its outcome indices). States from which no leaf can agree
// with the percepts are dropped; of the last depth only the states that
// agree are kept.
struct Forward {
  StateLayer last;           // the agreeing states after the plan
  std::vector<double> mass;  // of each of them (of its class)
  // Per state of the last depth: whether some history reaching it was
  // relabeled on the way (else its mass is that of the state alone).
  std::vector<char> mixed;
  std::vector<char> drop;          // of the layer being expanded (soft_bound.h)
  std::vector<Entry> worlds;       // the initial worlds kept, as depth-0 prefixes
  std::vector<int> sizes;          // distinct states per depth
  std::vector<Transitions> moves;  // per step (the first plan.size() are this pass's)
  Probabilities probs;             // of the branches
  // The layer being built.
  StateLayer next;
  std::vector<double> next_mass;
  std::vector<char> next_mixed;
  size_t capacityBytes() const {
    size_t bytes = last.capacityBytes() + next.capacityBytes() +
                   (mass.capacity() + next_mass.capacity()) * sizeof(double) + mixed.capacity() +
                   next_mixed.capacity() + worlds.capacity() * sizeof(Entry);
    for (auto& mv : moves)
      bytes += mv.offsets.capacity() * sizeof(int) + mv.branches.capacity() * sizeof(Branch);
    return bytes;
  }
};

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

void forwardPass(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
                 const PerceptMatcher& matcher, const DeadPayloads& dead, int lump_from,
                 SoftBound* bound, Forward& f) {
  const size_t n = plan.size();
  const SettledFilter settled(d, plan, matcher);
  auto keep = [&](const auto& s, size_t depth) {
    return depth == n ? matcher.matches(s) : settled.viable(s, depth);
  };
  if (f.moves.size() < n) f.moves.resize(n);
  f.mass.clear();
  f.mixed.clear();
  f.worlds.clear();
  f.sizes.clear();
  f.probs.clear();
  StateLayer& layer = f.last;
  StateLayer& next = f.next;
  std::vector<double>& next_mass = f.next_mass;
  std::vector<char>& next_mixed = f.next_mixed;
  layer.reset(b.worlds[0].first, static_cast<int>(b.worlds.size()));
  // Lumping costs a walk per successor, and a second pass when the explained
  // state's node merged relabeled histories: it only pays on large layers,
  // so it starts with the first layer of lump_from states or more.
  bool lumping = static_cast<int>(b.worlds.size()) >= lump_from;
  for (int w = 0; w < static_cast<int>(b.worlds.size()); ++w) {
    if (!(b.worlds[w].second > 0) || !keep(b.worlds[w].first, 0)) continue;
    bool relabeled = false;
    int node;
    if (lumping) {
      std::vector<uint64_t> key(layer.width());
      PackedState packed{reinterpret_cast<int8_t*>(key.data()), b.worlds[w].first.numPayloads()};
      b.worlds[w].first.pack(packed.bytes);
      relabeled = dead.canonicalise(packed, 0);
      node = layer.internPacked(key.data());
    } else {
      node = layer.intern(b.worlds[w].first);
    }
    if (node == static_cast<int>(f.mass.size())) {
      f.mass.push_back(0);
      f.mixed.push_back(0);
    }
    f.mass[node] += b.worlds[w].second;
    f.mixed[node] |= relabeled;
    f.worlds.push_back({b.worlds[w].second, w, node, 0, 0, 0});
  }
  f.sizes.push_back(layer.size());
  for (size_t t = 0; t < n; ++t) {
    Transitions& mv = f.moves[t];
    mv.offsets.assign(layer.size() + 1, 0);
    mv.branches.clear();
    mv.branches.reserve(static_cast<size_t>(layer.size()) * 2);
    next_mass.clear();
    next_mixed.clear();
    bool relabeled = false;  // the branch admit has just let through
    // The successors of a layer not lumped yet get the whole walk.
    const bool fresh = !lumping && layer.size() >= lump_from;
    lumping = lumping || fresh;
    auto record = [&](int from, int j, const Outcome& o, int to) {
      if (to == static_cast<int>(next_mass.size())) {
        next_mass.push_back(0);
        next_mixed.push_back(0);
      }
      next_mass[to] += f.mass[from] * o.p;
      next_mixed[to] |= f.mixed[from] | relabeled;
      mv.branches.push_back({to, f.probs.index(o.p, j), static_cast<int8_t>(j), !o.success,
                             o.exogenous.type != ExogenousType::kNone});
      mv.offsets[from + 1] = static_cast<int>(mv.branches.size());
    };
    const bool dropping = bound && t > 0;
    if (dropping) bound->mark(layer, f.mass, t, &f.drop);
    auto admit = [&](PackedState& s, int from, const Outcome&) {
      if ((dropping && f.drop[from]) || !keep(s, t + 1)) return false;
      relabeled = lumping && (fresh ? dead.canonicalise(s, t + 1)
                                    : dead.canonicalise(s, layer.words(from), t + 1));
      return true;
    };
    expandLayer(d, m, layer, plan[t], &next, admit, record);
    for (size_t i = 0; i + 1 < mv.offsets.size(); ++i)
      mv.offsets[i + 1] = std::max(mv.offsets[i + 1], mv.offsets[i]);
    std::swap(layer, next);
    std::swap(f.mass, next_mass);
    std::swap(f.mixed, next_mixed);
    f.sizes.push_back(layer.size());
  }
}

// The backward pass: the states from which an agreeing leaf is reachable
// (the states of the last depth with a positive likelihood). A useful state
// gets a number in its depth, the others -1; *useful counts them per depth.
void usefulStates(const Forward& f, const std::vector<double>& likelihood,
                  std::vector<std::vector<int32_t>>& slot_of, std::vector<int>* useful) {
  const size_t n = f.sizes.size() - 1;
  if (slot_of.size() < n + 1) slot_of.resize(n + 1);
  useful->assign(n + 1, 0);
  for (size_t t = n + 1; t-- > 0;) {
    slot_of[t].assign(f.sizes[t], -1);
    for (int i = 0; i < f.sizes[t]; ++i) {
      bool reaches = t == n && likelihood[i] > 0;
      if (t < n)
        for (int k = f.moves[t].offsets[i]; k < f.moves[t].offsets[i + 1] && !reaches; ++k)
          reaches = slot_of[t + 1][f.moves[t].branches[k].to] >= 0;
      if (reaches) slot_of[t][i] = (*useful)[t]++;
    }
  }
}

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
                   int k_alternatives) {
  return diagnoseLumping(d, m, b, plan, percepts, preference, k_alternatives, kLumpFromStates,
                         sensor);
}

Diagnosis diagnose(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
                   const Percepts& percepts, Preference preference, int k_alternatives) {
  return diagnoseLumping(d, m, b, plan, percepts, preference, k_alternatives, kLumpFromStates);
}

namespace {

// diagnoseLumping with the percepts split and the soft ones' likelihood
// table (null when there are none), dropping states by `bound` if set;
// *weakest: the weight of the (k+1)-th best leaf kept (0 if fewer).
Diagnosis diagnoseSplit(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
                        const Percepts& percepts, const SplitPercepts& split,
                        const LikelihoodTable* soft, Preference preference, int k_alternatives,
                        int lump_from, SoftBound* bound, double* weakest) {
  Diagnosis out;
  out.perceived = stateFromPercepts(d, percepts);
  *weakest = 0;
  if (b.worlds.empty()) return out;
  const PerceptMatcher matcher(d, split.hard);
  const DeadPayloads dead(d, b, plan, percepts);
  Scratch<DiagnosisTables> tables;
  const Forward& f = tables->forward;
  forwardPass(d, m, b, plan, matcher, dead, lump_from, bound, tables->forward);
  if (f.last.size() == 0) return out;  // unexplained
  std::vector<double>& likelihood = tables->likelihood;
  finalLikelihoods(soft, f.last, &likelihood);
  for (size_t i = 0; i < f.mass.size(); ++i) out.evidence += f.mass[i] * likelihood[i];
  if (!(out.evidence > 0)) {
    out.evidence = 0;
    return out;  // unexplained: no leaf has a positive likelihood
  }
  std::vector<int>& useful = tables->useful;
  const auto& slot_of = tables->slot_of;
  usefulStates(f, likelihood, tables->slot_of, &useful);

  // Viterbi over the useful states: the preferred leaf, and the k+1 most
  // probable ones for the alternatives (one table when the preference is map).
  const int k = std::clamp(k_alternatives, 0, kMaxAlternatives);
  const bool two = preference == Preference::kPaper && k > 0;
  std::vector<Track>& tracks = tables->tracks;
  tracks.resize(std::max<size_t>(tracks.size(), two ? 2 : 1));
  tracks[0].reset(preference, preference == Preference::kMap ? k + 1 : 1);
  if (two) tracks[1].reset(Preference::kMap, k + 1);
  const Track& alt = tracks[two ? 1 : 0];
  for (size_t i = 0; i < (two ? 2u : 1u); ++i) {
    Track& tr = tracks[i];
    tr.begin(useful[0]);
    for (auto& e : f.worlds)
      if (slot_of[0][e.node] >= 0) tr.offer(e, slot_of[0][e.node]);
    tr.end();
    for (size_t t = 0; t < plan.size(); ++t)
      tr.step(f.moves[t], f.probs, slot_of[t + 1], useful[t + 1]);
    if (soft) tr.weigh(likelihood);
  }

  auto explanation = [&](const Track& tr, int r) {
    auto [world, outcomes] = tr.path(r);
    const double p = tr.final(r).p;
    return Explanation{world, replay(d, m, b.worlds[world].first, plan, outcomes), p,
                       p / out.evidence};
  };
  const int best = tracks.front().best(1).at(0);
  out.consistent = true;
  out.perceived.reset();
  out.best = explanation(tracks.front(), best);
  out.explained = explainedSituation(b.worlds[out.best.world].first, out.best.event);
  // The concrete state (the layer holds its class's representative), and
  // its own mass by a separate pass when relabeled histories, maybe of
  // other states of the class, reached its node (the literals of a whole
  // state prune that pass to almost nothing).
  out.state = out.explained.state(d);
  const int node = tracks.front().final(best).node;
  const double mass = f.mixed[node]
                          ? literalGoalProbability(d, m, b, plan, stateLiterals(d, out.state))
                          : f.mass[node];
  out.state_posterior = mass * likelihood[node] / out.evidence;
  const std::vector<int> top = alt.best(static_cast<size_t>(k) + 1);
  if (static_cast<int>(top.size()) == k + 1) *weakest = alt.final(top.back()).p;
  for (int r : top) {
    Explanation x = explanation(alt, r);
    if (x.world == out.best.world && x.event == out.best.event) continue;
    if (static_cast<int>(out.alternatives.size()) < k) out.alternatives.push_back(std::move(x));
  }
  return out;
}

}  // namespace

Diagnosis diagnoseLumping(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
                          const Percepts& percepts, Preference preference, int k_alternatives,
                          int lump_from, const SensorModel& sensor, bool drop_states) {
  const SplitPercepts split = splitPercepts(sensor, percepts);
  std::optional<LikelihoodTable> table;
  if (!split.soft.empty()) table.emplace(d, sensor, split.soft);
  const LikelihoodTable* soft = table ? &*table : nullptr;
  double weakest = 0;
  // Dropping states needs the preference to rank by weight alone.
  if (drop_states && soft && preference == Preference::kMap && !b.worlds.empty()) {
    SoftBound bound(d, plan, *soft);
    Diagnosis g = diagnoseSplit(d, m, b, plan, percepts, split, soft, preference, k_alternatives,
                                lump_from, &bound, &weakest);
    g.dropped = bound.dropped();
    if (bound.certifies(weakest, g.evidence)) return g;
  }
  return diagnoseSplit(d, m, b, plan, percepts, split, soft, preference, k_alternatives, lump_from,
                       nullptr, &weakest);
}

}  // namespace pegaso
