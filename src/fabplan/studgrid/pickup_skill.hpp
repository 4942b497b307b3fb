#pragma once
// PickupSkillModule (paper, section 6): grasp and lift each free-standing part.
// Single grasp: exactly the gripped part comes up. Each way of holding a
// rectangular part (jaws along its length or across) is its own action, since
// it decides where the part can go; a square part can be turned in the jaws.

#include "fabplan/core/modules.hpp"
#include "fabplan/studgrid/context.hpp"
#include "fabplan/studgrid/deadlock_predictor.hpp"

namespace fabplan::studgrid {

// Its actions carry PickParameters (duplo/action_parameters.hpp).
class PickupSkill final : public SkillModule {
 public:
  // `veto`, when given, is asked whether the goal placement a hint counts on
  // would be pruned as a deadlock.
  explicit PickupSkill(const StudGridContext& context, const DeadlockPredictor* veto = nullptr)
      : context_(&context), veto_(veto) {}
  [[nodiscard]] std::string_view name() const override { return "stud-grid.pickup"; }
  void propose(const Situation& situation, std::vector<ProcessAction>& out) const override;
  bool apply(const ProcessAction& action, const ManipulatorSet& manipulators, Transition& out) const override;

 private:
  // The skill hint (one gripper, single grasp): a pick is worth proposing only
  // when the part can go straight to its goal pose, or lies on the goal's
  // site (its footprint, or beside it where fingers need room). Parts on the
  // footprint are cleared first. Nothing else can change the world while the only gripper holds it,
  // and putting any other part down elsewhere only has to be undone later.
  // Only for a part whose goal_cells_may_fit.
  [[nodiscard]] bool can_go_to_goal_after_lifting(PartIndex p, int local_axis) const;
  // False when standing part p's goal cells are taken or have nothing to plug onto (so it
  // cannot go there now, whatever the grasp); the cheap first half of the test above.
  [[nodiscard]] bool goal_cells_may_fit(PartIndex p) const;
  // Picks from feeders: no grid checks, the part is presented clear of everything.
  void propose_feeder_picks(bool hints, std::vector<ProcessAction>& out) const;

  // What goal_cells_may_fit knows of a part's goal from the problem alone.
  struct GoalCells {
    Box box;
    Box reach;              // the cells the place rules look at there: the box, the finger strips, the housing
    bool in_grid = false;   // inside the grid's window
    bool on_plate = false;  // plugs into plate studs
  };
  void know_goal_cells() const;  // fills goal_cells_ once

  const StudGridContext* context_;
  const DeadlockPredictor* veto_;
  mutable std::vector<GoalCells> goal_cells_;        // by part, filled on first use (parts with a goal)
  mutable std::vector<PartIndex> lifted_;            // scratch
  mutable std::vector<PartIndex> first_in_feeders_;  // scratch
};

}  // namespace fabplan::studgrid
