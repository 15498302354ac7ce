#include "sim/mjcf.h"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <string>

#include "sim/mujoco_handles.h"
#include "sim/world.h"
#include "sim_fixtures.h"

namespace pegaso::sim {
namespace {

class Model : public ::testing::Test {
 protected:
  ScenarioFile s = testing::mixedScenario();
  World w{s, s.sim, s.vision, 3};
  const mjModel* m = w.model();
  int id(int type, const std::string& name) { return mj_name2id(m, type, name.c_str()); }
};

TEST_F(Model, ArmHasSevenLimitedHingesEachWithAPositionServo) {
  for (int i = 0; i < kArmJoints; ++i) {
    int j = id(mjOBJ_JOINT, kArmJointNames[i]);
    ASSERT_GE(j, 0);
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
    EXPECT_TRUE(m->jnt_limited[j]);
    EXPECT_LT(m->jnt_range[2 * j], kHomePose[i]);
    EXPECT_GT(m->jnt_range[2 * j + 1], kHomePose[i]);
    int a = id(mjOBJ_ACTUATOR, kArmJointNames[i]);
    ASSERT_GE(a, 0);
    EXPECT_EQ(m->actuator_trnid[2 * a], j);
    // A position servo: force = kp ctrl - kp q.
    EXPECT_GT(m->actuator_gainprm[mjNGAIN * a], 0);
    EXPECT_EQ(m->actuator_biasprm[mjNBIAS * a + 1], -m->actuator_gainprm[mjNGAIN * a]);
  }
  EXPECT_EQ(m->nu, kArmJoints);
}

TEST_F(Model, PayloadsAreFreeBodiesWithTheScenarioShapeSizeColourAndMass) {
  const int types[] = {mjGEOM_BOX, mjGEOM_CYLINDER, mjGEOM_SPHERE, mjGEOM_ELLIPSOID};
  for (const auto& p : s.payloads) {
    int b = id(mjOBJ_BODY, payloadName(p.name)), g = id(mjOBJ_GEOM, payloadName(p.name));
    ASSERT_GE(b, 0);
    ASSERT_GE(g, 0);
    EXPECT_EQ(m->jnt_type[m->body_jntadr[b]], mjJNT_FREE);
    EXPECT_EQ(m->geom_type[g], types[static_cast<int>(p.shape)]);
    const int n = p.shape == Shape::kSphere ? 1 : p.shape == Shape::kCylinder ? 2 : 3;
    for (int k = 0; k < n; ++k) EXPECT_DOUBLE_EQ(m->geom_size[3 * g + k], p.size[k]) << p.name;
    EXPECT_NEAR(m->body_mass[b], p.mass, 1e-9);
    const float* c = m->mat_rgba + 4 * m->geom_matid[g];
    EXPECT_FLOAT_EQ(c[0], p.color.r);
    EXPECT_FLOAT_EQ(c[1], p.color.g);
    EXPECT_FLOAT_EQ(c[2], p.color.b);
  }
}

TEST_F(Model, EndEffectorColourIsFarFromEveryPayloadColour) {
  const int gripper = id(mjOBJ_BODY, "gripper");
  int found = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != gripper) continue;
    ++found;
    const float* c = m->mat_rgba + 4 * m->geom_matid[g];
    for (const auto& p : s.payloads)
      EXPECT_GT(std::hypot(c[0] - p.color.r, c[1] - p.color.g, c[2] - p.color.b), 0.35) << p.name;
  }
  EXPECT_GE(found, 1);
  EXPECT_GE(id(mjOBJ_SITE, "ee"), 0);
}

