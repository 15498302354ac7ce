// Reading a scenario file: the YAML structure, types, enumerations and
// ranges of every section; checks across sections are validate.cpp.
#include "bench/scenario/yaml.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <type_traits>

#include "bench/scenario/field.h"
#include "bench/scenario/sensor_yaml.h"
#include "bench/scenario/validate.h"
#include "controller/golog/goal.h"
#include "controller/golog/parser.h"
#include "reasoning/domain.h"
#include "reasoning/error.h"
#include "reasoning/text.h"
#include "sim/arm_geometry.h"

namespace pegaso {
namespace {

using Entries = std::vector<std::pair<std::string, Field>>;

const Field* find(const Entries& e, const std::string& key) {
  for (auto& [k, f] : e)
    if (k == key) return &f;
  return nullptr;
}

template <size_t N>
std::array<double, N> toArray(const std::vector<double>& v) {
  std::array<double, N> a{};
  for (size_t i = 0; i < N; ++i) a[i] = v[i];
  return a;
}

struct NamedColor {
  const char* name;
  Rgb rgb;
};

// The colour names of docs/scenario-format.md.
constexpr NamedColor kColors[] = {
    {"red", {1, 0, 0}},  {"green", {0, 1, 0}},   {"blue", {0, 0, 1}},     {"yellow", {1, 1, 0}},
    {"cyan", {0, 1, 1}}, {"magenta", {1, 0, 1}}, {"orange", {1, 0.5, 0}}, {"white", {1, 1, 1}},
};

// What the simulator, the renderer and the controller's search can honour
// (docs/scenario-format.md): a value outside is rejected by check
// rather than left to run for hours or fail deep inside a run.
constexpr double kMinTimestep = 1e-4, kMaxTimestep = 0.01;  // s: the arm and contacts are stable
constexpr double kMaxGravity = 20;                          // m/s^2, magnitude
constexpr int kMinImageSide = 16, kMaxImageSide = 4096;     // pixels, the offscreen buffer
constexpr double kMaxHalfSize = 0.1;                        // m, a payload's half-size
constexpr double kMaxPalletSide = 2;                        // m
constexpr int kMaxTasks = 1000, kMaxDepth = 100, kMaxTraces = 100000, kMaxLooks = 100;
constexpr size_t kMaxNameLength = 64;

// A value already read from f must lie in [lo, hi].
template <class T>
T within(const Field& f, T v, T lo, T hi, const std::string& unit, const std::string& why) {
  auto show = [](T x) {
    if constexpr (std::is_integral_v<T>)
      return std::to_string(x);
    else
      return significant(x, 6);
  };
  if (v < lo || v > hi)
    f.fail(show(v) + unit + " is outside [" + show(lo) + ", " + show(hi) + "]" + unit + " (" + why +
           ")");
  return v;
}

// A scenario's name, which names its output folder out/<name>: a letter,
// digit or '_', then letters, digits, '_', '-' or '.'; never a path.
bool safeScenarioName(const std::string& n) {
  auto word = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  };
  if (n.empty() || n.size() > kMaxNameLength || !word(n[0])) return false;
  for (char c : n)
    if (!word(c) && c != '-' && c != '.') return false;
  return true;
}

const char* const kNameRule =
    "a letter, digit or '_', then letters, digits, '_', '-' or '.', at most 64 in all";

class Parser {
 public:
  explicit Parser(const std::filesystem::path& file) { src_.file = s_.file = file.string(); }

