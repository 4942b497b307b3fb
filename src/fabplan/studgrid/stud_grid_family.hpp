#pragma once
// A stud-grid product family as data: the grid it is built on (stud pitch, the height of one
// level, of a brick, a plate and a base plate, how high a stud stands), which LDraw primitives are
// its studs and tubes, and which parts of the LDraw library belong to it. The measuring and the
// rules read these values, so one code serves every family; DUPLO and LEGO System are the two
// instances.

#include <string>
#include <string_view>
#include <vector>

#include "fabplan/ldraw/measure.hpp"

namespace fabplan::studgrid {

// LDraw's unit, the same for every family: 1 LDU = 0.4 mm.
inline constexpr double kMillimetresPerLdu = 0.4;

// Which parts of an LDraw library a family's catalogue lists: a part whose title names one of
// `title_words` (any case), or whose LDraw category is one of `categories`, unless its title names
// one of `other_family_words` (a part of another family filed under the same category).
struct FamilyPartSelection {
  std::vector<std::string> title_words;         // DUPLO: "duplo"
  std::vector<std::string> categories;          // System: "Brick", "Plate", "Baseplate", ...
  std::vector<std::string> other_family_words;  // System: "duplo", "quatro", "primo"
};

// Parts of another family that the table also lists as known, so that a model that uses them is
// told what they are and why they do not fit.
struct ForeignParts {
  std::vector<std::string> files;  // "3001.dat"
  std::string reason;              // "it is a LEGO System part, not DUPLO"
};

struct StudGridFamily {
  std::string name;              // the command-line value, "duplo", "system"
  std::string display_name;      // "DUPLO", "LEGO System"
  double pitch_ldu = 0.0;        // stud spacing and cell size
  double level_ldu = 0.0;        // the grid's height unit: part heights are whole numbers of it
  double brick_ldu = 0.0;        // a standard brick's body
  double plate_ldu = 0.0;        // a plate's body (DUPLO: one level; System: one level, a third of a brick)
  double baseplate_ldu = 0.0;    // a base plate's body, thinner than a level
  double stud_height_ldu = 0.0;  // a stud above the top face
  ldraw::StudPrimitives primitives;
  FamilyPartSelection selection;
  ForeignParts foreign;

  // A standard brick's height in levels: DUPLO 2, System 3.
  [[nodiscard]] int brick_levels() const;
  // Half the pitch: from a footprint's edge to its first stud's centre.
  [[nodiscard]] double half_pitch_ldu() const { return pitch_ldu / 2.0; }
  [[nodiscard]] double pitch_mm() const { return pitch_ldu * kMillimetresPerLdu; }
  [[nodiscard]] double level_mm() const { return level_ldu * kMillimetresPerLdu; }
  // A level in metres, rounded once from whole LDU (24 LDU -> 0.0096 m exactly as written).
  [[nodiscard]] double level_m() const { return level_ldu * 4.0 / 10000.0; }
  // Half the pitch in metres, rounded the same way (DUPLO 0.008 m).
  [[nodiscard]] double half_pitch_m() const { return pitch_ldu * 2.0 / 10000.0; }
  // True when the part with this title and LDraw category belongs to the family's catalogue.
  [[nodiscard]] bool selects(std::string_view title, std::string_view category) const;
};

[[nodiscard]] const StudGridFamily& duplo_family();
[[nodiscard]] const StudGridFamily& system_family();
// Every family, DUPLO first.
[[nodiscard]] std::vector<const StudGridFamily*> stud_grid_families();
// The family of that name ("duplo", "system"), nullptr when there is none.
[[nodiscard]] const StudGridFamily* find_stud_grid_family(std::string_view name);

}  // namespace fabplan::studgrid
