// Lumping of "dead" payloads in the layers of diagnosis. At depth t, a
// payload that no step of plan[t..] names (goTo, grasp, moveTo, as x or y)
// and that no known percept places (isOn about it or onto it, isClear of
// it) can never move again, and nothing below depends on which one it is:
// poss (Clear of the place of a goTo or moveTo, and of a grasped payload),
// the outcome lists (fall and shift concern the acted payload, shift
// ranges over clear landmarks) and the percepts only see that some payload
// is there. The held payload and the end effector's place stay named (the
// gripper and the arm refer to them). States that differ only by a
// permutation of their dead payloads thus have the same outcome lists, in
// the same order, below them, and one canonical representative stands for
// all of them: the Viterbi over the representatives finds the same leaves,
// and a leaf's concrete state is recovered by replaying its outcomes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "reasoning/action.h"
#include "reasoning/belief.h"
#include "reasoning/internal/state_layer.h"
#include "reasoning/percept.h"

namespace pegaso {

class DeadPayloads {
 public:
  DeadPayloads(const Domain& d, const Belief& b, const Plan& plan, const Percepts& percepts);

  // Relabels the dead payloads of s at `depth` so that every state of its
  // class gets the same bytes: dead payloads are numbered, lowest id first,
  // in the order met walking the towers bottom-up, the towers on landmarks
  // by landmark, then those on ground by the first named payload in them
  // (towers of dead payloads only, by height: equal ones are identical).
  // Returns whether s changed.
  bool canonicalise(PackedState& s, size_t depth) const;
  // The same for s, a successor at `depth` of `parent` (packed words of a
  // canonical state of depth - 1): most successors are canonical already,
  // and this sees it at a fraction of the cost of the walk. (The form only
  // decides which states merge: a state left in another form of its class
  // is merely not merged.)
  bool canonicalise(PackedState& s, const uint64_t* parent, size_t depth) const {
    if (count_[depth] < 2 || staysCanonical(parent, s, depth)) return false;
    return canonicalise(s, depth);
  }

 private:
  // Whether x is dead at `depth` in a state holding `holding` with the end
  // effector at `ee`.
  bool dead(int x, size_t depth, PlaceId holding, PlaceId ee) const {
    return static_cast<size_t>(from_[x]) <= depth && x != holding && x != ee;
  }
  bool staysCanonical(const uint64_t* parent, const PackedState& s, size_t depth) const;
  const Domain& d_;
  // Per payload, the first depth where it is dead unless held or under the
  // end effector (past the plan: never). A payload that stands where it
  // stood in every world, as long as no step has moved it, is left out:
  // every state has it there, lumping it would merge nothing.
  std::vector<int> from_;
  std::vector<int> count_;  // per depth, how many payloads have from_ <= depth
};

}  // namespace pegaso
