#include "fabplan/studgrid/layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>

#include "fabplan/core/input_error.hpp"
#include "fabplan/ldraw/pose_math.hpp"
#include "fabplan/studgrid/occupancy.hpp"

namespace fabplan::studgrid {
namespace {

constexpr double kGridTolerance = 0.05;  // in cells / levels
// Cells or levels from the plate's origin beyond which no part can be on its grid (and its index
// would not fit an int): refused before rounding.
constexpr double kMaxGridOffset = 1e6;
constexpr double kMatrixTolerance = 1e-3;

using ldraw::pose_math::determinant;
using ldraw::pose_math::Mat3;
using ldraw::pose_math::multiply;
using ldraw::pose_math::transpose;
using ldraw::pose_math::Vec3;

constexpr Mat3 kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};

Vec3 rotate(const Mat3& m, const Vec3& p) { return ldraw::pose_math::transform(m, p); }

// R_k = [cos 0 sin; 0 1 0; -sin 0 cos] for k quarter turns.
Mat3 quarter_turn_matrix(int k) {
  static constexpr int kCos[4] = {1, 0, -1, 0};
  static constexpr int kSin[4] = {0, 1, 0, -1};
  const int r = ((k % 4) + 4) % 4;
  const double c = kCos[r];
  const double s = kSin[r];
  return {c, 0, s, 0, 1, 0, -s, 0, c};
}

bool near(double a, double b) { return std::abs(a - b) <= kMatrixTolerance; }

enum class TurnCheck { kOk, kTilted, kMirrored };

// The quarter turn k with m == R_k, or why there is none.
TurnCheck quarter_turn_of(const Mat3& m, int& k) {
  if (determinant(m) < 0.0) return TurnCheck::kMirrored;
  for (int turn = 0; turn < 4; ++turn) {
    const Mat3 r = quarter_turn_matrix(turn);
    bool same = true;
    for (int e = 0; e < 9 && same; ++e) same = near(m[e], r[e]);
    if (same) {
      k = turn;
      return TurnCheck::kOk;
    }
  }
  return TurnCheck::kTilted;
}

std::string format_ldu(double v) {
  char buffer[32];
  if (std::abs(v - std::round(v)) < 0.05) {
    std::snprintf(buffer, sizeof buffer, "%.0f", std::round(v));
  } else {
    std::snprintf(buffer, sizeof buffer, "%.1f", v);
  }
  return buffer;
}

[[noreturn]] void fail(const LdrawPart& part, const std::string& reason) {
  throw InputError(part.file, part.line, reason);
}

int checked_turn(const LdrawPart& part, const Mat3& m, const std::string& what) {
  int k = 0;
  switch (quarter_turn_of(m, k)) {
    case TurnCheck::kOk:
      return k;
    case TurnCheck::kMirrored:
      fail(part, what + " is mirrored: its matrix has a negative determinant");
    case TurnCheck::kTilted:
      break;
  }
  fail(part, what + " is tilted: its matrix is not a quarter turn about the vertical");
}

// A part with its catalogue entry.
struct Placed {
  const LdrawPart* part = nullptr;
  const PartShape* shape = nullptr;
  std::string name;  // PartCatalogue::part_name
};

// Runs a check of one part; its InputError becomes one more problem, and false.
template <typename Check>
bool checked(InputProblems& problems, Check&& check) {
  try {
    check();
    return true;
  } catch (const InputError& e) {
    problems.add(e);
    return false;
  }
}

bool is_named(const std::vector<std::string>& names, const std::string& part) {
  return std::find(names.begin(), names.end(), part) != names.end();
}

// What a user can do about a part that is not a brick: the app's option (docs: README, Inputs).
constexpr const char* kSkipHint = "; --skip-parts unknown leaves such parts out";

// The model's buildable parts; the others are skipped (options.skip) or named as problems.
std::vector<Placed> resolve_parts(const LdrawModel& model, const PartCatalogue& catalogue, const SkipParts& skip,
                                  InputProblems& problems, std::vector<SkippedPart>& skipped) {
  std::vector<std::string> names;
  names.reserve(skip.names.size());
  for (const std::string& n : skip.names) names.push_back(part_lookup_key(n));
  std::vector<Placed> out;
  out.reserve(model.parts.size());
  for (const LdrawPart& part : model.parts) {
    const PartShape* shape = catalogue.find(part.part);
    const bool named = is_named(names, part_lookup_key(part.part));
    if (shape == nullptr || named) {
      const std::optional<std::string> title =
          shape != nullptr ? std::optional<std::string>(shape->title) : catalogue.known_title(part.part);
      if (named || skip.unknown) {
        skipped.push_back({part.id, part.file, part.line, part.part, title.value_or("unknown part")});
      } else if (title) {
        problems.add(part.file, part.line, part.part + " " + *title + " is not a brick on the stud grid" + kSkipHint);
      } else {
        problems.add(
            part.file, part.line,
            "unknown part " + part.part + " (not in the " + catalogue.family_names() + " part catalogue)" + kSkipHint);
      }
      continue;
    }
    out.push_back({&part, shape, catalogue.part_name(part.part)});
  }
  return out;
}

std::string where(const LdrawPart& part) { return part.file + ":" + std::to_string(part.line); }

// The family all of a model's known parts belong to, nullptr when it has none; a model that mixes
// families is bad input, named by a part of each.
const StudGridFamily* one_family(const std::vector<Placed>& parts, InputProblems& problems) {
  const Placed* first = nullptr;
  for (const Placed& p : parts) {
    if (first == nullptr) {
      first = &p;
    } else if (p.shape->family != first->shape->family) {
      problems.throw_with(
          p.part->file, p.part->line,
          "part " + p.part->part + " is " + p.shape->family->display_name + ", but " + where(*first->part) + " (" +
              first->part->part + ") is " + first->shape->family->display_name +
              ": a model is built of one family's parts (--skip-parts " + p.part->part + " leaves it out)");
    }
  }
  return first != nullptr ? first->shape->family : nullptr;
}

// A goal is built on a plate of its own family.
void check_goal_family(const std::vector<Placed>& parts, const Plate& scene_plate, InputProblems& problems) {
  const StudGridFamily* family = one_family(parts, problems);
  if (family == nullptr || scene_plate.shape == nullptr || family == scene_plate.shape->family) return;
  const LdrawPart& first = *parts.front().part;
  problems.throw_with(first.file, first.line,
                      "the goal's parts are " + family->display_name + ", the scene's base plate " +
                          scene_plate.shape->file + " (line " + std::to_string(scene_plate.line) + ") is " +
                          scene_plate.shape->family->display_name);
}

// The base plates of `family` the catalogue knows (of every family when it is null).
std::string list_base_plates(const PartCatalogue& catalogue, const StudGridFamily* family) {
  std::vector<std::string> names;
  for (const PartShape& shape : catalogue.shapes()) {
    if (shape.kind == PartKind::kBaseplate && shape.canonical == shape.file &&
        (family == nullptr || shape.family == family)) {
      names.push_back(shape.file);
    }
  }
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) out += k + 1 == names.size() ? " or " : ", ";
    out += names[k];
  }
  return out;
}

