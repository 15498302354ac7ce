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

namespace {

// Geoms a scene holds at most.
constexpr int kMaxGeoms = 2000;

// A copy of `m` with the offscreen buffer and tessellation `o` asks for, or
// null when it asks for the model's own.
ModelPtr withBuffer(const mjModel* m, const RenderOptions& o) {
  if (o.width <= 0 && o.height <= 0 && o.samples < 0 && o.slices <= 0 && o.stacks <= 0 &&
      o.quads <= 0 && o.plane_squares <= 0)
    return nullptr;
  ModelPtr copy(mj_copyModel(nullptr, m));
  if (!copy) throw MujocoError("the model could not be copied for rendering");
  if (o.width > 0) copy->vis.global.offwidth = o.width;
  if (o.height > 0) copy->vis.global.offheight = o.height;
  if (o.samples >= 0) copy->vis.quality.offsamples = o.samples;
  if (o.slices > 0) copy->vis.quality.numslices = o.slices;
  if (o.stacks > 0) copy->vis.quality.numstacks = o.stacks;
  if (o.quads > 0) copy->vis.quality.numquads = o.quads;
  // A plane is drawn as a grid of squares size[2] apart (for lighting that
  // varies along it; the scene's lights are directional).
  for (int g = 0; o.plane_squares > 0 && g < copy->ngeom; ++g)
    if (copy->geom_type[g] == mjGEOM_PLANE)
      copy->geom_size[3 * g + 2] = std::max(
          copy->geom_size[3 * g + 2],
          2 * std::max(copy->geom_size[3 * g], copy->geom_size[3 * g + 1]) / o.plane_squares);
  return copy;
}

}  // namespace

Renderer::Renderer(const mjModel* m, RenderOptions options)
    : source_(m),
      copy_(withBuffer(m, options)),
      model_(copy_ ? copy_.get() : m),
      options_(options),
      gl_(std::make_unique<Gl>()) {
  installMujocoHooks();
  gl_->osmesa = osmesaApi().createContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (!gl_->osmesa) throw MujocoError("osmesa: cannot create a context");
  gl_->makeCurrent();
  mjv_defaultScene(&gl_->scene);
  mjv_makeScene(model_, &gl_->scene, kMaxGeoms);
  gl_->scene_made = true;
  mjr_defaultContext(&gl_->context);
  mjr_makeContext(model_, &gl_->context, mjFONTSCALE_100);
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

Frame Renderer::render(World& world, const std::string& camera, int width, int height, bool depth) {
  if (world.model() != source_) throw std::invalid_argument("render: world of another model");
  return render(world.data(), camera, width, height, depth);
}

void Renderer::checkSize(int width, int height) const {
  if (width <= 0 || height <= 0 || width > gl_->context.offWidth || height > gl_->context.offHeight)
    throw std::invalid_argument("render: " + std::to_string(width) + "x" + std::to_string(height) +
                                " is outside 1x1.." + std::to_string(gl_->context.offWidth) + "x" +
                                std::to_string(gl_->context.offHeight));
}

Frame Renderer::render(mjData* d, const std::string& camera, int width, int height, bool depth) {
  checkSize(width, height);
  Frame f;
  f.camera = cameraModel(d, camera, width, height);
  Gl& gl = *gl_;
  gl.makeCurrent();
  gl.camera.fixedcamid = mj_name2id(model_, mjOBJ_CAMERA, camera.c_str());
  mjv_updateScene(model_, d, &gl.option, &gl.perturb, &gl.camera, mjCAT_ALL, &gl.scene);
  drawScene(width, height, depth, f);
  return f;
}

Frame Renderer::draw(const SceneSnapshot& s, int width, int height) {
  checkSize(width, height);
  Gl& gl = *gl_;
  if (s.geoms.size() > static_cast<size_t>(gl.scene.maxgeom) || s.lights.size() > mjMAXLIGHT)
    throw std::invalid_argument("draw: a snapshot of another model");
  gl.makeCurrent();
  gl.scene.ngeom = static_cast<int>(s.geoms.size());
  std::copy(s.geoms.begin(), s.geoms.end(), gl.scene.geoms);
  gl.scene.nlight = static_cast<int>(s.lights.size());
  std::copy(s.lights.begin(), s.lights.end(), gl.scene.lights);
  std::copy(s.camera.begin(), s.camera.end(), gl.scene.camera);
  Frame f;
  f.camera.width = width;
  f.camera.height = height;
  drawScene(width, height, false, f);
  return f;
}

void Renderer::drawScene(int width, int height, bool depth, Frame& f) {
  Gl& gl = *gl_;
  f.width = width;
  f.height = height;
  gl.scene.flags[mjRND_SHADOW] = options_.shadows;
  gl.scene.flags[mjRND_REFLECTION] = 0;
  gl.scene.flags[mjRND_SKYBOX] = 0;
  mjr_setBuffer(mjFB_OFFSCREEN, &gl.context);
  const mjrRect viewport{0, 0, width, height};
  mjr_render(viewport, &gl.scene, &gl.context);
  const size_t n = static_cast<size_t>(width) * height;
  gl.rgb.resize(3 * n);
  gl.depth.resize(depth ? n : 0);
  mjr_readPixels(gl.rgb.data(), depth ? gl.depth.data() : nullptr, viewport, &gl.context);

  // OpenGL's rows run bottom-up; its depth is the [0, 1] window value of a
  // perspective projection with near and far planes at these distances.
  const double zn = model_->vis.map.znear * model_->stat.extent;
  const double zf = model_->vis.map.zfar * model_->stat.extent;
  f.rgb.resize(3 * n);
  f.depth.resize(depth ? n : 0);
  for (int row = 0; row < height; ++row) {
    const size_t src = static_cast<size_t>(height - 1 - row) * width;
    const size_t dst = static_cast<size_t>(row) * width;
    std::copy_n(gl.rgb.begin() + 3 * src, 3 * width, f.rgb.begin() + 3 * dst);
    for (int col = 0; depth && col < width; ++col) {
      const double w = gl.depth[src + col];
      f.depth[dst + col] = w >= 1.0 ? std::numeric_limits<float>::infinity()
                                    : static_cast<float>(zn * zf / (zf - w * (zf - zn)));
    }
  }
}

SceneCapture::SceneCapture(const mjModel* m) : model_(m) {
  mjv_defaultScene(&scene_);
  mjv_makeScene(m, &scene_, kMaxGeoms);
  mjv_defaultOption(&option_);
  mjv_defaultPerturb(&perturb_);
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FIXED;
}

SceneCapture::~SceneCapture() { mjv_freeScene(&scene_); }

SceneSnapshot SceneCapture::capture(mjData* d, const std::string& camera) {
  camera_.fixedcamid = mj_name2id(model_, mjOBJ_CAMERA, camera.c_str());
  if (camera_.fixedcamid < 0)
    throw std::invalid_argument("no camera '" + camera + "' in the model");
  mjv_updateScene(model_, d, &option_, &perturb_, &camera_, mjCAT_ALL, &scene_);
  SceneSnapshot s;
  s.geoms.assign(scene_.geoms, scene_.geoms + scene_.ngeom);
  s.lights.assign(scene_.lights, scene_.lights + scene_.nlight);
  std::copy_n(scene_.camera, 2, s.camera.begin());
  return s;
}

}  // namespace pegaso::sim
