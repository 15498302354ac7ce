#include "controller/golog/check.h"

#include <algorithm>
#include <set>

#include "controller/golog/error.h"

namespace pegaso::golog {

namespace {

// What a path meets first.
constexpr int kActs = 1, kEnds = 2, kRecurses = 4;

// reach[a][b]: definition a calls b, directly or not.
using Reach = std::vector<std::vector<bool>>;

Reach closure(std::vector<std::vector<int>> calls) {
  size_t n = calls.size();
  Reach reach(n, std::vector<bool>(n, false));
  for (size_t a = 0; a < n; ++a) {
    std::vector<int> todo = calls[a];
    while (!todo.empty()) {
      int b = todo.back();
      todo.pop_back();
      if (reach[a][b]) continue;
      reach[a][b] = true;
      todo.insert(todo.end(), calls[b].begin(), calls[b].end());
    }
  }
  return reach;
}

void procCalls(const Program& p, std::vector<int>* out) {
  if (p.kind == Program::Kind::kCall) out->push_back(p.proc);
  for (auto& k : p.kids) procCalls(*k, out);
}

void predCalls(const Formula* f, std::vector<int>* out) {
  if (!f) return;
  if (f->kind == Formula::Kind::kPred) out->push_back(f->pred);
  predCalls(f->a.get(), out);
  predCalls(f->b.get(), out);
  for (auto& op : f->ops) predCalls(op.get(), out);
}

// What the paths of `p` meet first, given what each procedure meets (0: no base yet).
int firstMet(const Program& p, const std::vector<int>& met) {
  using K = Program::Kind;
  switch (p.kind) {
    case K::kAction:
      return kActs;
    case K::kNil:
    case K::kTest:
      return kEnds;
    case K::kCall:
      return met[p.proc] ? met[p.proc] : kRecurses;
    case K::kSeq: {
      // A step that may end lets the paths go on to the next one.
      int out = 0;
      for (auto& k : p.kids) {
        int first = firstMet(*k, met);
        out |= first & ~kEnds;
        if (!(first & kEnds)) return out;
      }
      return out | kEnds;
    }
    case K::kChoice:
    case K::kIf: {
      int out = p.kind == K::kIf && p.kids.size() == 1 ? kEnds : 0;
      for (auto& k : p.kids) out |= firstMet(*k, met);
      return out;
    }
    case K::kPi:
      return firstMet(*p.kids[0], met);
    case K::kWhile:
    case K::kStar:
      return kEnds | (firstMet(*p.kids[0], met) & ~kEnds);
  }
  return kEnds;
}

void checkProcs(const Library& lib) {
  const auto& procs = lib.procs();
  std::vector<std::vector<int>> calls(procs.size());
  for (size_t i = 0; i < procs.size(); ++i) procCalls(*procs[i].body, &calls[i]);
  Reach reach = closure(calls);
  std::vector<int> met(procs.size(), 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = 0; i < procs.size(); ++i) {
      int m = firstMet(*procs[i].body, met) & ~kRecurses;
      if (m != met[i]) changed = true;
      met[i] = m;
    }
  }
  for (size_t i = 0; i < procs.size(); ++i)
    if (!met[i] && reach[i][i])
      fail(lib.file(), procs[i].pos,
           "procedure '" + procs[i].name +
               "' recurses without a base: every path through its body reaches a recursive "
               "call before any action or its end");
}

// The operands of a top-level connective, flattened: a | (b | c) -> a, b, c.
void operands(const Formula* f, Formula::Kind kind, std::vector<const Formula*>* out) {
  if (f->kind == kind) {
    for (auto& op : f->ops) operands(op.get(), kind, out);
  } else {
    out->push_back(f);
  }
}

// Does every call in f go to a predicate with a base?
bool callsOnlyBased(const Formula* f, const std::vector<bool>& based) {
  std::vector<int> calls;
  predCalls(f, &calls);
  return std::all_of(calls.begin(), calls.end(), [&](int q) { return based[q]; });
}

class GuardCheck {
 public:
  GuardCheck(const Library& lib, const Reach& reach, int pred)
      : lib_(lib), reach_(reach), pred_(pred) {}

