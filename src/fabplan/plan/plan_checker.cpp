#include "fabplan/plan/plan_checker.hpp"

// Replays a plan's typed steps on boxes of stud cells. Every part, wherever it stands, takes a
// box of cells (a footprint rectangle times a run of levels), so cell sets are
// kept as boxes and the world as columns: stud cell (x, z) -> the standing parts
// that have cells in it. The rules and their order follow
// shared/tools/validate_plan.py step by step; where that script reports "the
// first" offending part in its dictionary order, this one reports the same part
// (scene parts in file order, then feeder parts in the order they were taken).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace fabplan::plan {
namespace {

constexpr double kMatrixTol = 1e-3;  // matrix entries must be this close to integers
constexpr double kGridTol = 0.05;    // cells and levels must be this close to integers

// A box of cells: x in [x0, x0 + ex), z in [z0, z0 + ez), level in [l0, l0 + h).
struct Box {
  int x0 = 0;
  int z0 = 0;
  int l0 = 0;
  int ex = 0;
  int ez = 0;
  int h = 0;
  [[nodiscard]] int top() const { return l0 + h; }
  friend bool operator==(const Box&, const Box&) = default;
};

// Lexicographic (x, z, level) order, the order of Python tuples.
using Cell = std::tuple<int, int, int>;

[[nodiscard]] Cell min_cell(const Box& b) { return {b.x0, b.z0, b.l0}; }

// Turn by a quarter about the vertical: (x, z) -> (-z, x).
[[nodiscard]] Box quarter_turn(const Box& b) { return Box{-(b.z0 + b.ez - 1), b.x0, b.l0, b.ez, b.ex, b.h}; }

// The checker's own footprint geometry (independent of layout.cpp on purpose).
[[nodiscard]] Box box_of(const studgrid::PartShape& shape, const studgrid::GridPose& pose) {
  const bool odd = (pose.rot % 2) != 0;
  return Box{pose.i,
             pose.j,
             pose.level,
             odd ? shape.studs_z : shape.studs_x,
             odd ? shape.studs_x : shape.studs_z,
             shape.height_levels};
}

[[nodiscard]] std::uint64_t column_key(int x, int z) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32U) |
         static_cast<std::uint64_t>(static_cast<std::uint32_t>(z));
}

// ---- Python-style text, so that messages read like validate_plan.py's ----

[[nodiscard]] std::string py_repr(const std::string& s) {
  const bool has_single = s.find('\'') != std::string::npos;
  const bool has_double = s.find('"') != std::string::npos;
  const char q = (has_single && !has_double) ? '"' : '\'';
  std::string out(1, q);
  for (char c : s) {
    if (c == '\\' || c == q) out += '\\';
    out += c;
  }
  out += q;
  return out;
}

template <typename Range>
[[nodiscard]] std::string py_list(const Range& ids) {
  std::string out = "[";
  bool first = true;
  for (const std::string& s : ids) {
    out += (first ? "" : ", ") + py_repr(s);
    first = false;
  }
  return out + "]";
}

// ---- the world ----

struct PartState {
  std::string id;
  std::string canonical;  // shape identity for goal filling
  int colour = 16;
  int sx = 0;  // studs along local X
  int sz = 0;  // studs along local Z
  int h = 0;   // levels
  bool standing = false;
  Box box;
};

struct Held {
  int grip_part = -1;
  std::vector<int> parts;      // sorted by id
  std::vector<Box> old;        // boxes when picked, same order as parts
  std::optional<Press> press;  // the top tool: the strip it took the part by
  JawAxis axis = JawAxis::kX;  // ... and the axis it runs along there
};

struct Failure {
  int step = 0;
  std::string message;
};