std::vector<const Placed*> base_plates(const std::vector<Placed>& parts) {
  std::vector<const Placed*> out;
  for (const Placed& p : parts) {
    if (p.shape->kind == PartKind::kBaseplate) out.push_back(&p);
  }
  return out;
}

// A part's pose in a grid frame, before rounding: footprint minimum corner in cells
// (cell 0 of a frame with nx = nz = 0 is centred on the origin's corner), bottom level.
struct ContinuousPose {
  double i = 0.0;
  double j = 0.0;
  double level = 0.0;
  int rot = 0;
};

ContinuousPose continuous_pose(const Placed& placed, const Vec3& position, const Mat3& matrix, int nx, int nz) {
  const PartShape& shape = *placed.shape;
  ContinuousPose out;
  const int k = checked_turn(*placed.part, matrix, "part " + placed.part->part);
  out.rot = k % shape.symmetry_period();
  const Extent ext = footprint_extent(shape, k);
  const StudGridFamily& grid = *shape.family;
  const double half = grid.half_pitch_ldu();
  out.i = (position[0] - half * ext.x + half * nx) / grid.pitch_ldu;
  out.j = (position[2] - half * ext.z + half * nz) / grid.pitch_ldu;
  out.level = -position[1] / grid.level_ldu - shape.height_levels;
  return out;
}

int snap_to_grid(const LdrawPart& part, double value, double unit, const char* axis, const char* what) {
  const double r = std::round(value);
  if (!(std::abs(r) <= kMaxGridOffset)) {  // also NaN
    fail(part, "part " + part.part + " lies too far from the base plate (along " + axis + ")");
  }
  if (std::abs(value - r) > kGridTolerance) {
    fail(part, "part " + part.part + " is off the stud grid (" + axis + " is " +
                   format_ldu(std::abs(value - r) * unit) + " LDU from " + what + ")");
  }
  return static_cast<int>(r);
}

GridPose snap_pose(const Placed& placed, const ContinuousPose& c) {
  const LdrawPart& part = *placed.part;
  const StudGridFamily& grid = *placed.shape->family;
  GridPose pose;
  pose.i = snap_to_grid(part, c.i, grid.pitch_ldu, "X", "a stud position");
  pose.j = snap_to_grid(part, c.j, grid.pitch_ldu, "Z", "a stud position");
  pose.level = snap_to_grid(part, c.level, grid.level_ldu, "Y", "a level");
  pose.rot = c.rot;
  return pose;
}

