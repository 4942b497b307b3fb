#pragma once
// One stud-grid planning problem, set up from a goal and a scene: the parts and
// which scene part fills which goal brick, the attribute table, the initial and
// goal situations from the brick analyzer, and the domain's modules wired into
// a core PlanningProblem.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fabplan/cell/robot_gripper_module.hpp"
#include "fabplan/core/planning_problem.hpp"
#include "fabplan/studgrid/assembly_order_check.hpp"
#include "fabplan/studgrid/brick_analyzer.hpp"
#include "fabplan/studgrid/context.hpp"
#include "fabplan/studgrid/deadlock_predictor.hpp"
#include "fabplan/studgrid/pickup_skill.hpp"
#include "fabplan/studgrid/place_skill.hpp"
#include "fabplan/studgrid/world.hpp"

namespace fabplan::studgrid {

struct StudGridOptions {
  FingerGeometry fingers;
  bool skill_hints = false;
  bool deadlock_veto = false;   // with skill_hints: the pick hint also asks deadlock prediction
  bool set_aside = true;        // held parts that cannot go to their goal may wait aside
  bool multi_grasp = false;     // picks lift sub-assemblies (paper, experiments #3 and #4)
  std::vector<Feeder> feeders;  // goal bricks the scene cannot fill are taken from these
  std::vector<Manipulator> cell = cell::default_cell(1);
  // With the cell's kinematics (its robots in the order of `cell`), actions go only to robots that reach them.
  const cell::CellDescription* robot_cell = nullptr;
};

class StudGridProblem {
 public:
  StudGridProblem(const Layout& goal, const Layout& scene, StudGridOptions options);
  StudGridProblem(const StudGridProblem&) = delete;
  StudGridProblem& operator=(const StudGridProblem&) = delete;

  [[nodiscard]] PlanningProblem& problem() { return problem_; }
  [[nodiscard]] const StudGridParts& parts() const { return parts_; }
  [[nodiscard]] const StudGridContext& context() const { return context_; }
  [[nodiscard]] const AssemblyOrderCheck& order_check() const { return *order_check_; }
  // Set when the options carry a robot cell.
  [[nodiscard]] const cell::Reachability* reachability() const { return reach_.get(); }

  // Why no plan can exist, found before searching (missing parts, goal parts
  // that no order can insert); nothing when the search should run.
  [[nodiscard]] const std::optional<std::string>& infeasible() const { return infeasible_; }

 private:
  void assign_parts(const Layout& goal, const Layout& scene);
  // A part from a feeder of the goal brick's kind for slot s, if one has parts left.
  bool take_from_feeder(std::size_t slot, std::vector<int>& used);
  void find_goal_supports();
  void check_feasibility();
  [[nodiscard]] std::optional<std::string> ungrippable_parts() const;
  [[nodiscard]] std::optional<std::string> hanging_parts() const;
  [[nodiscard]] std::optional<std::string> unpressable_parts() const;
  // Goal part p's cell (i, j) at its bottom stands on the plate's studs or on another goal part.
  [[nodiscard]] bool goal_cell_supported(PartIndex p, int i, int j) const;
  [[nodiscard]] std::string goal_part_words(PartIndex p) const;

  StudGridOptions options_;
  StudGridParts parts_;
  AttributeTable table_;
  StudGridContext context_;
  PlanningProblem problem_;
  std::unique_ptr<StudGridWorld> world_;
  std::unique_ptr<AssemblyOrderCheck> order_check_;
  std::unique_ptr<SetAside> set_aside_;
  std::unique_ptr<BrickAnalyzer> analyzer_;
  std::unique_ptr<PickupSkill> pickup_;
  std::unique_ptr<PlaceSkill> place_;
  std::unique_ptr<DeadlockPredictor> deadlock_;
  std::unique_ptr<cell::Reachability> reach_;
  std::unique_ptr<cell::ActionGeometry> geometry_;
  std::unique_ptr<cell::RobotGripperModule> manipulators_;
  std::optional<std::string> infeasible_;
};

// One unlimited feeder per shape and colour the goal uses, named "red-2x4".
[[nodiscard]] std::vector<Feeder> feeders_for(const Layout& goal);

// "yellow 2x4 brick (scene line 12)"
[[nodiscard]] std::string describe_part(const StudGridParts& parts, PartIndex p);

}  // namespace fabplan::studgrid
