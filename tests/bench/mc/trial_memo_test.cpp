// A Trial remembers the optimal history accuracies it scored by believed
// state and trace (reasoning/memo.h): one that ran many runs records each
// as a fresh Trial does, with an injection model like the belief and
// unlike it.
#include <gtest/gtest.h>

#include <string>

#include "bench/mc/seeds.h"
#include "bench/mc/trial.h"
#include "tests/bench/mc/fake_worlds.h"

namespace pegaso::mc {
namespace {

using testing::withoutSeconds;

class TrialMemo : public ::testing::TestWithParam<const char*> {};

TEST_P(TrialMemo, ATrialThatRanManyRunsRecordsEachLikeAFreshOne) {
  const ScenarioFile s = loadScenario(fixtures::shippedScenarioPath(GetParam()));
  const Trial warm(s, loop::modelWorlds(s));
  int tasks = 0;
  for (int64_t i = 0; i < 120; ++i) {
    const RunRecord r = warm.run(i, runSeed(s.seed, i));
    const Trial fresh(s, loop::modelWorlds(s));
    ASSERT_EQ(withoutSeconds(toJsonLine(r)), withoutSeconds(toJsonLine(fresh.run(i, r.seed))))
        << "run " << i;
    tasks += static_cast<int>(r.tasks.size());
  }
  EXPECT_GT(tasks, 500);
}

INSTANTIATE_TEST_SUITE_P(Shipped, TrialMemo,
                         ::testing::Values("express_pallet.yaml", "express_pallet_mismatch.yaml"));

}  // namespace
}  // namespace pegaso::mc
