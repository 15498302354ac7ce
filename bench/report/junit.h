// The JUnit XML report of `pegaso mc` and `merge` (--junit FILE), made from
// the content of summary.json and the gates asked for, so that a CI server
// (Jenkins, GitLab) lists each gate as a test: one <testcase> per gate, a
// <failure> when the figure's lower 95% bound is under its threshold; with
// no gates, one passing <testcase> per headline figure (goal_rate,
// state_accuracy, history_accuracy). The <testsuite> carries the MC's
// parameters as <properties> and its wall time.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/mc/summary.h"

namespace pegaso::report {

// The whole document, <testsuites> at its root, every text escaped
// (escapeXml, reasoning/text.h; the texts are UTF-8, as summary.json could
// not have been dumped otherwise); throws nlohmann's exceptions when
// `summary` is not what Summary::toJson writes.
std::string mcJunitXml(const nlohmann::ordered_json& summary, const std::vector<mc::Gate>& gates);

}  // namespace pegaso::report
