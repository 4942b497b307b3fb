#include "fabplan/formats/brickgpt.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <optional>

#include "fabplan/core/input_error.hpp"

namespace fabplan::formats {
namespace {

constexpr int kMaxCoordinate = 1000;  // far beyond any plate; keeps sums away from overflow

// Reads the text of one line piece by piece.
class Cursor {
 public:
  explicit Cursor(std::string_view s) : s_(s) {}
  std::optional<int> number() {
    std::size_t end = i_;
    while (end < s_.size() && s_[end] >= '0' && s_[end] <= '9') ++end;
    if (end == i_ || end - i_ > 6) return std::nullopt;
    int v = 0;
    std::from_chars(s_.data() + i_, s_.data() + end, v);
    i_ = end;
    return v;
  }
  bool literal(char c) {
    if (i_ >= s_.size() || s_[i_] != c) return false;
    ++i_;
    return true;
  }
  [[nodiscard]] bool done() const { return i_ == s_.size(); }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// "HxW (x,y,z)" as BrickGPT writes it: single space, no signs.
std::optional<BrickGptBrick> parse_line(std::string_view text) {
  Cursor c(trimmed(text));
  BrickGptBrick b;
  const auto h = c.number();
  if (!h || !c.literal('x')) return std::nullopt;
  const auto w = c.number();
  if (!w || !c.literal(' ') || !c.literal('(')) return std::nullopt;
  const auto x = c.number();
  if (!x || !c.literal(',')) return std::nullopt;
  const auto y = c.number();
  if (!y || !c.literal(',')) return std::nullopt;
  const auto z = c.number();
  if (!z || !c.literal(')') || !c.done()) return std::nullopt;
  b.h = *h;
  b.w = *w;
  b.x = *x;
  b.y = *y;
  b.z = *z;
  return b;
}

// Why a well-formed line is still not a brick, or empty.
std::string check_brick(const BrickGptBrick& b) {
  if (!system_brick_part(b.h, b.w)) {
    return "no LEGO System brick is " + std::to_string(b.h) + "x" + std::to_string(b.w) + " (there are " +
           system_brick_sizes() + ")";
  }
  if (b.x > kMaxCoordinate || b.y > kMaxCoordinate || b.z > kMaxCoordinate) {
    return "a coordinate above " + std::to_string(kMaxCoordinate);
  }
  return {};
}

}  // namespace

bool is_brickgpt_line(std::string_view line) { return parse_line(line).has_value(); }

std::vector<BrickGptBrick> parse_brickgpt(std::string_view text, const std::string& file) {
  InputProblems problems;
  std::vector<BrickGptBrick> out;
  int line_number = 0;
  while (!text.empty()) {
    ++line_number;
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    if (trimmed(line).empty()) continue;
    std::optional<BrickGptBrick> b = parse_line(line);
    if (!b) {
      problems.add(file, line_number, "expected a brick as HxW (x,y,z), e.g. 2x4 (3,5,0)");
      continue;
    }
    b->line = line_number;
    if (const std::string why = check_brick(*b); !why.empty()) {
      problems.add(file, line_number, why);
      continue;
    }
    out.push_back(*b);
  }
  if (out.empty() && problems.empty()) problems.add(file, 0, "no bricks (BrickGPT text has one HxW (x,y,z) a line)");
  problems.throw_if_any();
  return out;
}

StudStructure brickgpt_structure(const std::vector<BrickGptBrick>& bricks, const std::string& file) {
  int min_x = kMaxCoordinate, min_y = kMaxCoordinate, max_x = 0, max_y = 0;
  for (const BrickGptBrick& b : bricks) {
    min_x = std::min(min_x, b.x);
    min_y = std::min(min_y, b.y);
    max_x = std::max(max_x, b.x + b.h);
    max_y = std::max(max_y, b.y + b.w);
  }
  const int extent = std::max(max_x - min_x, max_y - min_y);
  const std::optional<int> plate = smallest_baseplate_for(extent);
  if (!plate) {
    throw InputError(file, 0,
                     "the structure is " + std::to_string(extent) + " studs across; the largest base plate is 48x48");
  }
  // The bounding box centred on the plate (rounded down), the same shift for every brick.
  const int shift_x = (*plate - (max_x - min_x)) / 2 - min_x;
  const int shift_y = (*plate - (max_y - min_y)) / 2 - min_y;
  const std::string name = std::filesystem::path(file).filename().string();
  StudStructure out{*plate, {}};
  for (const BrickGptBrick& b : bricks) {
    StudBrick s;
    s.x = b.x + shift_x;
    s.y = b.y + shift_y;
    s.level = b.z + 1;
    s.size_x = b.h;
    s.size_y = b.w;
    s.colour = colour_for_size(b.h, b.w);
    s.note = name + ":" + std::to_string(b.line) + " " + std::to_string(b.h) + "x" + std::to_string(b.w) + " (" +
             std::to_string(b.x) + "," + std::to_string(b.y) + "," + std::to_string(b.z) + ")";
    out.bricks.push_back(std::move(s));
  }
  return out;
}

namespace {
const std::string kBrickGptNote =
    "// format: BrickGPT (github.com/AvaLovelace1/BrickGPT, MIT licence, (c) 2025 Ava Pun): HxW (x,y,z), H along x, "
    "z the layer";
}  // namespace

std::string brickgpt_ldraw(std::string_view text, const std::string& path) {
  const std::vector<BrickGptBrick> bricks = parse_brickgpt(text, path);
  const StudStructure s = brickgpt_structure(bricks, path);
  const std::string stem = std::filesystem::path(path).stem().string();
  const std::string plate = std::to_string(s.plate_studs);
  const std::string from = "// from: " + std::filesystem::path(path).filename().string() + ", " +
                           std::to_string(bricks.size()) + " bricks, centred on a " + plate + "x" + plate +
                           " base plate";
  return structure_ldraw(s, {stem + " (BrickGPT text, as LDraw)", "Name: " + stem + ".ldr", "Author: fabplan convert",
                             from, kBrickGptNote, "// see docs/formats.md"});
}

}  // namespace fabplan::formats
