// The style sheet of report.html (bench/report/run_html.h) after the pages'
// shared one (bench/report/html.h): the timeline, rows that differ in red, history
// steps, frames side by side, clips with their marks.
#include "bench/report/run_html_parts.h"

namespace pegaso::report {

const char* const kRunStyle = R"css(
ol.timeline li { margin: 3px 0; }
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
.pair { display: flex; gap: 6px; }
.pair a { flex: 1 1 0; min-width: 0; }
.pair img { width: 100%; height: auto; border: 1px solid #d3d9e0; background: #000; }
.clips { display: flex; flex-wrap: wrap; gap: 12px; margin-top: 8px; }
figure.clip { margin: 0; }
figure.clip video { display: block; max-width: 100%; height: auto; background: #000; }
.marks { position: relative; height: 12px; margin: 2px 0; background: #eef2f6; }
.mark { position: absolute; top: 0; width: 3px; height: 12px; margin-left: -1px;
        background: #c0392b; }
ol.clip-steps { font-size: 14px; margin-top: 4px; }
ol.clip-steps .at { color: #4a5560; display: inline-block; min-width: 4em; }
.compare { display: flex; flex-wrap: wrap; gap: 0 28px; align-items: flex-start; }
ul.mismatches, p.fault { color: #c0392b; }
)css";

}  // namespace pegaso::report
