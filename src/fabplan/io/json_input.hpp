#pragma once
// JSON input files (plans, cells, timelines) parsed under caps: nesting depth is bounded, so no
// file can exhaust the stack or the reader's recursion, and a number out of range (1e999) is bad
// input naming its field and line, not an exception from deep inside the parser.

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace fabplan::io {

// Deeper than any fabplan file needs (a plan is 6 levels deep), far below what hurts the stack.
inline constexpr int kMaxJsonDepth = 64;

// The parsed document. Throws InputError(file, line, reason) for text that is not JSON, nests
// deeper than `max_depth`, or holds a number a double cannot hold.
[[nodiscard]] nlohmann::json parse_json_text(std::string_view text, const std::string& file,
                                             int max_depth = kMaxJsonDepth);

// read_input_file (regular files only, under the size cap), then parse_json_text.
[[nodiscard]] nlohmann::json read_json_file(const std::string& path, int max_depth = kMaxJsonDepth);

}  // namespace fabplan::io
