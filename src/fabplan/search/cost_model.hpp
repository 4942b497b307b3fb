#pragma once
// The paper's cost estimate (section 5): the number of goal attributes still to
// establish plus the number of established attributes to remove. With
// bottom-up preference (section 6) only established goal attributes that are
// transitively connected to a fixpoint through established goal attributes
// count as done, and only attributes connected to a fixpoint in the situation
// count as to be removed (a grasp, which ties a part to a gripper, does not).

#include <vector>

#include "fabplan/core/planning_problem.hpp"
#include "fabplan/search/anchor_forest.hpp"

namespace fabplan::search {

class PaperCost {
 public:
  PaperCost(const PlanningProblem& problem, bool bottom_up);
  [[nodiscard]] int operator()(const Situation& situation) const;
  [[nodiscard]] bool bottom_up() const { return bottom_up_; }
  // Tests: compare every bottom-up estimate with one computed from scratch (throws on a difference).
  static inline bool check_incremental = false;

 private:
  // Bottom-up estimate from scratch (two union-find passes over the situation).
  [[nodiscard]] int full_bottom_up(const Situation& situation) const;
  // The same, kept up to date from the last situation asked about: the
  // situations the search asks about in a row differ in a few attributes.
  [[nodiscard]] int incremental_bottom_up(const Situation& situation) const;
  void count(AttributeId id, int sign) const;  // the attribute's share of done / to_remove, before anchoring changes
  void link(AttributeId id, bool add) const;   // its edge or fixpoint mark in the forests

  mutable std::vector<AttributeId> current_;  // the situation the forests describe
  mutable bool current_valid_ = false;
  mutable AnchorForest goal_forest_;  // through established goal attributes
  mutable AnchorForest all_forest_;   // through all established attributes
  mutable int done_ = 0;
  mutable int to_remove_ = 0;
  mutable std::vector<int> goal_dependent_;  // per part: goal attributes whose count follows its goal anchoring
  mutable std::vector<int> removable_;       // per part: unwanted attributes that count while it is anchored
  mutable std::vector<AttributeId> removed_;
  mutable std::vector<AttributeId> added_;

  // Marks parts connected to a fixpoint through the chosen attributes.
  template <typename Keep>
  void anchor(const Situation& situation, Keep keep, std::vector<char>& anchored) const;

  [[nodiscard]] bool in_goal(AttributeId id) const { return id < goal_flags_.size() && goal_flags_[id]; }

  const PlanningProblem* problem_;
  bool bottom_up_;
  std::vector<char> goal_flags_;           // by attribute id; attributes interned later are never goal attributes
  std::vector<char> anchored_in_goal_;     // parts tied to a fixpoint in the goal itself
  mutable std::vector<PartIndex> parent_;  // union-find scratch
  mutable std::vector<char> fixed_;
  mutable std::vector<char> root_fixed_;
  mutable std::vector<char> in_goal_structure_;
  mutable std::vector<char> in_situation_;
};

}  // namespace fabplan::search
