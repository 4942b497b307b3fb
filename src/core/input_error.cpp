#include "core/input_error.hpp"

#include "core/printable.hpp"

namespace fabplan {

// The file name and the reason may carry text from the input (names, strings, lines): the
// message is printed to a terminal, so it is made printable; file() and reason() stay as given.
std::string InputError::format(const std::string& file, int line, const std::string& reason) {
  std::string s = printable(file);
  if (line > 0) {
    s.append(":");
    s.append(std::to_string(line));
  }
  s.append(": ");
  s.append(printable(reason));
  return s;
}

}  // namespace fabplan
