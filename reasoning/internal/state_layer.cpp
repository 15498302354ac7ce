#include "reasoning/internal/state_layer.h"

#include <algorithm>

namespace pegaso {

namespace {

// Folded 128-bit product: one multiplication mixes every bit of a and b.
inline uint64_t mix(uint64_t a, uint64_t b) {
  const unsigned __int128 r = static_cast<unsigned __int128>(a) * b;
  return static_cast<uint64_t>(r) ^ static_cast<uint64_t>(r >> 64);
}

// A 64-bit hash of packed words (the scheme of wyhash).
uint64_t hashWords(const uint64_t* w, int n) {
  uint64_t h = 0x9E3779B97F4A7C15ull;
  for (int i = 0; i < n; ++i) h = mix(h ^ w[i], 0xBF58476D1CE4E5B9ull);
  return mix(h, 0x94D049BB133111EBull);
}

}  // namespace

void StateLayer::reset(const State& shape, int expected) {
  width_ = (shape.packedSize() + 7) / 8;
  key_.assign(width_, 0);
  shape_ = shape;
  size_ = 0;
  words_.clear();
  words_.reserve(static_cast<size_t>(expected) * width_);
  size_t slots = 64;
  while (slots < 2 * static_cast<size_t>(expected)) slots *= 2;
  table_.assign(slots, 0);
}

State StateLayer::state(int i) const {
  State s = shape_;
  load(i, &s);
  return s;
}

int StateLayer::intern(const State& s) {
  // The padding bytes of the last word stay 0.
  s.pack(reinterpret_cast<int8_t*>(key_.data()));
  return internPacked(key_.data());
}

int StateLayer::internPacked(const uint64_t* key) {
  const uint64_t h = hashWords(key, width_);
  const uint64_t tag = h & 0xFFFFFFFF00000000ull;
  const size_t mask = table_.size() - 1;
  size_t slot = h & mask;
  for (uint64_t e; (e = table_[slot]) != 0; slot = (slot + 1) & mask) {
    if ((e & 0xFFFFFFFF00000000ull) != tag) continue;
    const int i = static_cast<int>(e & 0xFFFFFFFFull) - 1;
    const uint64_t* w = &words_[static_cast<size_t>(i) * width_];
    if (std::equal(w, w + width_, key)) return i;
  }
  table_[slot] = tag | static_cast<uint64_t>(size_ + 1);
  words_.insert(words_.end(), key, key + width_);
  if (2 * static_cast<size_t>(++size_) > table_.size()) rehash(table_.size() * 2);
  return size_ - 1;
}

void StateLayer::rehash(size_t slots) {
  table_.assign(slots, 0);
  const size_t mask = slots - 1;
  for (int i = 0; i < size_; ++i) {
    const uint64_t h = hashWords(&words_[static_cast<size_t>(i) * width_], width_);
    size_t slot = h & mask;
    while (table_[slot] != 0) slot = (slot + 1) & mask;
    table_[slot] = (h & 0xFFFFFFFF00000000ull) | static_cast<uint64_t>(i + 1);
  }
}

}  // namespace pegaso
