// Off-screen rendering with OSMesa: RGB and metric depth from the model's
// fixed cameras, with their intrinsics and poses.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "sim/frame.h"
#include "sim/mujoco_handles.h"

namespace pegaso::sim {

class World;

struct RenderOptions {
  bool shadows = false;  // shadow maps cost several ms a frame at 640x480
  // The offscreen buffer's size and multisampling; 0 and -1: the model's
  // (visual/global offwidth, offheight; visual/quality offsamples). Every
  // render clears the whole buffer and resolves its samples: a small
  // buffer costs a small frame's work.
  int width = 0, height = 0, samples = -1;
  // How finely round geoms are drawn (visual/quality numslices, numstacks);
  // 0: the model's. Coarser draws cost less of the renderer's vertex work.
  int slices = 0, stacks = 0;
  // Boxes' faces in quads x quads pieces (visual/quality numquads); planes in
  // at most plane_squares x plane_squares squares. 0: the model's.
  int quads = 0, plane_squares = 0;
};

// What MuJoCo draws of one data from one fixed camera, copied out of the
// data: drawn later, on another thread, while the data goes on stepping.
struct SceneSnapshot {
  std::vector<mjvGeom> geoms;
  std::vector<mjvLight> lights;
  std::array<mjvGLCamera, 2> camera{};
};

// Makes snapshots of a model's data (no OpenGL: on the data's thread).
class SceneCapture {
 public:
  // The model must be the one the snapshots are drawn with (Renderer::model()).
  explicit SceneCapture(const mjModel* m);
  ~SceneCapture();
  SceneCapture(const SceneCapture&) = delete;
  SceneCapture& operator=(const SceneCapture&) = delete;
  // Throws std::invalid_argument for an unknown camera.
  SceneSnapshot capture(mjData* d, const std::string& camera);

 private:
  const mjModel* model_;
  mjvScene scene_;
  mjvOption option_;
  mjvPerturb perturb_;
  mjvCamera camera_;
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
  // camera or a size out of range. Without `depth`, the frame's depth is
  // left empty and not read back (a clip's frame needs colour alone).
  Frame render(mjData* d, const std::string& camera, int width, int height, bool depth = true);
  Frame render(World& world, const std::string& camera, int width, int height, bool depth = true);

  // A snapshot's colour image, `width` x `height` (no depth; f.camera holds
  // its size alone). The same pixels as render() of the snapshot's data.
  Frame draw(const SceneSnapshot& s, int width, int height);
  // The model drawn from: the one given, or its copy with the options' buffer.
  const mjModel* model() const { return model_; }

  // The camera model of `camera` for data `d` at that size, without rendering.
  CameraModel cameraModel(const mjData* d, const std::string& camera, int width, int height) const;

 private:
  struct Gl;
  void checkSize(int width, int height) const;
  // Draws gl_'s scene and reads it back into f (rows from the top).
  void drawScene(int width, int height, bool depth, Frame& f);

  const mjModel* source_;  // the model given
  ModelPtr copy_;          // its copy with the options' buffer, if they change it
  const mjModel* model_;   // the one drawn from
  RenderOptions options_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace pegaso::sim