Brick make_brick(const Placed& placed, const GridPose& pose) {
  if (pose.level < 0) {
    fail(*placed.part, "part " + placed.part->part + " is below the base plate (its bottom is on level " +
                           std::to_string(pose.level) + ")");
  }
  if (pose.level + placed.shape->height_levels > kMaxLevels) {
    fail(*placed.part, "part " + placed.part->part + " stands too high: its top is on level " +
                           std::to_string(pose.level + placed.shape->height_levels) +
                           ", and fabplan plans up to level " + std::to_string(kMaxLevels));
  }
  Brick brick;
  brick.id = placed.part->id;
  brick.file = placed.part->file;
  brick.line = placed.part->line;
  brick.shape = placed.shape;
  brick.part = placed.name;
  brick.colour = placed.part->colour;
  brick.pose = pose;
  return brick;
}

// Converts every non-plate part into the frame of a plate pose (position, matrix); a part that
// cannot be converted is named in `problems` and left out.
std::vector<Brick> bricks_on_plate(const std::vector<Placed>& parts, const Vec3& plate_position,
                                   const Mat3& plate_matrix, int nx, int nz, InputProblems& problems) {
  const Mat3 inverse = transpose(plate_matrix);  // a quarter turn: orthogonal
  std::vector<Brick> out;
  for (const Placed& p : parts) {
    if (p.shape->kind == PartKind::kBaseplate) continue;
    const Vec3 d{p.part->position[0] - plate_position[0], p.part->position[1] - plate_position[1],
                 p.part->position[2] - plate_position[2]};
    const Vec3 local = rotate(inverse, d);
    const Mat3 local_matrix = multiply(inverse, p.part->matrix);
    checked(problems,
            [&] { out.push_back(make_brick(p, snap_pose(p, continuous_pose(p, local, local_matrix, nx, nz)))); });
  }
  return out;
}

struct Box {
  int i0, j0, i1, j1;  // half-open
};

Box footprint(const Brick& b) {
  const Extent e = footprint_extent(*b.shape, b.pose.rot);
  return {b.pose.i, b.pose.j, b.pose.i + e.x, b.pose.j + e.z};
}

// Which brick takes each occupied cell (stud cell and level), by a packed key.
using CellOwners = std::unordered_map<std::uint64_t, std::size_t>;

std::uint64_t cell_key(int i, int j, int level) {
  // Cells lie within a few thousand of the plate; the offsets keep the fields positive.
  return (static_cast<std::uint64_t>(i + (1 << 20)) << 42) | (static_cast<std::uint64_t>(j + (1 << 20)) << 21) |
         static_cast<std::uint64_t>(level + (1 << 20));
}

// Calls visit(i, j, level) for each cell of a brick until it returns false; false then.
template <typename Visit>
bool for_each_cell(const Brick& b, Visit&& visit) {
  const Box box = footprint(b);
  for (int level = b.pose.level; level < b.pose.level + b.shape->height_levels; ++level) {
    for (int i = box.i0; i < box.i1; ++i) {
      for (int j = box.j0; j < box.j1; ++j) {
        if (!visit(i, j, level)) return false;
      }
    }
  }
  return true;
}

// A brick that overlaps an earlier one is named, and takes none of its cells.
CellOwners check_overlaps(const std::vector<Brick>& bricks, InputProblems& problems) {
  CellOwners owner;
  for (std::size_t n = 0; n < bricks.size(); ++n) {
    const Brick& b = bricks[n];
    const bool free = for_each_cell(b, [&](int i, int j, int level) {
      const auto it = owner.find(cell_key(i, j, level));
      if (it == owner.end()) return true;
      problems.add(b.file, b.line,
                   "part " + b.shape->file + " overlaps part at line " + std::to_string(bricks[it->second].line) +
                       " (cell " + std::to_string(i) + "," + std::to_string(j) + " level " + std::to_string(level) +
                       ")");
      return false;
    });
    if (free) {
      for_each_cell(b, [&](int i, int j, int level) { return owner.try_emplace(cell_key(i, j, level), n).second; });
    }
  }
  return owner;
}

