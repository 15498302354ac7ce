// `pegaso check` as a user runs it: every bad file under tests/bench/scenario/data/ exits 2
// with one message naming its file and line and nothing on stdout; the
// shipped scenarios pass, and their resolved form loads to the same scenario.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/scenario/yaml.h"
#include "reasoning/error.h"
#include "tests/bench/cli/cli_runner.h"

namespace pegaso::testing_cli {
namespace {

using ::testing::HasSubstr;

std::vector<fs::path> badFiles() {
  std::vector<fs::path> files;
  for (auto& e : fs::directory_iterator(fs::path(PEGASO_SOURCE_DIR) / "tests" / "bench" /
                                        "scenario" / "data"))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(CheckCommand, EveryBadFileExitsTwoWithFileAndLine) {
  auto files = badFiles();
  ASSERT_GE(files.size(), 40u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    std::string expected;
    try {
      loadScenario(f);
      ADD_FAILURE() << "accepted by the loader";
      continue;
    } catch (const InputError& e) {
      expected = std::string("pegaso: ") + e.what() + "\n";
      EXPECT_GT(e.line(), 0);
    }
    Result r = pegaso("check " + shellQuote(f.string()));
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, expected);
    // One line: "pegaso: FILE:LINE: message".
    std::string prefix = "pegaso: " + f.string() + ":";
    ASSERT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
    std::string rest = r.err.substr(prefix.size());
    size_t digits = rest.find_first_not_of("0123456789");
    ASSERT_TRUE(digits > 0 && digits != std::string::npos) << r.err;
    // A goal formula's error also has its column: FILE:LINE:COLUMN: message.
    if (rest[digits] == ':' && std::isdigit(static_cast<unsigned char>(rest[digits + 1])))
      digits = rest.find_first_not_of("0123456789", digits + 1);
    EXPECT_EQ(rest.compare(digits, 2, ": "), 0) << r.err;
    EXPECT_EQ(rest.find('\n'), rest.size() - 1) << r.err;
  }
}

TEST(CheckCommand, ResolvedOfABadFilePrintsNothing) {
  auto f =
      fs::path(PEGASO_SOURCE_DIR) / "tests" / "bench" / "scenario" / "data" / "goal_cycle.yaml";
  Result r = pegaso("check --resolved " + shellQuote(f.string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr("goal_cycle.yaml:21: goal has a cycle"));
}

TEST(CheckCommand, MissingScenarioExitsTwo) {
  Result r = pegaso("check /nonexistent/scenario.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr("pegaso: /nonexistent/scenario.yaml: cannot read"));
}

TEST(CheckCommand, ResolvedAndJsonTogetherIsAUsageError) {
  Result r = pegaso("check --resolved --json " + std::string(PEGASO_SOURCE_DIR) +
                    "/scenarios/single.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
}

TEST(CheckCommand, ShippedScenariosPass) {
  for (const char* name : {"express_pallet", "express_pallet_mismatch", "single", "large"}) {
    SCOPED_TRACE(name);
    std::string file = std::string(PEGASO_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
    ScenarioFile s = loadScenario(file);

    Result text = pegaso("check " + shellQuote(file));
    EXPECT_EQ(text.code, 0);
    EXPECT_EQ(text.err, "");
    EXPECT_THAT(text.out, HasSubstr(s.name + ": "));
    EXPECT_THAT(text.out, HasSubstr("\nOK\n"));

    Result json = pegaso("check --json " + shellQuote(file));
    EXPECT_EQ(json.code, 0);
    auto j = nlohmann::json::parse(json.out);
    EXPECT_EQ(j["ok"], true);
    EXPECT_EQ(j["name"], s.name);
    EXPECT_EQ(j["payloads"], s.payloads.size());
    EXPECT_EQ(j["landmarks"], s.landmarks.size());

    Result resolved = pegaso("check --resolved " + shellQuote(file));
    EXPECT_EQ(resolved.code, 0);
    EXPECT_EQ(resolved.out, dumpScenarioYaml(s));
    EXPECT_EQ(loadScenarioText(resolved.out, file), s);
  }
}

}  // namespace
}  // namespace pegaso::testing_cli
