#include "fabplan/studgrid/colours.hpp"

#include <cctype>
#include <charconv>
#include <map>
#include <mutex>
#include <string_view>

#include "fabplan/studgrid/embedded_data.hpp"

namespace fabplan::studgrid {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// code -> colour, parsed once from the compiled-in LDConfig table (header row first).
std::map<int, LdrawColour> parse_colours(std::string_view text) {
  std::map<int, LdrawColour> out;
  bool header = true;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    if (trim(line).empty()) continue;
    if (header) {
      header = false;
      continue;
    }
    std::string_view fields[3];
    for (std::string_view& field : fields) {
      const std::size_t tab = line.find('\t');
      field = trim(line.substr(0, tab));
      line = tab == std::string_view::npos ? std::string_view() : line.substr(tab + 1);
    }
    int code = 0;
    const auto [ptr, ec] = std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), code);
    if (ec != std::errc() || ptr != fields[0].data() + fields[0].size()) continue;  // the table is ours; skip junk
    out[code] = LdrawColour{code, std::string(fields[1]), std::string(fields[2])};
  }
  return out;
}

const std::map<int, LdrawColour>& known_colours() {
  static const std::map<int, LdrawColour> colours = parse_colours(embedded::ldraw_colours_tsv());
  return colours;
}

}  // namespace

const LdrawColour& ldraw_colour(int code) {
  const auto& known = known_colours();
  if (auto it = known.find(code); it != known.end()) return it->second;
  // Unknown codes get a stable placeholder entry (std::map keeps references valid).
  static std::mutex mutex;
  static std::map<int, LdrawColour> unknown;
  const std::lock_guard<std::mutex> lock(mutex);
  auto [it, inserted] = unknown.try_emplace(code);
  if (inserted) it->second = LdrawColour{code, "colour " + std::to_string(code), "#808080"};
  return it->second;
}

std::string colour_name(int code) {
  std::string name = ldraw_colour(code).name;
  for (char& c : name) {
    c = c == '_' ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return name;
}

}  // namespace fabplan::studgrid
