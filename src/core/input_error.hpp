#pragma once
// Bad input and configuration: thrown at set-up with the file, line and reason.
// Planning outcomes (no plan, limit reached) are values, never exceptions.

#include <stdexcept>
#include <string>

namespace fabplan {

class InputError : public std::runtime_error {
 public:
  // line 0 means "the file as a whole" (missing file, missing base plate, ...).
  InputError(std::string file, int line, std::string reason)
      : std::runtime_error(format(file, line, reason)),
        file_(std::move(file)),
        line_(line),
        reason_(std::move(reason)) {}

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& reason);

  std::string file_;
  int line_;
  std::string reason_;
};

}  // namespace fabplan
