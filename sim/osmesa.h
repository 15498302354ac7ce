// OSMesa, loaded by the first Renderer instead of at every start of the
// program: Mesa and the LLVM under it take a tenth of a second to load, and
// most commands never render.
#pragma once

#include <GL/osmesa.h>

namespace pegaso::sim {

// The entry points of OSMesa that sim/ calls itself.
struct OsMesa {
  decltype(&::OSMesaCreateContextExt) createContextExt = nullptr;
  decltype(&::OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&::OSMesaDestroyContext) destroyContext = nullptr;
};

// Loads libOSMesa on the first call (for the life of the process, visible to
// MuJoCo's own OpenGL loader); thread-safe. Throws MujocoError naming the
// library or the symbol it cannot load.
const OsMesa& osmesaApi();

}  // namespace pegaso::sim
