#include "reasoning/event.h"

#include "reasoning/error.h"
#include "reasoning/internal/effects.h"
#include "reasoning/term.h"

namespace pegaso {

void applyExogenous(const Domain& d, State& s, const Exogenous& e) { exogenousEffect(d, s, e); }

std::string toString(const Domain& d, const Exogenous& e) {
  switch (e.type) {
    case ExogenousType::kNone:
      return "none";
    case ExogenousType::kSlip:
      return "slip";
    case ExogenousType::kFall:
      return "fall(" + d.name(e.x) + ")";
    case ExogenousType::kShift:
      return "shift(" + d.name(e.x) + "," + d.name(e.y) + ")";
  }
  return "none";
}

std::string toString(const Domain& d, const Step& s) {
  if (!s.control) return toString(d, s.exogenous);
  return std::string("<") + (s.success ? "1," : "0,") + toString(d, s.action) + ">";
}

std::vector<std::string> toStrings(const Domain& d, const Event& e) {
  std::vector<std::string> out;
  out.reserve(e.size());
  for (auto& s : e) out.push_back(toString(d, s));
  return out;
}

std::string toString(const Domain& d, const Event& e) {
  std::string s;
  for (size_t i = 0; i < e.size(); ++i) s += (i ? "; " : "") + toString(d, e[i]);
  return s;
}

Step parseStep(const Domain& d, std::string_view text) {
  std::string_view t = trimBlanks(text);
  const std::string what = "step '" + std::string(t) + "'";
  if (!t.empty() && t.front() == '<') {
    size_t comma = t.find(',');
    if (t.back() != '>' || comma == std::string_view::npos)
      throw InputError(what + ": a control step is <v,action>");
    std::string_view v = trimBlanks(t.substr(1, comma - 1));
    if (v != "0" && v != "1") throw InputError(what + ": the outcome v is 0 or 1");
    Action a = parseAction(d, t.substr(comma + 1, t.size() - comma - 2));
    return v == "1" ? Step::ok(a) : Step::failed(a);
  }
  Term term = parseTerm(t, what);
  auto arity = [&](size_t n) {
    if (term.args.size() != n)
      throw InputError(what + ": " + term.name + " takes " + std::to_string(n) + " argument" +
                       (n == 1 ? "" : "s"));
  };
  auto payload = [&](size_t i) {
    PlaceId x = resolveName(d, term.args[i], what);
    if (!d.isPayload(x)) throw InputError(what + ": '" + term.args[i] + "' is not a payload");
    return x;
  };
  if (term.name == "slip") {
    arity(0);
    return Step::nature(Exogenous::slip());
  }
  if (term.name == "fall") {
    arity(1);
    return Step::nature(Exogenous::fall(payload(0)));
  }
  if (term.name == "shift") {
    arity(2);
    PlaceId x = payload(0);
    PlaceId l = resolveName(d, term.args[1], what);
    if (!d.isLandmark(l)) throw InputError(what + ": '" + term.args[1] + "' is not a landmark");
    return Step::nature(Exogenous::shift(x, l));
  }
  throw InputError(what + ": unknown step '" + term.name +
                   "' (<v,action>, slip, fall(x), shift(x,l))");
}

Event parseEvent(const Domain& d, const std::vector<std::string>& steps) {
  Event e;
  e.reserve(steps.size());
  for (auto& s : steps) e.push_back(parseStep(d, s));
  return e;
}

Event parseEvent(const Domain& d, std::string_view text) {
  Event e;
  for (auto s : splitTrimmed(text, ';')) e.push_back(parseStep(d, s));
  return e;
}

Event trans(const Event& e) {
  Event out;
  for (auto& s : e)
    if (!s.control || s.success) out.push_back(s);
  return out;
}

int exogenousCount(const Event& e) {
  int n = 0;
  for (auto& s : e) n += !s.control;
  return n;
}

int failureCount(const Event& e) {
  int n = 0;
  for (auto& s : e) n += s.control && !s.success;
  return n;
}

State stateAfter(const Domain& d, const State& s0, const Event& e) {
  State s = s0;
  for (auto& step : e) {
    if (!step.control)
      applyExogenous(d, s, step.exogenous);
    else if (step.success)
      progressInPlace(d, s, step.action);
  }
  return s;
}

State Situation::state(const Domain& d) const { return stateAfter(d, initial, history); }

Situation explainedSituation(const State& s0, const Event& e) { return {s0, trans(e)}; }

namespace {

std::strong_ordering compareNames(const Domain& d, PlaceId a, PlaceId b) {
  if (a == b) return std::strong_ordering::equal;
  if (a < 0 || b < 0) return a <=> b;
  int c = d.name(a).compare(d.name(b));
  return c < 0 ? std::strong_ordering::less
               : (c > 0 ? std::strong_ordering::greater : std::strong_ordering::equal);
}

}  // namespace

std::strong_ordering compareSteps(const Domain& d, const Step& a, const Step& b) {
  // A control step first: "none" comes before any exogenous action.
  if (a.control != b.control)
    return a.control ? std::strong_ordering::less : std::strong_ordering::greater;
  if (a.control) {
    if (a.success != b.success)
      return a.success ? std::strong_ordering::less : std::strong_ordering::greater;
    if (auto c = a.action.type <=> b.action.type; c != 0) return c;
    if (auto c = compareNames(d, a.action.x, b.action.x); c != 0) return c;
    return compareNames(d, a.action.y, b.action.y);
  }
  if (auto c = a.exogenous.type <=> b.exogenous.type; c != 0) return c;
  if (auto c = compareNames(d, a.exogenous.x, b.exogenous.x); c != 0) return c;
  return compareNames(d, a.exogenous.y, b.exogenous.y);
}

std::strong_ordering compareTieOrder(const Domain& d, const Event& a, const Event& b) {
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (auto c = compareSteps(d, a[i], b[i]); c != 0) return c;
  return a.size() <=> b.size();
}

}  // namespace pegaso
