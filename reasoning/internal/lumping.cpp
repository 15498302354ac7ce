#include "reasoning/internal/lumping.h"

#include <algorithm>
#include <utility>

namespace pegaso {

namespace {
constexpr int kMaxPlaces = 128;  // place ids fit in int8 (State::pack)
}

DeadPayloads::DeadPayloads(const Domain& d, const Belief& b, const Plan& plan,
                           const Percepts& percepts)
    : d_(d), from_(d.numPayloads(), 0), count_(plan.size() + 1, 0) {
  const int np = d.numPayloads(), n = static_cast<int>(plan.size());
  // The first step that moves each payload; -1 for one a percept places.
  std::vector<int> first_move(np, n);
  auto place = [&](PlaceId p) {
    if (d.isPayload(p)) first_move[p] = -1;
  };
  for (const Percept& p : percepts) {
    if (!p.known()) continue;
    if (p.kind == PerceptKind::kIsOn) place(p.x);
    if (p.kind == PerceptKind::kIsOn || p.kind == PerceptKind::kIsClear) place(p.y);
  }
  for (int t = 0; t < n; ++t) {
    const Action& a = plan[t];
    if (d.isPayload(a.x)) from_[a.x] = t + 1;
    if (a.type == ActionType::kMoveTo && d.isPayload(a.y)) from_[a.y] = t + 1;
    if (a.type != ActionType::kGoTo && d.isPayload(a.x) && first_move[a.x] == n)
      first_move[a.x] = t;
  }
  for (int x = 0; x < np; ++x) {
    bool fixed = true;
    for (const auto& [w, p] : b.worlds)
      fixed = fixed && w.support(x) == b.worlds[0].first.support(x);
    if (first_move[x] < 0) from_[x] = n + 1;
    if (fixed) from_[x] = std::max(from_[x], first_move[x] + 1);
    for (int t = from_[x]; t <= n; ++t) ++count_[t];
  }
}

// The walk of canonicalise meets the dead payloads in the parent's order
// when they are the same ones and at most one payload moved, a clear one
// that is not dead, from and onto places that are not dead: then no dead
// payload changes towers, and no tower on ground gets another first named
// payload (that would take a dead payload right under the moved one).
bool DeadPayloads::staysCanonical(const uint64_t* parent_words, const PackedState& s,
                                  size_t depth) const {
  if (depth == 0 || count_[depth] != count_[depth - 1]) return false;
  // The parent's bytes as State::pack lays them out.
  const int np = s.numPayloads();
  const int8_t* p = reinterpret_cast<const int8_t*>(parent_words);
  const PlaceId p_holding = p[np], p_ee = p[np + 1];
  auto pinned = [&](PlaceId y) {
    return d_.isPayload(y) && static_cast<size_t>(from_[y]) <= depth ? y : -1;
  };
  const PlaceId h0 = pinned(p_holding), e0 = pinned(p_ee);
  const PlaceId h1 = pinned(s.holding()), e1 = pinned(s.ee());
  if (!((h0 == h1 && e0 == e1) || (h0 == e1 && e0 == h1))) return false;
  int moved = -1;
  for (int x = 0; x < np; ++x) {
    if (p[x] == s.support(x)) continue;
    if (moved >= 0) return false;
    moved = x;
  }
  if (moved < 0) return true;
  auto dead_there = [&](PlaceId y) { return d_.isPayload(y) && dead(y, depth, p_holding, p_ee); };
  if (dead_there(moved) || dead_there(p[moved]) || dead_there(s.support(moved))) return false;
  for (int z = 0; z < np; ++z)
    if (p[z] == moved) return false;
  return true;
}

bool DeadPayloads::canonicalise(PackedState& s, size_t depth) const {
  if (count_[depth] < 2) return false;
  const int np = s.numPayloads();
  const PlaceId holding = s.holding(), ee = s.ee();
  auto isDead = [&](int x) { return dead(x, depth, holding, ee); };
  // What stands on each payload or landmark, and the payloads on ground
  // (the bottoms of the towers there).
  int8_t above[kMaxPlaces];
  std::fill(above, above + d_.l0(), int8_t{-1});
  int bottoms[kMaxPlaces], nbottoms = 0;
  for (int x = 0; x < np; ++x) {
    const PlaceId y = s.support(x);
    if (y == d_.ground())
      bottoms[nbottoms++] = x;
    else if (y >= 0)
      above[y] = static_cast<int8_t>(x);
  }
  int order[kMaxPlaces], n = 0;
  auto walk = [&](int x) {
    for (; x >= 0; x = above[x])
      if (isDead(x)) order[n++] = x;
  };
  for (int j = 0; j < d_.numLandmarks(); ++j) walk(above[d_.landmark(j)]);
  // A tower on ground: the first named payload in it, else np + its height;
  // in that order (insertion sort: there are few).
  int key[kMaxPlaces];
  for (int i = 0; i < nbottoms; ++i) {
    int x = bottoms[i], h = 0;
    while (x >= 0 && isDead(x)) x = above[x], ++h;
    key[i] = x >= 0 ? x : np + h;
    for (int k = i; k > 0 && key[k - 1] > key[k]; --k) {
      std::swap(key[k - 1], key[k]);
      std::swap(bottoms[k - 1], bottoms[k]);
    }
  }
  for (int i = 0; i < nbottoms; ++i) walk(bottoms[i]);
  // order[i] becomes the i-th dead id; the others keep theirs.
  int8_t relabel[kMaxPlaces];
  bool same = true;
  for (int x = 0; x < np; ++x) relabel[x] = static_cast<int8_t>(x);
  int id = 0;
  for (int i = 0; i < n; ++i, ++id) {
    while (!isDead(id)) ++id;
    relabel[order[i]] = static_cast<int8_t>(id);
    same = same && order[i] == id;
  }
  if (same) return false;
  // Every dead payload met once (always so in a state of the theory).
  while (id < np && !isDead(id)) ++id;
  if (id != np) return false;
  int8_t support[kMaxPlaces];
  for (int x = 0; x < np; ++x) {
    const PlaceId y = s.support(x);
    support[relabel[x]] = static_cast<int8_t>(d_.isPayload(y) ? relabel[y] : y);
  }
  for (int x = 0; x < np; ++x) s.setOn(x, support[x]);
  return true;
}

}  // namespace pegaso
