#include "bench/mc/store.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "bench/mc/json_io.h"
#include "bench/mc/zstd_frames.h"
#include "reasoning/error.h"

namespace pegaso::mc {
namespace {

namespace fs = std::filesystem;

bool isZst(const fs::path& file) { return file.extension() == ".zst"; }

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

// Adds the whole lines of `text` to `out`, checking each record's index.
void addLines(std::string_view text, const std::vector<int64_t>& indices, const fs::path& file,
              RunLines& out) {
  for (size_t at = 0; at < text.size();) {
    const size_t end = text.find('\n', at);
    const int number = static_cast<int>(out.lines.size()) + 1;
    out.lines.emplace_back(text.substr(at, end - at));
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
}

// The size of the whole lines of a plain runs file, their records added to `out`.
size_t readPlain(const std::string& text, const std::vector<int64_t>& indices, const fs::path& file,
                 bool truncate, RunLines& out) {
  const size_t complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  if (complete < text.size() && !truncate)
    throw InputError("the last line is half-written: the MC did not finish", file.string(),
                     static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1);
  addLines(std::string_view(text).substr(0, complete), indices, file, out);
  return complete;
}

// The same for zstd frames: the size of the whole frames.
size_t readFrames(const std::string& bytes, const std::vector<int64_t>& indices,
                  const fs::path& file, bool truncate, RunLines& out) {
  int frames = 0;
  const size_t complete = decodeFrames(bytes, file.string(), [&](std::string_view text, int f) {
    addLines(text, indices, file, out);
    frames = f;
  });
  if (complete < bytes.size() && !truncate)
    throw InputError("frame " + std::to_string(frames + 1) + " (byte " + std::to_string(complete) +
                         "): the last frame is half-written: the MC did not finish",
                     file.string());
  return complete;
}

}  // namespace

RunsFormat parseRunsFormat(const std::string& name) {
  if (name == "zst") return RunsFormat::kZst;
  if (name == "jsonl") return RunsFormat::kJsonl;
  throw InputError("--runs-format: zst or jsonl, not " + name);
}

fs::path runsFile(const fs::path& dir, RunsFormat f) {
  return dir / (f == RunsFormat::kZst ? "runs.jsonl.zst" : "runs.jsonl");
}

std::optional<fs::path> findRunsFile(const fs::path& dir) {
  const fs::path zst = runsFile(dir, RunsFormat::kZst), plain = runsFile(dir, RunsFormat::kJsonl);
  if (fs::exists(zst) && fs::exists(plain))
    throw InputError(dir.string() + ": holds both runs.jsonl and runs.jsonl.zst; keep one");
  if (fs::exists(zst)) return zst;
  if (fs::exists(plain)) return plain;
  return std::nullopt;
}

void checkFolder(const fs::path& dir, const McParams& p, bool resume, RunsFormat format) {
  const std::optional<fs::path> runs = findRunsFile(dir);
  const fs::path params = dir / "mc.json";
  if (!resume) {
    if (runs)
      throw InputError(runs->string() +
                       ": the folder already holds the runs of a Monte Carlo; continue it with "
                       "--resume, or choose another --out");
    return;
  }
  if (!fs::exists(params)) {
    if (runs)
      throw InputError(runs->string() +
                       ": runs without mc.json; the folder's parameters are unknown");
    return;
  }
  const std::string diff = difference(readParams(dir), p);
  if (!diff.empty())
    throw InputError(params.string() + ": the folder holds another Monte Carlo (" + diff +
                     " as asked); resume with its parameters, or choose another --out");
  if (runs && *runs != runsFile(dir, format))
    throw InputError(runs->string() + ": the folder's runs are in the other format; resume with " +
                     (isZst(*runs) ? "--runs-format zst" : "--runs-format jsonl"));
}

RunLines readRuns(const fs::path& file, const std::vector<int64_t>& indices, bool truncate) {
  RunLines out;
  if (!fs::exists(file)) return out;
  const std::string bytes = readBytes(file);
  const size_t complete = isZst(file) ? readFrames(bytes, indices, file, truncate, out)
                                      : readPlain(bytes, indices, file, truncate, out);
  if (complete < bytes.size()) fs::resize_file(file, complete);
  return out;
}

std::string runsBytes(const std::vector<std::string>& lines, RunsFormat format) {
  std::string out, text;
  if (format == RunsFormat::kJsonl) {
    for (const std::string& line : lines) out.append(line).push_back('\n');
    return out;
  }
  FrameCompressor zstd;
  for (size_t i = 0; i < lines.size(); ++i) {
    text.append(lines[i]).push_back('\n');
    if ((i + 1) % RunsAppender::kFrameRuns == 0 || i + 1 == lines.size()) {
      out += zstd.frame(text);
      text.clear();
    }
  }
  return out;
}

RunsAppender::RunsAppender(const fs::path& file) : file_(file), last_frame_(Clock::now()) {
  if (isZst(file)) zstd_ = std::make_unique<FrameCompressor>();
  fd_ = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error("cannot open " + file.string() + ": " + std::strerror(errno));
}

RunsAppender::~RunsAppender() {
  try {
    finish();
  } catch (const std::exception&) {
    // The lines waiting are lost, as a kill would lose them.
  }
  if (fd_ >= 0) ::close(fd_);
}

void RunsAppender::append(const std::string& line) {
  if (!zstd_) return write(line + "\n");
  waiting_.append(line).push_back('\n');
  ++waiting_lines_;
  if (waiting_lines_ >= kFrameRuns || secondsSince(last_frame_) >= kFrameSeconds) finish();
}

void RunsAppender::finish() {
  if (waiting_.empty()) return;
  const std::string frame = zstd_->frame(waiting_);
  waiting_.clear();
  waiting_lines_ = 0;
  last_frame_ = Clock::now();
  write(frame);
}

void RunsAppender::write(const std::string& bytes) {
  for (size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw std::runtime_error("cannot write " + file_.string() + ": " + std::strerror(errno));
    done += static_cast<size_t>(n);
  }
}

}  // namespace pegaso::mc
