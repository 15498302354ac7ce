#include "bench/scenario/validate.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "bench/scenario/field.h"
#include "reasoning/error.h"
#include "reasoning/text.h"
#include "sim/arm_geometry.h"

namespace pegaso {
namespace {

constexpr const char* kReserved[] = {"ground", "l0", "lost", "none", "held"};
// State numbers every place with 8 bits: payloads + landmarks + l0, ground, lost.
constexpr size_t kMaxObjects = 124;
constexpr double kEps = 1e-9;

std::string at(int line) { return "line " + std::to_string(line); }

class Validator {
 public:
  Validator(Scenario& s, const ScenarioSource& src) : s_(s), src_(src) {}

  void run() {
    names();
    landmarks();
    initial();
    if (!src_.goal.empty()) goal();
    successKeys();
    validateArmLimits(s_, src_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw InputError(message, src_.file, line);
  }

  bool isPayload(const std::string& n) const { return payload_line_.count(n) > 0; }
  bool isLandmark(const std::string& n) const { return landmark_line_.count(n) > 0; }

  void names() {
    if (s_.payloads.size() + s_.landmarks.size() > kMaxObjects)
      fail(src_.world_line, "at most " + std::to_string(kMaxObjects) +
                                " payloads and landmarks in all, got " +
                                std::to_string(s_.payloads.size() + s_.landmarks.size()));
    auto check = [&](const std::string& name, int line, const char* kind,
                     std::map<std::string, int>& seen) {
      for (const char* r : kReserved)
        if (name == r)
          fail(line, std::string(kind) + " name \"" + name +
                         "\" is reserved (ground, l0, lost, none, held)");
      auto [it, fresh] = seen.emplace(name, line);
      if (!fresh)
        fail(line, std::string("duplicate ") + kind + " name \"" + name + "\" (first at " +
                       at(it->second) + ")");
    };
    for (size_t i = 0; i < s_.landmarks.size(); ++i)
      check(s_.landmarks[i].name, src_.landmark_lines[i], "landmark", landmark_line_);
    for (size_t i = 0; i < s_.payloads.size(); ++i) {
      const std::string& n = s_.payloads[i].name;
      if (isLandmark(n))
        fail(src_.payload_lines[i],
             "name \"" + n + "\" is both a payload and a landmark (" + at(landmark_line_[n]) + ")");
      check(n, src_.payload_lines[i], "payload", payload_line_);
    }
  }

  void landmarks() {
    const auto& pallet = s_.pallet;
    for (size_t i = 0; i < s_.landmarks.size(); ++i) {
      const auto& l = s_.landmarks[i];
      int line = src_.landmark_lines[i];
      double r = std::hypot(l.at[0], l.at[1]);
      if (r < sim::kArmMinReach - kEps || r > sim::kArmMaxReach + kEps)
        fail(line, "landmark " + l.name + " is out of the arm's reach: its centre is " +
                       significant(r, 6) + " m from the base, the reach is [" +
                       significant(sim::kArmMinReach, 6) + ", " +
                       significant(sim::kArmMaxReach, 6) + "] m");
      for (int k = 0; k < 2; ++k) {
        double lo = pallet.at[k] - pallet.size[k] / 2, hi = pallet.at[k] + pallet.size[k] / 2;
        if (l.at[k] - l.size[k] < lo - kEps || l.at[k] + l.size[k] > hi + kEps)
          fail(line, "landmark " + l.name + " falls off the pallet: its " + "xy"[k] + " spans [" +
                         significant(l.at[k] - l.size[k], 6) + ", " +
                         significant(l.at[k] + l.size[k], 6) + "], the pallet's [" +
                         significant(lo, 6) + ", " + significant(hi, 6) + "]");
      }
      for (size_t j = 0; j < i; ++j) {
        const auto& o = s_.landmarks[j];
        if (std::abs(l.at[0] - o.at[0]) < l.size[0] + o.size[0] - kEps &&
            std::abs(l.at[1] - o.at[1]) < l.size[1] + o.size[1] - kEps)
          fail(line, "landmarks " + l.name + " and " + o.name + " (" + at(src_.landmark_lines[j]) +
                         ") overlap");
      }
    }
  }

  // A payload in a tower on landmark `l` must fit its slot.
  void fits(const Named& p, const std::string& l) const {
    const PayloadSpec& spec = *s_.payload(p.name);
    const LandmarkSpec& slot = *s_.landmark(l);
    auto f = spec.halfFootprint();
    if (f[0] > slot.size[0] + kEps || f[1] > slot.size[1] + kEps)
      fail(p.line, "payload " + p.name + " is larger than its slot " + l +
                       ": footprint half-extent [" + significant(f[0], 6) + ", " +
                       significant(f[1], 6) + "], slot half-extent [" +
                       significant(slot.size[0], 6) + ", " + significant(slot.size[1], 6) + "]");
  }

  // Nothing may rest on a sphere or an ellipsoid (docs/theory.md, "Control actions").
  void flatSupports(const WrittenTower& t, const char* what) const {
    for (size_t i = 1; i < t.payloads.size(); ++i) {
      const PayloadSpec& below = *s_.payload(t.payloads[i - 1].name);
      if (hasFlatTop(below.shape)) continue;
      fail(t.payloads[i].line,
           std::string(what) + " on " + t.support.name + " puts " + t.payloads[i].name + " on " +
               below.name + (below.shape == Shape::kSphere ? ", a sphere" : ", an ellipsoid") +
               ": nothing may rest on a sphere or an ellipsoid");
    }
  }

  void supportIsLandmark(const Named& support, const char* what) const {
    if (isLandmark(support.name)) return;
    std::string why = isPayload(support.name) ? " is a payload" : " is not a landmark";
    fail(support.line, std::string(what) + " stand on landmarks; \"" + support.name + "\"" + why);
  }

  void knownPayload(const Named& p, const char* where) const {
    if (isPayload(p.name)) return;
    std::string why =
        isLandmark(p.name) ? "\" is a landmark, not a payload" : "\" is an unknown payload";
    fail(p.line, std::string(where) + ": \"" + p.name + why);
  }

  // Towers in landmark order.
  std::vector<Tower> ordered(const std::vector<WrittenTower>& written) const {
    std::vector<Tower> out;
    for (const auto& l : s_.landmarks)
      for (const auto& t : written)
        if (t.support.name == l.name && !t.payloads.empty()) {
          Tower tower{l.name, {}};
          for (const auto& p : t.payloads) tower.second.push_back(p.name);
          out.push_back(std::move(tower));
        }
    return out;
  }

  void initial() {
    std::map<std::string, int> placed;
    auto place = [&](const Named& p, const char* where) {
      knownPayload(p, where);
      auto [it, fresh] = placed.emplace(p.name, p.line);
      if (!fresh)
        fail(p.line,
             "initial: payload " + p.name + " appears twice (first at " + at(it->second) + ")");
    };
    for (const auto& t : src_.initial) {
      supportIsLandmark(t.support, "initial towers");
      for (const auto& p : t.payloads) {
        place(p, "initial tower");
        fits(p, t.support.name);
      }
      flatSupports(t, "initial tower");
    }
    for (const auto& p : src_.ground) place(p, "initial ground");
    for (const auto& p : s_.payloads)
      if (!placed.count(p.name))
        fail(src_.initial_line,
             "initial: payload " + p.name + " is missing; put it in a tower or in ground");
    s_.initial_towers = ordered(src_.initial);
    s_.initial_ground.clear();
    for (const auto& p : src_.ground) s_.initial_ground.push_back(p.name);
  }

  void goal() {
    // The goal's On atoms, in the order written: payloads[i] on its support.
    struct Atom {
      Named x;
      std::string y;
    };
    std::vector<Atom> atoms;
    for (const auto& t : src_.goal) {
      supportIsLandmark(t.support, "goal towers");
      if (t.payloads.empty()) fail(t.support.line, "goal tower on " + t.support.name + " is empty");
      for (size_t i = 0; i < t.payloads.size(); ++i) {
        knownPayload(t.payloads[i], "goal tower");
        atoms.push_back({t.payloads[i], i == 0 ? t.support.name : t.payloads[i - 1].name});
      }
    }
    for (const auto& a : atoms)
      if (a.x.name == a.y) fail(a.x.line, "goal puts payload " + a.x.name + " on itself");
    std::map<std::string, const Atom*> above;
    for (const auto& a : atoms) {
      auto [it, fresh] = above.emplace(a.y, &a);
      if (!fresh && it->second->x.name != a.x.name)
        fail(a.x.line, "goal puts two payloads directly on " + a.y + ": " + it->second->x.name +
                           " (" + at(it->second->x.line) + ") and " + a.x.name);
    }
    cycles(atoms);
    std::map<std::string, int> seen;
    for (const auto& a : atoms) {
      auto [it, fresh] = seen.emplace(a.x.name, a.x.line);
      if (!fresh)
        fail(a.x.line,
             "goal: payload " + a.x.name + " appears twice (first at " + at(it->second) + ")");
    }
    for (const auto& t : src_.goal) {
      for (const auto& p : t.payloads) fits(p, t.support.name);
      flatSupports(t, "goal tower");
    }
    s_.goal_towers = ordered(src_.goal);
  }

  // No payload may end up (indirectly) on itself.
  template <typename Atoms>
  void cycles(const Atoms& atoms) const {
    std::map<std::string, int> state;  // 0 unseen, 1 on the path, 2 done
    std::vector<std::string> path;
    std::function<void(const std::string&)> visit = [&](const std::string& x) {
      state[x] = 1;
      path.push_back(x);
      for (const auto& a : atoms) {
        if (a.x.name != x || !isPayload(a.y)) continue;
        if (state[a.y] == 1) {
          std::string loop;
          auto from = std::find(path.begin(), path.end(), a.y);
          for (auto it = from; it != path.end(); ++it) loop += *it + " on ";
          fail(a.x.line, "goal has a cycle: " + loop + a.y);
        }
        if (state[a.y] == 0) visit(a.y);
      }
      path.pop_back();
      state[x] = 2;
    };
    for (const auto& a : atoms)
      if (state[a.x.name] == 0) visit(a.x.name);
  }

  void successKeys() const {
    for (const auto& k : src_.success_keys) {
      const std::string& n = k.object.name;
      bool payload_only = k.action != "goTo";
      bool ok = isPayload(n) || (!payload_only && (isLandmark(n) || n == "l0"));
      if (!ok)
        fail(k.object.line, k.path + ": \"" + n + "\" is not " +
                                (payload_only ? "a payload" : "a payload, a landmark or l0"));
    }
  }

  Scenario& s_;
  const ScenarioSource& src_;
  std::map<std::string, int> landmark_line_, payload_line_;
};

}  // namespace

void validateScenario(Scenario& s, const ScenarioSource& src) { Validator(s, src).run(); }

}  // namespace pegaso
