// Errors split by cause: bad input from a user (InputError) versus our bug.
#pragma once

#include <stdexcept>
#include <string>

namespace pegaso {

// Bad input (scenario, task file, plan text, CLI argument). `what()` is the
// full message: "file:line[:column]: message", or just the message when the
// input has no file (a command-line string).
class InputError : public std::runtime_error {
 public:
  InputError(std::string message, std::string file = "", int line = 0, int column = 0)
      : std::runtime_error(format(message, file, line, column)),
        message_(std::move(message)),
        file_(std::move(file)),
        line_(line),
        column_(column) {}

  const std::string& message() const { return message_; }
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  static std::string format(const std::string& m, const std::string& f, int line, int col);
  std::string message_;
  std::string file_;
  int line_;
  int column_;
};

}  // namespace pegaso
