#include "vision/perceiver.h"

namespace pegaso::vision {

Perceiver::Perceiver(SceneSpec spec, PerceiverOptions options)
    : spec_(std::move(spec)), options_(options), classes_(spec_, options_.color) {}

Perception Perceiver::perceive(const std::vector<View>& views, const State* belief) const {
  Perception out;
  out.cloud = buildCloud(views, classes_, spec_, options_.cloud);
  out.detections = detect(out.cloud, views, spec_, classes_, options_.detect);
  out.relations = relate(out.detections, spec_, views, options_.relations);
  out.identification =
      identify(out.detections, out.relations, spec_, classes_, belief, options_.identify);
  std::vector<Percepts> each;
  for (const Naming& n : out.identification.namings)
    each.push_back(perceptsOf(out.detections, out.relations, spec_, n));
  out.percepts = agreed(each);
  out.naming = out.identification.namings.empty() ? Naming(out.detections.objects.size(), -1)
                                                  : out.identification.namings[0];
  out.state = stateFromPercepts(spec_.domain, out.percepts);
  return out;
}

}  // namespace pegaso::vision
