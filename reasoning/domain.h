// The objects of one world and the numbering every state uses.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reasoning/scenario.h"

namespace pegaso {

// A place id numbers every object a fluent can name:
//   payloads 0..P-1, landmarks P..P+L-1, then l0, ground, lost.
using PlaceId = int;

class Domain {
 public:
  Domain() = default;
  // Payload and landmark names, in scenario order; colours name sameColor;
  // flat_tops says per payload whether something may rest on it (empty:
  // every payload has a flat top).
  Domain(std::vector<std::string> payloads, std::vector<std::string> landmarks,
         std::vector<Rgb> colors = {}, std::vector<bool> flat_tops = {});
  // Colours, flat tops, payload heights and landmarks' stack limits from
  // the scenario (hasFlatTop, PayloadSpec::halfHeight, LandmarkSpec::max_stack).
  static Domain fromScenario(const Scenario& s);

  int numPayloads() const { return static_cast<int>(payloads_.size()); }
  int numLandmarks() const { return static_cast<int>(landmarks_.size()); }
  int numPlaces() const { return numPayloads() + numLandmarks() + 3; }

  PlaceId landmark(int j) const { return numPayloads() + j; }
  PlaceId l0() const { return numPayloads() + numLandmarks(); }
  PlaceId ground() const { return l0() + 1; }
  PlaceId lost() const { return l0() + 2; }

  bool isPayload(PlaceId p) const { return p >= 0 && p < numPayloads(); }
  bool isLandmark(PlaceId p) const { return p >= numPayloads() && p < l0(); }

  const std::string& name(PlaceId p) const { return names_.at(p); }
  // The id of a name (payload, landmark, l0, ground, lost), if any.
  std::optional<PlaceId> find(const std::string& name) const;

  bool sameColor(PlaceId x, PlaceId y) const;
  // Whether a payload may be put on y: a landmark, or a payload whose top
  // is flat (a static fact of its shape: docs/theory.md, "Control actions").
  bool flatTop(PlaceId y) const;
  // A payload's height (m; 0 in a domain without heights) and whether a
  // stack this high may stand on landmark l (a static fact of where l is:
  // docs/theory.md, "Control actions"; always in a domain without limits).
  double height(PlaceId x) const { return heights_.empty() ? 0.0 : heights_[x]; }
  bool stackFits(PlaceId l, double stack) const;
  // Sets the heights (one per payload) and the stack limits (one per landmark).
  void setStacks(std::vector<double> heights, std::vector<double> max_stacks);

 private:
  std::vector<std::string> payloads_, landmarks_, names_;
  std::vector<Rgb> colors_;
  std::vector<bool> flat_tops_;
  std::vector<double> heights_, max_stacks_;
};

}  // namespace pegaso
