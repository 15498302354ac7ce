// A scripted world for the monitor's tests: it shows scripted percepts,
// one list a look, and counts the looks.
#pragma once

#include <deque>
#include <stdexcept>
#include <utility>

#include "controller/monitor/world.h"

namespace pegaso::monitor {

// A world that shows scripted percepts, one list a look, and counts the looks.
class LookingWorld : public World {
 public:
  LookingWorld(const Domain& d, std::deque<Percepts> looks, State truth)
      : d_(d), looks_(std::move(looks)), truth_(std::move(truth)) {}
  void execute(const Action& a) override { executed.push_back(a); }
  Observation observe() override {
    if (looks_.empty()) throw std::logic_error("the script has no more looks");
    ++observed;
    Percepts p = std::move(looks_.front());
    looks_.pop_front();
    return {p, stateFromPercepts(d_, p)};
  }
  Truth truth() const override {
    Truth t;
    t.state = truth_;
    return t;
  }

  Plan executed;
  int observed = 0;

 private:
  const Domain& d_;
  std::deque<Percepts> looks_;
  State truth_;
};

}  // namespace pegaso::monitor
