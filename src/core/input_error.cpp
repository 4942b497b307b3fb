#include "core/input_error.hpp"

namespace fabplan {

std::string InputError::format(const std::string& file, int line, const std::string& reason) {
  std::string s = file;
  if (line > 0) {
    s.append(":");
    s.append(std::to_string(line));
  }
  s.append(": ");
  s.append(reason);
  return s;
}

}  // namespace fabplan
