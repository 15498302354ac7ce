#include "reasoning/internal/forward_pass.h"

#include <algorithm>
#include <utility>

namespace pegaso::viterbi {

namespace {

// The forward pass of one diagnosis into `f`, a depth at a time.
class ForwardPass {
 public:
  ForwardPass(const Domain& d, const FailureModel& m, const Plan& plan,
              const PerceptMatcher& matcher, const DeadPayloads& dead, int lump_from,
              SoftBound* bound, Forward& f)
      : d_(d),
        m_(m),
        plan_(plan),
        matcher_(matcher),
        settled_(d, plan, matcher),
        dead_(dead),
        lump_from_(lump_from),
        bound_(bound),
        f_(f) {}

  void run(const Belief& b) {
    const size_t n = plan_.size();
    if (f_.moves.size() < n) f_.moves.resize(n);
    f_.mass.clear();
    f_.mixed.clear();
    f_.worlds.clear();
    f_.sizes.clear();
    f_.probs.clear();
    f_.last.reset(b.worlds[0].first, static_cast<int>(b.worlds.size()));
    // Lumping costs a walk per successor, and a second pass when the explained
    // state's node merged relabeled histories: it only pays on large layers,
    // so it starts with the first layer of lump_from states or more.
    lumping_ = static_cast<int>(b.worlds.size()) >= lump_from_;
    for (int w = 0; w < static_cast<int>(b.worlds.size()); ++w) addWorld(b, w);
    f_.sizes.push_back(f_.last.size());
    for (size_t t = 0; t < n; ++t) expand(t);
  }

 private:
  // Whether s at `depth` may still lead to an agreeing leaf (at the last
  // depth: whether it agrees).
  template <class S>
  bool keep(const S& s, size_t depth) const {
    return depth == plan_.size() ? matcher_.matches(s) : settled_.viable(s, depth);
  }

  // World w of the belief as a state of depth 0, unless no leaf below it agrees.
  void addWorld(const Belief& b, int w) {
    const auto& [s, p] = b.worlds[w];
    if (!(p > 0) || !keep(s, 0)) return;
    StateLayer& layer = f_.last;
    bool relabeled = false;
    int node;
    if (lumping_) {
      std::vector<uint64_t> key(layer.width());
      PackedState packed{reinterpret_cast<int8_t*>(key.data()), s.numPayloads()};
      s.pack(packed.bytes);
      relabeled = dead_.canonicalise(packed, 0);
      node = layer.internPacked(key.data());
    } else {
      node = layer.intern(s);
    }
    if (node == static_cast<int>(f_.mass.size())) {
      f_.mass.push_back(0);
      f_.mixed.push_back(0);
    }
    f_.mass[node] += p;
    f_.mixed[node] |= relabeled;
    f_.worlds.push_back({p, w, node, 0, 0, 0});
  }

  // Depth t + 1 from depth t by plan[t]: the successors that may still
  // agree, their mass, and the branches to them.
  void expand(size_t t) {
    StateLayer& layer = f_.last;
    Transitions& mv = f_.moves[t];
    mv.offsets.assign(layer.size() + 1, 0);
    mv.branches.clear();
    mv.branches.reserve(static_cast<size_t>(layer.size()) * 2);
    f_.next_mass.clear();
    f_.next_mixed.clear();
    bool relabeled = false;  // the branch admit has just let through
    // The successors of a layer not lumped yet get the whole walk.
    const bool fresh = !lumping_ && layer.size() >= lump_from_;
    lumping_ = lumping_ || fresh;
    auto record = [&](int from, int j, const Outcome& o, int to) {
      if (to == static_cast<int>(f_.next_mass.size())) {
        f_.next_mass.push_back(0);
        f_.next_mixed.push_back(0);
      }
      f_.next_mass[to] += f_.mass[from] * o.p;
      f_.next_mixed[to] |= f_.mixed[from] | relabeled;
      mv.branches.push_back({to, f_.probs.index(o.p, j), static_cast<int8_t>(j), !o.success,
                             o.exogenous.type != ExogenousType::kNone});
      mv.offsets[from + 1] = static_cast<int>(mv.branches.size());
    };
    const bool dropping = bound_ && t > 0;
    if (dropping) bound_->mark(layer, f_.mass, t, &f_.drop);
    auto admit = [&](PackedState& s, int from, const Outcome&) {
      if ((dropping && f_.drop[from]) || !keep(s, t + 1)) return false;
      relabeled = lumping_ && (fresh ? dead_.canonicalise(s, t + 1)
                                     : dead_.canonicalise(s, layer.words(from), t + 1));
      return true;
    };
    expandLayer(d_, m_, layer, plan_[t], &f_.next, admit, record);
    for (size_t i = 0; i + 1 < mv.offsets.size(); ++i)
      mv.offsets[i + 1] = std::max(mv.offsets[i + 1], mv.offsets[i]);
    std::swap(layer, f_.next);
    std::swap(f_.mass, f_.next_mass);
    std::swap(f_.mixed, f_.next_mixed);
    f_.sizes.push_back(layer.size());
  }

  const Domain& d_;
  const FailureModel& m_;
  const Plan& plan_;
  const PerceptMatcher& matcher_;
  const SettledFilter settled_;
  const DeadPayloads& dead_;
  const int lump_from_;
  SoftBound* const bound_;
  Forward& f_;
  bool lumping_ = false;  // whether the layers from here on are lumped
};

}  // namespace

void forwardPass(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
                 const PerceptMatcher& matcher, const DeadPayloads& dead, int lump_from,
                 SoftBound* bound, Forward& f) {
  ForwardPass(d, m, plan, matcher, dead, lump_from, bound, f).run(b);
}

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

}  // namespace pegaso::viterbi
