// Which runs a Monte Carlo makes and with which seeds (docs/design.md,
// "Monte Carlo"): run i of an MC with seed S depends on (S, i) alone.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pegaso::mc {

// The seed of run i: the (i + 1)-th output of splitmix64 started at S.
uint64_t runSeed(uint64_t seed, int64_t index);

// Shard K of N (1 <= K <= N) runs the indices i with i % N == K - 1.
struct Shard {
  int64_t k = 1, n = 1;
  bool operator==(const Shard&) const = default;
  bool holds(int64_t index) const { return index % n == k - 1; }
  // "K/N".
  std::string text() const;
};

// Parses "K/N" (decimal digits, 1 <= K <= N <= 1000000); throws
// InputError("<what>: ...") otherwise.
Shard parseShard(const std::string& text, const std::string& what);

// The indices in [0, runs) of the shard, in increasing order.
std::vector<int64_t> shardIndices(int64_t runs, const Shard& shard);

}  // namespace pegaso::mc
