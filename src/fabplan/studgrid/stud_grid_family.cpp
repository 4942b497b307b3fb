#include "fabplan/studgrid/stud_grid_family.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace fabplan::studgrid {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool names_any(const std::string& lower_title, const std::vector<std::string>& words) {
  return std::any_of(words.begin(), words.end(),
                     [&](const std::string& w) { return lower_title.find(lower(w)) != std::string::npos; });
}

StudGridFamily make_duplo() {
  StudGridFamily f;
  f.name = "duplo";
  f.display_name = "DUPLO";
  f.pitch_ldu = 40.0;
  f.level_ldu = 24.0;
  f.brick_ldu = 48.0;
  f.plate_ldu = 24.0;
  f.baseplate_ldu = 4.0;
  f.stud_height_ldu = 11.0;
  // stud7, stud7a, stud20 on top; stud8, stud8a, stud11 below (tubes and sockets).
  f.primitives = {{"stud7.dat", "stud7a.dat", "stud20.dat"}, {"stud8.dat", "stud8a.dat", "stud11.dat"}};
  f.selection.title_words = {"duplo"};
  // The LEGO System parts fabplan listed before there was a System family.
  f.foreign = {{"3001.dat", "3003.dat", "3022.dat", "3811.dat"}, "it is a LEGO System part, not DUPLO"};
  return f;
}

StudGridFamily make_system() {
  StudGridFamily f;
  f.name = "system";
  f.display_name = "LEGO System";
  f.pitch_ldu = 20.0;
  f.level_ldu = 8.0;  // a plate: a brick is three levels, so plates and bricks share one grid
  f.brick_ldu = 24.0;
  f.plate_ldu = 8.0;
  f.baseplate_ldu = 4.0;
  f.stud_height_ldu = 4.0;
  // Full studs on top: plain, without base edges, open (hollow), with a dot or electric contact.
  // Truncated studs (stud10, stud13, stud15) and the round parts' stud6 are not full studs.
  f.primitives.studs = {"stud.dat",   "studa.dat", "stud26.dat",  "stud2.dat",
                        "stud2a.dat", "stud9.dat", "studp01.dat", "studel.dat"};
  // Tubes below: solid (1 x N), open (2 x N) in their variants, and the underside cross.
  f.primitives.anti_studs = {"stud3.dat",    "stud3a.dat",   "stud4.dat",    "stud4a.dat",   "stud4o.dat",
                             "stud4od.dat",  "stud4h.dat",   "stud4s.dat",   "stud4s2.dat",  "stud4f1n.dat",
                             "stud4f1s.dat", "stud4f1w.dat", "stud4f2n.dat", "stud4f2s.dat", "stud4f2w.dat",
                             "stud4f3n.dat", "stud4f3s.dat", "stud4f4n.dat", "stud4f4s.dat", "stud4f5n.dat",
                             "stud12.dat",   "stud16.dat",   "stud16a.dat",  "stud18a.dat"};
  f.selection.categories = {"Brick", "Plate", "Baseplate", "Tile", "Slope"};
  f.selection.other_family_words = {"duplo", "quatro", "primo"};
  return f;
}

}  // namespace

int StudGridFamily::brick_levels() const { return static_cast<int>(std::lround(brick_ldu / level_ldu)); }

bool StudGridFamily::selects(std::string_view title, std::string_view category) const {
  const std::string t = lower(title);
  if (names_any(t, selection.other_family_words)) return false;
  if (names_any(t, selection.title_words)) return true;
  return std::find(selection.categories.begin(), selection.categories.end(), category) != selection.categories.end();
}

const StudGridFamily& duplo_family() {
  static const StudGridFamily family = make_duplo();
  return family;
}

const StudGridFamily& system_family() {
  static const StudGridFamily family = make_system();
  return family;
}

std::vector<const StudGridFamily*> stud_grid_families() { return {&duplo_family(), &system_family()}; }

const StudGridFamily* find_stud_grid_family(std::string_view name) {
  for (const StudGridFamily* f : stud_grid_families()) {
    if (f->name == name) return f;
  }
  return nullptr;
}

}  // namespace fabplan::studgrid
