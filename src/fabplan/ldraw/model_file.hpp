#pragma once
// LDraw reader: .ldr and .mpd files into a flat list of placed parts.
// Submodels are resolved with composed transforms, colour 16 is inherited,
// and each part is named by the chain of type-1 line numbers from the main
// model down ("40/3"), as plan-format.md defines.
//
// MPDs as editors write them: blocks in any order, "0 NOFILE", names with spaces or either slash.
// A "0 FILE" block that is a part (packed by Stud.io, LDCad or LeoCAD: its "0 !LDRAW_ORG" type is
// a part, subpart, primitive or shortcut, or the caller's is_part_name says its name is a part) is a part,
// not a submodel: a line that uses it is one LdrawPart named by the block's name, and its own
// geometry is never read.

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "fabplan/core/input_error.hpp"

namespace fabplan::ldraw {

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
  // With LdrawReadOptions::keep_going: the bad lines, left out of `parts`. make_scene_layout and
  // make_goal_layout name them with the layout's own problems.
  InputProblems problems{};
};

// Caps on what one file may expand to. A model's parts are counted as its submodels expand, so a
// small file that uses its submodels many times over is refused before it takes the memory.
inline constexpr std::size_t kDefaultMaxParts = 100000;
struct LdrawReadOptions {
  std::size_t max_parts = kDefaultMaxParts;  // parts and submodel references, expanded (--max-parts)
  // Whether a FILE block of this name is a packed part even without a part header (the caller's
  // part tables know the name); empty: the header alone decides.
  std::function<bool(const std::string&)> is_part_name;
  // false: the bad lines (malformed, unrecognised, bad numbers) are thrown, all at once, as one
  // InputError. true: they are left in LdrawModel::problems, for the layout to name together
  // with the parts it refuses.
  bool keep_going = false;
};

// Reads a file from disk (a regular file, under io's size cap). Throws InputError(path, line,
// reason) for unreadable files, missing submodels, recursion and the caps (at once), and for
// malformed lines (every one, up to InputProblems' cap, unless keep_going).
[[nodiscard]] LdrawModel read_model_file(const std::string& path, const LdrawReadOptions& options = {});
// Parses text already in memory; display_name is used in messages.
[[nodiscard]] LdrawModel parse_model(std::string_view text, const std::string& display_name,
                                     const LdrawReadOptions& options = {});

// Lower-case, strips directories (either slash), keeps the extension; "parts\\3437.DAT" -> "3437.dat".
[[nodiscard]] std::string normalise_part_name(std::string_view name);

// LDraw text for a list of parts (type-1 lines, with a header comment), used to
// carry generated scenes in plan files.
[[nodiscard]] std::string write_ldraw(const std::vector<LdrawPart>& parts, const std::string& title);

}  // namespace fabplan::ldraw
