#include "bench/mc/seeds.h"

#include <charconv>

#include "reasoning/error.h"

namespace pegaso::mc {
namespace {

constexpr int64_t kMaxShards = 1000000;

// A decimal number, digits only, in [1, kMaxShards]; 0 otherwise.
int64_t shardNumber(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return 0;
  int64_t v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size() || v > kMaxShards) return 0;
  return v;
}

}  // namespace

uint64_t runSeed(uint64_t seed, int64_t index) {
  uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (static_cast<uint64_t>(index) + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::string Shard::text() const { return std::to_string(k) + "/" + std::to_string(n); }

Shard parseShard(const std::string& text, const std::string& what) {
  const size_t slash = text.find('/');
  Shard s;
  if (slash != std::string::npos) {
    s.k = shardNumber(text.substr(0, slash));
    s.n = shardNumber(text.substr(slash + 1));
  }
  if (slash == std::string::npos || s.k == 0 || s.n == 0 || s.k > s.n)
    throw InputError(what + ": expected K/N with 1 <= K <= N <= " + std::to_string(kMaxShards) +
                     ", got '" + text + "'");
  return s;
}

std::vector<int64_t> shardIndices(int64_t runs, const Shard& shard) {
  std::vector<int64_t> out;
  for (int64_t i = shard.k - 1; i < runs; i += shard.n) out.push_back(i);
  return out;
}

}  // namespace pegaso::mc
