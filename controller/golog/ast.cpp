#include "controller/golog/ast.h"

#include <initializer_list>

namespace pegaso::golog {

namespace {

constexpr FluentInfo kFluents[] = {
    {"on", Fluent::kOn, 2},
    {"holding", Fluent::kHolding, 1},
    {"eeAt", Fluent::kEEAt, 1},
    {"clear", Fluent::kClear, 1},
    {"bottom", Fluent::kBottom, 2},
    {"onPallet", Fluent::kOnPallet, 1},
    {"sameColor", Fluent::kSameColor, 2},
    {"badPosition", Fluent::kBadPosition, 1},
    {"payload", Fluent::kPayload, 1},
    {"land", Fluent::kLand, 1},
    {"goal", Fluent::kGoal, 0},
    {"goalOn", Fluent::kGoalOn, 2},
};

// Joins pieces (appending avoids GCC 12's -Wrestrict false positive on
// `"literal" + std::string`).
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string s;
  for (auto p : parts) s.append(p);
  return s;
}

std::string terms(const std::vector<Term>& args) {
  std::string s;
  for (size_t i = 0; i < args.size(); ++i) s.append(i ? ", " : "").append(args[i].text);
  return s;
}

std::string binders(const std::vector<Binder>& bs) {
  std::string s;
  for (size_t i = 0; i < bs.size(); ++i)
    s.append(i ? ", " : "").append(bs[i].name).append(" in ").append(sortName(bs[i].sort));
  return s;
}

std::string binary(const Formula& f, const char* op) {
  return cat({"(", toString(*f.a), " ", op, " ", toString(*f.b), ")"});
}

// A chain of `&` or `|`, grouped to the left: "((a & b) & c)".
std::string chain(const Formula& f, const char* op) {
  std::string s(f.ops.size() - 1, '(');
  s.append(toString(*f.ops[0]));
  for (size_t i = 1; i < f.ops.size(); ++i)
    s.append(" ").append(op).append(" ").append(toString(*f.ops[i])).append(")");
  return s;
}

}  // namespace

const char* sortName(Sort s) {
  switch (s) {
    case Sort::kPayload:
      return "Payload";
    case Sort::kLand:
      return "Land";
    case Sort::kPlace:
      return "Place";
  }
  return "Place";
}

std::pair<PlaceId, PlaceId> sortRange(const Domain& d, Sort s) {
  switch (s) {
    case Sort::kPayload:
      return {0, d.numPayloads()};
    case Sort::kLand:
      return {d.numPayloads(), d.l0()};
    case Sort::kPlace:
      return {0, d.l0() + 1};
  }
  return {0, 0};
}

std::optional<FluentInfo> findFluent(std::string_view name) {
  for (const auto& f : kFluents)
    if (name == f.name) return f;
  return std::nullopt;
}

const FluentInfo& fluentInfo(Fluent f) { return kFluents[static_cast<int>(f)]; }

std::optional<ActionType> findAction(std::string_view name) {
  for (auto t : {ActionType::kGoTo, ActionType::kGrasp, ActionType::kMoveTo})
    if (name == actionTypeName(t)) return t;
  return std::nullopt;
}

int actionArity(ActionType t) { return t == ActionType::kMoveTo ? 2 : 1; }

int Library::findProc(std::string_view name) const {
  for (size_t i = 0; i < procs_.size(); ++i)
    if (procs_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Library::findPred(std::string_view name) const {
  for (size_t i = 0; i < preds_.size(); ++i)
    if (preds_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<int> Library::tasks() const {
  std::vector<int> out;
  for (size_t i = 0; i < procs_.size(); ++i)
    if (procs_[i].params.empty()) out.push_back(static_cast<int>(i));
  return out;
}

bool Library::hasFallbacks() const {
  for (const Proc& p : procs_)
    if (p.fallback) return true;
  return false;
}

std::string toString(const Formula& f) {
  using K = Formula::Kind;
  switch (f.kind) {
    case K::kTrue:
      return "true";
    case K::kFalse:
      return "false";
    case K::kNot:
      return cat({"!", toString(*f.a)});
    case K::kAnd:
      return chain(f, "&");
    case K::kOr:
      return chain(f, "|");
    case K::kImplies:
      return binary(f, "->");
    case K::kEq:
    case K::kNeq:
      return cat({"(", f.args[0].text, f.kind == K::kEq ? " = " : " != ", f.args[1].text, ")"});
    case K::kExists:
    case K::kForall:
      return cat({"(", f.kind == K::kExists ? "exists " : "forall ", binders(f.binders), ": ",
                  toString(*f.a), ")"});
    case K::kFluent:
    case K::kPred:
      return cat({f.name, "(", terms(f.args), ")"});
  }
  return "?";
}

std::string toString(const Program& p) {
  using K = Program::Kind;
  switch (p.kind) {
    case K::kNil:
      return "nil";
    case K::kAction:
      return cat({actionTypeName(p.action), "(", terms(p.args), ")"});
    case K::kTest:
      return cat({"?(", toString(*p.cond), ")"});
    case K::kSeq: {
      // Grouped to the right: "(a; (b; c))".
      std::string s;
      for (size_t i = 0; i + 1 < p.kids.size(); ++i)
        s.append("(").append(toString(*p.kids[i])).append("; ");
      s.append(toString(*p.kids.back()));
      return s.append(p.kids.size() - 1, ')');
    }
    case K::kChoice: {
      std::string s = "(";
      for (size_t i = 0; i < p.kids.size(); ++i)
        s.append(i ? " | " : "").append(toString(*p.kids[i]));
      return s.append(")");
    }
    case K::kPi:
      return cat({"(pi ", binders(p.binders), ": ", toString(*p.kids[0]), ")"});
    case K::kIf:
      return cat({"(if ", toString(*p.cond), " then ", toString(*p.kids[0]),
                  p.kids.size() > 1 ? " else " : "", p.kids.size() > 1 ? toString(*p.kids[1]) : "",
                  " end)"});
    case K::kWhile:
      return cat({"(while ", toString(*p.cond), " do ", toString(*p.kids[0]), " end)"});
    case K::kStar:
      return cat({"(", toString(*p.kids[0]), ")*"});
    case K::kCall:
      return cat({p.name, "(", terms(p.args), ")"});
  }
  return "?";
}

}  // namespace pegaso::golog
