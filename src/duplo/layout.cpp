#include "duplo/layout.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>

#include "core/input_error.hpp"
#include "duplo/ldraw_pose_math.hpp"
#include "duplo/occupancy.hpp"

namespace fabplan::duplo {
namespace {

constexpr double kPitch = 40.0;          // LDU per stud cell
constexpr double kLevel = 24.0;          // LDU per level
constexpr double kGridTolerance = 0.05;  // in cells / levels
// Cells or levels from the plate's origin beyond which no part can be on its grid (and its index
// would not fit an int): refused before rounding.
constexpr double kMaxGridOffset = 1e6;
constexpr double kMatrixTolerance = 1e-3;

using pose_math::determinant;
using pose_math::Mat3;
using pose_math::multiply;
using pose_math::transpose;
using pose_math::Vec3;

Vec3 apply(const Mat3& m, const Vec3& p) { return pose_math::transform(m, p); }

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
};

std::vector<Placed> resolve_parts(const LdrawModel& model, const PartCatalogue& catalogue) {
  std::vector<Placed> out;
  out.reserve(model.parts.size());
  for (const LdrawPart& part : model.parts) {
    const PartShape* shape = catalogue.find(part.part);
    if (shape == nullptr) fail(part, "unknown part " + part.part + " (not in the DUPLO part catalogue)");
    out.push_back({&part, shape});
  }
  return out;
}

std::string list_base_plates(const PartCatalogue& catalogue) {
  std::vector<std::string> names;
  for (const PartShape& shape : catalogue.shapes()) {
    if (shape.kind == PartKind::kBaseplate && shape.canonical == shape.file) names.push_back(shape.file);
  }
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) out += k + 1 == names.size() ? " or " : ", ";
    out += names[k];
  }
  return out;
}

// The single base plate among the parts, or nullptr when there is none (InputError for two).
const Placed* find_base_plate(const std::vector<Placed>& parts) {
  const Placed* plate = nullptr;
  for (const Placed& p : parts) {
    if (p.shape->kind != PartKind::kBaseplate) continue;
    if (plate != nullptr) {
      fail(*p.part, "second base plate " + p.part->part + " (the first is at line " +
                        std::to_string(plate->part->line) + "): a model has exactly one base plate");
    }
    plate = &p;
  }
  return plate;
}

Plate make_plate(const Placed& placed) {
  const LdrawPart& part = *placed.part;
  checked_turn(part, part.matrix, "base plate " + part.part);
  Plate plate;
  plate.id = part.id;
  plate.line = part.line;
  plate.shape = placed.shape;
  plate.nx = placed.shape->studs_x;
  plate.nz = placed.shape->studs_z;
  plate.position = part.position;
  plate.matrix = part.matrix;
  return plate;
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
  out.i = (position[0] - 20.0 * ext.x + 20.0 * nx) / kPitch;
  out.j = (position[2] - 20.0 * ext.z + 20.0 * nz) / kPitch;
  out.level = -position[1] / kLevel - shape.height_levels;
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
  GridPose pose;
  pose.i = snap_to_grid(part, c.i, kPitch, "X", "a stud position");
  pose.j = snap_to_grid(part, c.j, kPitch, "Z", "a stud position");
  pose.level = snap_to_grid(part, c.level, kLevel, "Y", "a level");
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
  brick.colour = placed.part->colour;
  brick.pose = pose;
  return brick;
}