TEST_F(Model, EachPayloadHasAnInactiveGraspWeldFromTheGripper) {
  for (const auto& p : s.payloads) {
    int e = id(mjOBJ_EQUALITY, graspName(p.name));
    ASSERT_GE(e, 0) << p.name;
    EXPECT_EQ(m->eq_type[e], mjEQ_WELD);
    EXPECT_FALSE(m->eq_active[e]);
    EXPECT_EQ(m->eq_obj1id[e], id(mjOBJ_BODY, "gripper"));
    EXPECT_EQ(m->eq_obj2id[e], id(mjOBJ_BODY, payloadName(p.name)));
  }
}

TEST_F(Model, PalletTopIsTheWorldPlaneAndSlotsAreVisualOnly) {
  int pallet = id(mjOBJ_GEOM, "pallet");
  ASSERT_GE(pallet, 0);
  EXPECT_NEAR(m->geom_pos[3 * pallet + 2] + m->geom_size[3 * pallet + 2], 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(m->geom_pos[3 * pallet], s.pallet.at[0]);
  EXPECT_DOUBLE_EQ(2 * m->geom_size[3 * pallet + 1], s.pallet.size[1]);
  for (const auto& l : s.landmarks) {
    int site = id(mjOBJ_SITE, landmarkSiteName(l.name));
    ASSERT_GE(site, 0);
    EXPECT_DOUBLE_EQ(m->site_pos[3 * site], l.at[0]);
    EXPECT_DOUBLE_EQ(m->site_size[3 * site + 1], l.size[1]);
    for (int k = 0; k < 4; ++k) {
      int g = id(mjOBJ_GEOM, "slot_" + l.name + "_" + std::to_string(k));
      ASSERT_GE(g, 0);
      EXPECT_EQ(m->geom_contype[g], 0);
      EXPECT_EQ(m->geom_conaffinity[g], 0);
    }
  }
}

TEST_F(Model, TwoFixedCamerasAndNoMultisampling) {
  EXPECT_GE(id(mjOBJ_CAMERA, "top"), 0);
  EXPECT_GE(id(mjOBJ_CAMERA, "side"), 0);
  EXPECT_EQ(m->vis.quality.offsamples, 0);
  EXPECT_EQ(m->opt.timestep, s.sim.timestep);
}

TEST(Mjcf, NamesFromTheScenarioAreEscaped) {
  ScenarioFile s = testing::singleScenario();
  s.name = "a \"quoted\" <name> & more";
  const std::string payload = "p<\"&'>1";
  s.payloads[0].name = payload;
  s.initial_towers = {{"l1", {payload}}};
  const ModelPtr m = loadModel(mjcfFiles(s, {}, {}, 1), kWorldFile);
  // The model's name is the first of its names.
  EXPECT_EQ(std::string(m->names), s.name);
  const std::string body = payloadName(payload);
  const int b = mj_name2id(m.get(), mjOBJ_BODY, body.c_str());
  ASSERT_GE(b, 0) << body;
  EXPECT_EQ(std::string(mj_id2name(m.get(), mjOBJ_BODY, b)), body);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, body.c_str()), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_EQUALITY, graspName(payload).c_str()), 0);
}

TEST(MujocoHooks, EngineErrorsThrowInsteadOfWaitingForEnter) {
  World w(testing::singleScenario(), {}, {}, 1);
  // The engine reports a stack overflow through mju_error.
  EXPECT_THROW(mj_stackAlloc(w.data(), INT_MAX / 2), MujocoError);
  w.step(10);  // and the world is still usable
  EXPECT_FALSE(w.unstable());
}

TEST(MujocoHooks, WarningsArePrintedOnOneLine) {
  installMujocoHooks();
  ::testing::internal::CaptureStderr();
  mju_warning("look out");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "pegaso: mujoco warning: look out\n");
}

TEST(MujocoHooks, ModelThatDoesNotCompileThrowsWithMujocosMessage) {
  try {
    loadModel({{"bad.xml", "<mujoco><worldbody><geom type=\"nonsense\"/></worldbody></mujoco>"}},
              "bad.xml");
    FAIL() << "no exception";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.xml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nonsense"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pegaso::sim
