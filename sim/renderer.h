// Off-screen rendering with OSMesa: RGB and metric depth from the model's
// fixed cameras, with their intrinsics and poses.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "sim/frame.h"

namespace pegaso::sim {

class World;

struct RenderOptions {
  bool shadows = false;  // shadow maps cost several ms a frame at 640x480
};

// An OSMesa context and MuJoCo's GPU-side copy of one model. Owns both
// (RAII); not copyable. OpenGL contexts belong to a thread: use a Renderer
// from one thread at a time (each render makes its context current there).
class Renderer {
 public:
  // Throws MujocoError when OSMesa or MuJoCo's renderer cannot start. The
  // model must outlive the Renderer.
  explicit Renderer(const mjModel* m, RenderOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The view of fixed camera `camera` ("top", "side") of data `d` (of the
  // model given at construction), `width` x `height` pixels, at most the
  // model's offscreen size. Throws std::invalid_argument for an unknown
  // camera or a size out of range.
  Frame render(mjData* d, const std::string& camera, int width, int height);
  Frame render(World& world, const std::string& camera, int width, int height);

  // The camera model of `camera` for data `d` at that size, without rendering.
  CameraModel cameraModel(const mjData* d, const std::string& camera, int width, int height) const;

 private:
  struct Gl;
  const mjModel* model_;
  RenderOptions options_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace pegaso::sim
