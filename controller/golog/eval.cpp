#include "controller/golog/eval.h"

#include <vector>

#include "controller/golog/error.h"

namespace pegaso::golog {

void Evaluator::setState(const State& s) {
  state_ = &s;
  memo_.clear();
}

// Runs one evaluation from a fresh budget. Whatever ends it early leaves
// busy marks in the memo, so the memo goes too.
template <class Run>
bool Evaluator::evaluation(Pos at, Run run) {
  steps_ = 0;
  depth_ = 0;
  try {
    return run();
  } catch (const Exceeded& e) {
    memo_.clear();
    fail(file_, at, e.why);
  } catch (...) {
    memo_.clear();
    throw;
  }
}

bool Evaluator::holds(const Formula& f, PlaceId* env) {
  return evaluation(f.pos, [&] { return eval(f, env); });
}

bool Evaluator::callPred(int pred, const PlaceId* args) {
  return evaluation(lib_->preds()[pred].pos, [&] { return call(pred, args); });
}

void Evaluator::spend() {
  if (++steps_ > kEvalBudget)
    throw Exceeded{"evaluation budget exceeded: the formula needs more than " +
                   std::to_string(kEvalBudget) +
                   " steps (subformulas and bindings of quantified variables)"};
}

void Evaluator::enter() {
  if (++depth_ > kMaxEvalDepth)
    throw Exceeded{"evaluation nested deeper than " + std::to_string(kMaxEvalDepth) +
                   " (subformulas, quantified variables and predicate calls)"};
}

bool Evaluator::eval(const Formula& f, PlaceId* env) {
  spend();
  enter();
  bool v = node(f, env);
  --depth_;
  return v;
}

bool Evaluator::node(const Formula& f, PlaceId* env) {
  using K = Formula::Kind;
  switch (f.kind) {
    case K::kTrue:
      return true;
    case K::kFalse:
      return false;
    case K::kNot:
      return !eval(*f.a, env);
    case K::kAnd:
      for (auto& op : f.ops)
        if (!eval(*op, env)) return false;
      return true;
    case K::kOr:
      for (auto& op : f.ops)
        if (eval(*op, env)) return true;
      return false;
    case K::kImplies:
      return !eval(*f.a, env) || eval(*f.b, env);
    case K::kEq:
      return valueOf(f.args[0], env) == valueOf(f.args[1], env);
    case K::kNeq:
      return valueOf(f.args[0], env) != valueOf(f.args[1], env);
    case K::kExists:
    case K::kForall:
      return quantifier(f, 0, env);
    case K::kFluent:
      return fluent(f, env);
    case K::kPred: {
      PlaceId args[8];
      std::vector<PlaceId> many;
      PlaceId* out = args;
      if (f.args.size() > 8) {
        many.resize(f.args.size());
        out = many.data();
      }
      for (size_t i = 0; i < f.args.size(); ++i) out[i] = valueOf(f.args[i], env);
      return call(f.pred, out);
    }
  }
  return false;
}

// exists/forall over the binders from `binder` on, nested left to right.
bool Evaluator::quantifier(const Formula& f, size_t binder, PlaceId* env) {
  bool exists = f.kind == Formula::Kind::kExists;
  if (binder == f.binders.size()) return eval(*f.a, env);
  const Binder& b = f.binders[binder];
  auto [first, last] = sortRange(domain_, b.sort);
  PlaceId saved = env[b.slot];
  bool result = !exists;
  enter();
  for (PlaceId v = first; v < last; ++v) {
    spend();
    env[b.slot] = v;
    if (quantifier(f, binder + 1, env) == exists) {
      result = exists;
      break;
    }
  }
  --depth_;
  env[b.slot] = saved;
  return result;
}

bool Evaluator::call(int pred, const PlaceId* args) {
  const Pred& p = lib_->preds()[pred];
  std::string key(2 + p.params.size(), '\0');
  key[0] = static_cast<char>(pred & 0xff);
  key[1] = static_cast<char>(pred >> 8);
  for (size_t i = 0; i < p.params.size(); ++i) key[2 + i] = static_cast<char>(args[i]);
  if (auto it = memo_.find(key); it != memo_.end()) {
    if (it->second != kBusy) return it->second == kTrue;
    ++cycles_;
    return false;
  }
  memo_[key] = kBusy;
  int64_t before = cycles_;
  std::vector<PlaceId> frame(p.frame_size, 0);
  std::copy(args, args + p.params.size(), frame.begin());
  bool v = eval(*p.body, frame.data());
  if (cycles_ == before) {
    memo_[key] = v ? kTrue : kFalse;
  } else {
    memo_.erase(key);
  }
  return v;
}

bool Evaluator::fluent(const Formula& f, const PlaceId* env) const {
  const State& s = *state_;
  const Domain& d = domain_;
  PlaceId x = f.args.empty() ? 0 : valueOf(f.args[0], env);
  PlaceId y = f.args.size() < 2 ? 0 : valueOf(f.args[1], env);
  switch (f.fluent) {
    case Fluent::kOn:
      return d.isPayload(x) && s.on(x, y);
    case Fluent::kHolding:
      return d.isPayload(x) && s.holding() == x;
    case Fluent::kEEAt:
      return s.ee() == x;
    case Fluent::kClear:
      return x == d.ground() || s.clear(x);
    case Fluent::kBottom:
      return d.isPayload(x) && s.support(x) != State::kHeld && s.bottom(d, x) == y;
    case Fluent::kOnPallet:
      return d.isPayload(x) && s.onPallet(d, x);
    case Fluent::kSameColor:
      return d.sameColor(x, y);
    case Fluent::kBadPosition:
      return d.isPayload(x) && s.badPosition(d, x);
    case Fluent::kPayload:
      return d.isPayload(x);
    case Fluent::kLand:
      return d.isLandmark(x);
    case Fluent::kGoal:
      return goal_ && goal_->holds(s);
    case Fluent::kGoalOn:
      return goal_ && goal_->goalOn(x, y);
  }
  return false;
}

}  // namespace pegaso::golog
