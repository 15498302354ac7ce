#include "bench/mc/record.h"

namespace pegaso::mc {
namespace {

using Json = nlohmann::ordered_json;

Json taskJson(const TaskResult& t) {
  Json j;
  j["task"] = t.task;
  j["ep"] = t.ep;
  j["true_history"] = t.true_history;
  j["diagnosed_history"] = t.diagnosed_history ? Json(*t.diagnosed_history) : Json(nullptr);
  j["history_correct"] = t.history_correct;
  j["state_correct"] = t.state_correct;
  j["ideal_reached"] = t.ideal_reached;
  j["optimal"] = t.optimal;
  j["optimal_true_model"] = t.optimal_true;
  j["mismatches"] = t.mismatches;
  return j;
}

TaskResult taskFrom(const nlohmann::json& j) {
  TaskResult t;
  t.task = j.at("task").get<std::string>();
  t.ep = j.at("ep").get<double>();
  t.true_history = j.at("true_history").get<std::vector<std::string>>();
  if (!j.at("diagnosed_history").is_null())
    t.diagnosed_history = j.at("diagnosed_history").get<std::vector<std::string>>();
  t.history_correct = j.at("history_correct").get<bool>();
  t.state_correct = j.at("state_correct").get<bool>();
  t.ideal_reached = j.at("ideal_reached").get<bool>();
  t.optimal = j.at("optimal").get<double>();
  t.optimal_true = j.at("optimal_true_model").get<double>();
  t.mismatches = j.at("mismatches").get<int>();
  return t;
}

}  // namespace

nlohmann::ordered_json toJson(const RunSeconds& s) {
  Json j;
  j["physics"] = s.physics;
  j["planning"] = s.planning;
  j["render"] = s.render;
  j["vision"] = s.vision;
  j["reasoning"] = s.reasoning;
  j["total"] = s.total;
  return j;
}

namespace {

RunSeconds secondsFrom(const nlohmann::json& j) {
  RunSeconds s;
  s.physics = j.at("physics").get<double>();
  s.planning = j.at("planning").get<double>();
  s.render = j.at("render").get<double>();
  s.vision = j.at("vision").get<double>();
  s.reasoning = j.at("reasoning").get<double>();
  s.total = j.at("total").get<double>();
  return s;
}

}  // namespace

const char* kindName(Kind k) {
  switch (k) {
    case Kind::kGoToFailure:
      return "goTo_failure";
    case Kind::kGraspFailure:
      return "grasp_failure";
    case Kind::kMoveToFailure:
      return "moveTo_failure";
    case Kind::kSlip:
      return "slip";
    case Kind::kFall:
      return "fall";
    case Kind::kShift:
      return "shift";
  }
  return "?";
}

Tally& Tally::operator+=(const Tally& o) {
  observed += o.observed;
  expected += o.expected;
  variance += o.variance;
  return *this;
}

RunSeconds& RunSeconds::operator+=(const RunSeconds& o) {
  physics += o.physics;
  planning += o.planning;
  render += o.render;
  vision += o.vision;
  reasoning += o.reasoning;
  total += o.total;
  return *this;
}

std::string toJsonLine(const RunRecord& r) {
  Json j;
  j["run"] = r.run;
  j["seed"] = r.seed;
  j["goal_reached"] = r.goal_reached;
  j["goal_true"] = r.goal_true;
  j["stop_reason"] = r.stop_reason;
  j["tasks"] = Json::array();
  for (const TaskResult& t : r.tasks) j["tasks"].push_back(taskJson(t));
  Json injected;
  for (int k = 0; k < kKinds; ++k) {
    const Tally& t = r.injected[k];
    injected[kindName(static_cast<Kind>(k))] = {
        {"observed", t.observed}, {"expected", t.expected}, {"variance", t.variance}};
  }
  j["injected"] = injected;
  j["mismatches"] = r.mismatches;
  j["sim_fault"] = r.sim_fault ? Json(*r.sim_fault) : Json(nullptr);
  j["seconds"] = toJson(r.seconds);
  return j.dump();
}

RunRecord fromJson(const nlohmann::json& j) {
  RunRecord r;
  r.run = j.at("run").get<int64_t>();
  r.seed = j.at("seed").get<uint64_t>();
  r.goal_reached = j.at("goal_reached").get<bool>();
  r.goal_true = j.at("goal_true").get<bool>();
  r.stop_reason = j.at("stop_reason").get<std::string>();
  for (const auto& t : j.at("tasks")) r.tasks.push_back(taskFrom(t));
  for (int k = 0; k < kKinds; ++k) {
    const auto& t = j.at("injected").at(kindName(static_cast<Kind>(k)));
    r.injected[k] = {t.at("observed").get<int64_t>(), t.at("expected").get<double>(),
                     t.at("variance").get<double>()};
  }
  r.mismatches = j.at("mismatches").get<int>();
  if (!j.at("sim_fault").is_null()) r.sim_fault = j.at("sim_fault").get<std::string>();
  r.seconds = secondsFrom(j.at("seconds"));
  return r;
}

}  // namespace pegaso::mc
