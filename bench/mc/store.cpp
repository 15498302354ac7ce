#include "bench/mc/store.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "bench/mc/json_io.h"
#include "reasoning/error.h"

namespace pegaso::mc {
namespace {

namespace fs = std::filesystem;

RunRecord parseLine(const std::string& line, const std::string& file, int number) {
  try {
    return fromJson(nlohmann::json::parse(line));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError("not JSON (a syntax error at character " + std::to_string(e.byte) + ")", file,
                     number);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("not a run record of pegaso mc (" + plainMessage(e) + ")", file, number);
  }
}

}  // namespace

void checkFolder(const fs::path& dir, const McParams& p, bool resume) {
  const fs::path runs = dir / "runs.jsonl", params = dir / "mc.json";
  if (!resume) {
    if (fs::exists(runs))
      throw InputError(runs.string() +
                       ": the folder already holds the runs of a Monte Carlo; continue it with "
                       "--resume, or choose another --out");
    return;
  }
  if (!fs::exists(params)) {
    if (fs::exists(runs))
      throw InputError(runs.string() +
                       ": runs without mc.json; the folder's parameters are unknown");
    return;
  }
  const std::string diff = difference(readParams(dir), p);
  if (!diff.empty())
    throw InputError(params.string() + ": the folder holds another Monte Carlo (" + diff +
                     " as asked); resume with its parameters, or choose another --out");
}

RunLines readRuns(const fs::path& file, const std::vector<int64_t>& indices, bool truncate) {
  RunLines out;
  if (!fs::exists(file)) return out;
  const std::string text = readBytes(file);
  const size_t complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  if (complete < text.size()) {
    if (!truncate)
      throw InputError("the last line is half-written: the MC did not finish", file.string(),
                       static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1);
    fs::resize_file(file, complete);
  }
  for (size_t at = 0; at < complete;) {
    const size_t end = text.find('\n', at);
    const int number = static_cast<int>(out.lines.size()) + 1;
    out.lines.push_back(text.substr(at, end - at));
    out.records.push_back(parseLine(out.lines.back(), file.string(), number));
    const size_t pos = out.records.size() - 1;
    if (pos >= indices.size() || out.records.back().run != indices[pos])
      throw InputError("run " + std::to_string(out.records.back().run) + " where " +
                           (pos < indices.size() ? "run " + std::to_string(indices[pos])
                                                 : std::string("no further run")) +
                           " belongs",
                       file.string(), number);
    at = end + 1;
  }
  return out;
}

RunsAppender::RunsAppender(const fs::path& file) : file_(file) {
  fd_ = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error("cannot open " + file.string() + ": " + std::strerror(errno));
}

RunsAppender::~RunsAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void RunsAppender::append(const std::string& line) {
  const std::string text = line + "\n";
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw std::runtime_error("cannot write " + file_.string() + ": " + std::strerror(errno));
    done += static_cast<size_t>(n);
  }
}

}  // namespace pegaso::mc