class Replay {
 public:
  Replay(const studgrid::Layout& scene, const studgrid::PartCatalogue& catalogue, const CheckOptions& options)
      : scene_(scene), catalogue_(catalogue), options_(options) {
    const auto& pm = scene.plate.matrix;
    const bool zero = std::all_of(pm.begin(), pm.end(), [](double v) { return v == 0.0; });
    // A plate with no matrix at all (a hand-built layout) stands unturned.
    const std::array<double, 9> m = zero ? std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1} : pm;
    // The inverse of a rotation is its transpose.
    inv_ = {m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]};
  }

  std::optional<Failure> run(const studgrid::Layout& goal, const PlanDocument& plan, CheckResult& result);

 private:
  // -- geometry --
  [[nodiscard]] bool has_stud(int x, int z) const {
    return scene_.plate.has_stud(x, z);  // the plates of the region, each with its studless corners
  }
  [[nodiscard]] bool on_plate_studs(const Box& b) const {
    if (b.l0 != 0) return false;
    for (int x = b.x0; x < b.x0 + b.ex; ++x)
      for (int z = b.z0; z < b.z0 + b.ez; ++z)
        if (has_stud(x, z)) return true;
    return false;
  }
  // validate_plan.py's Grid.cells: an LDraw pose in the scene frame to a box, or
  // the reason it is not one.
  [[nodiscard]] std::optional<Box> pose_box(const PartState& part, const LdrawPartPose& pose, std::string& why) const;

  // -- columns of standing parts --
  void add(int p) {
    const Box& b = parts_[static_cast<std::size_t>(p)].box;
    for (int x = b.x0; x < b.x0 + b.ex; ++x)
      for (int z = b.z0; z < b.z0 + b.ez; ++z) columns_[column_key(x, z)].push_back(p);
    parts_[static_cast<std::size_t>(p)].standing = true;
  }
  void remove(int p) {
    const Box& b = parts_[static_cast<std::size_t>(p)].box;
    for (int x = b.x0; x < b.x0 + b.ex; ++x)
      for (int z = b.z0; z < b.z0 + b.ez; ++z) {
        auto it = columns_.find(column_key(x, z));
        if (it == columns_.end()) continue;
        auto& v = it->second;
        v.erase(std::remove(v.begin(), v.end(), p), v.end());
        if (v.empty()) columns_.erase(it);
      }
    parts_[static_cast<std::size_t>(p)].standing = false;
  }
  [[nodiscard]] const std::vector<int>* column(int x, int z) const {
    const auto it = columns_.find(column_key(x, z));
    return it == columns_.end() ? nullptr : &it->second;
  }
  template <typename Fn>
  void for_each_neighbour(int a, Fn&& fn) const {  // fn(p, p_is_above_a)
    const Box& b = parts_[static_cast<std::size_t>(a)].box;
    for (int x = b.x0; x < b.x0 + b.ex; ++x)
      for (int z = b.z0; z < b.z0 + b.ez; ++z)
        if (const auto* col = column(x, z))
          for (int p : *col) {
            if (p == a) continue;
            const Box& o = parts_[static_cast<std::size_t>(p)].box;
            if (o.l0 == b.top())
              fn(p, true);
            else if (o.top() == b.l0)
              fn(p, false);
          }
  }

  // -- rules --
  // A standing part (not excluded) with a cell above the lowest of `boxes` in a column.
  [[nodiscard]] int part_above(const std::vector<Box>& boxes, const std::vector<char>& excluded) const;
  // The top tool: the strip it presses must lie on the part, along an edge, with a stud over support.
  [[nodiscard]] std::optional<std::string> press_unsupported(const Box& grip, JawAxis axis, Press press,
                                                             int band_studs) const;
  // The top tool holds a part by the strip it took it by: the place presses that strip, as a turn
  // that maps the part's footprint at the pick onto its footprint at the place carries it.
  [[nodiscard]] static std::optional<std::string> strip_moved(const Box& picked_box, JawAxis picked_axis, Press picked,
                                                              const Box& placed_box, JawAxis axis, Press pressed,
                                                              int band_studs);
  // nullopt when free, else the reason; `rank` orders candidate blockers.
  [[nodiscard]] std::optional<std::string> fingers_blocked(const Box& grip, JawAxis axis,
                                                           const std::vector<int>& rank) const;
  // Standing parts (among those `member` says) not connected to the plate, sorted by id.
  [[nodiscard]] std::set<std::string> unsupported(const std::vector<char>& member) const;
  // The same answers for one step, searched from the parts the step changes alone. They hold
  // while every standing part is connected to the plate before the step (all_connected_).
  // A pick: of the `rest` once `lifted` is gone, those cut off (only a neighbour of a lifted part
  // can be: its way to the plate may have passed through the lifted ones).
  [[nodiscard]] std::set<std::string> cut_off_by(const std::vector<int>& lifted, const std::vector<char>& rest) const;
  // A place: of the standing `placed` parts, those connected neither to the plate nor, through
  // the others placed, to a part that stood before (which is connected).
  [[nodiscard]] std::set<std::string> unconnected_placed(const std::vector<int>& placed) const;

  [[nodiscard]] std::vector<int> where_rank() const {
    std::vector<int> r(parts_.size());
    for (std::size_t k = 0; k < r.size(); ++k) r[k] = static_cast<int>(k);
    return r;
  }
  [[nodiscard]] std::vector<char> standing_mask() const {
    std::vector<char> m(parts_.size(), 0);
    for (std::size_t k = 0; k < parts_.size(); ++k) m[k] = parts_[k].standing ? 1 : 0;
    return m;
  }

  int part_index(const std::string& id) const {
    const auto it = index_.find(id);
    return it == index_.end() ? -1 : it->second;
  }

  const studgrid::Layout& scene_;
  const studgrid::PartCatalogue& catalogue_;
  const CheckOptions& options_;
  std::array<double, 9> inv_{};
  std::vector<PartState> parts_;  // in validate_plan.py's `where` order
  std::unordered_map<std::string, int> index_;
  std::unordered_map<std::uint64_t, std::vector<int>> columns_;
  // Every standing part is connected to the plate: true once a support check found none loose
  // (the scene need not be), false again when a part leaves unchecked (a feeder id reused).
  bool all_connected_ = false;
};