// Every brick must reach the plate through connections. With ground_level_zero, any
// brick on level 0 stands on the plate (a goal without a plate of its own).
void check_support(const Layout& layout, const CellOwners& owner, bool ground_level_zero, InputProblems& problems) {
  const std::vector<Brick>& bricks = layout.bricks;
  const std::size_t n = bricks.size();
  std::vector<bool> connected(n, false);
  std::vector<std::size_t> queue;
  for (std::size_t k = 0; k < n; ++k) {
    if (bricks[k].pose.level != 0) continue;
    const Box box = footprint(bricks[k]);
    bool grounded = ground_level_zero;
    for (int i = box.i0; i < box.i1 && !grounded; ++i) {
      for (int j = box.j0; j < box.j1 && !grounded; ++j) grounded = layout.plate.has_stud(i, j);
    }
    if (grounded) {
      connected[k] = true;
      queue.push_back(k);
    }
  }
  // Neighbours through the cells just above a brick's top and just below its bottom.
  auto visit = [&](int i, int j, int level, bool above, int face) {
    const auto it = owner.find(cell_key(i, j, level));
    if (it == owner.end() || connected[it->second]) return;
    const Brick& b = bricks[it->second];
    const int edge = above ? b.pose.level : b.pose.level + b.shape->height_levels;
    if (edge != face) return;  // the cell belongs to the middle of a taller part
    connected[it->second] = true;
    queue.push_back(it->second);
  };
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Brick& a = bricks[queue[head]];
    const Box box = footprint(a);
    const int a_top = a.pose.level + a.shape->height_levels;
    for (int i = box.i0; i < box.i1; ++i) {
      for (int j = box.j0; j < box.j1; ++j) {
        visit(i, j, a_top, true, a_top);
        visit(i, j, a.pose.level - 1, false, a.pose.level);
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!connected[k]) {
      problems.add(
          bricks[k].file, bricks[k].line,
          "part " + bricks[k].shape->file + " floats: it is not connected to the base plate through other parts");
    }
  }
}

// Overlaps first; a part floats only when nothing else is wrong (a bad part below it may be why).
void check_bricks(const Layout& layout, bool ground_level_zero, InputProblems& problems) {
  const CellOwners owner = check_overlaps(layout.bricks, problems);
  if (problems.empty()) check_support(layout, owner, ground_level_zero, problems);
  problems.throw_if_any();
}

// A goal without a plate of its own stands on the scene's: each of its bottom parts over at least
// one stud of it. Else that part could never go in, and the search would only say that no order works.
void check_on_plate(const std::vector<Brick>& bricks, const Plate& plate, std::optional<std::array<int, 2>> at,
                    InputProblems& problems) {
  for (const Brick& b : bricks) {
    if (b.pose.level != 0) continue;
    const Box box = footprint(b);
    bool stud = false;
    for (int i = box.i0; i < box.i1 && !stud; ++i) {
      for (int j = box.j0; j < box.j1 && !stud; ++j) stud = plate.has_stud(i, j);
    }
    if (stud) continue;
    const std::string placed =
        at ? "placed by --at " + std::to_string((*at)[0]) + "," + std::to_string((*at)[1]) : "centred on it";
    problems.add(b.file, b.line,
                 "part " + b.shape->file + " stands on no stud of the scene's " + std::to_string(plate.nx) + "x" +
                     std::to_string(plate.nz) + " plate with the goal " + placed + " (its cells " +
                     std::to_string(box.i0) + ".." + std::to_string(box.i1 - 1) + ", " + std::to_string(box.j0) + ".." +
                     std::to_string(box.j1 - 1) + "; the plate's are 0.." + std::to_string(plate.nx - 1) + ", 0.." +
                     std::to_string(plate.nz - 1) + ")");
  }
}

int floor_div(int a, int b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0)) ? 1 : 0); }

// A goal without a plate: one shared stud grid, lowest part on level 0, centred or at `at`.
std::vector<Brick> bricks_without_plate(const std::vector<Placed>& all_parts, const Plate& scene_plate,
                                        std::optional<std::array<int, 2>> at, InputProblems& problems) {
  std::vector<Placed> parts;
  std::vector<ContinuousPose> poses;
  for (const Placed& p : all_parts) {
    checked(problems, [&] { poses.push_back(continuous_pose(p, p.part->position, p.part->matrix, 0, 0)); });
    if (poses.size() > parts.size()) parts.push_back(p);
  }
  if (poses.empty()) return {};
  // The grid offset of the first part, and the lowest bottom.
  const double oi = poses[0].i - std::round(poses[0].i);
  const double oj = poses[0].j - std::round(poses[0].j);
  double lowest = poses[0].level;
  for (const ContinuousPose& c : poses) lowest = std::min(lowest, c.level);
  std::vector<Placed> on_grid;
  std::vector<GridPose> grid;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    ContinuousPose c = poses[k];
    c.i -= oi;
    c.j -= oj;
    c.level -= lowest;
    if (checked(problems, [&] { grid.push_back(snap_pose(parts[k], c)); })) on_grid.push_back(parts[k]);
  }
  if (grid.empty()) return {};
  int min_i = grid[0].i;
  int min_j = grid[0].j;
  int max_i = min_i;
  int max_j = min_j;
  for (std::size_t k = 0; k < on_grid.size(); ++k) {
    const Extent e = footprint_extent(*on_grid[k].shape, grid[k].rot);
    min_i = std::min(min_i, grid[k].i);
    min_j = std::min(min_j, grid[k].j);
    max_i = std::max(max_i, grid[k].i + e.x);
    max_j = std::max(max_j, grid[k].j + e.z);
  }
  const int i0 = at ? (*at)[0] : floor_div(scene_plate.nx - (max_i - min_i), 2);
  const int j0 = at ? (*at)[1] : floor_div(scene_plate.nz - (max_j - min_j), 2);
  std::vector<Brick> out;
  for (std::size_t k = 0; k < on_grid.size(); ++k) {
    GridPose pose = grid[k];
    pose.i += i0 - min_i;
    pose.j += j0 - min_j;
    checked(problems, [&] { out.push_back(make_brick(on_grid[k], pose)); });
  }
  return out;
}

