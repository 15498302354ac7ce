#include "sim/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "sim/mujoco_handles.h"
#include "sim/osmesa.h"
#include "sim/world.h"

namespace pegaso::sim {

// The OpenGL side, destroyed in reverse order of creation: MuJoCo's
// context (freed while the OSMesa context is current), then the scene, then
// the OSMesa context.
struct Renderer::Gl {
  OSMesaContext osmesa = nullptr;
  // MuJoCo draws into its own offscreen framebuffer; the context only needs
  // some buffer to be current on.
  std::vector<unsigned char> window = std::vector<unsigned char>(64 * 64 * 4);
  mjvScene scene;
  mjrContext context;
  bool scene_made = false, context_made = false;
  mjvOption option;
  mjvPerturb perturb;
  mjvCamera camera;
  std::vector<unsigned char> rgb;
  std::vector<float> depth;

  void makeCurrent() {
    if (!osmesaApi().makeCurrent(osmesa, window.data(), GL_UNSIGNED_BYTE, 64, 64))
      throw MujocoError("osmesa: cannot make the context current");
  }
  ~Gl() {
    if (context_made && osmesaApi().makeCurrent(osmesa, window.data(), GL_UNSIGNED_BYTE, 64, 64))
      mjr_freeContext(&context);
    if (scene_made) mjv_freeScene(&scene);
    if (osmesa) osmesaApi().destroyContext(osmesa);
  }
};

Renderer::Renderer(const mjModel* m, RenderOptions options)
    : model_(m), options_(options), gl_(std::make_unique<Gl>()) {
  installMujocoHooks();
  gl_->osmesa = osmesaApi().createContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (!gl_->osmesa) throw MujocoError("osmesa: cannot create a context");
  gl_->makeCurrent();
  mjv_defaultScene(&gl_->scene);
  mjv_makeScene(m, &gl_->scene, 2000);
  gl_->scene_made = true;
  mjr_defaultContext(&gl_->context);
  mjr_makeContext(m, &gl_->context, mjFONTSCALE_100);
  gl_->context_made = true;
  mjv_defaultOption(&gl_->option);
  mjv_defaultPerturb(&gl_->perturb);
  mjv_defaultCamera(&gl_->camera);
  gl_->camera.type = mjCAMERA_FIXED;
}

Renderer::~Renderer() = default;

CameraModel Renderer::cameraModel(const mjData* d, const std::string& camera, int width,
                                  int height) const {
  int id = mj_name2id(model_, mjOBJ_CAMERA, camera.c_str());
  if (id < 0) throw std::invalid_argument("no camera '" + camera + "' in the model");
  CameraModel c;
  c.name = camera;
  c.width = width;
  c.height = height;
  c.fy = (height / 2.0) / std::tan(model_->cam_fovy[id] * M_PI / 360);
  c.fx = c.fy;
  c.cx = width / 2.0;
  c.cy = height / 2.0;
  const mjtNum* p = d->cam_xpos + 3 * id;
  const mjtNum* r = d->cam_xmat + 9 * id;
  // MuJoCo's camera looks along its -z with y up: flip y and z for OpenCV's.
  for (int i = 0; i < 3; ++i) {
    c.position[i] = p[i];
    c.rotation[3 * i] = r[3 * i];
    c.rotation[3 * i + 1] = -r[3 * i + 1];
    c.rotation[3 * i + 2] = -r[3 * i + 2];
  }
  return c;
}

Frame Renderer::render(World& world, const std::string& camera, int width, int height) {
  if (world.model() != model_) throw std::invalid_argument("render: world of another model");
  return render(world.data(), camera, width, height);
}

Frame Renderer::render(mjData* d, const std::string& camera, int width, int height) {
  if (width <= 0 || height <= 0 || width > gl_->context.offWidth || height > gl_->context.offHeight)
    throw std::invalid_argument("render: " + std::to_string(width) + "x" + std::to_string(height) +
                                " is outside 1x1.." + std::to_string(gl_->context.offWidth) + "x" +
                                std::to_string(gl_->context.offHeight));
  Frame f;
  f.camera = cameraModel(d, camera, width, height);
  f.width = width;
  f.height = height;
  Gl& gl = *gl_;
  gl.makeCurrent();
  gl.camera.fixedcamid = mj_name2id(model_, mjOBJ_CAMERA, camera.c_str());
  mjv_updateScene(model_, d, &gl.option, &gl.perturb, &gl.camera, mjCAT_ALL, &gl.scene);
  gl.scene.flags[mjRND_SHADOW] = options_.shadows;
  gl.scene.flags[mjRND_REFLECTION] = 0;
  gl.scene.flags[mjRND_SKYBOX] = 0;
  mjr_setBuffer(mjFB_OFFSCREEN, &gl.context);
  const mjrRect viewport{0, 0, width, height};
  mjr_render(viewport, &gl.scene, &gl.context);
  const size_t n = static_cast<size_t>(width) * height;
  gl.rgb.resize(3 * n);
  gl.depth.resize(n);
  mjr_readPixels(gl.rgb.data(), gl.depth.data(), viewport, &gl.context);

  // OpenGL's rows run bottom-up; its depth is the [0, 1] window value of a
  // perspective projection with near and far planes at these distances.
  const double zn = model_->vis.map.znear * model_->stat.extent;
  const double zf = model_->vis.map.zfar * model_->stat.extent;
  f.rgb.resize(3 * n);
  f.depth.resize(n);
  for (int row = 0; row < height; ++row) {
    const size_t src = static_cast<size_t>(height - 1 - row) * width;
    const size_t dst = static_cast<size_t>(row) * width;
    std::copy_n(gl.rgb.begin() + 3 * src, 3 * width, f.rgb.begin() + 3 * dst);
    for (int col = 0; col < width; ++col) {
      const double w = gl.depth[src + col];
      f.depth[dst + col] = w >= 1.0 ? std::numeric_limits<float>::infinity()
                                    : static_cast<float>(zn * zf / (zf - w * (zf - zn)));
    }
  }
  return f;
}

}  // namespace pegaso::sim
