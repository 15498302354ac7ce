#include "bench/scenario_field.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>

#include "reasoning/error.h"

namespace pegaso {
namespace {

std::string joinNames(const std::vector<const char*>& names) {
  std::string s;
  for (const char* n : names) s.append(s.empty() ? "" : ", ").append(n);
  return s;
}

}  // namespace

std::string formatNumber(double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string showNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

int lineOf(const YAML::Node& n, int fallback) {
  if (!n.IsDefined()) return fallback;
  int line = n.Mark().line;
  return line >= 0 ? line + 1 : fallback;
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
    fail(showNumber(v) + " is outside [" + showNumber(lo) + ", " + showNumber(hi) + "]");
  return v;
}

double Field::positive() const {
  double v = number();
  if (!(v > 0)) fail("must be > 0, got " + showNumber(v));
  return v;
}

double Field::nonNegative() const {
  double v = number();
  if (v < 0) fail("must be >= 0, got " + showNumber(v));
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

}  // namespace pegaso
