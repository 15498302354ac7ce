// A scenario whose task library does not parse is rejected at the library's
// own file, line and column.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bench/scenario/yaml.h"
#include "reasoning/error.h"

namespace pegaso {
namespace {

TEST(ScenarioTaskFile, UnparsableLibraryIsRejectedAtItsLine) {
  const std::string data = std::string(PEGASO_SOURCE_DIR) + "/tests/bench/scenario/data/";
  try {
    loadScenario(data + "task_file/unparsable.yaml");
    ADD_FAILURE() << "a scenario with an unparsable task file was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.file(), ::testing::HasSubstr("golog/data/syntax.golog"));
    EXPECT_EQ(e.line(), 4) << e.what();
    EXPECT_GT(e.column(), 0) << e.what();
  }
}

}  // namespace
}  // namespace pegaso
