#pragma once
// PlaceSkillModule (paper, section 6): put a held part where the goal wants it,
// relative to its supports as they stand now. Placing plugs every stud it
// lands on at once (the executionally equivalent attributes are established
// together, whatever they are).

#include <vector>

#include "fabplan/core/modules.hpp"
#include "fabplan/studgrid/context.hpp"

namespace fabplan::studgrid {

// Its actions carry PlaceParameters (duplo/action_parameters.hpp).
class PlaceSkill final : public SkillModule {
 public:
  explicit PlaceSkill(const StudGridContext& context) : context_(&context) {}
  [[nodiscard]] std::string_view name() const override { return "stud-grid.place"; }
  void propose(const Situation& situation, std::vector<ProcessAction>& out) const override;
  bool apply(const ProcessAction& action, const ManipulatorSet& manipulators, Transition& out) const override;

 private:
  // Multi grasp: where a carried sub-assembly held by h may go.
  void propose_set(PartIndex h, std::vector<ProcessAction>& out) const;

  const StudGridContext* context_;
  // Scratch kept between calls: the search calls these once per situation.
  mutable std::vector<GridPose> targets_;
  mutable std::vector<PartIndex> below_;
};

}  // namespace fabplan::studgrid
