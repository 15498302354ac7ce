#include "sim/mujoco_handles.h"

#include <cstdio>
#include <cstring>
#include <mutex>

#include "sim/box_box.h"

namespace pegaso::sim {
namespace {

void throwError(const char* msg) { throw MujocoError(std::string("mujoco: ") + msg); }

void printWarning(const char* msg) { std::fprintf(stderr, "pegaso: mujoco warning: %s\n", msg); }

// mjVFS is a 2 MB struct of fixed arrays: keep it on the heap, and free the
// file buffers it owns whatever happens.
struct VfsDeleter {
  void operator()(mjVFS* v) const {
    mj_deleteVFS(v);
    delete v;
  }
};

}  // namespace

void installMujocoHooks() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throwError;
    mju_user_warning = printWarning;
    installBoxBoxGuard();
  });
}

ModelPtr loadModel(const std::map<std::string, std::string>& files, const std::string& main) {
  installMujocoHooks();
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  for (const auto& [name, text] : files) {
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(text.size())) != 0)
      throw MujocoError("mujoco: cannot add '" + name + "' to the virtual file system");
    int i = mj_findFileVFS(vfs.get(), name.c_str());
    std::memcpy(vfs->filedata[i], text.data(), text.size());
  }
  char error[1024] = "";
  ModelPtr m(mj_loadXML(main.c_str(), vfs.get(), error, sizeof error));
  if (!m) throw MujocoError("mujoco: " + main + ": " + error);
  return m;
}

DataPtr makeData(const mjModel* m) {
  installMujocoHooks();
  DataPtr d(mj_makeData(m));
  if (!d) throw MujocoError("mujoco: cannot allocate mjData");
  return d;
}

}  // namespace pegaso::sim