// -- base plate regions --

// More plates, or a wider region, than any cell holds: refused before memory is spent on its grid.
constexpr std::size_t kMaxBasePlates = 64;
constexpr int kMaxRegionCells = 480;  // studs along either side: 20 plates of 24

std::string plate_name(const Placed& p) { return "base plate " + p.part->part; }

// A plate of the region in the grid of its first plate (whose minimum cell is 0,0): its
// minimum cell and extent. InputError when it is not on that grid.
PlatePiece piece_on_grid(const Placed& p, const Vec3& first_position, const Mat3& first_matrix, int first_nx,
                         int first_nz) {
  const LdrawPart& part = *p.part;
  const Mat3 inverse = transpose(first_matrix);
  const Vec3 d{part.position[0] - first_position[0], part.position[1] - first_position[1],
               part.position[2] - first_position[2]};
  const int k = checked_turn(part, part.matrix, plate_name(p));
  const ContinuousPose c = continuous_pose(p, rotate(inverse, d), multiply(inverse, part.matrix), first_nx, first_nz);
  const double ri = std::round(c.i);
  const double rj = std::round(c.j);
  if (!(std::abs(ri) <= kMaxRegionCells && std::abs(rj) <= kMaxRegionCells)) {
    fail(part, plate_name(p) + " lies more than " + std::to_string(kMaxRegionCells) +
                   " studs from the first base plate: the plates of a model lie side by side");
  }
  if (std::abs(c.i - ri) > kGridTolerance || std::abs(c.j - rj) > kGridTolerance) {
    fail(part, plate_name(p) + " is not on the first base plate's stud grid (it is off by " +
                   format_ldu(std::max(std::abs(c.i - ri), std::abs(c.j - rj)) * p.shape->family->pitch_ldu) +
                   " LDU): plates side by side share one grid");
  }
  if (std::abs(c.level) > kGridTolerance) {
    fail(part, plate_name(p) + " is not at the height of the first base plate (" +
                   format_ldu(std::abs(c.level) * p.shape->family->level_ldu) + " LDU from it)");
  }
  const Extent e = footprint_extent(*p.shape, k);
  PlatePiece piece;
  piece.id = part.id;
  piece.line = part.line;
  piece.shape = p.shape;
  piece.i0 = static_cast<int>(ri);
  piece.j0 = static_cast<int>(rj);
  piece.nx = e.x;
  piece.nz = e.z;
  piece.position = part.position;
  piece.matrix = part.matrix;
  return piece;
}

bool pieces_overlap(const PlatePiece& a, const PlatePiece& b) {
  return a.i0 < b.i0 + b.nx && b.i0 < a.i0 + a.nx && a.j0 < b.j0 + b.nz && b.j0 < a.j0 + a.nz;
}

// The region of the base plates, all on the first one's grid and none over another. Problems of
// the plates are thrown at once (with any found before): the bricks are placed by the region.
Plate make_region(const std::vector<const Placed*>& plates, InputProblems& problems) {
  const Placed& first = *plates.front();
  if (plates.size() > kMaxBasePlates) {
    problems.throw_with(plates[kMaxBasePlates]->part->file, plates[kMaxBasePlates]->part->line,
                        "more than " + std::to_string(kMaxBasePlates) + " base plates");
  }
  if (!checked(problems, [&] { checked_turn(*first.part, first.part->matrix, plate_name(first)); })) {
    problems.throw_if_any();
  }
  const std::size_t before = problems.count();
  const Vec3 p0 = first.part->position;
  const Mat3 m0 = first.part->matrix;
  std::vector<PlatePiece> pieces;
  for (const Placed* p : plates) {
    checked(problems, [&] {
      PlatePiece piece = piece_on_grid(*p, p0, m0, first.shape->studs_x, first.shape->studs_z);
      for (const PlatePiece& other : pieces) {
        if (pieces_overlap(piece, other)) {
          fail(*p->part, plate_name(*p) + " overlaps the base plate at line " + std::to_string(other.line));
        }
      }
      pieces.push_back(std::move(piece));
    });
  }
  if (problems.count() > before) problems.throw_if_any();
  int min_i = pieces[0].i0;
  int min_j = pieces[0].j0;
  int max_i = pieces[0].i0 + pieces[0].nx;
  int max_j = pieces[0].j0 + pieces[0].nz;
  for (const PlatePiece& piece : pieces) {
    min_i = std::min(min_i, piece.i0);
    min_j = std::min(min_j, piece.j0);
    max_i = std::max(max_i, piece.i0 + piece.nx);
    max_j = std::max(max_j, piece.j0 + piece.nz);
  }
  Plate plate;
  plate.id = first.part->id;
  plate.line = first.part->line;
  plate.shape = first.shape;
  plate.nx = max_i - min_i;
  plate.nz = max_j - min_j;
  plate.matrix = m0;
  // The centre of the bounding rectangle, in the first plate's frame, then in the file's.
  const StudGridFamily& grid = *first.shape->family;
  const double half = grid.half_pitch_ldu();
  const Vec3 centre{grid.pitch_ldu * min_i + half * plate.nx - half * first.shape->studs_x, 0.0,
                    grid.pitch_ldu * min_j + half * plate.nz - half * first.shape->studs_z};
  const Vec3 turned = rotate(m0, centre);
  for (int k = 0; k < 3; ++k) plate.position[k] = p0[k] + turned[k] + 0.0;
  for (PlatePiece& piece : pieces) {
    piece.i0 -= min_i;
    piece.j0 -= min_j;
  }
  plate.pieces = std::move(pieces);
  return plate;
}