// Converts every non-plate part into the frame of a plate pose (position, matrix).
std::vector<Brick> bricks_on_plate(const std::vector<Placed>& parts, const Vec3& plate_position,
                                   const Mat3& plate_matrix, int nx, int nz) {
  const Mat3 inverse = transpose(plate_matrix);  // a quarter turn: orthogonal
  std::vector<Brick> out;
  for (const Placed& p : parts) {
    if (p.shape->kind == PartKind::kBaseplate) continue;
    const Vec3 d{p.part->position[0] - plate_position[0], p.part->position[1] - plate_position[1],
                 p.part->position[2] - plate_position[2]};
    const Vec3 local = apply(inverse, d);
    const Mat3 local_matrix = multiply(inverse, p.part->matrix);
    out.push_back(make_brick(p, snap_pose(p, continuous_pose(p, local, local_matrix, nx, nz))));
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

CellOwners check_overlaps(const std::vector<Brick>& bricks) {
  CellOwners owner;
  for (std::size_t n = 0; n < bricks.size(); ++n) {
    const Brick& b = bricks[n];
    const Box box = footprint(b);
    for (int level = b.pose.level; level < b.pose.level + b.shape->height_levels; ++level) {
      for (int i = box.i0; i < box.i1; ++i) {
        for (int j = box.j0; j < box.j1; ++j) {
          auto [it, inserted] = owner.try_emplace(cell_key(i, j, level), n);
          if (!inserted) {
            const Brick& other = bricks[it->second];
            throw InputError(b.file, b.line,
                             "part " + b.shape->file + " overlaps part at line " + std::to_string(other.line) +
                                 " (cell " + std::to_string(i) + "," + std::to_string(j) + " level " +
                                 std::to_string(level) + ")");
          }
        }
      }
    }
  }
  return owner;
}

// Every brick must reach the plate through connections. With ground_level_zero, any
// brick on level 0 stands on the plate (a goal without a plate of its own).
void check_support(const Layout& layout, const CellOwners& owner, bool ground_level_zero) {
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
      throw InputError(
          bricks[k].file, bricks[k].line,
          "part " + bricks[k].shape->file + " floats: it is not connected to the base plate through other parts");
    }
  }
}

// A goal without a plate of its own stands on the scene's: each of its bottom parts over at least
// one stud of it. Else that part could never go in, and the search would only say that no order works.
void check_on_plate(const std::vector<Brick>& bricks, const Plate& plate, std::optional<std::array<int, 2>> at) {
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
    throw InputError(b.file, b.line,
                     "part " + b.shape->file + " stands on no stud of the scene's " + std::to_string(plate.nx) + "x" +
                         std::to_string(plate.nz) + " plate with the goal " + placed + " (its cells " +
                         std::to_string(box.i0) + ".." + std::to_string(box.i1 - 1) + ", " + std::to_string(box.j0) +
                         ".." + std::to_string(box.j1 - 1) + "; the plate's are 0.." + std::to_string(plate.nx - 1) +
                         ", 0.." + std::to_string(plate.nz - 1) + ")");
  }
}

int floor_div(int a, int b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0)) ? 1 : 0); }

// A goal without a plate: one shared stud grid, lowest part on level 0, centred or at `at`.
std::vector<Brick> bricks_without_plate(const std::vector<Placed>& parts, const Plate& scene_plate,
                                        std::optional<std::array<int, 2>> at) {
  std::vector<ContinuousPose> poses;
  poses.reserve(parts.size());
  for (const Placed& p : parts) poses.push_back(continuous_pose(p, p.part->position, p.part->matrix, 0, 0));
  if (poses.empty()) return {};
  // The grid offset of the first part, and the lowest bottom.
  const double oi = poses[0].i - std::round(poses[0].i);
  const double oj = poses[0].j - std::round(poses[0].j);
  double lowest = poses[0].level;
  for (const ContinuousPose& c : poses) lowest = std::min(lowest, c.level);
  std::vector<GridPose> grid;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    ContinuousPose c = poses[k];
    c.i -= oi;
    c.j -= oj;
    c.level -= lowest;
    grid.push_back(snap_pose(parts[k], c));
  }
  int min_i = grid[0].i;
  int min_j = grid[0].j;
  int max_i = min_i;
  int max_j = min_j;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Extent e = footprint_extent(*parts[k].shape, grid[k].rot);
    min_i = std::min(min_i, grid[k].i);
    min_j = std::min(min_j, grid[k].j);
    max_i = std::max(max_i, grid[k].i + e.x);
    max_j = std::max(max_j, grid[k].j + e.z);
  }
  const int i0 = at ? (*at)[0] : floor_div(scene_plate.nx - (max_i - min_i), 2);
  const int j0 = at ? (*at)[1] : floor_div(scene_plate.nz - (max_j - min_j), 2);
  std::vector<Brick> out;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    GridPose pose = grid[k];
    pose.i += i0 - min_i;
    pose.j += j0 - min_j;
    out.push_back(make_brick(parts[k], pose));
  }
  return out;
}

}  // namespace