std::optional<Box> Replay::pose_box(const PartState& part, const LdrawPartPose& pose, std::string& why) const {
  const auto& pos = pose.position;
  const auto& mat = pose.matrix;
  const auto& pp = scene_.plate.position;
  const double d[3] = {pos[0] - pp[0], pos[1] - pp[1], pos[2] - pp[2]};
  double lp[3];
  for (int r = 0; r < 3; ++r) lp[r] = inv_[3 * r] * d[0] + inv_[3 * r + 1] * d[1] + inv_[3 * r + 2] * d[2];
  double lm[9];
  int rm[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      lm[3 * r + c] = inv_[3 * r] * mat[c] + inv_[3 * r + 1] * mat[3 + c] + inv_[3 * r + 2] * mat[6 + c];
    }
  bool upright = true;
  for (int k = 0; k < 9; ++k) {
    const double rounded = std::nearbyint(lm[k]);
    if (!std::isfinite(lm[k]) || std::abs(rounded) > 1e6 || std::abs(lm[k] - rounded) > kMatrixTol) {
      upright = false;
      break;
    }
    rm[k] = static_cast<int>(rounded);
  }
  if (upright && (rm[4] != 1 || rm[1] != 0 || rm[3] != 0 || rm[5] != 0 || rm[7] != 0)) upright = false;
  int ex = 0;
  int ez = 0;
  if (upright) {
    ex = std::abs(rm[0]) * part.sx + std::abs(rm[2]) * part.sz;  // studs along plate X
    ez = std::abs(rm[6]) * part.sx + std::abs(rm[8]) * part.sz;
    // validate_plan.py has no answer for a flattened footprint (it crashes): not upright.
    if (ex <= 0 || ez <= 0) upright = false;
  }
  if (!upright) {
    why = "not upright on the plate grid";
    return std::nullopt;
  }
  // The plate's family gives the grid (its pitch and level in LDU).
  const studgrid::StudGridFamily& grid = *scene_.plate.shape->family;
  const double half = grid.half_pitch_ldu();
  const double x0 = lp[0] - half * ex + half * scene_.plate.nx;
  const double z0 = lp[2] - half * ez + half * scene_.plate.nz;
  const double bottom = -(lp[1] + grid.level_ldu * part.h) / grid.level_ldu;
  const double vals[3] = {x0 / grid.pitch_ldu, z0 / grid.pitch_ldu, bottom};
  int iv[3];
  for (int k = 0; k < 3; ++k) {
    const double rounded = std::nearbyint(vals[k]);
    if (!std::isfinite(vals[k]) || std::abs(rounded) > 1e8 || std::abs(vals[k] - rounded) > kGridTol) {
      why = "off the stud grid";
      return std::nullopt;
    }
    iv[k] = static_cast<int>(rounded);
  }
  if (iv[2] < 0) {
    why = "below the plate";
    return std::nullopt;
  }
  return Box{iv[0], iv[1], iv[2], ex, ez, part.h};
}

int Replay::part_above(const std::vector<Box>& boxes, const std::vector<char>& excluded) const {
  // (column, lowest level of `boxes` in it), sorted: a few cells, so a vector, not a hash map.
  std::vector<std::pair<std::uint64_t, int>> lowest;
  for (const Box& b : boxes)
    for (int x = b.x0; x < b.x0 + b.ex; ++x)
      for (int z = b.z0; z < b.z0 + b.ez; ++z) lowest.emplace_back(column_key(x, z), b.l0);
  std::sort(lowest.begin(), lowest.end());
  int best = -1;
  for (std::size_t q = 0; q < lowest.size(); ++q) {
    if (q > 0 && lowest[q].first == lowest[q - 1].first) continue;  // the first of a column is its lowest
    const auto [key, low] = lowest[q];
    const auto it = columns_.find(key);
    if (it == columns_.end()) continue;
    for (int p : it->second) {
      if (excluded[static_cast<std::size_t>(p)]) continue;
      if (parts_[static_cast<std::size_t>(p)].box.top() - 1 > low && (best < 0 || p < best)) best = p;
    }
  }
  return best;
}

std::optional<std::string> Replay::fingers_blocked(const Box& g, JawAxis axis, const std::vector<int>& rank) const {
  std::vector<std::pair<int, int>> strip;
  if (axis == JawAxis::kX) {
    for (int z = g.z0; z < g.z0 + g.ez; ++z) {
      strip.emplace_back(g.x0 - 1, z);
      strip.emplace_back(g.x0 + g.ex, z);
    }
  } else {
    for (int x = g.x0; x < g.x0 + g.ex; ++x) {
      strip.emplace_back(x, g.z0 - 1);
      strip.emplace_back(x, g.z0 + g.ez);
    }
  }
  int best = -1;
  for (const auto& [x, z] : strip)
    if (const auto* col = column(x, z))
      for (int p : *col)
        if (parts_[static_cast<std::size_t>(p)].box.top() > g.l0 &&
            (best < 0 || rank[static_cast<std::size_t>(p)] < rank[static_cast<std::size_t>(best)]))
          best = p;
  if (best < 0) return std::nullopt;
  return "finger strip blocked by part " + parts_[static_cast<std::size_t>(best)].id;
}

