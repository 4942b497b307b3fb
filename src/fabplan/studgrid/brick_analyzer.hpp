#pragma once
// LegoBrickAnalyzerModule (paper, section 6): checks every pair of parts for
// being plugged together and states it as a Placement attribute; the base
// plate is a Fixpoint. Applied to the goal it yields the goal situation, to
// the scene the initial one.

#include "fabplan/core/modules.hpp"
#include "fabplan/studgrid/context.hpp"

namespace fabplan::studgrid {

// The construction plan the analyzer reads: the problem's parts at their goal
// poses (goal parts only) or at their scene poses (every part).
class StudGridConstructionPlan final : public ConstructionPlan {
 public:
  enum class Poses { kGoal, kScene };
  StudGridConstructionPlan(const StudGridParts& parts, Poses poses) : parts_(&parts), poses_(poses) {}
  [[nodiscard]] const StudGridParts& parts() const { return *parts_; }
  [[nodiscard]] Poses poses() const { return poses_; }

 private:
  const StudGridParts* parts_;
  Poses poses_;
};

class BrickAnalyzer final : public AnalyzerModule {
 public:
  explicit BrickAnalyzer(const StudGridContext& context) : context_(&context) {}
  [[nodiscard]] std::string_view name() const override { return "stud-grid.brick-analyzer"; }
  // Throws std::invalid_argument for a plan of another domain.
  void analyze(const ConstructionPlan& plan, AttributeTable& table, std::vector<AttributeId>& out) const override;

 private:
  const StudGridContext* context_;
};

}  // namespace fabplan::studgrid