  ScenarioFile parse(const Field& root) {
    auto top = root.entries({"name", "description", "seed", "world", "initial", "goal", "tasks",
                             "model", "injection", "controller", "vision", "sim"},
                            {"world", "initial", "goal"});
    s_.name = std::filesystem::path(s_.file).stem().string();
    if (auto* f = find(top, "name")) {
      s_.name = nonEmpty(*f);
      if (!safeScenarioName(s_.name))
        f->fail("\"" + s_.name + "\" is not a scenario name (" + kNameRule +
                "; it names the output folder out/<name>)");
    } else if (!safeScenarioName(s_.name)) {
      root.fail("the file's stem \"" + s_.name + "\" is not a scenario name (" + kNameRule +
                "); give the scenario a name");
    }
    if (auto* f = find(top, "description")) s_.description = f->string();
    if (auto* f = find(top, "seed")) s_.seed = f->unsignedInt();
    world(*find(top, "world"));
    initial(*find(top, "initial"));
    goal(*find(top, "goal"));
    int tasks_line = root.line();  // where the default is implied
    if (auto* f = find(top, "tasks")) {
      s_.tasks = nonEmpty(*f);
      tasks_line = f->line();
    }
    s_.tasks_path = relativeToScenario(s_.tasks);
    if (auto* f = find(top, "model")) s_.model = model(*f, ModelSpec{});
    if (auto* f = find(top, "injection")) {
      if (f->isScalar() && f->string() == "model")
        s_.injection.reset();
      else if (f->isMap())
        s_.injection = model(*f, s_.model);
      else
        f->fail("expected \"model\" or a block shaped like model");
    }
    if (auto* f = find(top, "controller")) controller(*f);
    if (auto* f = find(top, "vision")) vision(*f);
    if (auto* f = find(top, "sim")) sim(*f);
    validateScenario(s_, src_);
    const golog::Library lib = validateTaskFile(s_, tasks_line);
    if (!s_.goal_formula.empty()) validateGoalFormula(s_, formula_at_);
    validateGoalReachable(s_, lib, goal_line_);
    return std::move(s_);
  }

 private:
  static std::string nonEmpty(const Field& f) {
    std::string v = f.string();
    if (v.empty()) f.fail("must not be empty");
    return v;
  }

  void world(const Field& f) {
    src_.world_line = f.line();
    auto e = f.entries({"pallet", "landmarks", "payloads"}, {"landmarks", "payloads"});
    if (auto* p = find(e, "pallet")) {
      src_.pallet_line = p->line();
      auto pe = p->entries({"at", "size"}, {});
      if (auto* a = find(pe, "at")) s_.pallet.at = toArray<2>(a->numbers(2));
      if (auto* z = find(pe, "size")) {
        s_.pallet.size = toArray<2>(z->numbers(2, &Field::positive));
        for (auto& item : z->items())
          within(item, item.positive(), 0.0, kMaxPalletSide, " m", "twice the arm's reach");
      }
    }
    auto landmarks = find(e, "landmarks")->items();
    if (landmarks.empty()) find(e, "landmarks")->fail("a world needs at least one landmark");
    for (auto& l : landmarks) s_.landmarks.push_back(landmark(l));
    auto payloads = find(e, "payloads")->items();
    if (payloads.empty()) find(e, "payloads")->fail("a world needs at least one payload");
    for (auto& p : payloads) s_.payloads.push_back(payload(p));
  }

  LandmarkSpec landmark(const Field& f) {
    auto e = f.entries({"name", "at", "size"}, {"name", "at"});
    LandmarkSpec l;
    l.name = find(e, "name")->name();
    src_.landmark_lines.push_back(find(e, "name")->line());
    l.at = toArray<2>(find(e, "at")->numbers(2));
    if (auto* z = find(e, "size")) l.size = toArray<2>(z->numbers(2, &Field::positive));
    return l;
  }

  PayloadSpec payload(const Field& f) {
    auto e =
        f.entries({"name", "shape", "size", "color", "mass"}, {"name", "shape", "size", "color"});
    PayloadSpec p;
    p.name = find(e, "name")->name();
    src_.payload_lines.push_back(find(e, "name")->line());
    std::string shape = find(e, "shape")->oneOf({"box", "cylinder", "sphere", "ellipsoid"});
    size_t count = 3;
    const char* meaning = "x, y, z";
    if (shape == "box") p.shape = Shape::kBox;
    if (shape == "ellipsoid") p.shape = Shape::kEllipsoid;
    if (shape == "cylinder") p.shape = Shape::kCylinder, count = 2, meaning = "radius, half-height";
    if (shape == "sphere") p.shape = Shape::kSphere, count = 1, meaning = "radius";
    const Field& size = *find(e, "size");
    if (size.isList() && size.items().size() != count)
      size.fail("a " + shape + " takes " + std::to_string(count) + " half-size" +
                (count > 1 ? "s" : "") + " (" + meaning + "), got " +
                std::to_string(size.items().size()));
    auto v = size.numbers(count, &Field::positive);
    for (size_t i = 0; i < count; ++i)
      p.size[i] = within(size.items()[i], v[i], 0.0, kMaxHalfSize, " m", "what the gripper holds");
    color(*find(e, "color"), p);
    if (auto* m = find(e, "mass"))
      p.mass = within(*m, m->positive(), 0.0, sim::kMaxPayloadMass, " kg",
                      "the heaviest the arm carries to every landmark and sets on any tower");
    return p;
  }

