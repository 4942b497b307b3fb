#include "fabplan/formats/json_lines.hpp"

#include <vector>

namespace fabplan::formats {
namespace {

// A JSON string starting at text[i] == '"': its raw contents (escapes kept as written: keys of
// these files are plain) and the index past its closing quote.
std::string_view read_string(std::string_view text, std::size_t& i, int& line) {
  const std::size_t start = ++i;
  while (i < text.size() && text[i] != '"') {
    if (text[i] == '\\') ++i;
    if (i < text.size() && text[i] == '\n') ++line;
    ++i;
  }
  const std::string_view contents = text.substr(start, std::min(i, text.size()) - start);
  if (i < text.size()) ++i;
  return contents;
}

bool followed_by_colon(std::string_view text, std::size_t i) {
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r' || text[i] == '\n')) ++i;
  return i < text.size() && text[i] == ':';
}

}  // namespace

std::unordered_map<std::string, int> json_key_lines(std::string_view text) {
  std::unordered_map<std::string, int> out;
  std::vector<std::string> open;  // the key of each object level open (empty: not a keyed member)
  std::string pending_key;        // the key whose value comes next
  int line = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '"') {
      const int at = line;
      const std::string_view s = read_string(text, i, line);
      if (followed_by_colon(text, i) && !open.empty() && open.size() <= 2) {
        const std::string path = open.size() == 1 ? std::string(s) : open.back() + "." + std::string(s);
        out.emplace(path, at);
        pending_key = std::string(s);
      }
      continue;
    }
    if (c == '\n') ++line;
    if (c == '{' || c == '[') {
      open.push_back(c == '{' && open.size() == 1 ? pending_key : std::string());
      pending_key.clear();
    } else if (c == '}' || c == ']') {
      if (!open.empty()) open.pop_back();
    }
    ++i;
  }
  return out;
}

int line_of_field(const std::unordered_map<std::string, int>& lines, const std::string& path) {
  if (const auto it = lines.find(path); it != lines.end()) return it->second;
  const std::size_t dot = path.find('.');
  if (dot == std::string::npos) return 0;
  const auto parent = lines.find(path.substr(0, dot));
  return parent == lines.end() ? 0 : parent->second;
}

}  // namespace fabplan::formats
