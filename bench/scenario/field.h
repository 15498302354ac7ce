// Checked access to one value of a YAML document: every accessor either
// returns a value of the expected type or throws InputError naming the file,
// the line and the value's path (e.g. `world.landmarks[2].at`).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace pegaso {

class Field {
 public:
  // `file` must outlive the field; `line` is 1-based.
  Field(YAML::Node node, const std::string* file, int line, std::string path)
      : node_(std::move(node)), file_(file), line_(line), path_(std::move(path)) {}

  int line() const { return line_; }
  // Where a scalar's text starts in the file: 1-based line and column,
  // past the opening quote of a quoted scalar (a position inside a one-line
  // scalar is then that column plus its offset).
  std::pair<int, int> textStart() const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  // Throws InputError("<path>: message") at this field's line.
  [[noreturn]] void fail(const std::string& message) const;
  // Throws InputError(message) at `line` of this field's file.
  [[noreturn]] void failAt(int line, const std::string& message) const;

  bool isMap() const { return node_.IsMap(); }
  bool isList() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }

  // A mapping whose keys are plain names, each once, all in `allowed`, with
  // every key of `required` present; the entries in file order. A field
  // keeps the line of its key.
  std::vector<std::pair<std::string, Field>> entries(
      const std::vector<const char*>& allowed, const std::vector<const char*>& required) const;
  // A mapping with free keys (names of objects): plain, each once.
  std::vector<std::pair<std::string, Field>> entries() const;
  // A list; each item keeps its own line.
  std::vector<Field> items() const;

  // A plain finite number.
  double number() const;
  double numberIn(double lo, double hi) const;  // in [lo, hi]
  double positive() const;                      // > 0
  double nonNegative() const;                   // >= 0
  int positiveInt() const;
  uint64_t unsignedInt() const;
  // Exactly `n` numbers, each checked by `check` (one of the above).
  std::vector<double> numbers(size_t n, double (Field::*check)() const = &Field::number) const;
  // Any scalar, as written.
  std::string string() const;
  // A name an object can have: a letter or '_', then letters, digits, '_'.
  std::string name() const;
  // One of `choices`.
  std::string oneOf(const std::vector<const char*>& choices) const;

 private:
  std::string kind() const;  // what the value is, for messages
  Field child(const YAML::Node& n, int line, std::string path) const {
    return Field(n, file_, line, std::move(path));
  }
  YAML::Node node_;
  const std::string* file_;
  int line_;
  std::string path_;
};

// What a file holds, for the messages of loadOneDocument: "a scenario
// needs world, initial, goal", "a scenario is a YAML mapping with at least
// world, initial and goal", "a scenario is one YAML document".
struct DocumentKind {
  const char* noun = "a scenario";
  const char* needs = "world, initial, goal";
  const char* at_least = "world, initial and goal";
};

// The one document of a file's text, a mapping; throws InputError (naming
// `file`) on a syntax error, an empty file, a document that is not a
// mapping, or a second document.
YAML::Node loadOneDocument(const std::string& yaml, const std::string& file,
                           const DocumentKind& kind = {});

// The bytes of an input file; throws InputError("cannot read <what>", file)
// when it is missing, a folder or unreadable.
std::string readInputFile(const std::filesystem::path& file, const std::string& what);

// The 1-based line of a node, or `fallback` when the node has no mark.
int lineOf(const YAML::Node& n, int fallback);

}  // namespace pegaso
