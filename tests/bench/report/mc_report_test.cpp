// The Monte Carlo's page from hand-made records, for what a shipped MC
// rarely shows: sim faults with messages HTML must escape, task names gnuplot
// must not read as syntax, an MC without a single task, gates passed and
// failed; and gnuplot's SVGs made fit to share a page.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "bench/mc/summary.h"
#include "bench/report/gnuplot.h"
#include "bench/report/mc_html.h"
#include "bench/report/mc_plots.h"

namespace pegaso::report {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

mc::RunRecord record(int64_t i, const std::string& task, const std::string& fault) {
  mc::RunRecord r;
  r.run = i;
  r.stop_reason = fault.empty() ? "goal" : "sim_fault";
  r.goal_reached = r.goal_true = fault.empty();
  if (!fault.empty()) r.sim_fault = fault;
  for (int t = 0; !task.empty() && t < 3; ++t) {
    mc::TaskResult x;
    x.task = task;
    x.ep = 0.3 * t + 0.05;
    x.state_correct = x.history_correct = x.ideal_reached = (i + t) % 2 == 0;
    x.optimal = 0.8;
    x.optimal_true = 0.7;
    x.diagnosed_history = std::vector<std::string>{"<1,goTo(p1)>"};
    r.tasks.push_back(x);
  }
  r.injected[static_cast<int>(mc::Kind::kGraspFailure)] = {2, 1.5, 0.9};
  r.seconds = {0.5, 0.25, 0.125, 0.0625, 0.03125, 1.5};
  return r;
}

nlohmann::ordered_json summary(const std::string& task, const std::string& fault) {
  mc::Summary s;
  for (int64_t i = 0; i < 4; ++i) s.add(record(i, i < 3 ? task : "", i == 3 ? fault : ""));
  mc::McParams p;
  p.scenario = "hostile";
  p.file = "dir/<b>hostile</b>.yaml";
  p.world = "model";
  return s.toJson(p, mc::Timing{2, 2, 1});
}

const char* const kHostile = "<script>alert('x')</script> & \"co\"";

TEST(McReport, EveryTextIsEscaped) {
  const auto j = summary("found<i>", kHostile);
  McPlots plots;
  plots.injected = plots.time = "<svg></svg>";
  const std::string page = report::mcReportHtml(j, {{"goal_rate", 0.1}}, plots);
  EXPECT_THAT(page, Not(HasSubstr("<script")));
  EXPECT_THAT(page, Not(HasSubstr("<b>hostile")));
  EXPECT_THAT(page, Not(HasSubstr("found<i>")));
  EXPECT_THAT(page,
              HasSubstr("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; &quot;co&quot;"));
  EXPECT_THAT(page, HasSubstr("found&lt;i&gt;"));
  EXPECT_THAT(page, HasSubstr("1 runs: &lt;script&gt;"));
  // No plot of calibration or accuracy given: the page says why.
  EXPECT_THAT(page, HasSubstr("no task was executed: nothing to plot"));
}

TEST(McReport, GatesPassOrFailByTheirLowerBound) {
  const auto j = summary("found", "");
  McPlots plots;
  const double lo = j["goal_rate"]["lo"].get<double>();
  const std::string page =
      report::mcReportHtml(j, {{"goal_rate", lo}, {"history_accuracy", 0.99}}, plots);
  EXPECT_THAT(page, HasSubstr("data-gate=\"goal_rate\">goal_rate &ge; "));
  EXPECT_THAT(page, HasSubstr("<span class=\"badge ok\">passed</span></span><br>"));
  EXPECT_THAT(page, HasSubstr("history_accuracy &ge; 0.99: lower bound "));
  EXPECT_THAT(page, HasSubstr("<span class=\"badge bad\">failed</span>"));
  EXPECT_THAT(report::mcReportHtml(j, {}, plots), HasSubstr("none asked for"));
}

TEST(McPlots, NamesGnuplotCouldMisreadAreDrawnAsPlainText) {
  const McPlots p = drawMcPlots(summary("a\"b\\c$d", kHostile));
  ASSERT_TRUE(p.calibration && p.accuracy);
  EXPECT_THAT(*p.accuracy, HasSubstr("a?b?c?d"));
  for (const std::string* svg : {&*p.calibration, &*p.accuracy, &p.injected, &p.time}) {
    EXPECT_EQ(svg->rfind("<svg", 0), 0u) << "no XML prolog";
    EXPECT_THAT(*svg, HasSubstr("</svg>"));
  }
  EXPECT_THAT(*p.calibration, HasSubstr("id='calibration-gpPt6'"));
  EXPECT_THAT(*p.accuracy, HasSubstr("optimal, injection (true) model")) << "0.7 is not 0.8";
}

TEST(McPlots, WithoutTasksOnlyTheEventsAndTheTimeAreDrawn) {
  mc::Summary s;
  s.add(record(0, "", "physics diverged"));
  const McPlots p = drawMcPlots(s.toJson(mc::McParams{}, mc::Timing{}));
  EXPECT_FALSE(p.calibration.has_value());
  EXPECT_FALSE(p.accuracy.has_value());
  EXPECT_THAT(p.injected, HasSubstr("grasp failure"));
  EXPECT_THAT(p.time, HasSubstr("reasoning"));
}

TEST(InlineSvg, DropsThePrologAndPrefixesEveryIdAndReference) {
  const std::string svg =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<svg id=\"canvas\" grid='g1'>"
      "<defs><circle id='gpPt5'/><use xlink:href='#gpPt5' id='gpPt6'/>"
      "<filter id='textbox'/></defs><use xlink:href='#gpPt6'/><g filter='url(#textbox)'/>"
      "<text>#gpPt5</text></svg>";
  EXPECT_EQ(inlineSvg(svg, "p"),
            "<svg id=\"p-canvas\" grid='g1'>"
            "<defs><circle id='p-gpPt5'/><use xlink:href='#p-gpPt5' id='p-gpPt6'/>"
            "<filter id='p-textbox'/></defs><use xlink:href='#p-gpPt6'/>"
            "<g filter='url(#p-textbox)'/>"
            "<text>#gpPt5</text></svg>");
}

}  // namespace
}  // namespace pegaso::report
