// Small worlds and helpers shared by the task-language tests.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "controller/golog/interpreter.h"
#include "controller/golog/parser.h"
#include "reasoning/action.h"
#include "reasoning/domain.h"
#include "reasoning/error.h"
#include "reasoning/state.h"

namespace pegaso::golog::testing {

// Payloads p1..pn and landmarks l1..lk.
inline Domain world(int payloads, int landmarks) {
  std::vector<std::string> p, l;
  // Appended, not `"p" + ...`: GCC 12 -Wrestrict false positive.
  for (int i = 1; i <= payloads; ++i) p.push_back(std::string("p").append(std::to_string(i)));
  for (int i = 1; i <= landmarks; ++i) l.push_back(std::string("l").append(std::to_string(i)));
  return Domain(p, l);
}

inline State towers(const Domain& d, Towers t) { return State::fromTowers(d, t); }

inline PlaceId id(const Domain& d, const std::string& name) { return *d.find(name); }

// The traces as text, "goTo(p1); grasp(p1)", in the order found.
inline std::vector<std::string> texts(const Domain& d, const Traces& t) {
  std::vector<std::string> out;
  for (const auto& tr : t.traces) out.push_back(toString(d, tr.actions));
  return out;
}

inline std::set<std::string> textSet(const Domain& d, const Traces& t) {
  auto v = texts(d, t);
  return {v.begin(), v.end()};
}

// The traces of `main()` in a library given as text.
inline Traces run(const Domain& d, const std::string& library, const State& s,
                  const Limits& limits = {}, const Goal& goal = {},
                  const FindPath& find_path = {}) {
  Library lib = parseLibrary(library, d, "test.golog");
  return doProc(lib, goal, "main", s, limits, find_path);
}

}  // namespace pegaso::golog::testing

namespace pegaso::golog::testing {

// Plans written by hand, in the text form toString(d, plan) gives.
inline std::vector<std::string> plans(const Domain& d, std::vector<std::string> texts) {
  for (auto& t : texts) t = toString(d, parsePlan(d, t));
  return texts;
}

inline std::set<std::string> planSet(const Domain& d, std::vector<std::string> texts) {
  auto v = plans(d, std::move(texts));
  return {v.begin(), v.end()};
}

}  // namespace pegaso::golog::testing