  static void color(const Field& f, PayloadSpec& p) {
    if (f.isList()) {
      auto v = f.numbers(3, &Field::number);
      for (auto& item : f.items()) item.numberIn(0, 1);
      p.color = {v[0], v[1], v[2]};
      p.color_name.clear();
      return;
    }
    if (!f.isScalar()) f.fail("a colour is a name or [r, g, b] in 0..1");
    std::string n = f.string();
    for (auto& c : kColors)
      if (n == c.name) {
        p.color = c.rgb;
        p.color_name = n;
        return;
      }
    f.fail("unknown colour \"" + n +
           "\" (red, green, blue, yellow, cyan, magenta, orange, white, or [r, g, b] in 0..1)");
  }

  // A mapping support -> list of payload names, bottom first.
  static std::vector<WrittenTower> towers(const Field& f, std::vector<Named>* ground) {
    std::vector<WrittenTower> out;
    for (auto& [key, value] : f.entries()) {
      std::vector<Named> stack;
      for (auto& item : value.items()) stack.push_back({item.name(), item.line()});
      if (ground && key == "ground")
        *ground = std::move(stack);
      else
        out.push_back({{key, value.line()}, std::move(stack)});
    }
    return out;
  }

  void initial(const Field& f) {
    src_.initial_line = f.line();
    src_.initial = towers(f, &src_.ground);
  }

  void goal(const Field& f) {
    goal_line_ = f.line();
    auto e = f.entries({"towers", "formula"}, {});
    auto* t = find(e, "towers");
    auto* formula = find(e, "formula");
    if (!t && !formula) f.fail("a goal has exactly one of towers, formula; got neither");
    if (t && formula) formula->fail("a goal has exactly one of towers, formula; got both");
    if (formula) {
      s_.goal_formula = nonEmpty(*formula);
      formula_at_ = formula->textStart();
    }
    if (t) {
      src_.goal = towers(*t, nullptr);
      if (src_.goal.empty()) t->fail("a goal needs at least one tower");
    }
  }

  SuccessSpec success(const Field& f, const std::string& action) {
    SuccessSpec out;
    if (!f.isMap()) {
      out.p = f.numberIn(0, 1);
      return out;
    }
    auto e = f.entries();
    if (!find(e, "default"))
      f.fail("missing key \"default\" (per-object form: {default: p, <object>: p, ...})");
    for (auto& [key, value] : e) {
      double p = value.numberIn(0, 1);
      if (key == "default") {
        out.p = p;
      } else {
        out.per_object[key] = p;
        src_.success_keys.push_back({f.path(), action, {key, value.line()}});
      }
    }
    return out;
  }

  // One exogenous row: its keys, each a probability, summing to at most 1.
  static void row(const Field& f, std::initializer_list<std::pair<const char*, double*>> masses) {
    std::vector<const char*> names;
    for (auto& m : masses) names.push_back(m.first);
    auto e = f.entries(names, {});
    for (auto& m : masses)
      if (auto* v = find(e, m.first)) *m.second = v->numberIn(0, 1);
    double sum = 0;
    for (auto& m : masses) sum += *m.second;
    if (sum > 1 + 1e-9) {
      std::string terms;
      for (auto& m : masses)
        terms.append(terms.empty() ? "" : " + ")
            .append(m.first)
            .append(" ")
            .append(significant(*m.second, 6));
      f.fail("exogenous masses sum above 1 (" + terms + " = " + significant(sum, 6) + ")");
    }
  }

