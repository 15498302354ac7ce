// The resolved scenario as YAML: every field written, in the layout of
// docs/scenario-format.md, numbers in their shortest exact form.
#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "bench/scenario/field.h"
#include "bench/scenario/yaml.h"
#include "reasoning/text.h"

namespace pegaso {
namespace {

struct Num {
  double v;
};

YAML::Emitter& operator<<(YAML::Emitter& out, Num n) { return out << shortest(n.v); }

template <typename Array>
void numbers(YAML::Emitter& out, const Array& a, size_t n) {
  out << YAML::Flow << YAML::BeginSeq;
  for (size_t i = 0; i < n; ++i) out << Num{a[i]};
  out << YAML::EndSeq;
}

void names(YAML::Emitter& out, const std::vector<std::string>& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (auto& n : v) out << n;
  out << YAML::EndSeq;
}

size_t sizeCount(Shape s) {
  switch (s) {
    case Shape::kCylinder:
      return 2;
    case Shape::kSphere:
      return 1;
    case Shape::kBox:
    case Shape::kEllipsoid:
      return 3;
  }
  return 3;
}

void world(YAML::Emitter& out, const Scenario& s) {
  out << YAML::Key << "world" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "pallet" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "at" << YAML::Value;
  numbers(out, s.pallet.at, 2);
  out << YAML::Key << "size" << YAML::Value;
  numbers(out, s.pallet.size, 2);
  out << YAML::EndMap;
  out << YAML::Key << "landmarks" << YAML::Value << YAML::BeginSeq;
  for (auto& l : s.landmarks) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << l.name;
    out << YAML::Key << "at" << YAML::Value;
    numbers(out, l.at, 2);
    out << YAML::Key << "size" << YAML::Value;
    numbers(out, l.size, 2);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "payloads" << YAML::Value << YAML::BeginSeq;
  for (auto& p : s.payloads) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << p.name;
    out << YAML::Key << "shape" << YAML::Value << shapeName(p.shape);
    out << YAML::Key << "size" << YAML::Value;
    numbers(out, p.size, sizeCount(p.shape));
    out << YAML::Key << "color" << YAML::Value;
    if (p.color_name.empty())
      numbers(out, std::array<double, 3>{p.color.r, p.color.g, p.color.b}, 3);
    else
      out << p.color_name;
    out << YAML::Key << "mass" << YAML::Value << Num{p.mass} << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
}

void towers(YAML::Emitter& out, const std::vector<Tower>& towers) {
  for (auto& [l, stack] : towers) {
    out << YAML::Key << l << YAML::Value;
    names(out, stack);
  }
}

void success(YAML::Emitter& out, const char* action, const SuccessSpec& s) {
  out << YAML::Key << action << YAML::Value;
  if (s.per_object.empty()) {
    out << Num{s.p};
    return;
  }
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "default" << YAML::Value << Num{s.p};
  for (auto& [object, p] : s.per_object) out << YAML::Key << object << YAML::Value << Num{p};
  out << YAML::EndMap;
}

void row(YAML::Emitter& out, const char* name,
         std::initializer_list<std::pair<const char*, double>> masses) {
  out << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (auto& [k, v] : masses) out << YAML::Key << k << YAML::Value << Num{v};
  out << YAML::EndMap;
}

void model(YAML::Emitter& out, const char* key, const ModelSpec& m) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "success" << YAML::Value << YAML::Flow << YAML::BeginMap;
  success(out, "goTo", m.goTo);
  success(out, "grasp", m.grasp);
  success(out, "moveTo", m.moveTo);
  out << YAML::EndMap;
  out << YAML::Key << "exogenous" << YAML::Value << YAML::BeginMap;
  row(out, "after_failed_grasp", {{"fall", m.fall_after_grasp}, {"shift", m.shift_after_grasp}});
  row(out, "after_failed_moveTo", {{"fall", m.fall_after_moveTo}, {"slip", m.slip_after_moveTo}});
  row(out, "after_failed_goTo", {{"slip", m.slip_after_goTo}});
  out << YAML::EndMap;
  out << YAML::Key << "diagnosis" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "preference" << YAML::Value << m.preference << YAML::EndMap;
  out << YAML::EndMap;
}

void settings(YAML::Emitter& out, const ScenarioFile& s) {
  const auto& c = s.controller;
  out << YAML::Key << "controller" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "min_safety" << YAML::Value << Num{c.min_safety};
  out << YAML::Key << "max_tasks" << YAML::Value << c.max_tasks;
  out << YAML::Key << "max_depth" << YAML::Value << c.max_depth;
  out << YAML::Key << "max_traces" << YAML::Value << c.max_traces;
  out << YAML::Key << "observe" << YAML::Value << c.observe;
  out << YAML::Key << "look_again_below" << YAML::Value << Num{c.look_again_below};
  out << YAML::Key << "max_looks" << YAML::Value << c.max_looks;
  out << YAML::Key << "doubt_ratio" << YAML::Value << Num{c.doubt_ratio} << YAML::EndMap;
  const auto& v = s.vision;
  out << YAML::Key << "vision" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "cameras" << YAML::Value;
  names(out, v.cameras);
  out << YAML::Key << "width" << YAML::Value << v.width;
  out << YAML::Key << "height" << YAML::Value << v.height;
  out << YAML::Key << "noise" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "rgb_sigma" << YAML::Value << Num{v.noise.rgb_sigma};
  out << YAML::Key << "depth_sigma" << YAML::Value << Num{v.noise.depth_sigma};
  out << YAML::EndMap;
  // Written as given, relative to the scenario's folder; none: the exact model.
  if (!v.sensor_model_file.empty())
    out << YAML::Key << "sensor_model" << YAML::Value << v.sensor_model_file;
  out << YAML::EndMap;
  out << YAML::Key << "sim" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "timestep" << YAML::Value << Num{s.sim.timestep};
  out << YAML::Key << "gravity" << YAML::Value;
  numbers(out, s.sim.gravity, 3);
  out << YAML::Key << "sleep" << YAML::Value << (s.sim.sleep ? "true" : "false");
  out << YAML::EndMap;
}

}  // namespace

std::string dumpScenarioYaml(const ScenarioFile& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << s.name;
  out << YAML::Key << "description" << YAML::Value << s.description;
  out << YAML::Key << "seed" << YAML::Value << std::to_string(s.seed);
  world(out, s);
  out << YAML::Key << "initial" << YAML::Value << YAML::BeginMap;
  towers(out, s.initial_towers);
  out << YAML::Key << "ground" << YAML::Value;
  names(out, s.initial_ground);
  out << YAML::EndMap;
  out << YAML::Key << "goal" << YAML::Value << YAML::BeginMap;
  if (s.goal_formula.empty()) {
    out << YAML::Key << "towers" << YAML::Value << YAML::BeginMap;
    towers(out, s.goal_towers);
    out << YAML::EndMap;
  } else {
    out << YAML::Key << "formula" << YAML::Value << s.goal_formula;
  }
  out << YAML::EndMap;
  out << YAML::Key << "tasks" << YAML::Value << s.tasks;
  model(out, "model", s.model);
  if (s.injection)
    model(out, "injection", *s.injection);
  else
    out << YAML::Key << "injection" << YAML::Value << "model";
  settings(out, s);
  out << YAML::EndMap;
  if (!out.good()) throw std::logic_error("dumpScenarioYaml: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

}  // namespace pegaso
