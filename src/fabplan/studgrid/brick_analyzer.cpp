#include "fabplan/studgrid/brick_analyzer.hpp"

#include <stdexcept>

namespace fabplan::studgrid {

void BrickAnalyzer::analyze(const ConstructionPlan& plan, AttributeTable& table, std::vector<AttributeId>& out) const {
  const auto* duplo = dynamic_cast<const StudGridConstructionPlan*>(&plan);  // once, at set-up
  if (!duplo) throw std::invalid_argument("stud-grid.brick-analyzer: not a DUPLO construction plan");
  const StudGridParts& parts = duplo->parts();
  const bool goal = duplo->poses() == StudGridConstructionPlan::Poses::kGoal;

  AttributeTraits fixed;
  fixed.fixpoint = true;
  out.push_back(table.intern(context_->types.fixpoint_key(kPlatePart), fixed));

  struct Placed {
    PartIndex part;
    GridPose pose;
    Box box;
  };
  std::vector<Placed> placed;
  for (PartIndex p = 1; p < static_cast<PartIndex>(parts.parts.size()); ++p) {
    const StudGridPart& part = parts.parts[p];
    if (goal && !part.goal_pose) continue;
    if (!goal && part.feeder >= 0) continue;  // still in its feeder: not in the scene
    const GridPose pose = goal ? *part.goal_pose : part.scene_pose;
    placed.push_back(Placed{p, pose, box_of(*part.shape, pose)});
  }
  for (const Placed& upper : placed) {
    if (plugs_into_plate(parts.plate, upper.box))
      out.push_back(context_->placement(upper.part, upper.pose, kPlatePart, GridPose{}));
    for (const Placed& lower : placed) {
      if (lower.box.top() == upper.box.level && lower.box.overlaps_footprint(upper.box)) {
        out.push_back(context_->placement(upper.part, upper.pose, lower.part, lower.pose));
      }
    }
  }
}

}  // namespace fabplan::studgrid
