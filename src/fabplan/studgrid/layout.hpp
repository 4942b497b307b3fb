#pragma once
// From placed LDraw parts to the stud grid: every part becomes a grid pose on
// the base plate (stud cell, level, quarter turn). This is where tilted, mirrored,
// off-grid, overlapping, floating and unknown parts are rejected, with the line.
// Every bad part is named, not only the first (InputError carries them all, up to
// InputProblems' cap, in line order, with the reader's bad lines when it was told to
// keep_going); a part floats only when nothing else is wrong, since a bad part below it
// may be why. Structural problems (no base plate, plates off one grid) stop at once.
//
// Several base plates side by side on one stud grid (any quarter turn each, offsets a whole
// number of cells, one height, not overlapping) are one region: `Plate` is then their bounding
// rectangle, studs only where some plate has them, and `Plate::pieces` lists each plate.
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

#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/ldraw.hpp"

namespace fabplan::studgrid {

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

// One base plate of a plate region.
struct PlatePiece {
  std::string id;  // part id in its file
  int line = 0;
  const PartShape* shape = nullptr;
  int i0 = 0;                        // its minimum stud cell in the region's grid, along region X
  int j0 = 0;                        // ... along region Z
  int nx = 0;                        // its stud cells along region X (its turn applied)
  int nz = 0;                        // ... along region Z
  std::array<double, 3> position{};  // its own pose in its file's frame (for drawings)
  std::array<double, 9> matrix{};
  [[nodiscard]] bool covers(int i, int j) const { return i >= i0 && j >= j0 && i < i0 + nx && j < j0 + nz; }
  // True where this plate has a stud (region cells): not on a studless corner (4268).
  [[nodiscard]] bool has_stud(int i, int j) const;
};

// The base plate region of a scene: one plate, or several on one stud grid. With several, the
// fields are those of their bounding rectangle: nx, nz its size, position the centre of its top
// face, matrix (and id, line, shape) the first plate's.
struct Plate {
  std::string id;  // part id in its file
  int line = 0;
  const PartShape* shape = nullptr;
  int nx = 0;                        // stud cells along plate X
  int nz = 0;                        // stud cells along plate Z
  std::array<double, 3> position{};  // pose of the plate in its file's frame
  std::array<double, 9> matrix{};    // a quarter turn about Y (checked)
  // Every base plate of the region, the first first. Empty for a plate built by hand, which is
  // then one plate of `shape`, nx by nz.
  std::vector<PlatePiece> pieces;
  [[nodiscard]] bool on_plate(int i, int j) const { return i >= 0 && j >= 0 && i < nx && j < nz; }
  // True where some plate of the region has a stud a part can plug onto.
  [[nodiscard]] bool has_stud(int i, int j) const;
};

struct Brick {
  std::string id;    // LdrawPart::id
  std::string file;  // for messages
  int line = 0;
  const PartShape* shape = nullptr;
  std::string part;  // PartCatalogue::part_name: "3437pe1.dat" keeps its print, "31460.dat" is "3437.dat"
  int colour = 16;
  GridPose pose;
};

// Parts to leave out of a model (the app's --skip-parts).
struct SkipParts {
  bool unknown = false;            // every part that is not a buildable brick or plate of the catalogue
  std::vector<std::string> names;  // these parts, buildable or not (any spelling normalise_part_name takes)
};

struct LayoutOptions {
  SkipParts skip;  // default: nothing is left out, and an unknown part is bad input
};

// A part left out by SkipParts, for the app to report.
struct SkippedPart {
  std::string id;    // LdrawPart::id
  std::string file;  // the file and line of its type-1 line
  int line = 0;
  std::string part;   // normalised part name, "31021p01.dat"
  std::string title;  // its LDraw title when the catalogue knows it, else "unknown part"
};

struct Layout {
  std::string path;
  Plate plate;                       // the scene's plate (for a goal: the plate it is mapped onto)
  std::vector<Brick> bricks;         // every non-plate part, in file order
  std::vector<SkippedPart> skipped;  // parts left out by LayoutOptions::skip, in file order
};

// A scene: one base plate, or several on one stud grid; every other part upright on the grid,
// not overlapping, and connected to a plate through parts (InputError otherwise, naming every
// bad part). A part that is not a buildable brick is bad input, named with its LDraw title when
// the catalogue knows it ("31021p01.dat Duplo Fence 1 x 6 x 2 is not a brick on the stud grid"),
// else "unknown part X (not in the DUPLO part catalogue)" (the catalogue's families), unless options.skip leaves it
// out. Parts are skipped before the float check: a brick left standing on nothing is refused.
[[nodiscard]] Layout make_scene_layout(const LdrawModel& model, const PartCatalogue& catalogue,
                                       const LayoutOptions& options = {});

// A goal mapped onto the scene's plate (plan-format.md, "Frames"). With base plates of its
// own, the goal's first plate is laid on the scene's first plate of the same part (InputError
// when there is none), and every other goal plate must then lie on a scene plate of its part.
// Without one, the goal is centred on the scene's plate region, lowest part on level 0, unless
// `at` names the stud cell of its minimum corner. A goal with nothing to place (no parts, only
// base plates, or every part skipped) is bad input. Parts are checked and skipped as for a scene.
[[nodiscard]] Layout make_goal_layout(const LdrawModel& model, const PartCatalogue& catalogue, const Plate& scene_plate,
                                      std::optional<std::array<int, 2>> at = std::nullopt,
                                      const LayoutOptions& options = {});

// The family of the model's known parts (those options.skip keeps), nullptr when it has none.
// InputError when they are of two families, naming a part of each.
[[nodiscard]] const StudGridFamily* model_family(const LdrawModel& model, const PartCatalogue& catalogue,
                                                 const LayoutOptions& options = {});

// The base plates of a generated scene (--scatter, an empty scene), in LDraw, colour 71:
// plates_for_goal gives the goal model's own plates moved so that its first lies at the origin
// unturned (the 24x24 plate there when the goal has none); region_plates gives the plates of a
// region laid with its centre at the origin, as make_scene_layout reads them back.
[[nodiscard]] std::vector<LdrawPart> plates_for_goal(const LdrawModel& goal, const PartCatalogue& catalogue);
[[nodiscard]] std::vector<LdrawPart> region_plates(const Plate& plate);

// Pose of a part at a grid pose in the scene file's frame (through the plate's pose).
struct LdrawPose {
  std::array<double, 3> position{};
  std::array<double, 9> matrix{};
};
[[nodiscard]] LdrawPose to_ldraw_pose(const Plate& plate, const PartShape& shape, const GridPose& pose);

}  // namespace fabplan::studgrid
