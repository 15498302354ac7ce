// Closed formulas of the task language (a scenario's goal.formula, the goal
// of `pegaso ep --goal F`) and the goal a task library sees: goal(), goalOn.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "controller/golog/ast.h"
#include "controller/golog/eval.h"
#include "reasoning/scenario.h"
#include "reasoning/state.h"

namespace pegaso::golog {

// A formula without free variables, over the fluents and built-ins of
// docs/task-language.md (no defined predicates, no goal() or goalOn), for one domain.
class Sentence {
 public:
  // One evaluation (eval.h): InputError beyond the evaluation budget.
  bool holds(const State& s) const;
  const Formula& formula() const { return *root_; }
  const std::string& text() const { return text_; }
  // The atoms on(a, b) of its top-level conjunction with objects on both sides.
  std::vector<std::pair<PlaceId, PlaceId>> onAtoms() const;

 private:
  friend Sentence parseFormula(std::string_view, const Domain&, const std::string&, Pos);
  std::shared_ptr<const Formula> root_;
  int frame_size_ = 0;
  std::shared_ptr<const Domain> domain_;
  std::string text_;
  std::string file_;
};

// Parses a closed formula. `file` and `origin` place the text in its file so
// that errors read "file:line:column: message"; without a file an error
// reads "column N: message". Throws InputError.
Sentence parseFormula(std::string_view text, const Domain& d, const std::string& file = "",
                      Pos origin = {});

// The goal of a scenario: a conjunction of On atoms (goal towers) or a formula.
// goal() is the formula, or the conjunction; goalOn(x, y) holds for the On
// atoms of the towers, or for the on(x, y) atoms of the formula's top-level
// conjunction.
class Goal : public GoalFacts {
 public:
  Goal() = default;  // the empty conjunction: holds everywhere, no goalOn
  // Throws InputError when a tower names an unknown payload or landmark.
  static Goal fromTowers(const Domain& d, const std::vector<Tower>& towers);
  static Goal fromSentence(const Domain& d, Sentence s);
  // goal_formula when it is set, else goal_towers; errors name the scenario file.
  static Goal fromScenario(const Domain& d, const Scenario& s);

  // A formula beyond the evaluation budget is an InputError (eval.h), which
  // names the scenario file for a goal from fromScenario.
  bool holds(const State& s) const override;
  bool goalOn(PlaceId x, PlaceId y) const override {
    return x >= 0 && y >= 0 && x < places_ && y < places_ && on_[x * places_ + y];
  }
  const std::vector<std::pair<PlaceId, PlaceId>>& onAtoms() const { return atoms_; }
  // "on(p1, l3) & on(p3, p1)", or the formula as written.
  std::string text(const Domain& d) const;

 private:
  void setAtoms(const Domain& d, std::vector<std::pair<PlaceId, PlaceId>> atoms);
  std::optional<Sentence> formula_;
  std::string scenario_file_;  // fromScenario's, for errors
  std::vector<std::pair<PlaceId, PlaceId>> atoms_;
  int places_ = 0;
  std::vector<char> on_;  // places_ x places_
};

}  // namespace pegaso::golog