// The plates of a region, a hand-built plate (no pieces) as one plate.
std::vector<PlatePiece> pieces_of(const Plate& plate) {
  if (!plate.pieces.empty()) return plate.pieces;
  PlatePiece piece;
  piece.id = plate.id;
  piece.line = plate.line;
  piece.shape = plate.shape;
  piece.nx = plate.nx;
  piece.nz = plate.nz;
  piece.position = plate.position;
  piece.matrix = plate.matrix;
  return {piece};
}

std::string canonical_of(const PartShape* shape) { return shape != nullptr ? shape->canonical : std::string("?"); }

std::string list_pieces(const std::vector<PlatePiece>& pieces) {
  std::string out;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (k > 0) out += k + 1 == pieces.size() ? " and " : ", ";
    out += canonical_of(pieces[k].shape);
  }
  return out;
}

// A pose carried by a rigid motion: rotation r then translation t.
struct Motion {
  Mat3 r{};
  Vec3 t{};
};

// The motion that lays the goal's plate `from` onto the scene's plate `onto`.
Motion lay_onto(const LdrawPart& from, const PlatePiece& onto) {
  Motion m;
  m.r = multiply(onto.matrix, transpose(from.matrix));
  const Vec3 turned = rotate(m.r, from.position);
  for (int k = 0; k < 3; ++k) m.t[k] = onto.position[k] - turned[k];
  return m;
}

std::vector<LdrawPart> moved(const std::vector<Placed>& parts, const Motion& m) {
  std::vector<LdrawPart> out;
  out.reserve(parts.size());
  for (const Placed& p : parts) {
    LdrawPart part = *p.part;
    const Vec3 turned = rotate(m.r, part.position);
    for (int k = 0; k < 3; ++k) part.position[k] = turned[k] + m.t[k];
    part.matrix = multiply(m.r, part.matrix);
    out.push_back(std::move(part));
  }
  return out;
}

// Every goal plate, laid on the scene's region, must be one of the scene's plates.
void check_goal_plates(const std::vector<Placed>& parts, const Plate& region, InputProblems& problems) {
  const std::vector<PlatePiece> scene_pieces = pieces_of(region);
  for (const Placed& p : parts) {
    if (p.shape->kind != PartKind::kBaseplate) continue;
    checked(problems, [&] {
      PlatePiece piece = piece_on_grid(p, region.position, region.matrix, region.nx, region.nz);
      const bool found = std::any_of(scene_pieces.begin(), scene_pieces.end(), [&](const PlatePiece& s) {
        return canonical_of(s.shape) == p.shape->canonical && s.i0 == piece.i0 && s.j0 == piece.j0 &&
               s.nx == piece.nx && s.nz == piece.nz;
      });
      if (!found) {
        fail(*p.part, "the goal's " + plate_name(p) +
                          " lies on no base plate of the scene (the goal is laid on the "
                          "scene by its first base plate; the scene's plates are " +
                          list_pieces(scene_pieces) + ")");
      }
    });
  }
}

std::string describe_goal_plates(const std::vector<const Placed*>& plates) {
  std::string out = plates.size() == 1 ? "its base plate " : "its base plates ";
  for (std::size_t k = 0; k < plates.size(); ++k) {
    if (k > 0) out += k + 1 == plates.size() ? " and " : ", ";
    out += plates[k]->part->part;
  }
  return out;
}