  // A `model` block; keys left out keep their value in `base`.
  ModelSpec model(const Field& f, const ModelSpec& base) {
    ModelSpec m = base;
    auto e = f.entries({"success", "exogenous", "diagnosis"}, {});
    if (auto* s = find(e, "success")) {
      auto se = s->entries({"goTo", "grasp", "moveTo"}, {});
      if (auto* v = find(se, "goTo")) m.goTo = success(*v, "goTo");
      if (auto* v = find(se, "grasp")) m.grasp = success(*v, "grasp");
      if (auto* v = find(se, "moveTo")) m.moveTo = success(*v, "moveTo");
    }
    if (auto* x = find(e, "exogenous")) {
      auto xe = x->entries({"after_failed_grasp", "after_failed_moveTo", "after_failed_goTo"}, {});
      if (auto* r = find(xe, "after_failed_grasp"))
        row(*r, {{"fall", &m.fall_after_grasp}, {"shift", &m.shift_after_grasp}});
      if (auto* r = find(xe, "after_failed_moveTo"))
        row(*r, {{"fall", &m.fall_after_moveTo}, {"slip", &m.slip_after_moveTo}});
      if (auto* r = find(xe, "after_failed_goTo")) row(*r, {{"slip", &m.slip_after_goTo}});
    }
    if (auto* d = find(e, "diagnosis")) {
      auto de = d->entries({"preference"}, {});
      if (auto* p = find(de, "preference")) m.preference = p->oneOf({"map", "paper"});
    }
    return m;
  }

  void controller(const Field& f) {
    auto e = f.entries({"min_safety", "max_tasks", "max_depth", "max_traces", "observe",
                        "look_again_below", "max_looks", "doubt_ratio"},
                       {});
    auto& c = s_.controller;
    if (auto* v = find(e, "min_safety")) c.min_safety = v->numberIn(0, 1);
    const char* search = "a search that ends";
    if (auto* v = find(e, "max_tasks"))
      c.max_tasks = within(*v, v->positiveInt(), 1, kMaxTasks, "", "a run that ends");
    if (auto* v = find(e, "max_depth"))
      c.max_depth = within(*v, v->positiveInt(), 1, kMaxDepth, "", search);
    if (auto* v = find(e, "max_traces"))
      c.max_traces = within(*v, v->positiveInt(), 1, kMaxTraces, "", search);
    if (auto* v = find(e, "observe")) c.observe = v->oneOf({"after_task", "after_action"});
    auto* again = find(e, "look_again_below");
    if (again) c.look_again_below = again->numberIn(0, 1);
    if (auto* v = find(e, "max_looks"))
      c.max_looks = within(*v, v->positiveInt(), 1, kMaxLooks, "", "an observation that ends");
    if (auto* v = find(e, "doubt_ratio")) c.doubt_ratio = v->nonNegative();
    // A second look needs room for it (docs/scenario-format.md, "Validation").
    if (again && c.look_again_below > 0 && c.max_looks < 2)
      again->fail("above 0 looks again only with max_looks 2 or more (max_looks is " +
                  std::to_string(c.max_looks) + "); set controller.max_looks");
  }

  void vision(const Field& f) {
    auto e = f.entries({"cameras", "width", "height", "noise", "sensor_model"}, {});
    auto& v = s_.vision;
    if (auto* c = find(e, "cameras")) {
      auto items = c->items();
      if (items.empty()) c->fail("at least one camera (top, side)");
      v.cameras.clear();
      for (auto& item : items) {
        std::string cam = item.oneOf({"top", "side"});
        for (auto& seen : v.cameras)
          if (seen == cam) item.fail("camera \"" + cam + "\" listed twice");
        v.cameras.push_back(cam);
      }
    }
    const char* buffer = "what the offscreen buffer renders";
    if (auto* w = find(e, "width"))
      v.width = within(*w, w->positiveInt(), kMinImageSide, kMaxImageSide, " px", buffer);
    if (auto* h = find(e, "height"))
      v.height = within(*h, h->positiveInt(), kMinImageSide, kMaxImageSide, " px", buffer);
    if (auto* n = find(e, "noise")) {
      auto ne = n->entries({"rgb_sigma", "depth_sigma"}, {});
      if (auto* x = find(ne, "rgb_sigma")) v.noise.rgb_sigma = x->nonNegative();
      if (auto* x = find(ne, "depth_sigma")) v.noise.depth_sigma = x->nonNegative();
    }
    if (auto* m = find(e, "sensor_model")) sensorModel(*m);
  }

  // vision.sensor_model: a file relative to the scenario's folder, loaded
  // here; its own errors name it and its line.
  void sensorModel(const Field& f) {
    auto& v = s_.vision;
    v.sensor_model_file = nonEmpty(f);
    const std::filesystem::path path = relativeToScenario(v.sensor_model_file);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      f.fail("sensor model file \"" + v.sensor_model_file + "\" not found (looked for " +
             path.string() + ")");
    v.sensor_model = loadSensorModel(path);
  }

