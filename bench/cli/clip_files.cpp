#include "bench/cli/clip_files.h"

namespace pegaso::cli {

nlohmann::json clipFiles(const Domain& d, physics::TaskClips clips, const std::string& stem,
                         Files& files) {
  nlohmann::json cameras = nlohmann::json::object(), marks = nlohmann::json::array();
  for (physics::CameraClip& c : clips.cameras) {
    const std::string path = stem + "_" + c.camera + ".webm";
    cameras[c.camera] = {{"path", path},
                         {"frames", c.frames},
                         {"width", c.width},
                         {"height", c.height},
                         {"duration", c.duration}};
    files.emplace_back(path, std::move(c.webm));
  }
  for (const physics::ClipMark& m : clips.marks)
    marks.push_back({{"time", m.time}, {"step", toString(d, m.step)}});
  return {{"frame_seconds", clips.frame_seconds},
          {"sim_seconds", clips.sim_seconds},
          {"cameras", cameras},
          {"marks", marks}};
}

}  // namespace pegaso::cli
