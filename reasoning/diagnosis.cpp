#include "reasoning/diagnosis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "reasoning/error.h"
#include "reasoning/expected_probability.h"
#include "reasoning/lumping.h"
#include "reasoning/scratch.h"
#include "reasoning/soft_bound.h"
#include "reasoning/state_layer.h"

namespace pegaso {

Preference parsePreference(const std::string& name) {
  if (name == "map") return Preference::kMap;
  if (name == "paper") return Preference::kPaper;
  throw InputError("preference '" + name + "' is neither map nor paper");
}

const char* preferenceName(Preference p) { return p == Preference::kMap ? "map" : "paper"; }

namespace {

// A surviving history prefix of one depth: its cost (P, exogenous and
// failed counts) and where it comes from. A depth keeps its prefixes in the
// tie order, so an index there is a rank.
struct Entry {
  double p = 0;
  int32_t parent = 0;  // index in the previous depth; the world at depth 0
  int32_t node = 0;    // its state in the layer
  int16_t exo = 0, fail = 0;
  int16_t outcome = 0;  // the outcome index of this step
};

// One branch of the layer being expanded, in 8 bytes (the transitions of
// every depth are kept until the Viterbi: their memory is much of the cost).
struct Branch {
  int32_t to;
  uint16_t p;  // its probability, an index in Probabilities
  int8_t outcome;
  bool fail : 1, exo : 1;
};

// The branches of one layer: those of node i are offsets[i] .. offsets[i+1].
struct Transitions {
  std::vector<int> offsets;
  std::vector<Branch> branches;
};

// The distinct probabilities of the outcomes of a plan: for each success
// probability of an action (at most 3 per place) a handful (success,
// failure without or with each row, a shift's share for each number of
// clear landmarks), below the 65536 an index can tell apart.
struct Probabilities {
  std::vector<double> values;
  // The index last given to the outcome of each index: the same one, most
  // of the time, for the nodes of one step.
  std::array<uint16_t, 128> last{};  // outcome indices are below 3 + 125 landmarks
  void clear() {
    values.clear();
    last.fill(0);
  }
  uint16_t index(double p, int outcome) {
    uint16_t& hint = last[outcome];
    if (hint < values.size() && values[hint] == p) return hint;
    for (size_t i = values.size(); i-- > 0;)
      if (values[i] == p) return hint = static_cast<uint16_t>(i);
    values.push_back(p);
    return hint = static_cast<uint16_t>(values.size() - 1);
  }
};

bool sameP(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); }

// Whether a costs strictly less than b under the preference (equal costs
// are decided by the tie order, elsewhere).
inline bool better(Preference pref, const Entry& a, const Entry& b) {
  const bool same_p = sameP(a.p, b.p);
  if (pref == Preference::kMap && !same_p) return a.p > b.p;
  if (a.exo != b.exo) return a.exo < b.exo;
  if (a.fail != b.fail) return a.fail < b.fail;
  return pref == Preference::kPaper && !same_p && a.p > b.p;
}

// The Viterbi table of one preference: per depth, up to `capacity` best
// prefixes per distinct state, in the tie order. Extending the prefixes of
// a depth in rank order, each by its outcomes in their tie order, makes the
// candidates arrive in the tie order of the next depth (the tie order is
// lexicographic, and the prefixes of one depth are distinct sequences), so
// a candidate only displaces an earlier one when it costs strictly less.
class Track {
 public:
  // Empties the table for a new pass, keeping its memory.
  void reset(Preference pref, int capacity) {
    pref_ = pref;
    cap_ = capacity;
    used_ = 0;
  }

