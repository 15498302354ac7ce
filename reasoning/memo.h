// A bounded memo of a pure function (docs/design.md, "Monte Carlo"): each
// value is computed once per key and shared after, until the memo holds
// `capacity` keys and is emptied. The key must hold everything the value
// depends on. Safe to use from several threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <utility>
#include <vector>

#include "reasoning/action.h"
#include "reasoning/belief.h"
#include "reasoning/percept.h"
#include "reasoning/state.h"

namespace pegaso {

template <class Key, class Value, class Hash>
class Memo {
 public:
  explicit Memo(size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {}

  // The value remembered for key, else compute()'s, remembered. What
  // compute throws passes and nothing is remembered.
  template <class Compute>
  std::shared_ptr<const Value> get(const Key& key, Compute compute) {
    {
      std::lock_guard lock(m_);
      if (auto it = table_.find(key); it != table_.end()) return it->second;
    }
    // Computed outside the lock: another thread's keys need not wait.
    auto value = std::make_shared<const Value>(compute());
    std::lock_guard lock(m_);
    ++misses_;
    if (table_.size() >= capacity_) table_.clear();
    table_.emplace(key, value);
    return value;
  }

  size_t size() const {  // keys remembered now
    std::lock_guard lock(m_);
    return table_.size();
  }
  int64_t misses() const {  // values computed so far
    std::lock_guard lock(m_);
    return misses_;
  }

 private:
  size_t capacity_;
  mutable std::mutex m_;
  std::unordered_map<Key, std::shared_ptr<const Value>, Hash> table_;
  int64_t misses_ = 0;
};

// A start (a known state, or a belief) and a plan from it, with the percepts
// seen after it (empty where none are).
template <class From>
struct StartPlanKey {
  From from;
  Plan plan;
  Percepts percepts;
  bool operator==(const StartPlanKey&) const = default;
};
using PlanKey = StartPlanKey<State>;
using BeliefPlanKey = StartPlanKey<Belief>;

struct PlanKeyHash {
  size_t operator()(const PlanKey& k) const;
};
struct BeliefPlanKeyHash {
  size_t operator()(const BeliefPlanKey& k) const;
};

}  // namespace pegaso
