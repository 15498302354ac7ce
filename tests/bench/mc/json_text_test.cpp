// JSON text written straight (bench/mc/json_text.h) is what nlohmann's dump()
// writes for the same values, numbers and strings of every kind.
#include "bench/mc/json_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace pegaso::mc {
namespace {

using Json = nlohmann::ordered_json;

template <class T>
std::string text(const T& v) {
  std::string out;
  appendJson(out, v);
  return out;
}

TEST(JsonText, DoublesAreWrittenAsNlohmannWritesThem) {
  std::vector<double> values{0.0,    -0.0, 1.0,  -1.0, 0.1,   1e-5,   1e-4,     123456789.0,
                             1e15,   1e16, 1e17, 1e21, 1e300, 5e-324, 2.2e-308, 0.7726666666666665,
                             1.0 / 3};
  std::mt19937_64 rng(5);
  for (int i = 0; i < 20000; ++i) {
    const uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
    values.push_back(
        std::ldexp(static_cast<double>(rng() % 1000000), -static_cast<int>(rng() % 40)));
    values.push_back(static_cast<double>(rng() % 1000) / 1000);
  }
  for (const double v : values) ASSERT_EQ(text(v), Json(v).dump()) << v;
  EXPECT_EQ(text(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(text(std::numeric_limits<double>::infinity()), Json(HUGE_VAL).dump());
}

TEST(JsonText, IntegersBooleansAndNullAsNlohmann) {
  for (const int64_t v : {int64_t{0}, int64_t{-1}, int64_t{42}, std::numeric_limits<int64_t>::min(),
                          std::numeric_limits<int64_t>::max()})
    EXPECT_EQ(text(v), Json(v).dump());
  EXPECT_EQ(text(std::numeric_limits<uint64_t>::max()),
            Json(std::numeric_limits<uint64_t>::max()).dump());
  EXPECT_EQ(text(-7), "-7");
  EXPECT_EQ(text(true) + text(false), "truefalse");
  EXPECT_EQ(text(std::optional<std::string>()), "null");
  EXPECT_EQ(text(std::vector<std::string>{}), "[]");
}

TEST(JsonText, StringsAreEscapedAsNlohmannEscapesThem) {
  std::vector<std::string> values{"",
                                  "<1,goTo(p1)>",
                                  "say \"hi\"",
                                  "back\\slash",
                                  "tab\there",
                                  "line\nbreak",
                                  std::string("nul\0byte", 8),
                                  "\x1f\x7f",
                                  "caf\xc3\xa9",
                                  "\xe2\x82\xac and \xf0\x9f\x98\x80"};
  std::mt19937_64 rng(6);
  for (int i = 0; i < 2000; ++i) {
    std::string s;
    for (int n = static_cast<int>(rng() % 12); n > 0; --n) s += static_cast<char>(rng() % 128);
    values.push_back(s);
  }
  for (const std::string& v : values) ASSERT_EQ(text(v), Json(v).dump()) << v;
  EXPECT_THROW(text(std::string("bad \xff utf-8")), nlohmann::json::type_error);
}

}  // namespace
}  // namespace pegaso::mc
