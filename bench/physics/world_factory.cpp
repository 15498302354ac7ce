#include "bench/physics/world_factory.h"

#include <memory>
#include <mutex>

#include "bench/physics/physics_world.h"

namespace pegaso::physics {

loop::WorldFactory worldFactory(const ScenarioFile& s, const std::string& world) {
  if (world != "physics") return loop::modelWorlds(s);
  auto building = std::make_shared<std::mutex>();
  return [&s, building](const Domain&, uint64_t seed) -> std::unique_ptr<monitor::World> {
    std::lock_guard lock(*building);
    return std::make_unique<PhysicsWorld>(s, seed);
  };
}

}  // namespace pegaso::physics