// A goal must give the search something to do.
void check_something_to_place(const LdrawModel& model, const std::vector<Placed>& parts,
                              const std::vector<const Placed*>& plates, const Layout& layout,
                              const InputProblems& problems) {
  if (!problems.empty() || parts.size() > plates.size()) return;
  if (model.parts.empty()) throw InputError(model.path, 0, "the goal file holds no parts");
  std::string reason = "the goal has nothing to place: ";
  const std::string skipped = std::to_string(layout.skipped.size());
  if (plates.empty()) {
    reason += "--skip-parts left out all " + skipped + " of its parts";
  } else {
    reason += "it holds only " + describe_goal_plates(plates);
    if (!layout.skipped.empty()) reason += " once --skip-parts has left out its " + skipped + " other parts";
  }
  throw InputError(model.path, 0, reason);
}

// A goal with base plates of its own, laid on the scene's region by its first plate: its bricks in
// the region's grid.
std::vector<Brick> bricks_on_goal_plates(const std::vector<Placed>& parts, const Placed& first,
                                         const Plate& scene_plate, std::optional<std::array<int, 2>> at,
                                         InputProblems& problems) {
  // --at would be ignored: say so rather than plan somewhere the user did not ask for.
  if (at) {
    problems.throw_with(first.part->file, first.part->line,
                        "--at " + std::to_string((*at)[0]) + "," + std::to_string((*at)[1]) +
                            " places a goal without a base plate; this goal has one (" + first.part->part +
                            "), which is aligned with the scene's");
  }
  if (!checked(problems, [&] { checked_turn(*first.part, first.part->matrix, plate_name(first)); })) {
    problems.throw_if_any();
  }
  const std::vector<PlatePiece> scene_pieces = pieces_of(scene_plate);
  const auto onto = std::find_if(scene_pieces.begin(), scene_pieces.end(),
                                 [&](const PlatePiece& s) { return canonical_of(s.shape) == first.shape->canonical; });
  if (onto == scene_pieces.end()) {
    problems.throw_with(first.part->file, first.part->line,
                        "the goal's base plate " + first.part->part + " (" + describe_shape(*first.shape) +
                            ") differs from the scene's base plate " + list_pieces(scene_pieces));
  }
  // The goal's parts in the scene's frame, its first plate laid on the scene's plate of that part.
  const std::vector<LdrawPart> in_scene = moved(parts, lay_onto(*first.part, *onto));
  std::vector<Placed> moved_parts;
  moved_parts.reserve(parts.size());
  for (std::size_t k = 0; k < parts.size(); ++k) moved_parts.push_back({&in_scene[k], parts[k].shape, parts[k].name});
  check_goal_plates(moved_parts, scene_plate, problems);
  return bricks_on_plate(moved_parts, scene_plate.position, scene_plate.matrix, scene_plate.nx, scene_plate.nz,
                         problems);
}

}  // namespace

Extent footprint_extent(const PartShape& shape, int rot) {
  return rot % 2 == 0 ? Extent{shape.studs_x, shape.studs_z} : Extent{shape.studs_z, shape.studs_x};
}

bool PlatePiece::has_stud(int i, int j) const {
  if (!covers(i, j)) return false;
  if (shape != nullptr && shape->studless_corners) {
    const bool edge_i = i == i0 || i == i0 + nx - 1;
    const bool edge_j = j == j0 || j == j0 + nz - 1;
    if (edge_i && edge_j) return false;
  }
  return true;
}

bool Plate::has_stud(int i, int j) const {
  if (!on_plate(i, j)) return false;
  if (pieces.empty()) {
    if (shape != nullptr && shape->studless_corners) {
      const bool edge_i = i == 0 || i == nx - 1;
      const bool edge_j = j == 0 || j == nz - 1;
      if (edge_i && edge_j) return false;
    }
    return true;
  }
  for (const PlatePiece& piece : pieces) {
    if (piece.covers(i, j)) return piece.has_stud(i, j);
  }
  return false;
}

Layout make_scene_layout(const LdrawModel& model, const PartCatalogue& catalogue, const LayoutOptions& options) {
  InputProblems problems = model.problems;
  Layout layout;
  layout.path = model.path;
  const std::vector<Placed> parts = resolve_parts(model, catalogue, options.skip, problems, layout.skipped);
  const StudGridFamily* family = one_family(parts, problems);
  const std::vector<const Placed*> plates = base_plates(parts);
  if (plates.empty()) {
    problems.throw_with(model.path, 0, "no base plate (" + list_base_plates(catalogue, family) + ")");
  }
  layout.plate = make_region(plates, problems);
  layout.bricks =
      bricks_on_plate(parts, layout.plate.position, layout.plate.matrix, layout.plate.nx, layout.plate.nz, problems);
  check_bricks(layout, false, problems);
  return layout;
}

