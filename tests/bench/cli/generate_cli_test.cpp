// `pegaso generate` as a user runs it: the same arguments write the same
// bytes and another seed other ones, every file it writes passes `pegaso
// check` with the task library copied beside it, --shapes is honoured, a
// round payload (sphere, ellipsoid) stands only on top of a tower, and bad
// arguments exit 2 with one message and nothing written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "bench/scenario/yaml.h"
#include "tests/bench/cli/cli_runner.h"

namespace pegaso::testing_cli {
namespace {

const std::string kLibrary =
    std::string(PEGASO_SOURCE_DIR) + "/scenarios/tasks/express_pallet.golog";

Result generate(const fs::path& out, const std::string& args) {
  return pegaso("generate " + args + " --out " + shellQuote(out.string()));
}

// The .yaml files of `dir`, by name.
std::vector<fs::path> scenarioFiles(const fs::path& dir) {
  std::set<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml") files.insert(e.path());
  return {files.begin(), files.end()};
}

// Whether every tower of `towers` has its round payloads on top only.
bool roundOnlyOnTop(const ScenarioFile& s, const std::vector<Tower>& towers) {
  for (const auto& [landmark, payloads] : towers)
    for (size_t i = 0; i + 1 < payloads.size(); ++i) {
      const Shape shape = s.payload(payloads[i])->shape;
      if (shape == Shape::kSphere || shape == Shape::kEllipsoid) return false;
    }
  return true;
}

TEST(GenerateCommand, TheSameSeedWritesTheSameBytesAnotherSeedOthers) {
  const fs::path dir = testDir("generate");
  const std::string args = "--payloads 4 --landmarks 3 --count 4";
  ASSERT_EQ(generate(dir / "a", args + " --seed 5").code, 0);
  ASSERT_EQ(generate(dir / "b", args + " --seed 5").code, 0);
  ASSERT_EQ(generate(dir / "c", args + " --seed 6").code, 0);
  for (int i = 1; i <= 4; ++i) {
    const std::string name = "gen_5_" + std::to_string(i) + ".yaml";
    EXPECT_EQ(readAll(dir / "a" / name), readAll(dir / "b" / name)) << name;
    EXPECT_NE(readAll(dir / "a" / name), "") << name;
    // Seed 6's scenario i differs from seed 5's, past its name.
    std::string other = readAll(dir / "c" / ("gen_6_" + std::to_string(i) + ".yaml"));
    ASSERT_NE(other, "");
    EXPECT_NE(other.substr(other.find("\nworld:")),
              readAll(dir / "a" / name).substr(readAll(dir / "a" / name).find("\nworld:")));
  }
  EXPECT_EQ(scenarioFiles(dir / "a").size(), 4u);
  fs::remove_all(dir);
}

TEST(GenerateCommand, EveryFilePassesCheckWithTheLibraryBesideIt) {
  const fs::path dir = testDir("generate");
  const Result r = generate(dir, "--payloads 5 --landmarks 4 --count 6 --seed 11 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["scenarios"].size(), 6u);
  EXPECT_EQ(readAll(dir / "tasks/express_pallet.golog"), readAll(kLibrary));
  EXPECT_FALSE(fs::exists(dir / "tasks/express_pallet.golog.tmp"));
  const std::vector<fs::path> files = scenarioFiles(dir);
  ASSERT_EQ(files.size(), 6u);
  for (const fs::path& f : files) {
    const Result check = pegaso("check " + shellQuote(f.string()));
    EXPECT_EQ(check.code, 0) << f << ": " << check.err;
    const ScenarioFile s = loadScenario(f);
    EXPECT_EQ(s.payloads.size(), 5u);
    EXPECT_EQ(s.landmarks.size(), 4u);
    EXPECT_EQ(fs::path(s.tasks_path), dir / "tasks/express_pallet.golog");
    EXPECT_EQ(s.controller.max_tasks, 20);
  }
  fs::remove_all(dir);
}

TEST(GenerateCommand, HonoursShapesAndStandsRoundPayloadsOnlyOnTop) {
  const fs::path dir = testDir("generate");
  for (const std::string shapes : {"sphere", "ellipsoid,box", "cylinder", "sphere,cylinder"}) {
    SCOPED_TRACE(shapes);
    const fs::path out = dir / shapes;
    const Result r =
        generate(out, "--payloads 3 --landmarks 3 --count 8 --seed 2 --shapes " + shapes);
    ASSERT_EQ(r.code, 0) << r.err;
    for (const fs::path& f : scenarioFiles(out)) {
      const ScenarioFile s = loadScenario(f);
      for (const PayloadSpec& p : s.payloads)
        EXPECT_NE(shapes.find(shapeName(p.shape)), std::string::npos) << f << ": " << p.name;
      EXPECT_TRUE(roundOnlyOnTop(s, s.initial_towers)) << f;
      EXPECT_TRUE(roundOnlyOnTop(s, s.goal_towers)) << f;
    }
  }
  fs::remove_all(dir);
}

TEST(GenerateCommand, BadArgumentsExitTwoAndWriteNothing) {
  const fs::path dir = testDir("generate");
  const fs::path out = dir / "out";
  expectInputError(generate(out, "--payloads 0 --landmarks 2"), "--payloads");
  expectInputError(generate(out, "--payloads 2 --landmarks 0"), "--landmarks");
  expectInputError(generate(out, "--payloads 2 --landmarks 9"), "--landmarks");
  expectInputError(generate(out, "--payloads 9 --landmarks 2"), "--payloads");
  expectInputError(generate(out, "--payloads 2 --landmarks 2 --count 0"), "--count");
  expectInputError(generate(out, "--payloads 2 --landmarks 2 --seed -1"), "--seed");
  expectInputError(generate(out, "--payloads 2 --landmarks 2 --shapes cube"),
                   "--shapes: unknown shape \"cube\"");
  expectInputError(generate(out, "--payloads 2 --landmarks 2 --shapes box,box"),
                   "--shapes: box is listed twice");
  expectInputError(generate(out, "--payloads 2 --landmarks 2 --shapes box,"), "--shapes");
  expectInputError(generate(out, "--payloads 3 --landmarks 2 --shapes sphere"),
                   "round payloads need as many landmarks");
  expectInputError(pegaso("generate --payloads 2 --landmarks 2"), "--out");
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pegaso::testing_cli
