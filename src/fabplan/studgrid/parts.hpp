#pragma once
// The parts of one planning problem, indexed densely: index 0 is the base
// plate, then the scene's parts in file order. Each knows its shape, colour,
// scene identity and, when the goal uses it, its goal slot and pose.

#include <optional>
#include <string>
#include <vector>

#include "fabplan/core/attribute.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/occupancy.hpp"

namespace fabplan::studgrid {

inline constexpr PartIndex kPlatePart = 0;

// A magazine of one part shape and colour at a fixed pick pose in the cell: it
// presents one part at a time, clear of everything (plan-format.md).
struct Feeder {
  std::string name;  // "red-2x4"
  const PartShape* shape = nullptr;
  std::string part;  // the part it presents (PartCatalogue::part_name)
  int colour = 16;
  std::optional<int> count;  // nothing = unlimited
};

struct StudGridPart {
  const PartShape* shape = nullptr;
  std::string part;  // PartCatalogue::part_name: a print or pattern keeps its own name
  int colour = 16;
  std::string id;  // scene id ("12")
  int line = 0;    // scene line
  GridPose scene_pose;
  int goal_slot = -1;  // index in StudGridParts::goal_bricks, or -1 when the goal does not use it
  int feeder = -1;     // index in StudGridParts::feeders for a part that comes from a feeder
  std::optional<GridPose> goal_pose;
};

struct StudGridParts {
  Plate plate;
  std::vector<StudGridPart> parts;                   // [0] is the plate
  std::vector<Brick> goal_bricks;                    // the goal layout's bricks, in goal file order
  std::vector<PartIndex> slot_part;                  // goal slot -> part filling it
  std::vector<Feeder> feeders;                       // the cell's feeders; their parts are indexed after the scene's
  std::vector<std::vector<PartIndex>> feeder_parts;  // per feeder: its parts, in the order it hands them out

  [[nodiscard]] bool is_goal_part(PartIndex p) const { return p == kPlatePart || parts[p].goal_slot >= 0; }
  [[nodiscard]] Box goal_box(PartIndex p) const { return box_of(*parts[p].shape, *parts[p].goal_pose); }
};

}  // namespace fabplan::studgrid