Layout make_goal_layout(const LdrawModel& model, const PartCatalogue& catalogue, const Plate& scene_plate,
                        std::optional<std::array<int, 2>> at, const LayoutOptions& options) {
  InputProblems problems = model.problems;
  Layout layout;
  layout.path = model.path;
  layout.plate = scene_plate;
  const std::vector<Placed> parts = resolve_parts(model, catalogue, options.skip, problems, layout.skipped);
  check_goal_family(parts, scene_plate, problems);
  const std::vector<const Placed*> plates = base_plates(parts);
  check_something_to_place(model, parts, plates, layout, problems);
  if (plates.empty()) {
    layout.bricks = bricks_without_plate(parts, scene_plate, at, problems);
    check_on_plate(layout.bricks, scene_plate, at, problems);
    check_bricks(layout, true, problems);
    return layout;
  }
  layout.bricks = bricks_on_goal_plates(parts, *plates.front(), scene_plate, at, problems);
  check_bricks(layout, false, problems);
  return layout;
}

const StudGridFamily* model_family(const LdrawModel& model, const PartCatalogue& catalogue,
                                   const LayoutOptions& options) {
  InputProblems problems;
  std::vector<SkippedPart> skipped;
  return one_family(resolve_parts(model, catalogue, options.skip, problems, skipped), problems);
}

std::vector<LdrawPart> plates_for_goal(const LdrawModel& goal, const PartCatalogue& catalogue) {
  constexpr int kPlateColour = 71;
  std::vector<const LdrawPart*> plates;
  for (const LdrawPart& p : goal.parts) {
    const PartShape* s = catalogue.find(p.part);
    if (s != nullptr && s->kind == PartKind::kBaseplate) plates.push_back(&p);
  }
  std::vector<LdrawPart> out;
  if (plates.size() <= 1) {
    LdrawPart plate;
    plate.part = plates.empty() ? std::string("4268.dat") : catalogue.find(plates[0]->part)->file;
    plate.colour = kPlateColour;
    plate.matrix = kIdentity;
    out.push_back(plate);
    return out;
  }
  const Mat3 inverse = transpose(plates[0]->matrix);
  for (const LdrawPart* p : plates) {
    LdrawPart plate;
    plate.part = catalogue.find(p->part)->file;
    plate.colour = kPlateColour;
    const Vec3 d{p->position[0] - plates[0]->position[0], p->position[1] - plates[0]->position[1],
                 p->position[2] - plates[0]->position[2]};
    plate.position = rotate(inverse, d);
    plate.matrix = multiply(inverse, p->matrix);
    for (double& v : plate.position) v = std::round(v * 1e6) / 1e6 + 0.0;
    for (double& v : plate.matrix) v = std::round(v) + 0.0;  // a quarter turn's entries
    out.push_back(plate);
  }
  return out;
}

std::vector<LdrawPart> region_plates(const Plate& plate) {
  constexpr int kPlateColour = 71;
  std::vector<LdrawPart> out;
  if (plate.pieces.size() <= 1) {
    LdrawPart part;
    part.part = plate.shape != nullptr ? plate.shape->file : std::string("4268.dat");
    part.colour = kPlateColour;
    part.matrix = kIdentity;
    out.push_back(part);
    return out;
  }
  const Mat3 inverse = transpose(plate.matrix);
  for (const PlatePiece& piece : plate.pieces) {
    LdrawPart part;
    part.part = piece.shape->file;
    part.colour = kPlateColour;
    const StudGridFamily& grid = *piece.shape->family;
    const double half = grid.half_pitch_ldu();
    part.position = {grid.pitch_ldu * piece.i0 + half * piece.nx - half * plate.nx + 0.0, 0.0,
                     grid.pitch_ldu * piece.j0 + half * piece.nz - half * plate.nz + 0.0};
    part.matrix = multiply(inverse, piece.matrix);
    for (double& v : part.matrix) v = std::round(v) + 0.0;
    out.push_back(part);
  }
  return out;
}

LdrawPose to_ldraw_pose(const Plate& plate, const PartShape& shape, const GridPose& pose) {
  const Extent ext = footprint_extent(shape, pose.rot);
  const StudGridFamily& grid = *shape.family;
  const double half = grid.half_pitch_ldu();
  const Vec3 local{grid.pitch_ldu * pose.i + half * ext.x - half * plate.nx,
                   -grid.level_ldu * (pose.level + shape.height_levels),
                   grid.pitch_ldu * pose.j + half * ext.z - half * plate.nz};
  const Vec3 turned = rotate(plate.matrix, local);
  LdrawPose out;
  for (int k = 0; k < 3; ++k) out.position[k] = turned[k] + plate.position[k] + 0.0;
  out.matrix = multiply(plate.matrix, quarter_turn_matrix(pose.rot));
  for (double& v : out.matrix) v += 0.0;
  return out;
}

}  // namespace fabplan::studgrid