std::optional<std::string> Replay::strip_moved(const Box& picked_box, JawAxis picked_axis, Press picked,
                                               const Box& placed_box, JawAxis axis, Press pressed, int band_studs) {
  const bool square = picked_box.ex == picked_box.ez;
  const bool kept = picked_box.ex == placed_box.ex;  // not turned a quarter (a square: either)
  const auto flip = [](PressEdge e) { return e == PressEdge::kLow ? PressEdge::kHigh : PressEdge::kLow; };
  const int length = picked_axis == JawAxis::kX ? picked_box.ex : picked_box.ez;
  const int across = picked_axis == JawAxis::kX ? picked_box.ez : picked_box.ex;
  const int reversed = length - std::min(band_studs, length) - picked.offset;
  const auto same = [&](JawAxis a, PressEdge e, int offset) {
    return a == axis && offset == pressed.offset && (across == 1 || e == pressed.edge);
  };
  const JawAxis other = picked_axis == JawAxis::kX ? JawAxis::kZ : JawAxis::kX;
  bool carried = false;
  if (kept || square) {  // no turn, or half a turn
    carried = same(picked_axis, picked.edge, picked.offset) || same(picked_axis, flip(picked.edge), reversed);
  }
  if (!kept || square) {  // a quarter turn either way
    carried = carried || same(other, flip(picked.edge), picked.offset) || same(other, picked.edge, reversed);
  }
  if (carried) return std::nullopt;
  return std::string("the top tool took it by studs along ") + to_string(picked_axis) + " at its " +
         to_string(picked.edge) + " edge from " + std::to_string(picked.offset) +
         " and cannot press another strip (it holds the part by the studs it engaged)";
}

std::optional<std::string> Replay::press_unsupported(const Box& g, JawAxis axis, Press press, int band_studs) const {
  const bool along_x = axis == JawAxis::kX;
  const int length = along_x ? g.ex : g.ez;
  const int studs = std::min(band_studs, length);
  if (press.offset + studs > length) {
    return "the top tool's strip of " + std::to_string(studs) + " studs from " + std::to_string(press.offset) +
           " runs past the part's " + std::to_string(length);
  }
  const int row = (along_x ? g.z0 : g.x0) + (press.edge == PressEdge::kHigh ? (along_x ? g.ez : g.ex) - 1 : 0);
  const int first = (along_x ? g.x0 : g.z0) + press.offset;
  for (int r = first; r < first + studs; ++r) {
    const int x = along_x ? r : row;
    const int z = along_x ? row : r;
    bool supported = g.l0 == 0 && on_plate_studs(Box{x, z, g.l0, 1, 1, g.h});
    if (const auto* col = column(x, z); col && !supported) {
      for (int p : *col) supported = supported || parts_[static_cast<std::size_t>(p)].box.top() == g.l0;
    }
    if (supported) return std::nullopt;
  }
  return "the top tool presses studs along " + std::string(to_string(axis)) + " at the part's " +
         to_string(press.edge) + " edge with nothing under any of them";
}

std::set<std::string> Replay::unsupported(const std::vector<char>& member) const {
  std::vector<char> grounded(parts_.size(), 0);
  std::vector<int> frontier;
  for (std::size_t k = 0; k < parts_.size(); ++k)
    if (member[k] && on_plate_studs(parts_[k].box)) {
      grounded[k] = 1;
      frontier.push_back(static_cast<int>(k));
    }
  while (!frontier.empty()) {
    const int a = frontier.back();
    frontier.pop_back();
    for_each_neighbour(a, [&](int p, bool) {
      const auto u = static_cast<std::size_t>(p);
      if (member[u] && !grounded[u]) {
        grounded[u] = 1;
        frontier.push_back(p);
      }
    });
  }
  std::set<std::string> loose;
  for (std::size_t k = 0; k < parts_.size(); ++k)
    if (member[k] && !grounded[k]) loose.insert(parts_[k].id);
  return loose;
}

