#include "bench/mc/record.h"

#include "bench/mc/json_io.h"

namespace pegaso::mc {
namespace {

using Json = nlohmann::ordered_json;

// The keys of each object of a record, in the order written
// (docs/scenario-format.md, "Outputs of mc and merge").
constexpr std::tuple kTaskKeys{Key{"task", &TaskResult::task},
                               Key{"ep", &TaskResult::ep},
                               Key{"true_history", &TaskResult::true_history},
                               Key{"diagnosed_history", &TaskResult::diagnosed_history},
                               Key{"history_correct", &TaskResult::history_correct},
                               Key{"state_correct", &TaskResult::state_correct},
                               Key{"ideal_reached", &TaskResult::ideal_reached},
                               Key{"optimal", &TaskResult::optimal},
                               Key{"optimal_true_model", &TaskResult::optimal_true},
                               Key{"mismatches", &TaskResult::mismatches}};
constexpr std::tuple kTallyKeys{Key{"observed", &Tally::observed},
                                Key{"expected", &Tally::expected},
                                Key{"variance", &Tally::variance}};
using SecondsKey = Key<RunSeconds, double>;  // the stages' members are StageSeconds'
constexpr std::tuple kSecondsKeys{
    SecondsKey{"physics", &RunSeconds::physics},     SecondsKey{"planning", &RunSeconds::planning},
    SecondsKey{"render", &RunSeconds::render},       SecondsKey{"vision", &RunSeconds::vision},
    SecondsKey{"reasoning", &RunSeconds::reasoning}, SecondsKey{"total", &RunSeconds::total}};
// A run's keys before "tasks" and "injected", then those after them but
// before "seconds".
constexpr std::tuple kRunHeadKeys{Key{"run", &RunRecord::run}, Key{"seed", &RunRecord::seed},
                                  Key{"goal_reached", &RunRecord::goal_reached},
                                  Key{"goal_true", &RunRecord::goal_true},
                                  Key{"stop_reason", &RunRecord::stop_reason}};
constexpr std::tuple kRunTailKeys{Key{"mismatches", &RunRecord::mismatches},
                                  Key{"sim_fault", &RunRecord::sim_fault}};

// An object of `keys` written from s, or s read back from one.
template <class S, class Keys>
Json write(const S& s, const Keys& keys) {
  Json j;
  writeKeys(j, s, keys);
  return j;
}
template <class S, class Keys>
S read(const nlohmann::json& j, const Keys& keys) {
  S s;
  readKeys(j, s, keys);
  return s;
}

}  // namespace

nlohmann::ordered_json toJson(const RunSeconds& s) { return write(s, kSecondsKeys); }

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
  StageSeconds::operator+=(o);
  total += o.total;
  return *this;
}

std::string toJsonLine(const RunRecord& r) {
  Json j;
  writeKeys(j, r, kRunHeadKeys);
  j["tasks"] = Json::array();
  for (const TaskResult& t : r.tasks) {
    j["tasks"].push_back(write(t, kTaskKeys));
    if (t.looks) j["tasks"].back()["looks"] = *t.looks;
    if (t.belief) j["tasks"].back()["belief"] = *t.belief;
  }
  Json injected;
  for (int k = 0; k < kKinds; ++k)
    injected[kindName(static_cast<Kind>(k))] = write(r.injected[k], kTallyKeys);
  j["injected"] = injected;
  writeKeys(j, r, kRunTailKeys);
  if (r.final_poses) j["final_poses"] = *r.final_poses;
  j["seconds"] = toJson(r.seconds);
  return j.dump();
}

RunRecord fromJson(const nlohmann::json& j) {
  RunRecord r;
  readKeys(j, r, kRunHeadKeys);
  for (const auto& t : j.at("tasks")) {
    r.tasks.push_back(read<TaskResult>(t, kTaskKeys));
    if (t.contains("looks")) r.tasks.back().looks = field<int>(t, "looks");
    if (t.contains("belief")) r.tasks.back().belief = t.at("belief");
  }
  for (int k = 0; k < kKinds; ++k)
    r.injected[k] = read<Tally>(j.at("injected").at(kindName(static_cast<Kind>(k))), kTallyKeys);
  readKeys(j, r, kRunTailKeys);
  if (j.contains("final_poses")) r.final_poses = j.at("final_poses");
  r.seconds = read<RunSeconds>(j.at("seconds"), kSecondsKeys);
  return r;
}

}  // namespace pegaso::mc
