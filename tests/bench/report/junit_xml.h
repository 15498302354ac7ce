// JUnit XML files read back with xmllint (Debian's libxml2-utils, which
// bench/quickstart.sh test installs): validated against the JUnit schema
// CI servers accept (tests/bench/report/data/junit-10.xsd), queried with
// XPath. Shared by the report's tests and the command line's.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace pegaso::testing_junit {

namespace fs = std::filesystem;

inline const fs::path kSchema =
    fs::path(PEGASO_SOURCE_DIR) / "tests" / "bench" / "report" / "data" / "junit-10.xsd";

struct Lint {
  int code = -1;
  std::string out;  // stdout and stderr
};

// Runs `xmllint ARGS` (ARGS shell-quoted by the caller).
inline Lint xmllint(const std::string& args) {
  const fs::path log =
      fs::path(::testing::TempDir()) / ("pegaso_xmllint_" + std::to_string(::getpid()) + ".log");
  const std::string cmd = "xmllint " + args + " >'" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  Lint l;
  l.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::ostringstream s;
  s << in.rdbuf();
  l.out = s.str();
  fs::remove(log);
  return l;
}

inline std::string quotedPath(const fs::path& p) { return "'" + p.string() + "'"; }

// Fails the test unless xmllint is there and `file` is valid against the schema.
inline void expectValid(const fs::path& file) {
  const Lint l = xmllint("--noout --schema " + quotedPath(kSchema) + " " + quotedPath(file));
  ASSERT_NE(l.code, 127) << "xmllint not found: install libxml2-utils";
  EXPECT_EQ(l.code, 0) << l.out;
}

// The value in `file` of an XPath expression that yields a number or a
// string (count(), string()), its string literals in single quotes;
// trailing white space cut.
inline std::string xpath(const fs::path& file, const std::string& expr) {
  const Lint l = xmllint("--xpath \"" + expr + "\" " + quotedPath(file));
  EXPECT_EQ(l.code, 0) << expr << ": " << l.out;
  std::string out = l.out;
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

// Each expression of `expected` has its value in `file`.
inline void expectXpaths(const fs::path& file,
                         const std::vector<std::pair<std::string, std::string>>& expected) {
  for (const auto& [expr, value] : expected) EXPECT_EQ(xpath(file, expr), value) << expr;
}

// The <property> elements of `file` named in `expected` have these values.
inline void expectProperties(const fs::path& file,
                             const std::vector<std::pair<std::string, std::string>>& expected) {
  for (const auto& [name, value] : expected)
    EXPECT_EQ(xpath(file, "string(//properties/property[@name='" + name + "']/@value)"), value)
        << name;
}

}  // namespace pegaso::testing_junit