Extent footprint_extent(const PartShape& shape, int rot) {
  return rot % 2 == 0 ? Extent{shape.studs_x, shape.studs_z} : Extent{shape.studs_z, shape.studs_x};
}

bool Plate::has_stud(int i, int j) const {
  if (!on_plate(i, j)) return false;
  if (shape != nullptr && shape->studless_corners) {
    const bool edge_i = i == 0 || i == nx - 1;
    const bool edge_j = j == 0 || j == nz - 1;
    if (edge_i && edge_j) return false;
  }
  return true;
}

Layout make_scene_layout(const LdrawModel& model, const PartCatalogue& catalogue) {
  const std::vector<Placed> parts = resolve_parts(model, catalogue);
  const Placed* plate_part = find_base_plate(parts);
  if (plate_part == nullptr) throw InputError(model.path, 0, "no base plate (" + list_base_plates(catalogue) + ")");
  Layout layout;
  layout.path = model.path;
  layout.plate = make_plate(*plate_part);
  layout.bricks = bricks_on_plate(parts, layout.plate.position, layout.plate.matrix, layout.plate.nx, layout.plate.nz);
  check_support(layout, check_overlaps(layout.bricks), false);
  return layout;
}

Layout make_goal_layout(const LdrawModel& model, const PartCatalogue& catalogue, const Plate& scene_plate,
                        std::optional<std::array<int, 2>> at) {
  const std::vector<Placed> parts = resolve_parts(model, catalogue);
  const Placed* plate_part = find_base_plate(parts);
  Layout layout;
  layout.path = model.path;
  layout.plate = scene_plate;
  if (plate_part != nullptr) {
    // --at would be ignored: say so rather than plan somewhere the user did not ask for.
    if (at) {
      fail(*plate_part->part, "--at " + std::to_string((*at)[0]) + "," + std::to_string((*at)[1]) +
                                  " places a goal without a base plate; this goal has one (" + plate_part->part->part +
                                  "), which is aligned with the scene's");
    }
    const Plate goal_plate = make_plate(*plate_part);
    const std::string scene_file = scene_plate.shape != nullptr ? scene_plate.shape->canonical : std::string("?");
    if (goal_plate.shape->canonical != scene_file) {
      fail(*plate_part->part, "the goal's base plate " + plate_part->part->part + " (" +
                                  describe_shape(*goal_plate.shape) + ") differs from the scene's base plate " +
                                  scene_file);
    }
    layout.bricks = bricks_on_plate(parts, goal_plate.position, goal_plate.matrix, goal_plate.nx, goal_plate.nz);
  } else {
    layout.bricks = bricks_without_plate(parts, scene_plate, at);
    check_on_plate(layout.bricks, scene_plate, at);
  }
  check_support(layout, check_overlaps(layout.bricks), plate_part == nullptr);
  return layout;
}

LdrawPose to_ldraw_pose(const Plate& plate, const PartShape& shape, const GridPose& pose) {
  const Extent ext = footprint_extent(shape, pose.rot);
  const Vec3 local{kPitch * pose.i + 20.0 * ext.x - 20.0 * plate.nx, -kLevel * (pose.level + shape.height_levels),
                   kPitch * pose.j + 20.0 * ext.z - 20.0 * plate.nz};
  const Vec3 turned = apply(plate.matrix, local);
  LdrawPose out;
  for (int k = 0; k < 3; ++k) out.position[k] = turned[k] + plate.position[k] + 0.0;
  out.matrix = multiply(plate.matrix, quarter_turn_matrix(pose.rot));
  for (double& v : out.matrix) v += 0.0;
  return out;
}

}  // namespace fabplan::duplo
