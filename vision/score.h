// Scoring percepts against the true ones: per percept type, how often a
// true atom was perceived 1, 0 or unknown, and the same for a false atom.
#pragma once

#include <array>
#include <string>

#include "reasoning/percept.h"

namespace pegaso::vision {

class Confusion {
 public:
  // `truth` and `perceived` list the same atoms in the same order (both
  // from pegaso::perceptsOf's vocabulary); truth's values are 0 or 1.
  void add(const Percepts& truth, const Percepts& perceived);
  // The counts of `other` added to these.
  void add(const Confusion& other);

  // counts(kind, truth, perceived): truth 1 or 0; perceived 1, 0 or -1 (unknown).
  long count(PerceptKind kind, int truth, int perceived) const;
  // Of the atoms perceived 1, the share that are true (1 when none is).
  double precision(PerceptKind kind) const;
  // Of the true atoms, the share perceived 1 (an unknown counts as missed).
  double recall(PerceptKind kind) const;
  long atoms() const;

  // One line a percept type: the six counts, precision and recall.
  std::string table() const;

 private:
  // [kind][truth 1, 0][perceived 1, 0, unknown]
  std::array<std::array<std::array<long, 3>, 2>, 4> n_{};
};

const char* kindName(PerceptKind kind);

}  // namespace pegaso::vision
