// Reading and writing sensor model files: the keys, one entry per bin for
// each kind, every rate in [0, 1]; reasoning/sensor_model.h's validate()
// backs the checks made here at each value's line.
#include "bench/scenario/sensor_yaml.h"

#include <yaml-cpp/yaml.h>

#include <limits>
#include <sstream>
#include <stdexcept>

#include "bench/scenario/field.h"
#include "reasoning/error.h"
#include "reasoning/text.h"

namespace pegaso {
namespace {

const DocumentKind kSensorDocument{"a sensor model", "bins, isOn, isClear, isHolding, isEEAt",
                                   "bins, isOn, isClear, isHolding and isEEAt"};

const Field* find(const std::vector<std::pair<std::string, Field>>& e, const std::string& key) {
  for (auto& [k, f] : e)
    if (k == key) return &f;
  return nullptr;
}

// The upper edges of the bins: ascending in (0, 1], the last 1.
std::vector<double> bins(const Field& f) {
  std::vector<double> edges;
  const auto items = f.items();
  if (items.empty()) f.fail("at least one bin (the last edge is 1)");
  for (const Field& item : items) {
    const double e = item.numberIn(0, 1);
    if (e <= (edges.empty() ? 0.0 : edges.back()))
      item.fail("bin edges ascend from above 0: " + significant(e, 6) + " is not above " +
                significant(edges.empty() ? 0.0 : edges.back(), 6));
    edges.push_back(e);
  }
  if (edges.back() != 1.0)
    items.back().fail("the last bin edge is 1, got " + significant(edges.back(), 6));
  return edges;
}

int64_t count(const Field& f) {
  const uint64_t n = f.unsignedInt();
  if (n > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) f.fail("count too large");
  return static_cast<int64_t>(n);
}

SensorRates rates(const Field& f) {
  auto e = f.entries({"says_true_if_true", "count_true", "says_true_if_false", "count_false"},
                     {"says_true_if_true", "says_true_if_false"});
  SensorRates r;
  r.says_true_if_true = find(e, "says_true_if_true")->numberIn(0, 1);
  r.says_true_if_false = find(e, "says_true_if_false")->numberIn(0, 1);
  if (auto* c = find(e, "count_true")) r.count_true = count(*c);
  if (auto* c = find(e, "count_false")) r.count_false = count(*c);
  return r;
}

SensorModel parse(const Field& root) {
  std::vector<const char*> keys{"bins"};
  for (const auto& k : kSensorKinds) keys.push_back(k.name);
  auto e = root.entries(keys, keys);
  SensorModel m;
  m.bin_edges = bins(*find(e, "bins"));
  for (const auto& k : kSensorKinds) {
    const Field& list = *find(e, k.name);
    const auto items = list.items();
    if (items.size() != m.bin_edges.size())
      list.fail("expected " + std::to_string(m.bin_edges.size()) + " entries, one per bin, got " +
                std::to_string(items.size()));
    auto& out = m.rates[static_cast<int>(k.kind)];
    out.clear();
    for (const Field& item : items) out.push_back(rates(item));
  }
  try {
    m.validate();
  } catch (const InputError& err) {  // what the checks above let through
    root.fail(err.message());
  }
  return m;
}

}  // namespace

SensorModel loadSensorModelText(const std::string& yaml, const std::filesystem::path& file) {
  const std::string name = file.string();
  YAML::Node root = loadOneDocument(yaml, name, kSensorDocument);
  try {
    return parse(Field(root, &name, lineOf(root, 1), ""));
  } catch (const YAML::Exception& e) {
    throw InputError(e.msg, name, e.mark.line >= 0 ? e.mark.line + 1 : 1);
  }
}

SensorModel loadSensorModel(const std::filesystem::path& file) {
  return loadSensorModelText(readInputFile(file, "the sensor model file"), file);
}

std::string dumpSensorModelYaml(const SensorModel& m, const std::string& comment) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "bins" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double e : m.bin_edges) out << shortest(e);
  out << YAML::EndSeq;
  for (const auto& k : kSensorKinds) {
    out << YAML::Key << k.name << YAML::Value << YAML::BeginSeq;
    for (const SensorRates& r : m.rates[static_cast<int>(k.kind)]) {
      out << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "says_true_if_true" << YAML::Value << shortest(r.says_true_if_true);
      out << YAML::Key << "count_true" << YAML::Value << r.count_true;
      out << YAML::Key << "says_true_if_false" << YAML::Value << shortest(r.says_true_if_false);
      out << YAML::Key << "count_false" << YAML::Value << r.count_false << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  if (!out.good()) throw std::logic_error("dumpSensorModelYaml: " + out.GetLastError());
  std::string text;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);)
    text += (line.empty() ? "#" : "# " + line) + "\n";
  return text + out.c_str() + "\n";
}

}  // namespace pegaso
