// Owning handles for MuJoCo's C objects, its error hooks, and loading a
// model from text held in memory.
#pragma once

#include <mujoco/mujoco.h>

#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace pegaso::sim {

// An error MuJoCo reported (a model that does not compile, an engine
// error). Thrown by the hook installMujocoHooks() sets.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Makes MuJoCo's errors throw MujocoError and prints its warnings to stderr
// as one line, instead of its default of waiting for Enter and exiting, and
// guards its box-box collider (sim/box_box.h). Idempotent and thread-safe;
// every entry point of sim/ calls it before touching MuJoCo.
void installMujocoHooks();

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles the MJCF `files[main]` from memory (MuJoCo's virtual file
// system); `<include file>` resolves among `files` by name. Throws
// MujocoError with MuJoCo's message when it does not compile.
ModelPtr loadModel(const std::map<std::string, std::string>& files, const std::string& main);

// A fresh mjData for `m` (throws MujocoError when MuJoCo cannot allocate).
DataPtr makeData(const mjModel* m);

}  // namespace pegaso::sim
