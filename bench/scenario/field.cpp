#include "bench/scenario/field.h"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "reasoning/error.h"
#include "reasoning/text.h"

namespace pegaso {
namespace {

std::string joinNames(const std::vector<const char*>& names) {
  std::string s;
  for (const char* n : names) s.append(s.empty() ? "" : ", ").append(n);
  return s;
}

int countLines(const std::string& text) {
  int n = 1;
  for (size_t i = 0; i + 1 < text.size(); ++i) n += text[i] == '\n';
  return n;
}

// The first line that is neither blank nor a comment, or 0.
int firstContentLine(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    size_t i = line.find_first_not_of(" \t\r");
    if (i != std::string::npos && line[i] != '#') return n;
  }
  return 0;
}

// Records where each document starts (1-based lines).
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<int> lines;
  void OnDocumentStart(const YAML::Mark& m) override { lines.push_back(m.line + 1); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

std::string readInputFile(const std::filesystem::path& file, const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(file, ec))
    throw InputError("cannot read " + what, file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int lineOf(const YAML::Node& n, int fallback) {
  if (!n.IsDefined()) return fallback;
  int line = n.Mark().line;
  return line >= 0 ? line + 1 : fallback;
}

std::pair<int, int> Field::textStart() const {
  const YAML::Mark m = node_.Mark();
  if (m.line < 0) return {line_, 1};
  // yaml-cpp tags a quoted scalar "!" and a plain one "?".
  return {m.line + 1, m.column + 1 + (node_.Tag() == "!" ? 1 : 0)};
}

void Field::fail(const std::string& message) const {
  throw InputError(path_.empty() ? message : path_ + ": " + message, *file_, line_);
}

void Field::failAt(int line, const std::string& message) const {
  throw InputError(message, *file_, line);
}

std::string Field::kind() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsMap()) return "a mapping";
  if (node_.IsSequence()) return "a list";
  return "\"" + node_.Scalar() + "\"";
}

std::vector<std::pair<std::string, Field>> Field::entries() const {
  if (!node_.IsMap()) fail("expected a mapping, got " + kind());
  std::vector<std::pair<std::string, Field>> out;
  std::map<std::string, int> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    int key_line = lineOf(it->first, line_);
    if (!it->first.IsScalar())
      failAt(key_line, (path_.empty() ? "" : path_ + ": ") + "a key must be a plain name");
    std::string key = it->first.Scalar();
    std::string path = path_.empty() ? key : path_ + "." + key;
    auto [pos, fresh] = seen.emplace(key, key_line);
    if (!fresh)
      failAt(key_line,
             "duplicate key \"" + path + "\" (first at line " + std::to_string(pos->second) + ")");
    out.emplace_back(key, child(it->second, key_line, path));
  }
  return out;
}

std::vector<std::pair<std::string, Field>> Field::entries(
    const std::vector<const char*>& allowed, const std::vector<const char*>& required) const {
  auto out = entries();
  for (auto& [key, value] : out) {
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) {
      std::string where = path_.empty() ? "at the top level" : "in " + path_;
      failAt(value.line(), "unknown key \"" + key + "\" " + where +
                               " (expected one of: " + joinNames(allowed) + ")");
    }
  }
  for (const char* r : required) {
    bool present = false;
    for (auto& e : out) present = present || e.first == r;
    if (!present) fail(std::string("missing key \"") + r + "\"");
  }
  return out;
}

std::vector<Field> Field::items() const {
  if (!node_.IsSequence()) fail("expected a list, got " + kind());
  std::vector<Field> out;
  for (size_t i = 0; i < node_.size(); ++i) {
    YAML::Node item = node_[i];
    out.push_back(child(item, lineOf(item, line_), path_ + "[" + std::to_string(i) + "]"));
  }
  return out;
}

double Field::number() const {
  // A quoted scalar is a string, never a number; so is any tagged one.
  if (!node_.IsScalar() || node_.Tag() != "?") fail("expected a number, got " + kind());
  double v = 0;
  if (!YAML::convert<double>::decode(node_, v) || !std::isfinite(v))
    fail("expected a finite number, got " + kind());
  return v;
}