std::set<std::string> Replay::cut_off_by(const std::vector<int>& lifted, const std::vector<char>& rest) const {
  enum : char { kUnknown, kSearching, kConnected, kLoose };
  std::vector<char> state(parts_.size(), kUnknown);
  std::vector<int> seeds;
  for (int a : lifted)
    for_each_neighbour(a, [&](int p, bool) {
      if (rest[static_cast<std::size_t>(p)]) seeds.push_back(p);
    });
  std::set<std::string> loose;
  std::vector<int> seen;
  std::vector<int> stack;
  std::vector<int> below;
  for (int seed : seeds) {
    if (state[static_cast<std::size_t>(seed)] != kUnknown) continue;
    // Depth first, downward first: the way to the plate is usually the short one. The search
    // stops at the plate or at a part found connected; a loose seed's whole component is seen.
    seen.assign(1, seed);
    stack.assign(1, seed);
    state[static_cast<std::size_t>(seed)] = kSearching;
    bool connected = false;
    while (!stack.empty() && !connected) {
      const int a = stack.back();
      stack.pop_back();
      if (on_plate_studs(parts_[static_cast<std::size_t>(a)].box)) {
        connected = true;
        break;
      }
      below.clear();
      for_each_neighbour(a, [&](int p, bool above) {
        const auto u = static_cast<std::size_t>(p);
        if (!rest[u]) return;
        connected = connected || state[u] == kConnected;
        if (state[u] != kUnknown) return;
        state[u] = kSearching;
        seen.push_back(p);
        (above ? stack : below).push_back(p);
      });
      stack.insert(stack.end(), below.begin(), below.end());
    }
    for (int p : seen) {
      state[static_cast<std::size_t>(p)] = connected ? kConnected : kLoose;
      if (!connected) loose.insert(parts_[static_cast<std::size_t>(p)].id);
    }
  }
  return loose;
}

std::set<std::string> Replay::unconnected_placed(const std::vector<int>& placed) const {
  std::vector<char> is_placed(parts_.size(), 0);
  for (int a : placed) is_placed[static_cast<std::size_t>(a)] = 1;
  std::vector<char> connected(parts_.size(), 0);
  std::vector<int> frontier;
  for (int a : placed) {
    bool anchored = on_plate_studs(parts_[static_cast<std::size_t>(a)].box);
    for_each_neighbour(a, [&](int p, bool) {
      const auto u = static_cast<std::size_t>(p);
      anchored = anchored || (parts_[u].standing && !is_placed[u]);
    });
    if (anchored) {
      connected[static_cast<std::size_t>(a)] = 1;
      frontier.push_back(a);
    }
  }
  if (placed.size() == 1) frontier.clear();  // a part alone: nothing more to reach
  while (!frontier.empty()) {
    const int a = frontier.back();
    frontier.pop_back();
    for_each_neighbour(a, [&](int p, bool) {
      const auto u = static_cast<std::size_t>(p);
      if (is_placed[u] && !connected[u]) {
        connected[u] = 1;
        frontier.push_back(p);
      }
    });
  }
  std::set<std::string> loose;
  for (int a : placed)
    if (!connected[static_cast<std::size_t>(a)]) loose.insert(parts_[static_cast<std::size_t>(a)].id);
  return loose;
}

