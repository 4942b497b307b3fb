#pragma once
// The shelf domain's skills: pick a box from the table, place a held box into its slot. Each
// proposes actions from the loaded ShelfModel and says what an action changes; which robot and
// gripper run it is the manipulator module's business.

#include <cstdint>
#include <string_view>
#include <vector>

#include "fabplan/core/modules.hpp"
#include "fabplan/core/process_action.hpp"
#include "shelf_attributes.hpp"
#include "shelf_model.hpp"

namespace shelf {

// Action kinds are unique across the domain's skills, so the filter can tell a place by its kind.
enum ShelfActionKind : std::uint16_t { kPick = 1, kPlace = 2 };

// The one parameter both skills carry (one int32: no padding, as ProcessAction requires).
struct BoxParameters {
  std::int32_t box = 0;
};

class PickSkill final : public fabplan::SkillModule {
 public:
  PickSkill(const ShelfAttributes& attributes, const ShelfModel& model) : attributes_(&attributes), model_(&model) {}
  [[nodiscard]] std::string_view name() const override { return "shelf.pick"; }
  void propose(const fabplan::Situation& situation, std::vector<fabplan::ProcessAction>& out) const override;
  bool apply(const fabplan::ProcessAction& action, const fabplan::ManipulatorSet& manipulators,
             fabplan::Transition& out) const override;

 private:
  const ShelfAttributes* attributes_;
  const ShelfModel* model_;
};

// Places only where the gripper can reach now; whether the placement dooms a slot behind it is
// left to the filter, so the skill states the physics and the filter the foresight.
class PlaceSkill final : public fabplan::SkillModule {
 public:
  PlaceSkill(const ShelfAttributes& attributes, const ShelfModel& model) : attributes_(&attributes), model_(&model) {}
  [[nodiscard]] std::string_view name() const override { return "shelf.place"; }
  void propose(const fabplan::Situation& situation, std::vector<fabplan::ProcessAction>& out) const override;
  bool apply(const fabplan::ProcessAction& action, const fabplan::ManipulatorSet& manipulators,
             fabplan::Transition& out) const override;

 private:
  const ShelfAttributes* attributes_;
  const ShelfModel* model_;
};

}  // namespace shelf
