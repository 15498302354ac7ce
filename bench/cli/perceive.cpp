// `pegaso perceive SCENARIO [--seed N] [--json] [--out DIR]`: render the
// initial scene from the scenario's cameras, with its sensor noise, and
// print the percepts vision derives from the images alone; with --out, the
// annotated image goes to DIR/perceive.png.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "bench/cli/command.h"
#include "bench/io/output.h"
#include "bench/physics/perceive_scene.h"
#include "bench/scenario/state_json.h"
#include "bench/scenario/yaml.h"
#include "reasoning/text.h"
#include "sim/renderer.h"
#include "sim/world.h"
#include "vision/annotate.h"
#include "vision/perceiver.h"

namespace pegaso::cli {
namespace {

struct PerceiveOptions {
  std::string scenario;
  std::optional<std::string> seed;
  bool json = false;
  std::string out;
};

nlohmann::json valueJson(const Percept& p) {
  if (!p.known()) return nullptr;
  return p.value == PerceptValue::kTrue ? 1 : 0;
}

// The perceived state: towers as far up as their supports are known,
// payloads known on the ground, what is held and where the tool is, null
// where unknown; `unknown` names every fluent vision could not tell.
nlohmann::json perceivedState(const Domain& d, const Percepts& ps) {
  if (auto s = stateFromPercepts(d, ps)) return toJson(d, *s);
  auto holds = [&](PerceptKind k, PlaceId x, PlaceId y) {
    for (const Percept& p : ps)
      if (p.kind == k && p.x == x && p.y == y) return p.value;
    return PerceptValue::kUnknown;
  };
  nlohmann::json towers = nlohmann::json::object(), ground = nlohmann::json::array();
  nlohmann::json unknown = nlohmann::json::array();
  for (int j = 0; j < d.numLandmarks(); ++j) {
    std::vector<std::string> stack;
    PlaceId below = d.landmark(j);
    for (bool found = true; found;) {
      found = false;
      for (int x = 0; x < d.numPayloads() && !found; ++x)
        if (holds(PerceptKind::kIsOn, x, below) == PerceptValue::kTrue) {
          stack.push_back(d.name(x));
          below = x;
          found = true;
        }
    }
    if (!stack.empty()) towers[d.name(d.landmark(j))] = stack;
  }
  nlohmann::json holding = nullptr;
  bool holding_known = true;
  for (int x = 0; x < d.numPayloads(); ++x) {
    if (holds(PerceptKind::kIsOn, x, d.ground()) == PerceptValue::kTrue)
      ground.push_back(d.name(x));
    PerceptValue h = holds(PerceptKind::kIsHolding, x, -1);
    if (h == PerceptValue::kTrue) holding = d.name(x);
    if (h == PerceptValue::kUnknown) holding_known = false;
    bool support_known = h == PerceptValue::kTrue;
    for (PlaceId y = 0; y <= d.ground() && !support_known; ++y)
      support_known = holds(PerceptKind::kIsOn, x, y) == PerceptValue::kTrue;
    if (!support_known) unknown.push_back(d.name(x));
  }
  nlohmann::json ee = nullptr;
  for (PlaceId y = 0; y <= d.lost(); ++y)
    if (holds(PerceptKind::kIsEEAt, -1, y) == PerceptValue::kTrue) ee = d.name(y);
  if (!holding_known && holding.is_null()) unknown.push_back("holding");
  if (ee.is_null()) unknown.push_back("ee");
  return {{"towers", towers},
          {"ground", ground},
          {"holding", holding},
          {"ee", ee},
          {"unknown", unknown}};
}

nlohmann::json toJson(const Domain& d, const vision::Perception& p, uint64_t seed) {
  nlohmann::json percepts = nlohmann::json::array();
  for (const Percept& q : p.percepts)
    percepts.push_back(
        {{"percept", toString(d, q)}, {"value", valueJson(q)}, {"confidence", q.confidence}});
  nlohmann::json ambiguous = nlohmann::json::array();
  for (int x : p.identification.ambiguous) ambiguous.push_back(d.name(x));
  return {{"percepts", percepts},
          {"state", perceivedState(d, p.percepts)},
          {"ambiguous", ambiguous},
          {"detections", p.detections.objects.size()},
          {"seed", seed}};
}

std::string toText(const Domain& d, const Scenario& s, const vision::Perception& p,
                   const nlohmann::json& state) {
  std::ostringstream out;
  int known = 0, unknown = 0;
  for (const Percept& q : p.percepts) (q.known() ? known : unknown)++;
  out << s.name << ": " << p.detections.objects.size() << " detections, " << known
      << " percepts known, " << unknown << " unknown\n";
  for (const Percept& q : p.percepts) {
    if (q.value == PerceptValue::kFalse) continue;
    out << "  " << toString(d, q) << " = " << (q.known() ? "1" : "unknown")
        << (q.known() ? "  (confidence " + fixed(q.confidence, 2) + ")" : "") << "\n";
  }
  if (!p.identification.ambiguous.empty()) {
    out << "cannot tell apart:";
    for (int x : p.identification.ambiguous) out << " " << d.name(x);
    out << "\n";
  }
  out << "state: " << state.dump() << "\n";
  return out.str();
}

}  // namespace

void addPerceive(CLI::App& app, Runner* selected) {
  auto opts = std::make_shared<PerceiveOptions>();
  auto* cmd = app.add_subcommand(
      "perceive", "Render the initial scene and print the percepts vision derives from it");
  cmd->add_option("SCENARIO", opts->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--seed", opts->seed,
                  "seed of the ground payloads' places and of the sensor noise (default: the "
                  "scenario's)");
  cmd->add_flag("--json", opts->json, "print one JSON object");
  cmd->add_option("--out", opts->out, "folder for the annotated image perceive.png");
  cmd->callback([selected, opts] {
    *selected = [opts] {
      ScenarioFile s = loadScenario(opts->scenario);
      const uint64_t seed = seedOr(opts->seed, s.seed);
      if (!opts->out.empty()) io::checkOutputFolder(opts->out, "--out");
      sim::World world(s, s.sim, s.vision, seed);
      world.settle();
      sim::Renderer renderer(world.model(), physics::viewRendering(s));
      std::mt19937_64 rng(seed);
      const std::vector<vision::View> views = physics::renderViews(renderer, world, s, &rng);
      const vision::Perceiver perceiver(physics::visionScene(s, world));
      const Domain& d = world.domain();
      const State belief = State::initial(d, s);
      const vision::Perception p = perceiver.perceive(views, &belief);
      // Everything is computed before anything is printed or written.
      const nlohmann::json j = toJson(d, p, seed);
      std::string text = opts->json ? j.dump() + "\n" : toText(d, s, p, j["state"]);
      if (!opts->out.empty()) {
        cv::Mat rgb;
        cv::cvtColor(vision::annotate(views, p, perceiver.spec()), rgb, cv::COLOR_BGR2RGB);
        io::writeFileAtomic(std::filesystem::path(opts->out) / "perceive.png",
                            io::encodePng(rgb.cols, rgb.rows, rgb.ptr<uint8_t>()));
      }
      std::cout << text << std::flush;
      return kOk;
    };
  });
}

}  // namespace pegaso::cli
