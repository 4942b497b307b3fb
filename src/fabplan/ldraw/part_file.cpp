#include "fabplan/ldraw/part_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstddef>
#include <system_error>

#include "fabplan/core/input_error.hpp"

namespace fabplan::ldraw {
namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Splits off the next whitespace-separated word of `rest`.
std::string_view next_word(std::string_view& rest) {
  rest = trim(rest);
  std::size_t end = 0;
  while (end < rest.size() && !std::isspace(static_cast<unsigned char>(rest[end]))) ++end;
  const std::string_view word = rest.substr(0, end);
  rest.remove_prefix(end);
  return word;
}

class LineReader {
 public:
  LineReader(std::string_view rest, const std::string& source, int line) : rest_(rest), source_(source), line_(line) {}

  double number() {
    const std::string_view word = next_word(rest_);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (word.empty() || ec != std::errc() || ptr != word.data() + word.size()) {
      throw InputError(source_, line_, "expected a number, got '" + std::string(word) + "'");
    }
    return value;
  }
  Vec3 point() { return {number(), number(), number()}; }
  void skip_word() { next_word(rest_); }
  [[nodiscard]] std::string_view rest() const { return trim(rest_); }

 private:
  std::string_view rest_;
  const std::string& source_;
  int line_;
};

SubfileRef read_subfile(LineReader& reader, const std::string& source, int line) {
  SubfileRef ref;
  ref.line = line;
  ref.transform.t = reader.point();
  for (double& v : ref.transform.m) v = reader.number();
  ref.name = std::string(reader.rest());
  if (ref.name.empty()) throw InputError(source, line, "subfile reference without a file name");
  return ref;
}

// "Part Alias UPDATE 2013-02" -> "Part Alias"; "Primitive ORIGINAL" -> "Primitive".
std::string org_type(std::string_view rest) {
  std::string out;
  while (true) {
    const std::string_view word = next_word(rest);
    if (word.empty() || word == "UPDATE" || word == "ORIGINAL") return out;
    if (!out.empty()) out += ' ';
    out += word;
  }
}

void read_meta(std::string_view rest, PartHeader& header, bool first_line) {
  if (first_line) {
    header.title = std::string(trim(rest));
    return;
  }
  std::string_view words = rest;
  const std::string_view key = next_word(words);
  if (key == "!CATEGORY") header.category = std::string(trim(words));
  if (key == "!LDRAW_ORG") header.ldraw_org = org_type(words);
}

// The category of a file without !CATEGORY: the title's first word, without the ~ = _ markers.
std::string category_from_title(std::string_view title) {
  while (!title.empty() && (title.front() == '~' || title.front() == '=' || title.front() == '_')) {
    title.remove_prefix(1);
  }
  return std::string(next_word(title));
}

// The edges of the `count` points just read: a line's one, a polygon's all round.
void add_edges(PartFile& file, std::size_t first, int count) {
  const std::size_t n = static_cast<std::size_t>(count);
  const std::size_t sides = n == 2 ? 1 : n;
  for (std::size_t k = 0; k < sides; ++k) {
    file.edges.push_back({file.points[first + k], file.points[first + (k + 1) % n]});
  }
}

void read_line(std::string_view raw, int line, const std::string& source, PartFile& file) {
  std::string_view rest = raw;
  const std::string_view type = next_word(rest);
  if (type.empty()) return;
  if (type == "0") {
    read_meta(rest, file.header, line == 1);
    return;
  }
  LineReader reader(rest, source, line);
  reader.skip_word();  // colour
  if (type == "1") {
    file.subfiles.push_back(read_subfile(reader, source, line));
    return;
  }
  static constexpr std::array<std::string_view, 4> kTypes{"2", "3", "4", "5"};
  static constexpr std::array<int, 4> kPoints{2, 3, 4, 2};  // a conditional line's control points are no geometry
  for (std::size_t i = 0; i < kTypes.size(); ++i) {
    if (type != kTypes[i]) continue;
    const std::size_t first = file.points.size();
    for (int p = 0; p < kPoints[i]; ++p) file.points.push_back(reader.point());
    add_edges(file, first, kPoints[i]);
    return;
  }
  throw InputError(source, line, "unknown line type '" + std::string(type) + "'");
}

}  // namespace

PartSummary parse_summary(std::string_view text) {
  if (text.substr(0, 3) == kByteOrderMark) text.remove_prefix(3);
  PartSummary out;
  bool first = true;
  while (!text.empty()) {  // the header: the comment lines before the first other line
    const std::size_t end = std::min(text.find('\n'), text.size());
    std::string_view rest = text.substr(0, end);
    text.remove_prefix(std::min(end + 1, text.size()));
    const std::string_view type = next_word(rest);
    if (type.empty()) continue;
    if (type != "0") break;
    if (first) out.title = std::string(trim(rest));
    first = false;
    const std::string_view key = next_word(rest);
    if (key == "!CATEGORY") out.category = std::string(trim(rest));
    if (key != "!LDRAW_ORG") continue;
    for (std::string_view word = next_word(rest); !word.empty(); word = next_word(rest)) {
      if (word == "UPDATE") out.update = std::string(next_word(rest));
    }
  }
  if (out.category.empty()) out.category = category_from_title(out.title);
  return out;
}

PartFile parse_part_file(std::string_view text, const std::string& source) {
  PartFile file;
  if (text.substr(0, 3) == kByteOrderMark) text.remove_prefix(3);
  int line = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    read_line(text.substr(start, end - start), ++line, source, file);
    start = end + 1;
  }
  if (file.header.category.empty()) file.header.category = category_from_title(file.header.title);
  return file;
}

}  // namespace fabplan::ldraw
