#pragma once
// LDraw reader: .ldr and .mpd files into a flat list of placed parts.
// Submodels are resolved with composed transforms, colour 16 is inherited,
// and each part is named by the chain of type-1 line numbers from the main
// model down ("40/3"), as plan-format.md defines.

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace fabplan::duplo {

struct LdrawPart {
  std::string id;    // "12" or "40/3"
  std::string file;  // the file the type-1 line is in (for error messages)
  int line = 0;      // line number of the part's own type-1 line in that file
  std::string part;  // normalised part name, e.g. "3437.dat"
  int colour = 16;
  std::array<double, 3> position{};  // LDU, in the main model's frame
  std::array<double, 9> matrix{};    // row-major a b c d e f g h i, main model's frame
};

struct LdrawModel {
  std::string path;              // as given, used in messages
  std::vector<LdrawPart> parts;  // in file order (depth-first through submodels)
};

// Reads a file from disk. Throws InputError(path, line, reason) for unreadable
// files, malformed lines, missing submodels and recursion.
[[nodiscard]] LdrawModel read_ldraw_file(const std::string& path);
// Parses text already in memory; display_name is used in messages.
[[nodiscard]] LdrawModel parse_ldraw(std::string_view text, const std::string& display_name);

// LDraw text for a list of parts (type-1 lines, with a header comment), used to
// carry generated scenes in plan files.
[[nodiscard]] std::string write_ldraw(const std::vector<LdrawPart>& parts, const std::string& title);

}  // namespace fabplan::duplo
