#include "reasoning/failure_model.h"

#include <algorithm>
#include <cstdint>

#include "reasoning/error.h"

namespace pegaso {

namespace {

// An exogenous row sum within this of 1 leaves no mass to "none".
constexpr double kNoneEpsilon = 1e-12;

void checkProbability(double p, const std::string& what) {
  if (!(p >= 0 && p <= 1))
    throw InputError("model: " + what + " = " + std::to_string(p) + " is not in [0, 1]");
}

// shift(x, l) needs x on a landmark or a payload (docs/theory.md).
bool shiftable(const Domain& d, const State& s, PlaceId x) {
  return d.isLandmark(s.support(x)) || d.isPayload(s.support(x));
}

// The exogenous row possible after a genuine failure of a in s (docs/theory.md).
bool rowPossible(const Domain& d, const State& s, const Action& a, const Exogenous& e) {
  switch (a.type) {
    case ActionType::kGoTo:
      return e.type == ExogenousType::kSlip;
    case ActionType::kGrasp: {
      if (e.type == ExogenousType::kFall) return e.x == a.x && s.support(a.x) != d.ground();
      if (e.type == ExogenousType::kShift)
        return e.x == a.x && shiftable(d, s, a.x) && d.isLandmark(e.y) && s.clear(e.y);
      return false;
    }
    case ActionType::kMoveTo:
      return e.type == ExogenousType::kSlip || (e.type == ExogenousType::kFall && e.x == a.x);
  }
  return false;
}

}  // namespace

FailureModel FailureModel::fromSpec(const Domain& d, const ModelSpec& spec) {
  FailureModel m;
  const SuccessSpec* specs[3] = {&spec.goTo, &spec.grasp, &spec.moveTo};
  for (int t = 0; t < 3; ++t) {
    const char* name = actionTypeName(static_cast<ActionType>(t));
    checkProbability(specs[t]->p, std::string("success.") + name);
    m.success_[t].assign(d.numPlaces(), specs[t]->p);
    for (auto& [object, p] : specs[t]->per_object) {
      auto id = d.find(object);
      if (!id)
        throw InputError(std::string("model: success.") + name + " names unknown object '" +
                         object + "'");
      checkProbability(p, std::string("success.") + name + "." + object);
      m.success_[t][*id] = p;
    }
  }
  m.fall_grasp_ = spec.fall_after_grasp;
  m.shift_grasp_ = spec.shift_after_grasp;
  m.fall_move_ = spec.fall_after_moveTo;
  m.slip_move_ = spec.slip_after_moveTo;
  m.slip_goto_ = spec.slip_after_goTo;
  checkProbability(m.fall_grasp_, "after_failed_grasp.fall");
  checkProbability(m.shift_grasp_, "after_failed_grasp.shift");
  checkProbability(m.fall_move_, "after_failed_moveTo.fall");
  checkProbability(m.slip_move_, "after_failed_moveTo.slip");
  checkProbability(m.slip_goto_, "after_failed_goTo.slip");
  if (m.fall_grasp_ + m.shift_grasp_ > 1 + kNoneEpsilon)
    throw InputError("model: after_failed_grasp sums above 1");
  if (m.fall_move_ + m.slip_move_ > 1 + kNoneEpsilon)
    throw InputError("model: after_failed_moveTo sums above 1");
  for (int j = 0; j < d.numLandmarks(); ++j) m.landmarks_by_name_.push_back(d.landmark(j));
  std::sort(m.landmarks_by_name_.begin(), m.landmarks_by_name_.end(),
            [&](PlaceId a, PlaceId b) { return d.name(a) < d.name(b); });
  return m;
}

double FailureModel::successProbability(const Domain& d, const State& s, const Action& a) const {
  return poss(d, s, a) ? successProbability(a) : 0.0;
}

int FailureModel::outcomes(const Domain& d, const State& s, const Action& a, Outcome* out) const {
  int n = 0;
  if (!poss(d, s, a)) {
    out[n++] = {false, true, Exogenous::none(), 1.0};
    return n;
  }
  const double ps = successProbability(a);
  if (ps > 0) out[n++] = {true, false, Exogenous::none(), ps};
  const double pf = 1 - ps;
  if (pf <= 0) return n;
  // "none" first, its mass known once the rows that apply are summed.
  const int none_at = n;
  out[n++] = {false, false, Exogenous::none(), 0};
  double rows = 0;
  auto add = [&](const Exogenous& e, double r) {
    if (r <= 0) return;
    out[n++] = {false, false, e, pf * r};
    rows += r;
  };
  switch (a.type) {
    case ActionType::kGoTo:
      add(Exogenous::slip(), slip_goto_);
      break;
    case ActionType::kGrasp: {
      if (rowPossible(d, s, a, Exogenous::fall(a.x))) add(Exogenous::fall(a.x), fall_grasp_);
      if (!shiftable(d, s, a.x)) break;
      // The clear landmarks (rowPossible's s.clear(l)), from one pass over
      // the supports: places number below 128.
      uint64_t occupied[2] = {0, 0};
      for (int z = 0; z < s.numPayloads(); ++z)
        if (s.support(z) >= 0) occupied[s.support(z) >> 6] |= uint64_t{1} << (s.support(z) & 63);
      auto isClear = [&](PlaceId l) { return !((occupied[l >> 6] >> (l & 63)) & 1); };
      int clear = 0;
      for (PlaceId l : landmarks_by_name_) clear += isClear(l);
      for (PlaceId l : landmarks_by_name_)
        if (isClear(l)) add(Exogenous::shift(a.x, l), shift_grasp_ / clear);
      break;
    }
    case ActionType::kMoveTo:
      add(Exogenous::slip(), slip_move_);
      add(Exogenous::fall(a.x), fall_move_);
      break;
  }
  const double none = 1 - rows;
  if (none > kNoneEpsilon) {
    out[none_at].p = pf * none;
    return n;
  }
  std::copy(out + none_at + 1, out + n, out + none_at);
  return n - 1;
}

void FailureModel::outcomes(const Domain& d, const State& s, const Action& a,
                            std::vector<Outcome>* out) const {
  out->resize(maxOutcomes(d));
  out->resize(outcomes(d, s, a, out->data()));
}

std::vector<Outcome> FailureModel::outcomes(const Domain& d, const State& s,
                                            const Action& a) const {
  std::vector<Outcome> out;
  outcomes(d, s, a, &out);
  return out;
}

void applyOutcome(const Domain& d, State& s, const Action& a, const Outcome& o) {
  if (o.success) progressInPlace(d, s, a);
  applyExogenous(d, s, o.exogenous);
}

bool could(const Domain& d, const State& s, const Step& step, const Step* after) {
  if (step.control) return !step.success || poss(d, s, step.action);
  if (!after || !after->control || after->success || !poss(d, s, after->action)) return false;
  return rowPossible(d, s, after->action, step.exogenous);
}

double stepProbability(const Domain& d, const FailureModel& m, const State& s0, const Event& e,
                       const Step& next) {
  const State s = stateAfter(d, s0, e);
  if (next.control) {
    const double p = m.successProbability(d, s, next.action);
    return next.success ? p : 1 - p;
  }
  if (e.empty() || !could(d, s, next, &e.back())) return 0;
  // The row's share of the failure: its outcome's mass over P(<0,a>).
  const Action& a = e.back().action;
  const double failure = 1 - m.successProbability(d, s, a);
  for (const Outcome& o : m.outcomes(d, s, a))
    if (!o.success && o.exogenous == next.exogenous) return o.p / failure;
  return 0;
}

double leafProbability(const Domain& d, const FailureModel& m, const State& s0, const Event& e) {
  State s = s0;
  std::vector<Outcome> outs;
  double p = 1;
  for (size_t i = 0; i < e.size(); ++i) {
    if (!e[i].control) return 0;  // an exogenous step must follow a control step
    const Action& a = e[i].action;
    const bool success = e[i].success;
    Exogenous exo;
    if (i + 1 < e.size() && !e[i + 1].control) exo = e[++i].exogenous;
    m.outcomes(d, s, a, &outs);
    auto it = std::find_if(outs.begin(), outs.end(), [&](const Outcome& o) {
      return o.success == success && o.exogenous == exo;
    });
    if (it == outs.end()) return 0;
    p *= it->p;
    applyOutcome(d, s, a, *it);
  }
  return p;
}

Plan planOf(const Event& e) {
  Plan p;
  for (auto& s : e)
    if (s.control) p.push_back(s.action);
  return p;
}

}  // namespace pegaso