double Field::numberIn(double lo, double hi) const {
  double v = number();
  if (v < lo || v > hi)
    fail(significant(v, 6) + " is outside [" + significant(lo, 6) + ", " + significant(hi, 6) +
         "]");
  return v;
}

double Field::positive() const {
  double v = number();
  if (!(v > 0)) fail("must be > 0, got " + significant(v, 6));
  return v;
}

double Field::nonNegative() const {
  double v = number();
  if (v < 0) fail("must be >= 0, got " + significant(v, 6));
  return v;
}

int Field::positiveInt() const {
  int v = 0;
  if (!node_.IsScalar() || node_.Tag() != "?" || !YAML::convert<int>::decode(node_, v))
    fail("expected a whole number, got " + kind());
  if (v <= 0) fail("must be > 0, got " + std::to_string(v));
  return v;
}

uint64_t Field::unsignedInt() const {
  uint64_t v = 0;
  bool plain = node_.IsScalar() && node_.Tag() == "?";
  if (!plain || node_.Scalar().empty() || node_.Scalar()[0] == '-' ||
      !YAML::convert<uint64_t>::decode(node_, v))
    fail("expected a whole number >= 0, got " + kind());
  return v;
}

std::vector<double> Field::numbers(size_t n, double (Field::*check)() const) const {
  if (!node_.IsSequence())
    fail("expected a list of " + std::to_string(n) + " numbers, got " + kind());
  auto list = items();
  if (list.size() != n)
    fail("expected " + std::to_string(n) + " numbers, got " + std::to_string(list.size()));
  std::vector<double> out;
  for (auto& f : list) out.push_back((f.*check)());
  return out;
}

std::string Field::string() const {
  if (!node_.IsScalar()) fail("expected a string, got " + kind());
  return node_.Scalar();
}

std::string Field::name() const {
  if (!node_.IsScalar()) fail("expected a name, got " + kind());
  const std::string& s = node_.Scalar();
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  bool ok = !s.empty() && letter(s[0]);
  for (char c : s) ok = ok && (letter(c) || (c >= '0' && c <= '9'));
  if (!ok) fail("\"" + s + "\" is not a name (a letter or '_', then letters, digits or '_')");
  return s;
}

std::string Field::oneOf(const std::vector<const char*>& choices) const {
  if (!node_.IsScalar()) fail("expected one of " + joinNames(choices) + ", got " + kind());
  for (const char* c : choices)
    if (node_.Scalar() == c) return c;
  fail("\"" + node_.Scalar() + "\" is not one of " + joinNames(choices));
}

// The one document of `yaml`. yaml-cpp's LoadAll can loop forever (a stray
// ',' before the first key yields endless empty documents), so documents
// are counted here with a bound and only the first is built.
YAML::Node loadOneDocument(const std::string& yaml, const std::string& name,
                           const DocumentKind& kind) {
  YAML::Node root;
  std::vector<int> starts;
  try {
    std::istringstream in(yaml);
    YAML::Parser parser(in);
    DocumentStarts events;
    for (int i = 0; i < 2 && parser.HandleNextDocument(events); ++i) {
    }
    starts = events.lines;
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    // The parser may point one line past the end on an unclosed bracket.
    int line = std::min(e.mark.line >= 0 ? e.mark.line + 1 : 1, countLines(yaml));
    throw InputError("YAML syntax: " + e.msg, name, line);
  }
  int content = firstContentLine(yaml);
  const std::string noun = kind.noun;
  if (content == 0)
    throw InputError("the file is empty; " + noun + " needs " + kind.needs, name, 1);
  if (!root.IsMap())
    throw InputError(noun + " is a YAML mapping with at least " + kind.at_least, name,
                     root.IsNull() ? content : lineOf(root, content));
  if (starts.size() > 1)
    throw InputError(noun + " is one YAML document; a second one starts here", name, starts[1]);
  return root;
}

}  // namespace pegaso
