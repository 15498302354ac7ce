// gnuplot as pegaso runs it for its plots (docs/design.md, "Monte Carlo"):
// the data files and the script written to a temporary folder, gnuplot run
// there as a child process with its SVG terminal, the SVGs read back ready
// to be inlined in a page, the folder removed.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pegaso::report {

struct GnuplotJob {
  std::vector<std::pair<std::string, std::string>> data;  // file name, content
  std::string script;                // writes `outputs`, by name, in its folder
  std::vector<std::string> outputs;  // SVG file names: "calibration.svg"
};

// A plot that could not be made; its message is one line.
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs `gnuplot plots.gp` (found on PATH) in a fresh temporary folder and
// returns each output, in order, as an inline <svg> element (inlineSvg, its
// file name's stem as the prefix). Throws PlotError when gnuplot is not on
// PATH, fails (its exit status and the first line it wrote on stderr), runs
// past 60 s, or leaves an output unwritten.
std::vector<std::string> runGnuplot(const GnuplotJob& job);

// An SVG file as an element of an HTML page: what comes before <svg> (the
// XML prolog) dropped, and every id and reference to one prefixed with
// `prefix` and "-", so that several plots share a page without their ids
// (gnuplot names its point shapes alike in every file) meeting.
std::string inlineSvg(const std::string& svg, const std::string& prefix);

}  // namespace pegaso::report
