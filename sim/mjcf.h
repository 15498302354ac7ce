// The procedural world model: the arm (assets/arm.xml, compiled in), the
// pallet with its landmark slots, the scenario's payloads, lights and the
// cameras `top` and `side`.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "reasoning/scenario.h"
#include "sim/settings.h"

namespace pegaso::sim {

// The generated model's file name; it includes kArmFile.
inline constexpr const char* kWorldFile = "world.xml";
inline constexpr const char* kArmFile = "arm.xml";

// Model names, so that sim/ and its users agree:
//   bodies and free joints `payload_<p>` (one geom each, also `payload_<p>`),
//   inactive welds `grasp_<p>` (body1 `gripper`, body2 the payload),
//   geom `pallet` (a box whose top face is z = 0), plane `floor`,
//   sites `landmark_<l>` (box: centre and half-extents of the slot),
//   visual-only geoms `slot_<l>_<k>` (the slot's outline),
//   cameras `top` and `side`, keyframe `initial` (the arm at l0).
std::string payloadName(const std::string& p);
std::string graspName(const std::string& p);
std::string landmarkSiteName(const std::string& l);

// The text of world.xml for the scenario; `seed` places its ground payloads
// (sim/layout.h). Throws InputError when they find no room.
std::string buildMjcf(const Scenario& s, const SimSpec& sim, const RenderSpec& render,
                      uint64_t seed);

// The text of assets/arm.xml.
const std::string& armMjcf();

// Both files, ready for loadModel(files, kWorldFile).
std::map<std::string, std::string> mjcfFiles(const Scenario& s, const SimSpec& sim,
                                             const RenderSpec& render, uint64_t seed);

}  // namespace pegaso::sim
