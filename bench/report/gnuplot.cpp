#include "bench/report/gnuplot.h"

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "bench/io/child_process.h"

namespace pegaso::report {
namespace {

namespace fs = std::filesystem;

// A fresh temporary folder, removed with everything in it when this goes.
class TempFolder {
 public:
  TempFolder() {
    std::string pattern = (fs::temp_directory_path() / "pegaso-gnuplot-XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw PlotError("a temporary folder for gnuplot: " + std::string(std::strerror(errno)));
    path_ = pattern;
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f.flush()) throw PlotError(p.string() + ": cannot be written");
}

std::string readText(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// The first line of `text` that is not blank, its blanks trimmed, at most 200 bytes.
std::string firstLine(const std::string& text) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const size_t a = line.find_first_not_of(" \t\r^");
    if (a == std::string::npos) continue;
    line = line.substr(a, line.find_last_not_of(" \t\r") + 1 - a);
    return line.size() > 200 ? line.substr(0, 200) + "..." : line;
  }
  return "";
}

// `s` with every `from` replaced by `to`.
void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

}  // namespace

std::string inlineSvg(const std::string& svg, const std::string& prefix) {
  const size_t start = svg.find("<svg");
  std::string out = start == std::string::npos ? svg : svg.substr(start);
  std::set<std::string> ids;
  for (const char* q : {"'", "\""}) {
    const std::string open = std::string(" id=") + q;
    for (size_t at = out.find(open); at != std::string::npos; at = out.find(open, at + 1)) {
      const size_t from = at + open.size(), to = out.find(q, from);
      if (to != std::string::npos) ids.insert(out.substr(from, to - from));
    }
  }
  for (const std::string& id : ids) {
    const std::string renamed = prefix + "-" + id;
    for (const std::string q : {"'", "\""}) {
      replaceAll(out, " id=" + q + id + q, " id=" + q + renamed + q);
      replaceAll(out, q + "#" + id + q, q + "#" + renamed + q);
    }
    replaceAll(out, "url(#" + id + ")", "url(#" + renamed + ")");
  }
  return out;
}

std::vector<std::string> runGnuplot(const GnuplotJob& job) {
  const auto gnuplot = io::findOnPath("gnuplot");
  if (!gnuplot)
    throw PlotError("gnuplot was not found on PATH (Debian's package gnuplot-nox has it)");
  const TempFolder dir;
  for (const auto& [name, content] : job.data) writeText(dir.path() / name, content);
  writeText(dir.path() / "plots.gp", job.script);
  io::ChildRun run;
  run.program = *gnuplot;
  run.args = {"plots.gp"};
  run.cwd = dir.path();
  run.out = dir.path() / "gnuplot.out";
  run.err = dir.path() / "gnuplot.err";
  run.env = {"HOME=" + dir.path().string()};  // no ~/.gnuplot of the user's changes the plots
  const io::ChildStatus s = io::runChild(run);
  if (s.kind != io::ChildStatus::Kind::kExited || s.code != 0) {
    const std::string said = firstLine(readText(run.err));
    throw PlotError(gnuplot->string() + " " + s.describe() + (said.empty() ? "" : ": " + said));
  }
  std::vector<std::string> svgs;
  for (const std::string& name : job.outputs) {
    const std::string svg = readText(dir.path() / name);
    if (svg.find("</svg>") == std::string::npos)
      throw PlotError(gnuplot->string() + " wrote no whole " + name);
    svgs.push_back(inlineSvg(svg, fs::path(name).stem().string()));
  }
  return svgs;
}

}  // namespace pegaso::report
