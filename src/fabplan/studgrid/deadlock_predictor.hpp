#pragma once
// Early deadlock prediction (paper, section 6): drop a situation as soon as
// placing a part makes some missing goal part impossible to insert without
// taking built goal parts out again (the diamond's "C": the top brick on one
// side bars the other side's brick forever). Only a step that builds a goal
// part can cause this; a situation that was already stuck (for example a scene
// that starts with goal parts in the way) is not pruned further, so the search
// can still dig its way out.

#include <memory>
#include <unordered_map>

#include "fabplan/core/modules.hpp"
#include "fabplan/studgrid/assembly_order_check.hpp"
#include "fabplan/studgrid/context.hpp"

namespace fabplan::studgrid {

class DeadlockPredictor final : public SituationFilter {
 public:
  DeadlockPredictor(const StudGridContext& context, const AssemblyOrderCheck& check)
      : context_(&context), check_(&check) {}
  [[nodiscard]] std::string_view name() const override { return "stud-grid.deadlock-prediction"; }
  [[nodiscard]] bool rejects(const Situation& parent, const ProcessAction& action,
                             const Situation& child) const override;
  // Whether putting p down at `target` in the loaded situation would be
  // rejected; also tells the insertion order of the situation after the place
  // when that comes for free (in `child_order_`, when `child_known_`).
  [[nodiscard]] bool dooms(PartIndex p, const GridPose& target) const;
  // The same for a carried sub-assembly put down with gripped part h at `target`.
  [[nodiscard]] bool dooms_set(PartIndex h, const GridPose& target) const;

 private:
  // The loaded situation's insertion order, or nullptr when it is already stuck
  // (computed once per loaded situation, or taken over from its parent).
  [[nodiscard]] const InsertionOrder* parent_order() const;
  // The child of the loaded situation gets `order` without a check of its own
  // (shared: a pick's children keep their parent's order as it is).
  void remember(const Situation& child, std::shared_ptr<const InsertionOrder> order) const;

  const StudGridContext* context_;
  const AssemblyOrderCheck* check_;
  mutable std::uint64_t cached_generation_ = 0;
  mutable bool cached_stuck_ = false;
  mutable std::shared_ptr<const InsertionOrder> cached_order_;
  mutable std::vector<char> built_;
  mutable bool child_known_ = false;
  mutable bool child_keeps_parent_order_ = false;  // when known: the parent's order, else child_order_
  mutable InsertionOrder child_order_;
  // Orders of generated children by situation hash: a situation expanded
  // after its parent starts from the order its parent's check derived for it.
  mutable std::unordered_map<std::uint64_t, std::shared_ptr<const InsertionOrder>> derived_;
};

}  // namespace fabplan::studgrid
