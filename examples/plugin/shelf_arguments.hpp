#pragma once
// The command line of shelf_planner: [COLUMNS | COLUMNSxROWS], checked before anything is built,
// so a bad argument is named instead of ending in a huge or empty problem.

#include <string>
#include <string_view>
#include <vector>

#include "shelf_attributes.hpp"

namespace shelf {

inline constexpr int kMaxColumns = 12;
inline constexpr int kMaxRows = 4;

struct Arguments {
  ShelfSize size;     // 3 x 2 when no argument is given
  bool help = false;  // -h or --help: print the usage and stop
  std::string error;  // not empty: the argument was refused, and why
};

[[nodiscard]] Arguments parse_arguments(const std::vector<std::string_view>& args);
[[nodiscard]] std::string usage();

}  // namespace shelf
