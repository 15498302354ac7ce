#include "sim/osmesa.h"

#include <dlfcn.h>

#include <string>

#include "sim/mujoco_handles.h"

namespace pegaso::sim {
namespace {

// Debian 12's soname first, then the development symlink.
constexpr const char* kLibraries[] = {"libOSMesa.so.8", "libOSMesa.so"};

OsMesa load() {
  void* lib = nullptr;
  std::string why;
  for (const char* name : kLibraries) {
    // RTLD_GLOBAL: MuJoCo looks OSMesaGetProcAddress up among the loaded
    // libraries to reach OpenGL. Never closed.
    lib = dlopen(name, RTLD_NOW | RTLD_GLOBAL);
    if (lib) break;
    why += std::string(why.empty() ? "" : "; ") + dlerror();
  }
  if (!lib) throw MujocoError("osmesa: cannot load libOSMesa: " + why);
  const auto symbol = [lib](const char* name) {
    void* p = dlsym(lib, name);
    if (!p) throw MujocoError(std::string("osmesa: libOSMesa has no ") + name);
    return p;
  };
  OsMesa api;
  api.createContextExt =
      reinterpret_cast<decltype(api.createContextExt)>(symbol("OSMesaCreateContextExt"));
  api.makeCurrent = reinterpret_cast<decltype(api.makeCurrent)>(symbol("OSMesaMakeCurrent"));
  api.destroyContext =
      reinterpret_cast<decltype(api.destroyContext)>(symbol("OSMesaDestroyContext"));
  return api;
}

}  // namespace

const OsMesa& osmesaApi() {
  static const OsMesa api = load();
  return api;
}

}  // namespace pegaso::sim
