// What a world keeps for scoring: a mismatch names the payloads that differ
// or moved unexplained and says how in one line; stage seconds add and
// subtract stage by stage.
#include "controller/monitor/truth.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/scenario/state_json.h"
#include "bench/scenario/yaml.h"
#include "tests/fixtures/paths.h"

namespace pegaso::monitor {
namespace {

TEST(Mismatch, NamesThePayloadsThatDifferOrMovedUnexplained) {
  const Domain d =
      Domain::fromScenario(loadScenario(fixtures::shippedScenarioPath("express_pallet.yaml")));
  Mismatch m;
  m.index = 2;
  m.action = "moveTo(p3,l3)";
  m.expected = parseState(d, R"({"towers": {"l1": ["p1", "p2"], "l2": ["p4", "p5", "p6"],
                                           "l3": ["p3"]}, "ee": "p3"})",
                          "expected");
  m.physical = parseState(d, R"({"towers": {"l1": ["p1", "p2"], "l2": ["p4", "p5"],
                                           "l3": ["p3"]}, "ground": ["p6"], "ee": "p3"})",
                          "physical");
  m.moved = {"p5", "p6"};
  EXPECT_EQ(m.payloads(d), (std::vector<std::string>{"p6", "p5"}));
  const std::string message = m.message(d);
  EXPECT_EQ(message.find("after moveTo(p3,l3) (action 3): the true history reaches "), 0u)
      << message;
  EXPECT_NE(message.find("; p5, p6 moved with no step naming them"), std::string::npos) << message;
  m.physical = m.expected;
  EXPECT_EQ(m.payloads(d), (std::vector<std::string>{"p5", "p6"}));
  EXPECT_EQ(m.message(d), "after moveTo(p3,l3) (action 3): p5, p6 moved with no step naming them");
}

TEST(StageSeconds, AddAndSubtractStageByStage) {
  StageSeconds a{1, 2, 3, 4, 5};
  const StageSeconds b{0.5, 0.25, 1, 2, 4};
  const StageSeconds d = a - b;
  EXPECT_EQ(d.physics, 0.5);
  EXPECT_EQ(d.planning, 1.75);
  EXPECT_EQ(d.render, 2);
  EXPECT_EQ(d.vision, 2);
  EXPECT_EQ(d.reasoning, 1);
  EXPECT_EQ(d.sum(), 7.25);
  a += b;
  EXPECT_EQ(a.physics, 1.5);
  EXPECT_EQ(a.reasoning, 9);
}

}  // namespace
}  // namespace pegaso::monitor
