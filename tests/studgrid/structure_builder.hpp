#pragma once
// Test helper: DUPLO structures written as grid poses, turned into LDraw text
// and read back through the real reader and layout code.

#include <string>
#include <vector>

#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/ldraw.hpp"

namespace fabplan::studgrid::testing {

struct BrickSpec {
  std::string part;  // "3437.dat"
  int colour = 14;
  GridPose pose;
};

inline const PartCatalogue& test_catalogue() {
  static const PartCatalogue c = PartCatalogue::builtin();
  return c;
}

// LDraw text: a comment line, the 24x24 plate on line 2, then one brick per line from line 3.
inline std::string structure_text(const std::vector<BrickSpec>& bricks) {
  const PartCatalogue& cat = test_catalogue();
  Plate plate;
  plate.shape = cat.find("4268.dat");
  plate.nx = 24;
  plate.nz = 24;
  plate.matrix = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<LdrawPart> parts;
  LdrawPart p;
  p.part = "4268.dat";
  p.colour = 71;
  p.matrix = plate.matrix;
  parts.push_back(p);
  for (const BrickSpec& b : bricks) {
    const LdrawPose pose = to_ldraw_pose(plate, *cat.find(b.part), b.pose);
    LdrawPart q;
    q.part = b.part;
    q.colour = b.colour;
    q.position = pose.position;
    q.matrix = pose.matrix;
    parts.push_back(q);
  }
  // write_ldraw puts two header lines first: drop one so the plate is line 2.
  std::string text = write_ldraw(parts, "test structure");
  return text.substr(text.find('\n') + 1);
}

inline Layout scene_of(const std::vector<BrickSpec>& bricks) {
  return make_scene_layout(parse_ldraw(structure_text(bricks), "scene.ldr"), test_catalogue());
}

inline Layout goal_of(const std::vector<BrickSpec>& bricks, const Plate& plate) {
  // make_goal_layout refuses a goal with nothing to place; the rule tests still use one (every
  // part taken away), so it is built by hand.
  if (bricks.empty()) {
    Layout empty;
    empty.path = "goal.ldr";
    empty.plate = plate;
    return empty;
  }
  return make_goal_layout(parse_ldraw(structure_text(bricks), "goal.ldr"), test_catalogue(), plate);
}

}  // namespace fabplan::studgrid::testing
