// The runner: runs come out in index order whatever the number of threads,
// each depending on (S, i) alone; a faulting run does not stop the others;
// a failing sink stops the MC.
#include "bench/mc/runner.h"

#include <gtest/gtest.h>

#include <numeric>
#include <stdexcept>

#include "bench/mc/seeds.h"
#include "tests/bench/mc/fake_worlds.h"

namespace pegaso::mc {
namespace {

using testing::pallet;
using testing::withoutSeconds;

std::vector<std::unique_ptr<Trial>> trials(int n, const WorldFactory& f) {
  std::vector<std::unique_ptr<Trial>> out;
  for (int i = 0; i < n; ++i) out.push_back(std::make_unique<Trial>(pallet(), f));
  return out;
}

std::vector<std::string> lines(const std::vector<int64_t>& indices, int threads,
                               const WorldFactory& f, std::vector<int64_t>* order = nullptr) {
  std::vector<std::string> out;
  runAll(indices, 7, trials(threads, f), [&](const RunRecord& r, const std::string& line) {
    if (order) order->push_back(r.run);
    EXPECT_EQ(line, toJsonLine(r));
    out.push_back(withoutSeconds(line));
  });
  return out;
}

TEST(RunAll, ThreadsChangeNothingButTheSeconds) {
  std::vector<int64_t> indices(40);
  std::iota(indices.begin(), indices.end(), 0);
  std::vector<int64_t> order;
  const auto one = lines(indices, 1, loop::modelWorlds(pallet()));
  const auto three = lines(indices, 3, loop::modelWorlds(pallet()), &order);
  EXPECT_EQ(order, indices) << "handed on in index order";
  EXPECT_EQ(one, three);
}

TEST(RunAll, RunIDependsOnSAndIAlone) {
  const auto all = lines({0, 1, 2, 3, 4, 5}, 2, loop::modelWorlds(pallet()));
  const auto some = lines({1, 4}, 2, loop::modelWorlds(pallet()));
  EXPECT_EQ(some[0], all[1]);
  EXPECT_EQ(some[1], all[4]);
  EXPECT_NE(all[1], all[4]);
  EXPECT_NE(all[1].find("\"seed\":" + std::to_string(runSeed(7, 1))), std::string::npos);
}

TEST(RunAll, FaultingRunsAreRecordedAndTheOthersGoOn) {
  // Worlds of even seeds fault at their third action.
  const WorldFactory faulty = [](const Domain& d,
                                 uint64_t seed) -> std::unique_ptr<monitor::World> {
    if (seed % 2 == 0)
      return std::make_unique<testing::ThrowingWorld<monitor::WorldFault>>(d, pallet(), seed, 2,
                                                                           "diverged");
    return loop::modelWorlds(pallet())(d, seed);
  };
  std::vector<int64_t> indices(16);
  std::iota(indices.begin(), indices.end(), 0);
  const auto clean = lines(indices, 1, loop::modelWorlds(pallet()));
  const auto mixed = lines(indices, 2, faulty);
  ASSERT_EQ(mixed.size(), indices.size());
  int faults = 0;
  for (size_t i = 0; i < indices.size(); ++i) {
    if (runSeed(7, indices[i]) % 2 == 0) {
      ++faults;
      EXPECT_NE(mixed[i].find("\"stop_reason\":\"sim_fault\""), std::string::npos);
      EXPECT_NE(mixed[i].find("\"sim_fault\":\"diverged\""), std::string::npos);
    } else {
      EXPECT_EQ(mixed[i], clean[i]);
    }
  }
  EXPECT_GT(faults, 0);
  EXPECT_LT(faults, 16);
}

TEST(RunAll, ASinkThatThrowsStopsTheRun) {
  std::vector<int64_t> indices(200);
  std::iota(indices.begin(), indices.end(), 0);
  int calls = 0;
  EXPECT_THROW(runAll(indices, 7, trials(2, loop::modelWorlds(pallet())),
                      [&](const RunRecord&, const std::string&) {
                        if (++calls == 5) throw std::runtime_error("disk full");
                      }),
               std::runtime_error);
  EXPECT_EQ(calls, 5);
}

TEST(RunAll, NoIndicesNoRuns) {
  int calls = 0;
  runAll({}, 7, trials(2, loop::modelWorlds(pallet())),
         [&](const RunRecord&, const std::string&) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace pegaso::mc
