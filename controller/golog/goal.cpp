#include "controller/golog/goal.h"

#include "controller/golog/parser_impl.h"
#include "reasoning/error.h"

namespace pegaso::golog {

Sentence parseFormula(std::string_view text, const Domain& d, const std::string& file, Pos origin) {
  Sentence s;
  Parser parser(text, d, file, origin, nullptr, true);
  s.root_ = parser.parseSentence(&s.frame_size_);
  s.domain_ = std::make_shared<const Domain>(d);
  s.text_ = std::string(text);
  s.file_ = file;
  return s;
}

bool Sentence::holds(const State& s) const {
  Evaluator ev(*domain_, nullptr, nullptr, file_);
  ev.setState(s);
  std::vector<PlaceId> env(frame_size_, 0);
  return ev.holds(*root_, env.data());
}

std::vector<std::pair<PlaceId, PlaceId>> Sentence::onAtoms() const {
  std::vector<std::pair<PlaceId, PlaceId>> out;
  std::vector<const Formula*> todo = {root_.get()};
  while (!todo.empty()) {
    const Formula* f = todo.back();
    todo.pop_back();
    if (f->kind == Formula::Kind::kAnd) {
      for (size_t i = f->ops.size(); i-- > 0;) todo.push_back(f->ops[i].get());
    } else if (f->kind == Formula::Kind::kFluent && f->fluent == Fluent::kOn &&
               !f->args[0].is_var && !f->args[1].is_var) {
      out.emplace_back(f->args[0].value, f->args[1].value);
    }
  }
  return out;
}

Goal Goal::fromTowers(const Domain& d, const std::vector<Tower>& towers) {
  std::vector<std::pair<PlaceId, PlaceId>> atoms;
  for (const auto& [land, stack] : towers) {
    auto below = d.find(land);
    if (!below || !d.isLandmark(*below)) throw InputError("goal: '" + land + "' is not a landmark");
    for (const auto& name : stack) {
      auto x = d.find(name);
      if (!x || !d.isPayload(*x)) throw InputError("goal: '" + name + "' is not a payload");
      atoms.emplace_back(*x, *below);
      below = x;
    }
  }
  Goal g;
  g.setAtoms(d, std::move(atoms));
  return g;
}

Goal Goal::fromSentence(const Domain& d, Sentence s) {
  Goal g;
  g.setAtoms(d, s.onAtoms());
  g.formula_ = std::move(s);
  return g;
}

Goal Goal::fromScenario(const Domain& d, const Scenario& s) {
  if (s.goal_formula.empty()) return fromTowers(d, s.goal_towers);
  try {
    Goal g = fromSentence(d, parseFormula(s.goal_formula, d));
    g.scenario_file_ = s.file;
    return g;
  } catch (const InputError& e) {
    throw InputError("goal.formula: " + e.message(), s.file);
  }
}

void Goal::setAtoms(const Domain& d, std::vector<std::pair<PlaceId, PlaceId>> atoms) {
  places_ = d.numPlaces();
  on_.assign(static_cast<size_t>(places_) * places_, 0);
  for (auto [x, y] : atoms) on_[x * places_ + y] = 1;
  atoms_ = std::move(atoms);
}

bool Goal::holds(const State& s) const {
  if (formula_) {
    try {
      return formula_->holds(s);
    } catch (const InputError& e) {
      if (scenario_file_.empty()) throw;
      throw InputError("goal.formula: " + e.message(), scenario_file_);
    }
  }
  for (auto [x, y] : atoms_)
    if (!s.on(x, y)) return false;
  return true;
}

std::string Goal::text(const Domain& d) const {
  if (formula_) return formula_->text();
  std::string out;
  for (size_t i = 0; i < atoms_.size(); ++i)
    out += (i ? " & on(" : "on(") + d.name(atoms_[i].first) + ", " + d.name(atoms_[i].second) + ")";
  return out.empty() ? "true" : out;
}

}  // namespace pegaso::golog
