#include "fabplan/formats/stud_structure.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace fabplan::formats {
namespace {

struct BrickPart {
  int short_side;
  int long_side;
  std::string_view part;
  int colour;
};

// Plain System bricks; each number checked against the title of its part file in the LDraw
// library ("Brick  2 x  4" for 3001.dat).
constexpr std::array<BrickPart, 14> kBricks{{
    {1, 1, "3005.dat", 14},
    {1, 2, "3004.dat", 4},
    {1, 3, "3622.dat", 25},
    {1, 4, "3010.dat", 1},
    {1, 6, "3009.dat", 2},
    {1, 8, "3008.dat", 5},
    {1, 10, "6111.dat", 22},
    {1, 12, "6112.dat", 19},
    {2, 2, "3003.dat", 15},
    {2, 3, "3002.dat", 10},
    {2, 4, "3001.dat", 4},
    {2, 6, "2456.dat", 1},
    {2, 8, "3007.dat", 2},
    {2, 10, "3006.dat", 14},
}};

struct BaseplatePart {
  int studs;
  std::string_view part;
};
// "Baseplate 16 x 16", "Baseplate 32 x 32", "Baseplate 48 x 48" in the LDraw library.
constexpr std::array<BaseplatePart, 3> kBaseplates{{{16, "3867.dat"}, {32, "3811.dat"}, {48, "4186.dat"}}};

constexpr int kBaseplateColour = 71;  // light bluish grey

const BrickPart* find_brick(int a, int b) {
  const int s = std::min(a, b);
  const int l = std::max(a, b);
  for (const BrickPart& p : kBricks) {
    if (p.short_side == s && p.long_side == l) return &p;
  }
  return nullptr;
}

// LDraw numbers as editors write them: integers without a decimal point.
std::string ldu(double v) {
  const double r = static_cast<double>(static_cast<long long>(v));
  if (r == v) return std::to_string(static_cast<long long>(v));
  std::string s = std::to_string(v);
  while (!s.empty() && s.back() == '0') s.pop_back();
  return s;
}

std::string brick_line(const StudBrick& b, int plate_studs) {
  const BrickPart* part = find_brick(b.size_x, b.size_y);
  if (part == nullptr) throw std::logic_error("structure_ldraw: a brick size without a part");
  const double half_plate = plate_studs / 2.0;
  const double x = (b.x + b.size_x / 2.0 - half_plate) * kSystemPitchLdu;
  const double z = (b.y + b.size_y / 2.0 - half_plate) * kSystemPitchLdu;
  const double y = -static_cast<double>(b.level) * kSystemBrickHeightLdu;
  // The part's long side is along x; a brick longer along y is turned a quarter about y.
  const bool turned = b.size_y > b.size_x;
  const std::string_view matrix = turned ? "0 0 1 0 1 0 -1 0 0" : "1 0 0 0 1 0 0 0 1";
  return "1 " + std::to_string(b.colour) + " " + ldu(x) + " " + ldu(y) + " " + ldu(z) + " " + std::string(matrix) +
         " " + std::string(part->part) + "\n";
}

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

}  // namespace

std::optional<std::string_view> system_brick_part(int a, int b) {
  const BrickPart* p = find_brick(a, b);
  if (p == nullptr) return std::nullopt;
  return p->part;
}

std::string system_brick_sizes() {
  std::string out;
  for (const BrickPart& p : kBricks) {
    if (!out.empty()) out += ", ";
    out += std::to_string(p.short_side) + "x" + std::to_string(p.long_side);
  }
  return out;
}

std::optional<std::string_view> system_baseplate_part(int studs) {
  for (const BaseplatePart& p : kBaseplates) {
    if (p.studs == studs) return p.part;
  }
  return std::nullopt;
}

std::optional<int> smallest_baseplate_for(int studs) {
  for (const BaseplatePart& p : kBaseplates) {
    if (p.studs >= studs) return p.studs;
  }
  return std::nullopt;
}

int colour_for_size(int a, int b) {
  const BrickPart* p = find_brick(a, b);
  return p == nullptr ? 4 : p->colour;
}

std::string structure_ldraw(const StudStructure& structure, const std::vector<std::string>& header) {
  const std::optional<std::string_view> plate = system_baseplate_part(structure.plate_studs);
  if (!plate) throw std::logic_error("structure_ldraw: no base plate of that size");
  std::string out;
  for (const std::string& line : header) out += "0 " + one_line(line) + "\n";
  out += "1 " + std::to_string(kBaseplateColour) + " 0 0 0 1 0 0 0 1 0 0 0 1 " + std::string(*plate) + "\n";
  for (const StudBrick& b : structure.bricks) {
    if (!b.note.empty()) out += "0 // " + one_line(b.note) + "\n";
    out += brick_line(b, structure.plate_studs);
  }
  return out;
}

}  // namespace fabplan::formats