  // A depth of `nodes` useful states (numbered 0 .. nodes-1 in `slot_of`).
  void begin(int nodes) {
    slots_.resize(static_cast<size_t>(nodes) * cap_);
    ids_.resize(slots_.size());
    counts_.assign(nodes, 0);
    candidates_ = 0;
  }
  // Offers a prefix ending in the useful state numbered c.
  void offer(const Entry& e, int c) {
    const size_t base = static_cast<size_t>(c) * cap_;
    const int id = candidates_++;
    int n = counts_[c], at = n;
    while (at > 0 && better(pref_, e, slots_[base + at - 1])) --at;
    if (at >= cap_) return;
    for (int i = std::min(n, cap_ - 1); i > at; --i) {
      slots_[base + i] = slots_[base + i - 1];
      ids_[base + i] = ids_[base + i - 1];
    }
    slots_[base + at] = e;
    ids_[base + at] = id;
    counts_[c] = std::min(n + 1, cap_);
  }
  // Keeps the survivors as the new depth, in the order they arrived.
  void end() {
    where_.assign(candidates_, -1);
    size_t survivors = 0;
    for (size_t node = 0; node < counts_.size(); ++node) {
      for (int i = 0; i < counts_[node]; ++i) where_[ids_[node * cap_ + i]] = node * cap_ + i;
      survivors += counts_[node];
    }
    if (used_ == depths_.size()) depths_.emplace_back();
    auto& depth = depths_[used_++];
    depth.clear();
    depth.reserve(survivors);
    for (int32_t slot : where_)
      if (slot >= 0) depth.push_back(slots_[slot]);
  }
  // The next depth from the branches of each node of the last one, into
  // the useful states only (slot_of: a useful state's number, else -1).
  void step(const Transitions& t, const Probabilities& probs, const std::vector<int32_t>& slot_of,
            int useful) {
    begin(useful);
    const auto& prev = depths_[used_ - 1];
    for (int r = 0; r < static_cast<int>(prev.size()); ++r) {
      const Entry& pe = prev[r];
      for (int k = t.offsets[pe.node]; k < t.offsets[pe.node + 1]; ++k) {
        const Branch& b = t.branches[k];
        const int c = slot_of[b.to];
        if (c < 0) continue;
        offer({pe.p * probs.values[b.p], r, b.to, static_cast<int16_t>(pe.exo + b.exo),
               static_cast<int16_t>(pe.fail + b.fail), b.outcome},
              c);
      }
    }
    end();
  }
  // Multiplies each complete prefix's P by the likelihood of its final
  // state (the same for every prefix of a state: their order stays).
  void weigh(const std::vector<double>& likelihood) {
    for (Entry& e : depths_[used_ - 1]) e.p *= likelihood[e.node];
  }
  // The `count` best complete prefixes, best first.
  std::vector<int> best(size_t count) const {
    const auto& last = depths_[used_ - 1];
    std::vector<int> pool(last.size()), out;
    for (size_t r = 0; r < pool.size(); ++r) pool[r] = static_cast<int>(r);
    while (out.size() < count && !pool.empty()) {
      size_t b = 0;  // ranks ascend in the pool: the first of equal costs wins
      for (size_t i = 1; i < pool.size(); ++i)
        if (better(pref_, last[pool[i]], last[pool[b]])) b = i;
      out.push_back(pool[b]);
      pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(b));
    }
    return out;
  }
  const Entry& final(int r) const { return depths_[used_ - 1][r]; }
  // The world and the outcome index of each step of a complete prefix.
  std::pair<int, std::vector<int>> path(int r) const {
    std::vector<int> outcomes(used_ - 1);
    for (size_t depth = used_ - 1; depth > 0; --depth) {
      const Entry& e = depths_[depth][r];
      outcomes[depth - 1] = e.outcome;
      r = e.parent;
    }
    return {depths_[0][r].parent, outcomes};
  }

  size_t capacityBytes() const {
    size_t entries = slots_.capacity();
    for (auto& depth : depths_) entries += depth.capacity();
    return entries * sizeof(Entry) +
           (ids_.capacity() + counts_.capacity() + where_.capacity()) * sizeof(int);
  }

 private:
  Preference pref_ = Preference::kMap;
  int cap_ = 1;
  std::vector<std::vector<Entry>> depths_;  // the first used_ are this pass's
  size_t used_ = 0;
  // The depth being built: slots per node, the arrival number of each.
  std::vector<Entry> slots_;
  std::vector<int> ids_, counts_;
  std::vector<int32_t> where_;
  int candidates_ = 0;
};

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

// P(soft | s) for each state of the last depth (1 when there are none: the
// hard percepts alone decided which states agree). A lumped node stands for
// its class, whose states the percepts cannot tell apart (lumping.h).
void finalLikelihoods(const Domain& d, const SensorModel& sensor, const Percepts& soft,
                      const StateLayer& last, std::vector<double>* out) {
  out->assign(last.size(), 1.0);
  if (soft.empty()) return;
  const LikelihoodTable likelihood(d, sensor, soft);
  State s = last.shape();
  for (int i = 0; i < last.size(); ++i) {
    last.load(i, &s);
    (*out)[i] = likelihood(s);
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

// diagnoseLumping with the percepts split, dropping states by `bound` if
// set; *weakest: the weight of the (k+1)-th best leaf kept (0 if fewer).
Diagnosis diagnoseSplit(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
                        const Percepts& percepts, const SensorModel& sensor,
                        const SplitPercepts& split, Preference preference, int k_alternatives,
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
  finalLikelihoods(d, sensor, split.soft, f.last, &likelihood);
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
    if (!split.soft.empty()) tr.weigh(likelihood);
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
  double weakest = 0;
  // Dropping states needs the preference to rank by weight alone.
  if (drop_states && !split.soft.empty() && preference == Preference::kMap && !b.worlds.empty()) {
    const LikelihoodTable table(d, sensor, split.soft);
    SoftBound bound(d, plan, table);
    Diagnosis g = diagnoseSplit(d, m, b, plan, percepts, sensor, split, preference, k_alternatives,
                                lump_from, &bound, &weakest);
    g.dropped = bound.dropped();
    if (bound.certifies(weakest, g.evidence)) return g;
  }
  return diagnoseSplit(d, m, b, plan, percepts, sensor, split, preference, k_alternatives,
                       lump_from, nullptr, &weakest);
}

}  // namespace pegaso