std::optional<Failure> Replay::run(const studgrid::Layout& goal, const PlanDocument& plan, CheckResult& result) {
  const auto fail0 = [](std::string m) { return Failure{0, std::move(m)}; };
  // The schema and every field's type are the reader's (plan_reader.hpp); a document built in
  // memory has the schema it was given.
  if (plan.schema != "fabplan.plan/1") return fail0("schema is not fabplan.plan/1");
  if (plan.status != PlanStatus::kSolved)
    return fail0(std::string("status ") + to_string(plan.status) + ": " + plan.reason.value_or("None"));

  // The scene as the replay's start.
  for (const studgrid::Brick& b : scene_.bricks) {
    if (b.shape == nullptr) return fail0("scene part " + b.id + " unknown to this checker");
    if (index_.count(b.id)) return fail0("scene part " + b.id + " appears twice");
    PartState s;
    s.id = b.id;
    s.canonical = b.shape->canonical.empty() ? b.shape->file : b.shape->canonical;
    s.colour = b.colour;
    s.sx = b.shape->studs_x;
    s.sz = b.shape->studs_z;
    s.h = b.shape->height_levels;
    s.box = box_of(*b.shape, b.pose);
    index_.emplace(s.id, static_cast<int>(parts_.size()));
    parts_.push_back(std::move(s));
  }
  {
    std::unordered_map<std::uint64_t, std::vector<int>> seen;  // column -> parts so far
    for (std::size_t k = 0; k < parts_.size(); ++k) {
      const Box& b = parts_[k].box;
      for (int x = b.x0; x < b.x0 + b.ex; ++x)
        for (int z = b.z0; z < b.z0 + b.ez; ++z) {
          auto& col = seen[column_key(x, z)];
          for (int o : col) {
            const Box& ob = parts_[static_cast<std::size_t>(o)].box;
            if (ob.l0 < b.top() && b.l0 < ob.top())
              return fail0("scene parts " + parts_[k].id + " and " + parts_[static_cast<std::size_t>(o)].id +
                           " overlap");
          }
          col.push_back(static_cast<int>(k));
        }
    }
  }
  for (std::size_t k = 0; k < parts_.size(); ++k) add(static_cast<int>(k));
  all_connected_ = unsupported(standing_mask()).empty();

  struct GoalBrick {
    std::string canonical;
    int colour = 16;
    Box box;
  };
  std::vector<GoalBrick> goal_bricks;
  for (const studgrid::Brick& b : goal.bricks) {
    if (b.shape == nullptr) return fail0("goal part " + b.id + " unknown to this checker");
    goal_bricks.push_back(
        {b.shape->canonical.empty() ? b.shape->file : b.shape->canonical, b.colour, box_of(*b.shape, b.pose)});
  }

  std::set<std::string> grippers;
  std::map<std::string, int> top_tools;  // an insert_twist gripper's strip of studs
  for (const PlanManipulator& m : plan.manipulators) {
    if (m.kind == ManipulatorKind::kGripper) grippers.insert(m.name);
    if (m.tool == GripperTool::kInsertTwist) top_tools[m.name] = m.band_studs;
  }
  if (grippers.empty()) return fail0("cell lists no gripper");

  result.steps = static_cast<int>(plan.steps.size());

  std::map<std::string, Held> held;
  std::set<std::string> moved;
  std::map<std::string, int> fed;

  int k = 0;
  for (const PlanStep& st : plan.steps) {
    ++k;  // the step's place in the list, as validate_plan.py counts (not its "index")
    const auto fail = [k](std::string m) { return Failure{k, "step " + std::to_string(k) + ": " + std::move(m)}; };
    std::vector<std::string> g;
    for (const std::string& m : st.manipulators)
      if (grippers.count(m)) g.push_back(m);
    if (g.size() != 1) return fail("expected one gripper among " + py_list(st.manipulators));
    const std::string gripper = g.front();
    const std::string& gpart = st.grip.part;
    const JawAxis axis = st.grip.axis;
    const std::set<std::string> parts(st.parts.begin(), st.parts.end());
    const auto top_tool = top_tools.find(gripper);
    const bool top = top_tool != top_tools.end();
    if (top != st.grip.press.has_value()) {
      return fail(top ? "the top tool's grip names no \"press\" strip" : "\"press\" is for a top tool, not side jaws");
    }

    if (st.action == PlanAction::kPick && st.feeder) {
      ++result.picks;
      const std::string& fname = *st.feeder;
      const PlanFeeder* feeder = nullptr;
      for (const PlanFeeder& f : plan.feeders)
        if (f.name == fname) feeder = &f;  // the last of that name, as a dict would keep
      if (!feeder) return fail("unknown feeder " + py_repr(fname));
      const int taken = ++fed[fname];
      if (feeder->count && taken > *feeder->count) return fail("feeder " + fname + " is empty");
      const std::string pid = fname + "/" + std::to_string(taken);
      if (held.count(gripper)) return fail("gripper " + gripper + " already holds parts");
      if (parts != std::set<std::string>{pid} || gpart != pid)
        return fail("a feeder pick takes part " + pid + ", the plan says " + py_list(parts));
      const studgrid::PartShape* shape = catalogue_.find(feeder->part);
      if (shape == nullptr) return fail("feeder part " + feeder->part + " unknown to this checker");
      if (!shape->canonical.empty() && shape->canonical != shape->file)
        if (const studgrid::PartShape* canon = catalogue_.find(shape->canonical)) shape = canon;
      int p = part_index(pid);
      if (p < 0) {
        p = static_cast<int>(parts_.size());
        parts_.emplace_back();
        index_.emplace(pid, p);
      } else if (parts_[static_cast<std::size_t>(p)].standing) {
        remove(p);
        all_connected_ = false;  // what stood on it was not checked
      }
      PartState& s = parts_[static_cast<std::size_t>(p)];
      s.id = pid;
      s.canonical = shape->canonical.empty() ? shape->file : shape->canonical;
      s.colour = feeder->colour;
      s.sx = shape->studs_x;
      s.sz = shape->studs_z;
      s.h = shape->height_levels;
      s.standing = false;
      // A fresh part in the jaws, in its own frame: only its shape matters.
      held[gripper] = Held{p, {p}, {Box{0, 0, 0, s.sx, s.sz, s.h}}, st.grip.press, axis};
      moved.insert(pid);
    } else if (st.action == PlanAction::kPick) {
      ++result.picks;
      if (held.count(gripper)) return fail("gripper " + gripper + " already holds parts");
      const int gp = part_index(gpart);
      if (gp < 0 || !parts_[static_cast<std::size_t>(gp)].standing)
        return fail("grip part " + gpart + " is not standing");
      // What comes up: the component of the gripped part once its lower connections are cut.
      std::vector<char> in_comp(parts_.size(), 0);
      std::vector<int> comp{gp};
      in_comp[static_cast<std::size_t>(gp)] = 1;
      for (std::size_t q = 0; q < comp.size(); ++q) {
        const int a = comp[q];
        for_each_neighbour(a, [&](int p, bool above) {
          const auto u = static_cast<std::size_t>(p);
          if (in_comp[u] || !parts_[u].standing) return;
          if (above || a != gp) {
            in_comp[u] = 1;
            comp.push_back(p);
          }
        });
      }
      std::set<std::string> comp_ids;
      for (int a : comp) comp_ids.insert(parts_[static_cast<std::size_t>(a)].id);
      for (const std::string& id : comp_ids) {  // in id order
        const int a = part_index(id);
        if (a != gp && on_plate_studs(parts_[static_cast<std::size_t>(a)].box))
          return fail("lifting " + gpart + " would tear part " + id + " off the base plate");
      }
      if (parts != comp_ids) return fail("pick lifts " + py_list(comp_ids) + " but the plan says " + py_list(parts));
      if (options_.single_grasp && comp.size() != 1)
        return fail("single grasp, but " + std::to_string(comp.size()) + " parts come up");
      std::vector<Box> lifted;
      lifted.reserve(comp.size());
      for (int a : comp) lifted.push_back(parts_[static_cast<std::size_t>(a)].box);
      if (const int blk = part_above(lifted, in_comp); blk >= 0)
        return fail("part " + parts_[static_cast<std::size_t>(blk)].id + " lies above the lifted parts");
      if (top && comp.size() != 1)
        return fail("the top tool twists one part off, but " + py_list(comp_ids) + " come up");
      if (auto why = top ? std::nullopt : fingers_blocked(parts_[static_cast<std::size_t>(gp)].box, axis, where_rank()))
        return fail("pick " + gpart + ": " + *why);
      std::vector<char> rest = standing_mask();
      for (int a : comp) rest[static_cast<std::size_t>(a)] = 0;
      if (auto loose = all_connected_ ? cut_off_by(comp, rest) : unsupported(rest); !loose.empty())
        return fail("parts " + py_list(loose) + " lose their connection to the plate");
      all_connected_ = true;
      Held h;
      h.grip_part = gp;
      h.press = st.grip.press;
      h.axis = axis;
      for (const std::string& id : comp_ids) {
        const int a = part_index(id);
        h.parts.push_back(a);
        h.old.push_back(parts_[static_cast<std::size_t>(a)].box);
        remove(a);
        moved.insert(id);
      }
      held[gripper] = std::move(h);
    } else {  // a place
      ++result.places;
      const auto hit = held.find(gripper);
      if (hit == held.end()) return fail("gripper " + gripper + " holds nothing");
      const Held& h = hit->second;
      std::set<std::string> comp_ids;
      for (int a : h.parts) comp_ids.insert(parts_[static_cast<std::size_t>(a)].id);
      if (parts != comp_ids) return fail("place of " + py_list(parts) + " but the gripper holds " + py_list(comp_ids));
      const std::string& hpart = parts_[static_cast<std::size_t>(h.grip_part)].id;
      if (gpart != hpart) return fail("grip part " + gpart + " differs from the picked " + hpart);
      std::vector<Box> fresh;
      for (int a : h.parts) {  // sorted by id
        const PartState& s = parts_[static_cast<std::size_t>(a)];
        const auto pose = st.poses.find(s.id);
        if (pose == st.poses.end()) return fail("no pose for part " + s.id);
        std::string why;
        const auto box = pose_box(s, pose->second, why);
        if (!box) return fail("part " + s.id + ": bad pose (" + why + ")");
        fresh.push_back(*box);
      }
      // Rigid: relative offsets kept up to a quarter turn about the vertical.
      Cell an = min_cell(fresh.front());
      for (const Box& b : fresh) an = std::min(an, min_cell(b));
      bool rigid = false;
      std::vector<Box> turned = h.old;
      for (int turn = 0; turn < 4 && !rigid; ++turn) {
        if (turn > 0)
          for (Box& b : turned) b = quarter_turn(b);
        Cell ao = min_cell(turned.front());
        for (const Box& b : turned) ao = std::min(ao, min_cell(b));
        const int dx = std::get<0>(an) - std::get<0>(ao);
        const int dz = std::get<1>(an) - std::get<1>(ao);
        const int dl = std::get<2>(an) - std::get<2>(ao);
        rigid = true;
        for (std::size_t q = 0; q < turned.size() && rigid; ++q) {
          Box moved_box = turned[q];
          moved_box.x0 += dx;
          moved_box.z0 += dz;
          moved_box.l0 += dl;
          rigid = moved_box == fresh[q];
        }
      }
      if (!rigid) return fail("placed parts are not a rigid move of what was picked");
      int collide = -1;
      for (const Box& b : fresh)
        for (int x = b.x0; x < b.x0 + b.ex; ++x)
          for (int z = b.z0; z < b.z0 + b.ez; ++z)
            if (const auto* col = column(x, z))
              for (int p : *col) {
                const Box& o = parts_[static_cast<std::size_t>(p)].box;
                if (o.l0 < b.top() && b.l0 < o.top() && (collide < 0 || p < collide)) collide = p;
              }
      if (collide >= 0) return fail("placed parts collide with part " + parts_[static_cast<std::size_t>(collide)].id);
      const std::vector<char> none(parts_.size(), 0);
      if (const int blk = part_above(fresh, none); blk >= 0)
        return fail("part " + parts_[static_cast<std::size_t>(blk)].id + " lies above the placed parts (no way down)");
      if (top) {
        const auto at = std::find(h.parts.begin(), h.parts.end(), h.grip_part) - h.parts.begin();
        const Box& placed = fresh[static_cast<std::size_t>(at)];
        const Box& picked = h.old[static_cast<std::size_t>(at)];
        if (auto why = strip_moved(picked, h.axis, *h.press, placed, axis, *st.grip.press, top_tool->second))
          return fail("place " + hpart + ": " + *why);
        if (auto why = press_unsupported(placed, axis, *st.grip.press, top_tool->second))
          return fail("place " + hpart + ": " + *why);
      }
      // `after`: the standing parts in order, then the placed ones.
      std::vector<int> rank = where_rank();
      const int base = static_cast<int>(parts_.size());
      Box grip_box;
      for (std::size_t q = 0; q < h.parts.size(); ++q) {
        const int a = h.parts[q];
        rank[static_cast<std::size_t>(a)] = base + static_cast<int>(q);
        parts_[static_cast<std::size_t>(a)].box = fresh[q];
        add(a);
        if (a == h.grip_part) grip_box = fresh[q];
      }
      if (auto why = top ? std::nullopt : fingers_blocked(grip_box, axis, rank)) {
        return fail("place " + hpart + ": " + *why);
      }
      if (auto loose = all_connected_ ? unconnected_placed(h.parts) : unsupported(standing_mask()); !loose.empty())
        return fail("parts " + py_list(loose) + " stand unconnected to the plate");
      all_connected_ = true;
      held.erase(hit);
    }
  }

  if (!held.empty()) return fail0("the plan ends with parts still held");
  std::map<std::tuple<int, int, int, int, int, int>, int> by_box;
  for (std::size_t q = 0; q < parts_.size(); ++q)
    if (parts_[q].standing) {
      const Box& b = parts_[q].box;
      by_box.emplace(std::make_tuple(b.x0, b.z0, b.l0, b.ex, b.ez, b.h), static_cast<int>(q));
    }
  for (const GoalBrick& gb : goal_bricks) {
    const Box& b = gb.box;
    const auto it = by_box.find(std::make_tuple(b.x0, b.z0, b.l0, b.ex, b.ez, b.h));
    if (it == by_box.end()) {
      // sorted(cells)[:2], as the Python prints them
      std::vector<Cell> first;
      for (int x = b.x0; x < b.x0 + b.ex && first.size() < 2; ++x)
        for (int z = b.z0; z < b.z0 + b.ez && first.size() < 2; ++z)
          for (int l = b.l0; l < b.top() && first.size() < 2; ++l) first.emplace_back(x, z, l);
      std::string cells = "[";
      for (std::size_t q = 0; q < first.size(); ++q) {
        const auto& [x, z, l] = first[q];
        cells += (q ? ", (" : "(") + std::to_string(x) + ", " + std::to_string(z) + ", " + std::to_string(l) + ")";
      }
      cells += "]";
      return fail0("goal brick " + gb.canonical + " colour " + std::to_string(gb.colour) + " at cells " + cells +
                   "... is not filled");
    }
    const PartState& s = parts_[static_cast<std::size_t>(it->second)];
    if (s.canonical != gb.canonical || s.colour != gb.colour)
      return fail0("goal brick " + gb.canonical + "/" + std::to_string(gb.colour) + " is filled by part " + s.id +
                   " = (" + py_repr(s.canonical) + ", " + std::to_string(s.colour) + ")");
  }
  result.moved = static_cast<int>(moved.size());
  return std::nullopt;
}

}  // namespace

CheckResult check_plan(const studgrid::Layout& goal, const studgrid::Layout& scene, const PlanDocument& plan,
                       const studgrid::PartCatalogue& catalogue, const CheckOptions& options) {
  CheckResult result;
  Replay replay(scene, catalogue, options);
  if (auto failure = replay.run(goal, plan, result)) {
    result.valid = false;
    result.step = failure->step;
    result.message = std::move(failure->message);
    return result;
  }
  result.valid = true;
  result.step = 0;
  std::ostringstream out;
  out << "VALID steps=" << result.steps << " picks=" << result.picks << " places=" << result.places
      << " moved=" << result.moved;
  result.message = out.str();
  return result;
}

void require_valid_plan_to_write(const studgrid::Layout& goal, const studgrid::Layout& scene, const PlanDocument& plan,
                                 const studgrid::PartCatalogue& catalogue, const std::string& file,
                                 const CheckOptions& options) {
  const CheckResult check = check_plan(goal, scene, plan, catalogue, options);
  if (!check.valid) {
    throw std::logic_error(
        file + ": the plan to write breaks a rule of the plan format, so it is not written: " + check.message);
  }
}

}  // namespace fabplan::plan
