#pragma once
// From placed LDraw parts to the DUPLO grid: every part becomes a grid pose on
// the base plate (stud cell, level, quarter turn). This is where tilted, mirrored,
// off-grid, overlapping, floating and unknown parts are rejected, with the line.
//
// Grid conventions (plate-local frame, plan-format.md):
//  - stud cell (i, j) of an nx-by-nz plate has its centre at
//    X = -20 nx + 20 + 40 i, Z = -20 nz + 20 + 40 j;
//  - levels are 24 LDU; level 0 is the plate's top face (Y = 0); a part whose
//    bottom is on level b and whose body is h levels high has its origin
//    (top centre of the body) at Y = -24 (b + h);
//  - quarter turn k is the rotation about Y by k * 90 degrees,
//    R_k = [cos 0 sin; 0 1 0; -sin 0 cos]; R_1 = [0 0 1; 0 1 0; -1 0 0] turns a
//    2x4's long side from X onto Z. Rotations are stored modulo the part's
//    symmetry period (PartShape::symmetry_period()).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "duplo/catalogue.hpp"
#include "duplo/ldraw.hpp"

namespace fabplan::duplo {

struct GridPose {
  int i = 0;      // minimum stud cell of the footprint along plate X (may lie off the plate)
  int j = 0;      // ... along plate Z
  int level = 0;  // bottom level, 0 = on the plate
  int rot = 0;    // canonical quarter turn, 0 <= rot < shape.symmetry_period()
  friend bool operator==(const GridPose&, const GridPose&) = default;
};

// Footprint extent in cells along plate X and Z for a shape at a rotation.
struct Extent {
  int x = 0;
  int z = 0;
};
[[nodiscard]] Extent footprint_extent(const PartShape& shape, int rot);

struct Plate {
  std::string id;  // part id in its file
  int line = 0;
  const PartShape* shape = nullptr;
  int nx = 0;                        // stud cells along plate X
  int nz = 0;                        // stud cells along plate Z
  std::array<double, 3> position{};  // pose of the plate in its file's frame
  std::array<double, 9> matrix{};    // a quarter turn about Y (checked)
  [[nodiscard]] bool on_plate(int i, int j) const { return i >= 0 && j >= 0 && i < nx && j < nz; }
  // True where the plate has a stud a part can plug onto.
  [[nodiscard]] bool has_stud(int i, int j) const;
};

struct Brick {
  std::string id;    // LdrawPart::id
  std::string file;  // for messages
  int line = 0;
  const PartShape* shape = nullptr;
  int colour = 16;
  GridPose pose;
};

struct Layout {
  std::string path;
  Plate plate;                // the scene's plate (for a goal: the plate it is mapped onto)
  std::vector<Brick> bricks;  // every non-plate part, in file order
};

// A scene: exactly one base plate; every other part upright on the grid,
// not overlapping, and connected to the plate through parts (InputError otherwise).
[[nodiscard]] Layout make_scene_layout(const LdrawModel& model, const PartCatalogue& catalogue);

// A goal mapped onto the scene's plate (plan-format.md, "Frames"). With a base
// plate of its own, the goal's plate is aligned with the scene's (same plate part,
// else InputError). Without one, the goal is centred on the scene's plate, lowest
// part on level 0, unless `at` names the stud cell of its minimum corner.
[[nodiscard]] Layout make_goal_layout(const LdrawModel& model, const PartCatalogue& catalogue, const Plate& scene_plate,
                                      std::optional<std::array<int, 2>> at = std::nullopt);

// Pose of a part at a grid pose in the scene file's frame (through the plate's pose).
struct LdrawPose {
  std::array<double, 3> position{};
  std::array<double, 9> matrix{};
};
[[nodiscard]] LdrawPose to_ldraw_pose(const Plate& plate, const PartShape& shape, const GridPose& pose);

}  // namespace fabplan::duplo
