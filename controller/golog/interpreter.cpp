#include "controller/golog/interpreter.h"

#include <deque>
#include <set>
#include <stdexcept>

#include "controller/golog/eval.h"
#include "reasoning/error.h"

namespace pegaso::golog {

Limits Limits::fromSpec(const ControllerSpec& c) {
  Limits l;
  l.max_depth = c.max_depth;
  l.max_traces = c.max_traces;
  return l;
}

std::string Bounds::describe() const {
  std::string s;
  auto add = [&](bool hit, const char* name) {
    if (hit) s += (s.empty() ? "" : ", ") + std::string(name);
  };
  add(depth, "max_depth");
  add(traces, "max_traces");
  add(calls, "max_calls");
  add(steps, "max_steps");
  add(nesting, "max_nesting");
  return s;
}

Bounds& Bounds::operator|=(const Bounds& o) {
  depth |= o.depth;
  traces |= o.traces;
  calls |= o.calls;
  steps |= o.steps;
  nesting |= o.nesting;
  return *this;
}

namespace {

// The depth-first search of Do. The rest of the program is a chain of
// continuations on the C++ stack; states and evaluators are kept per depth.
class Search {
 public:
  Search(const Library& lib, const Goal& goal, const Limits& limits, const FindPath& find_path,
         const State& s0)
      : lib_(lib), goal_(goal), limits_(limits), find_path_(find_path) {
    grow(s0);
  }

  Traces run(int proc, const std::vector<PlaceId>& args) {
    const Proc& p = lib_.procs().at(proc);
    if (args.size() != p.params.size())
      throw std::invalid_argument("procedure '" + p.name + "' takes " +
                                  std::to_string(p.params.size()) + " arguments");
    std::vector<PlaceId> frame(p.frame_size, 0);
    std::copy(args.begin(), args.end(), frame.begin());
    exec(*p.body, frame.data(), nullptr);
    return std::move(out_);
  }

 private:
  // A program to run after the current one. `mark` >= 0 marks the end of a
  // loop iteration that began when the trace had `mark` actions.
  // A continuation in a sequence runs its steps from `step` on.
  struct Cont {
    const Program* prog;
    PlaceId* env;
    const Cont* next;
    int mark;
    size_t step = 0;
  };

  int depth() const { return static_cast<int>(trace_.size()); }
  Evaluator& eval() { return evals_[depth()]; }

  // Counts one program step; false when the search must stop.
  bool tick() {
    if (stop_) return false;
    if (++steps_ > limits_.max_steps) {
      out_.bounded.steps = stop_ = true;
      return false;
    }
    return true;
  }

  // False, and the bound reported, when the path holds max_nesting steps.
  bool roomToNest() {
    if (nesting_ < limits_.max_nesting) return true;
    out_.bounded.nesting = true;
    return false;
  }

  // Runs p, then k; a path that would hold more than max_nesting steps
  // at once is cut there.
  void exec(const Program& p, PlaceId* env, const Cont* k) {
    if (!tick() || !roomToNest()) return;
    ++nesting_;
    step(p, env, k);
    --nesting_;
  }

  void step(const Program& p, PlaceId* env, const Cont* k) {
    using K = Program::Kind;
    switch (p.kind) {
      case K::kNil:
        return resume(k);
      case K::kAction:
        return act(p, env, k);
      case K::kTest:
        if (eval().holds(*p.cond, env)) resume(k);
        return;
      case K::kSeq:
        return sequence(p, 0, env, k);
      case K::kChoice:
        for (auto& alt : p.kids) exec(*alt, env, k);
        return;
      case K::kPi:
        return bind(p, 0, env, k);
      case K::kIf:
        if (eval().holds(*p.cond, env)) return exec(*p.kids[0], env, k);
        if (p.kids.size() > 1) return exec(*p.kids[1], env, k);
        return resume(k);
      case K::kWhile: {
        if (!eval().holds(*p.cond, env)) return resume(k);
        Cont again{&p, env, k, depth()};
        return exec(*p.kids[0], env, &again);
      }
      case K::kStar: {
        resume(k);
        Cont again{&p, env, k, depth()};
        return exec(*p.kids[0], env, &again);
      }
      case K::kCall:
        return call(p, env, k);
    }
  }

  void resume(const Cont* k) {
    if (!k) return record();
    if (k->mark == depth()) return;  // an iteration without an action
    if (k->step) return sequence(*k->prog, k->step, k->env, k->next);
    exec(*k->prog, k->env, k->next);
  }

