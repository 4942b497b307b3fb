#pragma once
// The line of each key of a JSON object file, for messages: a parsed document does not keep
// where its members were, but a bad brick should be named by the line it is written on.

#include <string>
#include <string_view>
#include <unordered_map>

namespace fabplan::formats {

// Field path -> line (1-based) of the keys of the top-level object ("17") and of the objects
// it holds ("17.brick_id"). A key written twice keeps its first line. Text that is not JSON
// gives what it can: the caller parses the file with io::parse_json_text first.
[[nodiscard]] std::unordered_map<std::string, int> json_key_lines(std::string_view text);

// The line of `path` in `lines`, else of its parent ("17" for "17.x"), else 0 (the file).
[[nodiscard]] int line_of_field(const std::unordered_map<std::string, int>& lines, const std::string& path);

}  // namespace fabplan::formats
