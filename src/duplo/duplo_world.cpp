#include "duplo/duplo_world.hpp"

#include <algorithm>

namespace fabplan::duplo {

void DuploWorld::Csr::build(std::size_t parts, const std::vector<std::pair<PartIndex, AttributeId>>& pairs) {
  first.assign(parts + 1, 0);
  for (const auto& [p, id] : pairs) ++first[static_cast<std::size_t>(p) + 1];
  for (std::size_t k = 0; k < parts; ++k) first[k + 1] += first[k];
  ids.resize(pairs.size());
  fill.assign(first.begin(), first.end() - 1);
  for (const auto& [p, id] : pairs) ids[fill[static_cast<std::size_t>(p)]++] = id;
}

DuploWorld::DuploWorld(const DuploParts& parts, const AttributeTable& table, const DuploAttributeTypes& types,
                       const Situation& goal)
    : parts_(&parts), table_(&table), types_(types), grid_(parts.plate.nx, parts.plate.nz) {
  for (AttributeId id : goal.ids()) {
    if (goal_flags_.size() <= id) goal_flags_.resize(id + 1, 0);
    goal_flags_[id] = 1;
  }
}

void DuploWorld::load(const Situation& situation) {
  ++generation_;
  situation_hash_ = situation.hash();
  const std::size_t n = parts_->parts.size();
  state_.assign(n, PartState::kAbsent);
  pose_.assign(n, GridPose{});
  holder_.assign(n, kNoManipulator);
  grip_axis_.assign(n, 0);
  grasp_attr_.assign(n, AttributeTable::kMissing);
  built_.assign(n, 0);
  down_grounded_.assign(n, 0);
  held_.clear();
  // Clearing only what the last situation occupied is cheaper than the whole grid.
  for (const Box& b : occupied_) grid_.remove(b);
  occupied_.clear();
  for (auto& bucket : by_top_) bucket.clear();

  pairs_.clear();
  for (AttributeId id : situation.ids()) {
    const AttributeKey& k = table_->key(id);
    if (k.type == types_.placement) {
      pairs_.emplace_back(k.part_a, id);
    } else if (k.type == types_.grasp) {
      state_[k.part_a] = PartState::kHeld;
      holder_[k.part_a] = static_cast<ManipulatorId>(k.data[0]);
      grip_axis_[k.part_a] = k.data[1];
      grasp_attr_[k.part_a] = id;
      held_.push_back(k.part_a);
    }
  }
  by_upper_.build(n, pairs_);
  for (auto& [p, id] : pairs_) p = table_->key(id).part_b;
  by_lower_.build(n, pairs_);

  // Poses: breadth first from the plate; the plate's top face is level 0.
  state_[kPlatePart] = PartState::kStanding;
  queue_.assign(1, kPlatePart);
  spread(0, PartState::kStanding, kNoManipulator);
  const std::size_t standing = queue_.size();

  // Carried sets: what hangs together with each gripped part.
  carried_.clear();
  carried_first_.assign(n, 0);
  carried_last_.assign(n, 0);
  for (PartIndex h : held_) {
    const std::size_t first = queue_.size();
    int rot = 0;
    if (const auto up = by_upper_.of(h); !up.empty()) {
      rot = table_->key(up.front()).data[2];
    } else if (const auto down = by_lower_.of(h); !down.empty()) {
      rot = table_->key(down.front()).data[3];
    }
    pose_[h] = GridPose{0, 0, 0, rot};
    queue_.push_back(h);
    spread(first, PartState::kHeld, holder_[h]);
    carried_first_[h] = static_cast<std::uint32_t>(carried_.size());
    carried_.insert(carried_.end(), queue_.begin() + static_cast<std::ptrdiff_t>(first), queue_.end());
    carried_last_[h] = static_cast<std::uint32_t>(carried_.size());
  }
  queue_.resize(standing);

  // Occupancy, parts by top level, and support chains, in order of level.
  for (std::size_t q = 1; q < queue_.size(); ++q) {
    const PartIndex p = queue_[q];
    const Box b = box(p);
    grid_.add(b);
    occupied_.push_back(b);
    if (by_top_.size() <= static_cast<std::size_t>(b.top())) by_top_.resize(static_cast<std::size_t>(b.top()) + 1);
    by_top_[static_cast<std::size_t>(b.top())].push_back(p);
  }
  std::vector<PartIndex>& order = queue_;
  std::stable_sort(order.begin() + 1, order.end(),
                   [&](PartIndex a, PartIndex b) { return pose_[a].level < pose_[b].level; });
  for (std::size_t q = 1; q < order.size(); ++q) {
    const PartIndex p = order[q];
    for (AttributeId id : by_upper_.of(p)) {
      const PartIndex lower = table_->key(id).part_b;
      if (lower == kPlatePart || down_grounded_[lower]) {
        down_grounded_[p] = 1;
        break;
      }
    }
  }

  // Built: goal parts reached from the plate through goal attributes only.
  queue_.assign(1, kPlatePart);
  for (std::size_t q = 0; q < queue_.size(); ++q) {
    for (AttributeId id : by_lower_.of(queue_[q])) {
      const PartIndex upper = table_->key(id).part_a;
      if (built_[upper] || id >= goal_flags_.size() || !goal_flags_[id]) continue;
      built_[upper] = 1;
      queue_.push_back(upper);
    }
  }
}

void DuploWorld::spread(std::size_t first, PartState state, ManipulatorId holder) {
  for (std::size_t q = first; q < queue_.size(); ++q) {
    const PartIndex from = queue_[q];
    const GridPose& fp = pose_[from];
    const int top = from == kPlatePart ? 0 : fp.level + parts_->parts[from].shape->height_levels;
    auto reach = [&](PartIndex p, const GridPose& pose) {
      state_[p] = state;
      holder_[p] = state == PartState::kHeld ? holder : kNoManipulator;
      pose_[p] = pose;
      queue_.push_back(p);
    };
    for (AttributeId id : by_lower_.of(from)) {  // parts standing on `from`
      const AttributeKey& k = table_->key(id);
      if (state_[k.part_a] != PartState::kAbsent) continue;
      reach(k.part_a, GridPose{fp.i + k.data[0], fp.j + k.data[1], top, k.data[2]});
    }
    for (AttributeId id : by_upper_.of(from)) {  // parts `from` stands on (a part hanging under it)
      const AttributeKey& k = table_->key(id);
      if (state_[k.part_b] != PartState::kAbsent) continue;
      const int height = parts_->parts[k.part_b].shape->height_levels;
      reach(k.part_b, GridPose{fp.i - k.data[0], fp.j - k.data[1], fp.level - height, k.data[3]});
    }
  }
}

void DuploWorld::placements_of(PartIndex p, std::vector<AttributeId>& out) const {
  for (AttributeId id : by_upper_.of(p)) out.push_back(id);
}

void DuploWorld::parts_below(const Box& b, std::vector<PartIndex>& out) const {
  if (static_cast<std::size_t>(b.level) >= by_top_.size()) return;
  for (PartIndex p : by_top_[static_cast<std::size_t>(b.level)]) {
    if (box(p).overlaps_footprint(b)) out.push_back(p);
  }
}

int DuploWorld::used_columns(int i0, int j0, int ex, int ez) const {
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

bool DuploWorld::any_part_below(const Box& b) const {
  if (static_cast<std::size_t>(b.level) >= by_top_.size()) return false;
  for (PartIndex p : by_top_[static_cast<std::size_t>(b.level)]) {
    if (box(p).overlaps_footprint(b)) return true;
  }
  return false;
}

bool DuploWorld::on_plate_studs(const Box& b) const { return plugs_into_plate(parts_->plate, b); }

bool DuploWorld::rest_stays_grounded(PartIndex removed) const {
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

bool DuploWorld::rest_stays_grounded(const std::vector<char>& removed) const {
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

bool DuploWorld::lifted_with(PartIndex p, std::vector<PartIndex>& out) const {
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

}  // namespace fabplan::duplo
