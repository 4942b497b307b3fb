#include "fabplan/search/cost_model.hpp"

#include <algorithm>
#include <stdexcept>

namespace fabplan::search {
namespace {

PartIndex find_root(std::vector<PartIndex>& parent, PartIndex x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

}  // namespace

PaperCost::PaperCost(const PlanningProblem& problem, bool bottom_up) : problem_(&problem), bottom_up_(bottom_up) {
  for (AttributeId id : problem.goal.ids()) {
    if (goal_flags_.size() <= id) goal_flags_.resize(id + 1, 0);
    goal_flags_[id] = 1;
  }
  anchor(
      problem.goal, [](AttributeId) { return true; }, anchored_in_goal_);
}

template <typename Keep>
void PaperCost::anchor(const Situation& situation, Keep keep, std::vector<char>& anchored) const {
  const AttributeTable& table = *problem_->attributes;
  const auto n = static_cast<PartIndex>(problem_->part_count);
  parent_.resize(static_cast<std::size_t>(n));
  for (PartIndex p = 0; p < n; ++p) parent_[p] = p;
  std::vector<char>& fixed = fixed_;
  fixed.assign(static_cast<std::size_t>(n), 0);
  for (AttributeId id : situation.ids()) {
    const AttributeTraits& t = table.traits(id);
    if (!t.structural || !keep(id)) continue;
    const AttributeKey& k = table.key(id);
    if (k.part_a < 0 || k.part_a >= n) continue;  // a fact about no part anchors nothing
    if (t.fixpoint) {
      fixed[k.part_a] = 1;
    } else if (k.part_b >= 0 && k.part_b < n) {
      parent_[find_root(parent_, k.part_a)] = find_root(parent_, k.part_b);
    }
  }
  std::vector<char>& root_fixed = root_fixed_;
  root_fixed.assign(static_cast<std::size_t>(n), 0);
  for (PartIndex p = 0; p < n; ++p) {
    if (fixed[p]) root_fixed[find_root(parent_, p)] = 1;
  }
  anchored.assign(static_cast<std::size_t>(n), 0);
  for (PartIndex p = 0; p < n; ++p) anchored[p] = root_fixed[find_root(parent_, p)];
}

int PaperCost::operator()(const Situation& situation) const {
  const AttributeTable& table = *problem_->attributes;
  const Situation& goal = problem_->goal;
  if (!bottom_up_) {
    int cost = 0;
    auto g = goal.ids().begin();
    for (AttributeId id : situation.ids()) {
      while (g != goal.ids().end() && *g < id) {
        ++cost;  // goal attribute missing
        ++g;
      }
      if (g != goal.ids().end() && *g == id) {
        ++g;
      } else if (table.traits(id).counted) {
        ++cost;  // established, not wanted
      }
    }
    return cost + static_cast<int>(goal.ids().end() - g);
  }

  const int cost = incremental_bottom_up(situation);
  if (check_incremental && cost != full_bottom_up(situation)) {
    throw std::logic_error("incremental bottom-up estimate differs from a full one");
  }
  return cost;
}

int PaperCost::full_bottom_up(const Situation& situation) const {
  const AttributeTable& table = *problem_->attributes;
  const Situation& goal = problem_->goal;
  anchor(
      situation, [&](AttributeId id) { return in_goal(id); }, in_goal_structure_);
  anchor(
      situation, [](AttributeId) { return true; }, in_situation_);
  int done = 0;
  int to_remove = 0;
  for (AttributeId id : situation.ids()) {
    const AttributeTraits& t = table.traits(id);
    const AttributeKey& k = table.key(id);
    const bool part_known = k.part_a >= 0 && static_cast<std::size_t>(k.part_a) < problem_->part_count;
    if (in_goal(id)) {
      // Facts that tie no parts to a fixpoint, even in the goal, count as soon as they hold.
      if (!t.structural || !part_known || !anchored_in_goal_[k.part_a] || in_goal_structure_[k.part_a]) ++done;
    } else if (t.counted && t.structural && part_known && in_situation_[k.part_a]) {
      ++to_remove;
    }
  }
  return static_cast<int>(goal.size()) - done + to_remove;
}

namespace {
constexpr std::size_t kMaxDifference = 64;  // beyond this, starting over is as cheap
}  // namespace

void PaperCost::count(AttributeId id, int sign) const {
  const AttributeTable& table = *problem_->attributes;
  const AttributeTraits& t = table.traits(id);
  const AttributeKey& k = table.key(id);
  const bool part_known = k.part_a >= 0 && static_cast<std::size_t>(k.part_a) < problem_->part_count;
  if (in_goal(id)) {
    if (!t.structural || !part_known || !anchored_in_goal_[k.part_a]) {
      done_ += sign;
    } else {
      goal_dependent_[k.part_a] += sign;
      if (goal_forest_.anchored(k.part_a)) done_ += sign;
    }
  } else if (t.counted && t.structural && part_known) {
    removable_[k.part_a] += sign;
    if (all_forest_.anchored(k.part_a)) to_remove_ += sign;
  }
}

void PaperCost::link(AttributeId id, bool add) const {
  const AttributeTable& table = *problem_->attributes;
  const AttributeTraits& t = table.traits(id);
  if (!t.structural) return;
  const AttributeKey& k = table.key(id);
  const auto n = static_cast<PartIndex>(problem_->part_count);
  if (k.part_a < 0 || k.part_a >= n) return;
  const bool edge = !t.fixpoint;
  if (edge && (k.part_b < 0 || k.part_b >= n)) return;
  auto apply = [&](AnchorForest& f) {
    if (edge) {
      add ? f.add_edge(k.part_a, k.part_b) : f.remove_edge(k.part_a, k.part_b);
    } else {
      add ? f.add_fixpoint(k.part_a) : f.remove_fixpoint(k.part_a);
    }
  };
  apply(all_forest_);
  if (in_goal(id)) apply(goal_forest_);
}

int PaperCost::incremental_bottom_up(const Situation& situation) const {
  const auto ids = situation.ids();
  removed_.clear();
  added_.clear();
  const bool fresh = !current_valid_ || !id_difference(current_, ids, kMaxDifference, removed_, added_);
  if (fresh) {
    const std::size_t n = problem_->part_count;
    goal_forest_.reset(n);
    all_forest_.reset(n);
    goal_dependent_.assign(n, 0);
    removable_.assign(n, 0);
    done_ = 0;
    to_remove_ = 0;
    removed_.clear();
    copy_ids(ids, added_);
  }
  // Shares first, with the anchoring as it was; then the changes to the
  // forests, whose anchoring changes move the shares of the parts concerned.
  for (AttributeId id : removed_) count(id, -1);
  for (AttributeId id : added_) count(id, +1);
  for (AttributeId id : removed_) link(id, false);
  for (AttributeId id : added_) link(id, true);
  goal_forest_.settle([&](PartIndex p, bool now) { done_ += now ? goal_dependent_[p] : -goal_dependent_[p]; });
  all_forest_.settle([&](PartIndex p, bool now) { to_remove_ += now ? removable_[p] : -removable_[p]; });
  copy_ids(ids, current_);
  current_valid_ = true;
  return static_cast<int>(problem_->goal.size()) - done_ + to_remove_;
}

}  // namespace fabplan::search