  void walk(const Formula* f, bool positive, const std::set<int>& guards) {
    using K = Formula::Kind;
    switch (f->kind) {
      case K::kNot:
        walk(f->a.get(), !positive, guards);
        return;
      case K::kOr:
        for (auto& op : f->ops) walk(op.get(), positive, guards);
        return;
      case K::kAnd: {
        // Each conjunct is guarded by the on atoms of those before it.
        std::set<int> before = guards;
        for (auto& op : f->ops) {
          walk(op.get(), positive, before);
          before = withOnEnds(op.get(), std::move(before));
        }
        return;
      }
      case K::kImplies:
        walk(f->a.get(), !positive, guards);
        walk(f->b.get(), positive, withOnEnds(f->a.get(), guards));
        return;
      case K::kExists:
      case K::kForall:
        for (auto& b : f->binders) quantified_.insert(b.slot);
        walk(f->a.get(), positive, guards);
        return;
      case K::kPred:
        if (reach_[pred_][f->pred] && reach_[f->pred][pred_]) checkCall(f, positive, guards);
        return;
      default:
        return;
    }
  }

 private:
  // The guards after the conjuncts of f: the quantified ends of its on atoms.
  std::set<int> withOnEnds(const Formula* f, std::set<int> guards) const {
    std::vector<const Formula*> conj;
    operands(f, Formula::Kind::kAnd, &conj);
    for (auto* c : conj)
      if (c->kind == Formula::Kind::kFluent && c->fluent == Fluent::kOn)
        for (auto& t : c->args)
          if (t.is_var && quantified_.count(t.value)) guards.insert(t.value);
    return guards;
  }

  void checkCall(const Formula* f, bool positive, const std::set<int>& guards) const {
    const std::string& name = lib_.preds()[f->pred].name;
    if (!positive)
      fail(lib_.file(), f->pos,
           "recursive call to '" + name + "' under a negation: recursion must be positive");
    for (auto& t : f->args)
      if (t.is_var && guards.count(t.value)) return;
    fail(lib_.file(), f->pos,
         "recursive call to '" + name +
             "' is not guarded: it must come after a test on(u, y) or on(y, u) in the same "
             "conjunction, with y a variable of an enclosing exists or forall that it receives");
  }

  const Library& lib_;
  const Reach& reach_;
  int pred_;
  std::set<int> quantified_;
};

void checkPreds(const Library& lib) {
  const auto& preds = lib.preds();
  std::vector<std::vector<int>> calls(preds.size());
  for (size_t i = 0; i < preds.size(); ++i) predCalls(preds[i].body.get(), &calls[i]);
  Reach reach = closure(calls);
  std::vector<bool> based(preds.size(), false);
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = 0; i < preds.size(); ++i) {
      if (based[i]) continue;
      std::vector<const Formula*> alts;
      operands(preds[i].body.get(), Formula::Kind::kOr, &alts);
      if (std::any_of(alts.begin(), alts.end(), [&](auto* a) { return callsOnlyBased(a, based); }))
        based[i] = changed = true;
    }
  }
  for (size_t i = 0; i < preds.size(); ++i) {
    if (!reach[i][i]) continue;
    if (!based[i])
      fail(lib.file(), preds[i].pos,
           "predicate '" + preds[i].name +
               "' recurses without a base: every alternative of its body (the operands of "
               "its top-level '|') makes a recursive call");
    GuardCheck(lib, reach, static_cast<int>(i)).walk(preds[i].body.get(), true, {});
  }
}

}  // namespace

void checkRecursion(const Library& lib) {
  checkPreds(lib);
  checkProcs(lib);
}

}  // namespace pegaso::golog