  // The steps of a sequence from the i-th on. Each rest of two or more steps
  // counts as one program step (for max_steps), as a nested sequence would.
  void sequence(const Program& seq, size_t i, PlaceId* env, const Cont* k) {
    if (i + 1 == seq.kids.size()) return exec(*seq.kids[i], env, k);
    if (i > 0 && !tick()) return;
    Cont rest{&seq, env, k, -1, i + 1};
    exec(*seq.kids[i], env, &rest);
  }

  // Each variable holds a level of nesting while it is bound.
  void bind(const Program& p, size_t i, PlaceId* env, const Cont* k) {
    if (i == p.binders.size()) return exec(*p.kids[0], env, k);
    if (!roomToNest()) return;
    const Binder& b = p.binders[i];
    auto [first, last] = sortRange(lib_.domain(), b.sort);
    PlaceId saved = env[b.slot];
    ++nesting_;
    for (PlaceId v = first; v < last && !stop_; ++v) {
      env[b.slot] = v;
      bind(p, i + 1, env, k);
    }
    --nesting_;
    env[b.slot] = saved;
  }

  void call(const Program& p, PlaceId* env, const Cont* k) {
    if (calls_ >= limits_.max_calls) {
      out_.bounded.calls = true;
      return;
    }
    const Proc& callee = lib_.procs()[p.proc];
    std::vector<PlaceId> frame(callee.frame_size, 0);
    for (size_t i = 0; i < p.args.size(); ++i) frame[i] = valueOf(p.args[i], env);
    ++calls_;
    exec(*callee.body, frame.data(), k);
    --calls_;
  }

  void act(const Program& p, PlaceId* env, const Cont* k) {
    Action a;
    a.type = p.action;
    a.x = valueOf(p.args[0], env);
    a.y = p.args.size() > 1 ? valueOf(p.args[1], env) : -1;
    const State& s = states_[depth()];
    if (!poss(lib_.domain(), s, a)) return;
    if (depth() == limits_.max_depth) {
      out_.bounded.depth = true;
      return;
    }
    if (find_path_ && !find_path_(s, a)) return;
    size_t d = trace_.size();
    if (states_.size() == d + 1) {
      grow(progress(lib_.domain(), s, a));
    } else {
      states_[d + 1] = progress(lib_.domain(), s, a);
      evals_[d + 1].setState(states_[d + 1]);
    }
    trace_.push_back(a);
    int calls = calls_;
    calls_ = 0;
    resume(k);
    calls_ = calls;
    trace_.pop_back();
  }

  // One more depth: its state and its evaluator (a deque keeps both in place).
  void grow(State s) {
    states_.push_back(std::move(s));
    evals_.emplace_back(lib_.domain(), &lib_, &goal_);
    evals_.back().setState(states_.back());
  }

  void record() {
    if (seen_.count(trace_)) return;
    if (static_cast<int>(out_.traces.size()) >= limits_.max_traces) {
      out_.bounded.traces = stop_ = true;
      return;
    }
    seen_.insert(trace_);
    out_.traces.push_back({trace_, states_[depth()]});
  }

  const Library& lib_;
  const Goal& goal_;
  const Limits& limits_;
  const FindPath& find_path_;
  std::deque<State> states_;  // states_[k]: the state after the first k actions of trace_
  std::deque<Evaluator> evals_;
  Plan trace_;
  std::set<Plan> seen_;
  Traces out_;
  int calls_ = 0;
  int nesting_ = 0;  // steps open on the stack now
  int64_t steps_ = 0;
  bool stop_ = false;
};

}  // namespace

Traces doProc(const Library& lib, const Goal& goal, int proc, const std::vector<PlaceId>& args,
              const State& s, const Limits& limits, const FindPath& find_path) {
  if (limits.max_depth < 0 || limits.max_traces < 0)
    throw std::invalid_argument("doProc: negative limits");
  if (limits.max_nesting < 0 || limits.max_nesting > kMaxRunNesting)
    throw std::invalid_argument("doProc: max_nesting outside 0.." + std::to_string(kMaxRunNesting));
  if (limits.max_depth > kMaxSearchDepth)
    throw InputError("max_depth " + std::to_string(limits.max_depth) + " is above " +
                     std::to_string(kMaxSearchDepth) + ", the deepest search the interpreter runs");
  return Search(lib, goal, limits, find_path, s).run(proc, args);
}

Traces doProc(const Library& lib, const Goal& goal, std::string_view name, const State& s,
              const Limits& limits, const FindPath& find_path) {
  int proc = lib.findProc(name);
  if (proc < 0) throw std::invalid_argument("no procedure '" + std::string(name) + "'");
  return doProc(lib, goal, proc, {}, s, limits, find_path);
}

}  // namespace pegaso::golog