  // `written` as a path: absolute, or relative to the scenario's folder.
  std::string relativeToScenario(const std::string& written) const {
    const std::filesystem::path p(written);
    return p.is_absolute()
               ? p.lexically_normal().string()
               : (std::filesystem::path(s_.file).parent_path() / p).lexically_normal().string();
  }

  void sim(const Field& f) {
    auto e = f.entries({"timestep", "gravity", "sleep"}, {});
    if (auto* t = find(e, "timestep"))
      s_.sim.timestep = within(*t, t->positive(), kMinTimestep, kMaxTimestep, " s",
                               "where the arm and its contacts are stable");
    if (auto* g = find(e, "gravity")) {
      s_.sim.gravity = toArray<3>(g->numbers(3));
      const auto& a = s_.sim.gravity;
      double magnitude = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
      if (magnitude > kMaxGravity)
        g->fail("magnitude " + significant(magnitude, 6) + " m/s^2 is above " +
                significant(kMaxGravity, 6) + " m/s^2 (what the arm holds against)");
    }
    if (auto* z = find(e, "sleep")) s_.sim.sleep = z->oneOf({"true", "false"}) == "true";
  }

  ScenarioFile s_;
  ScenarioSource src_;
  std::pair<int, int> formula_at_{1, 1};  // where goal.formula's text starts
  int goal_line_ = 1;                     // the line of the goal key
};

// Where `text` stops being UTF-8, YAML's encoding (line, column), or nullopt
// when all of it is. Overlong forms, surrogates and code points past
// U+10FFFF count as not UTF-8: text that is not would not dump back as read.
std::optional<std::pair<int, int>> firstNonUtf8(const std::string& text) {
  int line = 1, column = 1;
  for (size_t i = 0; i < text.size(); ++column) {
    const auto c = static_cast<unsigned char>(text[i]);
    const int more = c < 0x80           ? 0
                     : (c >> 5) == 0x6  ? 1
                     : (c >> 4) == 0xE  ? 2
                     : (c >> 3) == 0x1E ? 3
                                        : -1;
    if (more < 0 || i + more >= text.size()) return std::pair{line, column};
    uint32_t cp = more == 0 ? c : c & (0x3F >> more);
    for (int k = 1; k <= more; ++k) {
      const auto b = static_cast<unsigned char>(text[i + k]);
      if ((b & 0xC0) != 0x80) return std::pair{line, column};
      cp = (cp << 6) | (b & 0x3F);
    }
    static constexpr uint32_t kLeast[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kLeast[more] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
      return std::pair{line, column};
    if (c == '\n') ++line, column = 0;
    i += more + 1;
  }
  return std::nullopt;
}

}  // namespace

ScenarioFile loadScenarioText(const std::string& yaml, const std::filesystem::path& file,
                              bool warn) {
  const std::string name = file.string();
  if (auto at = firstNonUtf8(yaml)) throw InputError("not UTF-8 text", name, at->first, at->second);
  YAML::Node root = loadOneDocument(yaml, name);
  try {
    Parser parser(file);
    ScenarioFile s = parser.parse(Field(root, &name, lineOf(root, 1), ""));
    if (warn && !s.reach_warning.empty()) std::cerr << s.reach_warning << "\n";
    return s;
  } catch (const YAML::Exception& e) {
    // Any yaml-cpp error the checks above did not turn into a message.
    throw InputError(e.msg, name, e.mark.line >= 0 ? e.mark.line + 1 : 1);
  }
}

ScenarioFile loadScenario(const std::filesystem::path& file) {
  return loadScenarioText(readInputFile(file, "the scenario file"), file);
}

void validateGoalFormula(const Scenario& s, std::pair<int, int> text_start) {
  try {
    golog::parseFormula(s.goal_formula, Domain::fromScenario(s), s.file,
                        golog::Pos{text_start.first, text_start.second});
  } catch (const InputError& e) {
    throw InputError("goal.formula: " + e.message(), e.file(), e.line(), e.column());
  }
}

golog::Library validateTaskFile(const Scenario& s, int line) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(s.tasks_path, ec))
    throw InputError("task file \"" + s.tasks + "\" not found (looked for " + s.tasks_path + ")",
                     s.file, line);
  // Rejects a library that does not parse, at its own file:line:column.
  return golog::loadLibrary(s.tasks_path, Domain::fromScenario(s));
}

}  // namespace pegaso
