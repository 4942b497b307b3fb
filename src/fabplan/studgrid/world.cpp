#include "fabplan/studgrid/world.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <string>

namespace fabplan::studgrid {

StudGridWorld::StudGridWorld(const StudGridParts& parts, const AttributeTable& table,
                             const StudGridAttributeTypes& types, const Situation& goal)
    : parts_(&parts), table_(&table), types_(types), grid_(parts.plate.nx, parts.plate.nz) {
  for (AttributeId id : goal.ids()) {
    if (goal_flags_.size() <= id) goal_flags_.resize(id + 1, 0);
    goal_flags_[id] = 1;
  }
}

namespace {

// The largest difference between two situations worth applying piece by piece.
constexpr std::size_t kMaxDifference = 48;

void erase_one(std::vector<AttributeId>& list, AttributeId id) {
  const auto it = std::find(list.begin(), list.end(), id);
  if (it != list.end()) {
    *it = list.back();
    list.pop_back();
  }
}

void erase_part(std::vector<PartIndex>& list, PartIndex p) {
  const auto it = std::find(list.begin(), list.end(), p);
  if (it != list.end()) {
    *it = list.back();
    list.pop_back();
  }
}

}  // namespace

void StudGridWorld::load(const Situation& situation) {
  ++generation_;
  situation_hash_ = situation.hash();
  if (loaded_ids_.empty() || !load_difference(situation)) load_full(situation);
  copy_ids(situation.ids(), loaded_ids_);
  if (check_incremental) verify_against_full(situation);
}

void StudGridWorld::reset_part(PartIndex p) {
  state_[p] = PartState::kAbsent;
  holder_[p] = kNoManipulator;
  parent_[p] = -1;
}

void StudGridWorld::load_full(const Situation& situation) {
  const std::size_t n = parts_->parts.size();
  for (std::size_t p = 0; p < in_grid_.size(); ++p) {
    if (in_grid_[p]) grid_.remove(grid_box_[p]);
  }
  state_.assign(n, PartState::kAbsent);
  pose_.assign(n, GridPose{});
  box_.assign(n, Box{});
  grid_box_.assign(n, Box{});
  in_grid_.assign(n, 0);
  holder_.assign(n, kNoManipulator);
  grip_axis_.assign(n, 0);
  grasp_attr_.assign(n, AttributeTable::kMissing);
  built_.assign(n, 0);
  down_grounded_.assign(n, 0);
  parent_.assign(n, -1);
  children_.resize(n);
  for (auto& c : children_) c.clear();
  by_upper_.lists.resize(n);
  by_lower_.lists.resize(n);
  for (auto& l : by_upper_.lists) l.clear();
  for (auto& l : by_lower_.lists) l.clear();
  invalid_flag_.assign(n, 0);
  held_.clear();
  for (auto& bucket : by_top_) bucket.clear();

  for (AttributeId id : situation.ids()) {
    const AttributeKey& k = table_->key(id);
    if (k.type == types_.placement) {
      by_upper_.lists[static_cast<std::size_t>(k.part_a)].push_back(id);
      by_lower_.lists[static_cast<std::size_t>(k.part_b)].push_back(id);
    } else if (k.type == types_.grasp) {
      holder_[k.part_a] = static_cast<ManipulatorId>(k.data[0]);
      grip_axis_[k.part_a] = k.data[1];
      grasp_attr_[k.part_a] = id;
      held_.push_back(k.part_a);
    }
  }

  // Poses: breadth first from the plate (its top face is level 0), then from
  // each gripped part over what came up with it.
  state_[kPlatePart] = PartState::kStanding;
  queue_.assign(1, kPlatePart);
  for (PartIndex h : held_) state_[h] = PartState::kHeld;  // not reached from the plate
  spread(0);
  for (PartIndex h : held_) {
    const std::size_t first = queue_.size();
    make_root(h);
    spread(first);
  }
  for (std::size_t p = 1; p < n; ++p) {
    if (state_[p] == PartState::kStanding) place_in_grid(static_cast<PartIndex>(p));
  }
  // Flags in order of top level: a part's supports end lower than it does.
  worklist_.clear();
  for (const auto& bucket : by_top_) worklist_.insert(worklist_.end(), bucket.begin(), bucket.end());
  settle_flags();
  rebuild_carried();
}

bool StudGridWorld::load_difference(const Situation& situation) {
  if (!id_difference(loaded_ids_, situation.ids(), kMaxDifference, removed_, added_)) return false;

  invalid_.clear();
  worklist_.clear();
  auto invalidate_one = [&](PartIndex p) {
    if (p == kPlatePart || invalid_flag_[p]) return;
    invalid_flag_[p] = 1;
    invalid_.push_back(p);
  };
  for (AttributeId id : removed_) {
    const AttributeKey& k = table_->key(id);
    if (k.type == types_.placement) {
      erase_one(by_upper_.lists[static_cast<std::size_t>(k.part_a)], id);
      erase_one(by_lower_.lists[static_cast<std::size_t>(k.part_b)], id);
      if (parent_[k.part_a] == k.part_b) invalidate_subtree(k.part_a);
      if (parent_[k.part_b] == k.part_a) invalidate_subtree(k.part_b);
      worklist_.push_back(k.part_a);
    } else if (k.type == types_.grasp) {
      const PartIndex h = k.part_a;
      erase_part(held_, h);
      grasp_attr_[h] = AttributeTable::kMissing;
      grip_axis_[h] = 0;
      invalidate_subtree(h);
    }
  }
  for (AttributeId id : added_) {
    const AttributeKey& k = table_->key(id);
    if (k.type == types_.placement) {
      by_upper_.lists[static_cast<std::size_t>(k.part_a)].push_back(id);
      by_lower_.lists[static_cast<std::size_t>(k.part_b)].push_back(id);
      if (state_[k.part_a] == PartState::kAbsent) invalidate_one(k.part_a);
      if (state_[k.part_b] == PartState::kAbsent) invalidate_one(k.part_b);
      worklist_.push_back(k.part_a);
    } else if (k.type == types_.grasp) {
      const PartIndex h = k.part_a;
      held_.push_back(h);
      holder_[h] = static_cast<ManipulatorId>(k.data[0]);
      grip_axis_[h] = k.data[1];
      grasp_attr_[h] = id;
      if (state_[h] == PartState::kAbsent) invalidate_one(h);
      invalidate_subtree(h);
    }
  }

  // Take the invalid parts off their parents and re-attach them from the
  // parts that kept their poses, or from the gripped parts.
  old_state_.resize(invalid_.size());
  old_pose_.resize(invalid_.size());
  for (std::size_t k = 0; k < invalid_.size(); ++k) {
    const PartIndex p = invalid_[k];
    old_state_[k] = state_[p];
    old_pose_[k] = pose_[p];
    if (parent_[p] > kPlatePart && !invalid_flag_[parent_[p]])
      erase_part(children_[static_cast<std::size_t>(parent_[p])], p);
    children_[static_cast<std::size_t>(p)].clear();
    reset_part(p);
  }
  queue_.clear();
  for (PartIndex h : held_) {
    if (invalid_flag_[h]) make_root(h);
  }
  for (PartIndex p : invalid_) {
    if (!invalid_flag_[p]) continue;          // reached already
    for (AttributeId id : by_upper_.of(p)) {  // a support that kept its pose
      const AttributeKey& k = table_->key(id);
      if (invalid_flag_[k.part_b] || state_[k.part_b] == PartState::kAbsent) continue;
      const GridPose& lp = pose_[k.part_b];
      const int top = k.part_b == kPlatePart ? 0 : lp.level + parts_->parts[k.part_b].shape->height_levels;
      attach(p, k.part_b, GridPose{lp.i + k.data[0], lp.j + k.data[1], top, k.data[2]});
      break;
    }
    if (!invalid_flag_[p]) continue;
    for (AttributeId id : by_lower_.of(p)) {  // or something it hangs from
      const AttributeKey& k = table_->key(id);
      if (invalid_flag_[k.part_a] || state_[k.part_a] == PartState::kAbsent) continue;
      const GridPose& up = pose_[k.part_a];
      const int height = parts_->parts[p].shape->height_levels;
      attach(p, k.part_a, GridPose{up.i - k.data[0], up.j - k.data[1], up.level - height, k.data[3]});
      break;
    }
  }
  spread(0);

  for (std::size_t k = 0; k < invalid_.size(); ++k) {
    const PartIndex p = invalid_[k];
    invalid_flag_[p] = 0;
    if (state_[p] != old_state_[k] || pose_[p] != old_pose_[k]) place_in_grid(p);
    worklist_.push_back(p);
  }
  sort_by_top(worklist_);
  worklist_.erase(std::unique(worklist_.begin(), worklist_.end()), worklist_.end());
  settle_flags();
  rebuild_carried();
  return true;
}

void StudGridWorld::invalidate_subtree(PartIndex root) {
  if (root == kPlatePart || invalid_flag_[root]) return;
  const std::size_t first = invalid_.size();
  invalid_flag_[root] = 1;
  invalid_.push_back(root);
  for (std::size_t q = first; q < invalid_.size(); ++q) {
    for (PartIndex c : children_[static_cast<std::size_t>(invalid_[q])]) {
      if (!invalid_flag_[c]) {
        invalid_flag_[c] = 1;
        invalid_.push_back(c);
      }
    }
  }
}

int StudGridWorld::held_turn(PartIndex h) const {
  // The gripped part keeps its canonical turn, which any of its placements states.
  if (const auto up = by_upper_.of(h); !up.empty()) return table_->key(up.front()).data[2];
  if (const auto down = by_lower_.of(h); !down.empty()) return table_->key(down.front()).data[3];
  return 0;
}

void StudGridWorld::make_root(PartIndex h) {
  state_[h] = PartState::kHeld;
  holder_[h] = static_cast<ManipulatorId>(table_->key(grasp_attr_[h]).data[0]);
  parent_[h] = -1;
  pose_[h] = GridPose{0, 0, 0, held_turn(h)};
  box_[h] = box_of(*parts_->parts[h].shape, pose_[h]);
  invalid_flag_[h] = 0;
  queue_.push_back(h);
}

void StudGridWorld::attach(PartIndex p, PartIndex from, const GridPose& pose) {
  state_[p] = state_[from];
  holder_[p] = state_[from] == PartState::kHeld ? holder_[from] : kNoManipulator;
  pose_[p] = pose;
  box_[p] = box_of(*parts_->parts[p].shape, pose);
  parent_[p] = from;
  // The plate is never invalidated: its children need no list.
  if (from != kPlatePart) children_[static_cast<std::size_t>(from)].push_back(p);
  invalid_flag_[p] = 0;
  queue_.push_back(p);
}

void StudGridWorld::spread(std::size_t first) {
  for (std::size_t q = first; q < queue_.size(); ++q) {
    const PartIndex from = queue_[q];
    const GridPose fp = pose_[from];
    const int top = from == kPlatePart ? 0 : fp.level + parts_->parts[from].shape->height_levels;
    auto open = [&](PartIndex p) { return state_[p] == PartState::kAbsent || invalid_flag_[p]; };
    for (AttributeId id : by_lower_.of(from)) {  // parts standing on `from`
      const AttributeKey& k = table_->key(id);
      if (open(k.part_a) && k.part_a != kPlatePart) {
        attach(k.part_a, from, GridPose{fp.i + k.data[0], fp.j + k.data[1], top, k.data[2]});
      }
    }
    for (AttributeId id : by_upper_.of(from)) {  // parts `from` stands on (a part hanging under it)
      const AttributeKey& k = table_->key(id);
      if (!open(k.part_b) || k.part_b == kPlatePart) continue;
      const int height = parts_->parts[k.part_b].shape->height_levels;
      attach(k.part_b, from, GridPose{fp.i - k.data[0], fp.j - k.data[1], fp.level - height, k.data[3]});
    }
  }
}

void StudGridWorld::place_in_grid(PartIndex p) {
  if (in_grid_[p]) {
    const Box& old = grid_box_[p];
    grid_.remove(old);
    erase_part(by_top_[static_cast<std::size_t>(old.top())], p);
    in_grid_[p] = 0;
  }
  if (state_[p] != PartState::kStanding || p == kPlatePart) return;
  const Box& b = box_[p];
  grid_.add(b);
  if (by_top_.size() <= static_cast<std::size_t>(b.top())) by_top_.resize(static_cast<std::size_t>(b.top()) + 1);
  by_top_[static_cast<std::size_t>(b.top())].push_back(p);
  grid_box_[p] = b;
  in_grid_[p] = 1;
}

void StudGridWorld::sort_by_top(std::vector<PartIndex>& parts) const {
  auto top = [&](PartIndex p) { return state_[p] == PartState::kStanding ? box_[p].top() : -1; };
  std::sort(parts.begin(), parts.end(),
            [&](PartIndex a, PartIndex b) { return top(a) < top(b) || (top(a) == top(b) && a < b); });
}

void StudGridWorld::settle_flags() {
  // worklist_ is in order of top level; a part whose flags change passes the
  // question on to the parts standing on it.
  while (!worklist_.empty()) {
    next_.clear();
    for (PartIndex p : worklist_) {
      char grounded = 0;
      char built = 0;
      if (state_[p] == PartState::kStanding && p != kPlatePart) {
        for (AttributeId id : by_upper_.of(p)) {
          const PartIndex lower = table_->key(id).part_b;
          const bool on_plate = lower == kPlatePart;
          if (on_plate || down_grounded_[lower]) grounded = 1;
          const bool goal = id < goal_flags_.size() && goal_flags_[id];
          if (goal && (on_plate || built_[lower])) built = 1;
        }
      }
      if (grounded == down_grounded_[p] && built == built_[p]) continue;
      down_grounded_[p] = grounded;
      built_[p] = built;
      for (AttributeId id : by_lower_.of(p)) next_.push_back(table_->key(id).part_a);
    }
    sort_by_top(next_);
    next_.erase(std::unique(next_.begin(), next_.end()), next_.end());
    worklist_.swap(next_);
  }
}

void StudGridWorld::rebuild_carried() {
  std::sort(held_.begin(), held_.end());
  carried_.clear();
  carried_first_.assign(parts_->parts.size(), 0);
  carried_last_.assign(parts_->parts.size(), 0);
  for (PartIndex h : held_) {
    const std::size_t first = carried_.size();
    carried_.push_back(h);
    for (std::size_t q = first; q < carried_.size(); ++q) {
      const auto& c = children_[static_cast<std::size_t>(carried_[q])];
      carried_.insert(carried_.end(), c.begin(), c.end());
    }
    std::sort(carried_.begin() + static_cast<std::ptrdiff_t>(first) + 1, carried_.end());
    carried_first_[h] = static_cast<std::uint32_t>(first);
    carried_last_[h] = static_cast<std::uint32_t>(carried_.size());
  }
}

void StudGridWorld::verify_against_full(const Situation& situation) const {
  StudGridWorld full(*this);
  full.load_full(situation);
  auto fail = [](const char* what) {
    throw std::logic_error(std::string("incremental world load differs from a full load: ") + what);
  };
  const std::size_t n = parts_->parts.size();
  for (std::size_t p = 0; p < n; ++p) {
    if (state_[p] != full.state_[p]) fail("state");
    if (state_[p] == PartState::kAbsent) continue;
    if (pose_[p] != full.pose_[p]) fail("pose");
    if (holder_[p] != full.holder_[p]) fail("holder");
    if (grip_axis_[p] != full.grip_axis_[p] || grasp_attr_[p] != full.grasp_attr_[p]) fail("grasp");
    if (built_[p] != full.built_[p]) fail("built");
    if (down_grounded_[p] != full.down_grounded_[p]) fail("held from below");
    if (in_grid_[p] != full.in_grid_[p]) fail("in grid");
  }
  if (held_ != full.held_) fail("held parts");
  for (PartIndex h : held_) {
    const auto a = carried(h);
    const auto b = full.carried(h);
    if (!std::equal(a.begin(), a.end(), b.begin(), b.end())) fail("carried set");
  }
  if (!(grid_ == full.grid_)) fail("occupancy grid");
  for (std::size_t t = 0; t < std::max(by_top_.size(), full.by_top_.size()); ++t) {
    std::vector<PartIndex> a = t < by_top_.size() ? by_top_[t] : std::vector<PartIndex>{};
    std::vector<PartIndex> b = t < full.by_top_.size() ? full.by_top_[t] : std::vector<PartIndex>{};
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (a != b) fail("parts by top level");
  }
}

void StudGridWorld::placements_of(PartIndex p, std::vector<AttributeId>& out) const {
  for (AttributeId id : by_upper_.of(p)) out.push_back(id);
}

void StudGridWorld::parts_below(const Box& b, std::vector<PartIndex>& out) const {
  if (static_cast<std::size_t>(b.level) >= by_top_.size()) return;
  for (PartIndex p : by_top_[static_cast<std::size_t>(b.level)]) {
    if (box(p).overlaps_footprint(b)) out.push_back(p);
  }
}

int StudGridWorld::used_columns(int i0, int j0, int ex, int ez) const {
  // Window: the plate and one cell around it; sat(a, b) counts columns with i < a, j < b.
  const int w = parts_->plate.nx + 2;
  const int d = parts_->plate.nz + 2;
  auto at = [&](int a, int b) -> int& { return used_sat_[static_cast<std::size_t>(a + b * (w + 1))]; };
  if (used_sat_generation_ != generation_ || used_sat_.empty()) {
    used_sat_.assign(static_cast<std::size_t>((w + 1) * (d + 1)), 0);
    for (int b = 1; b <= d; ++b) {
      for (int a = 1; a <= w; ++a) {
        at(a, b) = at(a - 1, b) + at(a, b - 1) - at(a - 1, b - 1) + (grid_.column_used(a - 2, b - 2) ? 1 : 0);
      }
    }
    used_sat_generation_ = generation_;
  }
  const int a0 = std::clamp(i0 + 1, 0, w), a1 = std::clamp(i0 + ex + 1, 0, w);
  const int b0 = std::clamp(j0 + 1, 0, d), b1 = std::clamp(j0 + ez + 1, 0, d);
  return at(a1, b1) - at(a0, b1) - at(a1, b0) + at(a0, b0);
}

bool StudGridWorld::any_part_below(const Box& b) const {
  if (static_cast<std::size_t>(b.level) >= by_top_.size()) return false;
  for (PartIndex p : by_top_[static_cast<std::size_t>(b.level)]) {
    if (box(p).overlaps_footprint(b)) return true;
  }
  return false;
}

bool StudGridWorld::on_plate_studs(const Box& b) const { return plugs_into_plate(parts_->plate, b); }

bool StudGridWorld::rest_stays_grounded(PartIndex removed) const {
  // Nothing stands on `removed`, so only its supports can lose their way to the
  // plate, and a support held up from below cannot.
  bool all_held_from_below = true;
  for (AttributeId id : by_upper_.of(removed)) {
    const PartIndex lower = table_->key(id).part_b;
    if (lower != kPlatePart && !down_grounded_[lower]) all_held_from_below = false;
  }
  if (all_held_from_below) return true;

  // Rare (a part hanging under another): search the whole structure.
  std::vector<char> lifted(parts_->parts.size(), 0);
  lifted[removed] = 1;
  return rest_stays_grounded(lifted);
}

bool StudGridWorld::rest_stays_grounded(const std::vector<char>& removed) const {
  std::vector<char> seen(removed);
  std::vector<PartIndex> queue{kPlatePart};
  seen[kPlatePart] = 1;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const PartIndex p = queue[q];
    auto visit = [&](PartIndex other) {
      if (!seen[other] && state_[other] == PartState::kStanding) {
        seen[other] = 1;
        queue.push_back(other);
      }
    };
    for (AttributeId id : by_lower_.of(p)) visit(table_->key(id).part_a);
    for (AttributeId id : by_upper_.of(p)) visit(table_->key(id).part_b);
  }
  for (std::size_t p = 0; p < parts_->parts.size(); ++p) {
    if (state_[p] == PartState::kStanding && !seen[p]) return false;
  }
  return true;
}

bool StudGridWorld::lifted_with(PartIndex p, std::vector<PartIndex>& out) const {
  const std::size_t first = out.size();
  out.push_back(p);
  auto known = [&](PartIndex q) {
    return std::find(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(), q) != out.end();
  };
  for (std::size_t q = first; q < out.size(); ++q) {
    const PartIndex a = out[q];
    for (AttributeId id : by_lower_.of(a)) {
      const PartIndex upper = table_->key(id).part_a;
      if (!known(upper)) out.push_back(upper);
    }
    if (a == p) continue;  // p lets go of its own supports
    for (AttributeId id : by_upper_.of(a)) {
      const PartIndex lower = table_->key(id).part_b;
      if (lower == kPlatePart) return false;
      if (!known(lower)) out.push_back(lower);
    }
  }
  return true;
}

}  // namespace fabplan::studgrid
