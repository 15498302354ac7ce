// The style sheet of report.html (bench/report_html.h): plain, printable,
// differences in red, agreement in green.
#include "bench/report_html_parts.h"

namespace pegaso::report::html {

const char* const kStyle = R"css(
body { font: 15px/1.45 system-ui, sans-serif; color: #1d232b; background: #f4f6f8; margin: 0; }
header { background: #23415f; color: #fff; padding: 18px 32px 22px; }
header h1 { margin: 0 0 10px; font-size: 24px; }
header .muted { color: #b9c8d8; }
nav, main { max-width: 1240px; margin: 0 auto; padding: 0 32px; }
nav h2 { margin-top: 24px; }
code { font: 13px/1.3 ui-monospace, monospace; }
table { border-collapse: collapse; margin: 8px 0 14px; background: #fff; }
th, td { border: 1px solid #d3d9e0; padding: 4px 10px; text-align: left; vertical-align: top; }
th { background: #eaeef2; font-weight: 600; }
table.summary { background: transparent; }
table.summary th, table.summary td { border-color: #3d5c7c; background: transparent; }
table.summary th { color: #b9c8d8; width: 170px; }
.muted { color: #6b7785; font-weight: normal; font-size: 14px; }
.badge { display: inline-block; padding: 0 8px; border-radius: 9px; font-size: 13px;
         font-weight: 600; color: #fff; }
.badge.ok { background: #2f8a4c; }
.badge.bad { background: #c0392b; }
ol.timeline li { margin: 3px 0; }
section { background: #fff; border: 1px solid #d3d9e0; border-radius: 6px; margin: 22px 0;
          padding: 4px 22px 12px; }
section h2 { font-size: 19px; }
tr.diff td, tr.diff th { background: #fde3e0; }
tr.diff td:first-child::before, tr.diff th:first-child::before { content: "\2260  "; color: #c0392b;
                                                                 font-weight: 700; }
tr.chosen td { background: #e3f3e8; }
tr.refused td { color: #8a949f; }
.step { display: inline-block; font: 13px/1.3 ui-monospace, monospace; background: #eef2f6;
        border-radius: 3px; padding: 1px 5px; margin: 1px 3px 1px 0; }
td.note { color: #c0392b; }
ol.alternatives { color: #4a5560; font-size: 14px; margin-top: 0; }
.frames { display: grid; grid-template-columns: repeat(auto-fit, minmax(520px, 1fr)); gap: 12px; }
figure { margin: 0; }
.pair { display: flex; gap: 6px; }
.pair a { flex: 1 1 0; min-width: 0; }
.pair img { width: 100%; height: auto; border: 1px solid #d3d9e0; background: #000; }
.compare { display: flex; flex-wrap: wrap; gap: 0 28px; align-items: flex-start; }
figcaption { color: #6b7785; font-size: 13px; }
ul.mismatches, p.fault { color: #c0392b; }
)css";

}  // namespace pegaso::report::html
