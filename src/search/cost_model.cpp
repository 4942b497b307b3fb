#include "search/cost_model.hpp"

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

}  // namespace fabplan::search
