// Wilson intervals against published values, and the calibration bins.
#include "bench/mc/interval.h"

#include <gtest/gtest.h>

#include "bench/mc/calibration.h"

namespace pegaso::mc {
namespace {

void expectInterval(double k, int64_t n, double lo, double hi) {
  const Interval i = wilson(k, n);
  ASSERT_TRUE(i.value.has_value());
  EXPECT_DOUBLE_EQ(*i.value, k / static_cast<double>(n));
  EXPECT_NEAR(i.lo, lo, 5e-5) << k << "/" << n;
  EXPECT_NEAR(i.hi, hi, 5e-5) << k << "/" << n;
  EXPECT_EQ(i.n, n);
}

TEST(Wilson, KnownValues) {
  expectInterval(5, 10, 0.2366, 0.7634);
  expectInterval(1, 10, 0.0179, 0.4042);
  expectInterval(0, 10, 0.0, 0.2775);
  expectInterval(10, 10, 0.7225, 1.0);
  expectInterval(50, 100, 0.4038, 0.5962);
}

TEST(Wilson, AllOrNothingTouchTheBoundExactly) {
  EXPECT_EQ(wilson(0, 7).lo, 0.0);
  EXPECT_EQ(wilson(7, 7).hi, 1.0);
  EXPECT_LT(wilson(7, 7).lo, 1.0);
}

TEST(Wilson, NoTrialsIsTheWholeRangeWithoutAValue) {
  const Interval i = wilson(0, 0);
  EXPECT_FALSE(i.value.has_value());
  EXPECT_EQ(i.lo, 0.0);
  EXPECT_EQ(i.hi, 1.0);
  const auto j = toJson(i);
  EXPECT_TRUE(j["value"].is_null());
  EXPECT_EQ(j["n"], 0);
}

TEST(Wilson, JsonHasValueBoundsAndCount) {
  const auto j = toJson(wilson(5, 10));
  EXPECT_EQ(j.size(), 4u);
  EXPECT_DOUBLE_EQ(j["value"].get<double>(), 0.5);
  EXPECT_NEAR(j["lo"].get<double>(), 0.2366, 5e-5);
  EXPECT_EQ(j["n"], 10);
}

TEST(Calibration, BinsOfWidthATenth) {
  EXPECT_EQ(Calibration::binOf(0.0), 0);
  EXPECT_EQ(Calibration::binOf(0.0999), 0);
  EXPECT_EQ(Calibration::binOf(0.1), 1);
  EXPECT_EQ(Calibration::binOf(0.77), 7);
  EXPECT_EQ(Calibration::binOf(0.95), 9);
  EXPECT_EQ(Calibration::binOf(1.0), 9);
  EXPECT_EQ(Calibration::binOf(-0.5), 0);
  EXPECT_EQ(Calibration::binOf(1.5), 9);
}

TEST(Calibration, NonEmptyBinsWithMeanPredictionAndObservedFrequency) {
  Calibration c;
  c.add(0.72, true);
  c.add(0.78, false);
  c.add(0.74, true);
  c.add(1.0, true);
  const auto j = c.toJson();
  ASSERT_EQ(j.size(), 2u);
  EXPECT_DOUBLE_EQ(j[0]["from"].get<double>(), 0.7);
  EXPECT_DOUBLE_EQ(j[0]["to"].get<double>(), 0.8);
  EXPECT_EQ(j[0]["n"], 3);
  EXPECT_NEAR(j[0]["mean_ep"].get<double>(), (0.72 + 0.78 + 0.74) / 3, 1e-12);
  EXPECT_NEAR(j[0]["observed"]["value"].get<double>(), 2.0 / 3, 1e-12);
  EXPECT_EQ(j[0]["observed"]["n"], 3);
  EXPECT_DOUBLE_EQ(j[1]["from"].get<double>(), 0.9);
  EXPECT_EQ(j[1]["n"], 1);
  EXPECT_DOUBLE_EQ(j[1]["observed"]["value"].get<double>(), 1.0);
}

TEST(Calibration, NoTasksNoBins) { EXPECT_TRUE(Calibration().toJson().empty()); }

}  // namespace
}  // namespace pegaso::mc
