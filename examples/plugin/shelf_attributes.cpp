#include "shelf_attributes.hpp"

#include <cstdint>
#include <stdexcept>

namespace shelf {

using fabplan::AttributeId;
using fabplan::AttributeKey;
using fabplan::AttributeTraits;
using fabplan::PartIndex;

ShelfAttributes::ShelfAttributes(ShelfSize size, const std::vector<fabplan::Manipulator>& manipulators)
    : size_(size), manipulator_count_(manipulators.size()) {
  if (size_.columns < 1 || size_.rows < 1) throw std::invalid_argument("a shelf has at least one slot");
  const fabplan::AttributeType fixed_type = table_.register_type("shelf.fixed");
  on_table_type_ = table_.register_type("shelf.on-table");
  in_slot_type_ = table_.register_type("shelf.in-slot");
  held_type_ = table_.register_type("shelf.held");

  AttributeTraits fixpoint;
  fixpoint.fixpoint = true;
  for (PartIndex p : {table_part(), shelf_part()}) {
    AttributeKey key;
    key.type = fixed_type;
    key.part_a = p;
    fixed_.push_back(table_.intern(key, fixpoint));
  }

  for (PartIndex box = 0; box < boxes(); ++box) {
    // Default traits (structural, counted): the bottom-up estimate sees a box on the table as
    // something still to remove, and a box in its slot as done once the shelf anchors it.
    AttributeKey on_table;
    on_table.type = on_table_type_;
    on_table.part_a = box;
    on_table.part_b = table_part();
    on_table_.push_back(table_.intern(on_table));

    AttributeKey in_slot;
    in_slot.type = in_slot_type_;
    in_slot.part_a = box;
    in_slot.part_b = shelf_part();
    in_slot.data = {column_of(box), depth_of(box), 0, 0};
    in_slot_.push_back(table_.intern(in_slot));

    for (std::size_t m = 0; m < manipulators.size(); ++m) {
      if (manipulators[m].kind != fabplan::ManipulatorKind::kGripper) {
        held_.push_back(fabplan::AttributeTable::kMissing);
        continue;
      }
      // A grasp ties the box to a gripper, not to the product: not structural. It keeps the
      // gripper busy, which is how the search tells the manipulator module who is free.
      AttributeKey held;
      held.type = held_type_;
      held.part_a = box;
      held.data = {static_cast<std::int32_t>(m), 0, 0, 0};
      AttributeTraits traits;
      traits.structural = false;
      traits.occupies = static_cast<std::int16_t>(m);
      held_.push_back(table_.intern(held, traits));
    }
  }
}

std::string ShelfAttributes::slot_name(PartIndex box) const {
  const int depth = depth_of(box);
  std::string row;
  if (size_.rows == 1) {
    row = "the only row";
  } else if (depth == 0) {
    row = "back row";
  } else if (depth == size_.rows - 1) {
    row = "front row";
  } else {
    row = "row " + std::to_string(depth + 1) + " from the back";
  }
  return "column " + std::to_string(column_of(box) + 1) + ", " + row;
}

AttributeId ShelfAttributes::held(PartIndex box, fabplan::ManipulatorId gripper) const {
  if (gripper < 0 || static_cast<std::size_t>(gripper) >= manipulator_count_) return fabplan::AttributeTable::kMissing;
  return held_.at(index(box) * manipulator_count_ + static_cast<std::size_t>(gripper));
}

fabplan::Situation ShelfAttributes::initial() const {
  std::vector<AttributeId> ids = fixed_;
  ids.insert(ids.end(), on_table_.begin(), on_table_.end());
  return fabplan::Situation(std::move(ids), table_);
}

fabplan::Situation ShelfAttributes::goal() const {
  std::vector<AttributeId> ids = fixed_;
  ids.insert(ids.end(), in_slot_.begin(), in_slot_.end());
  return fabplan::Situation(std::move(ids), table_);
}

}  // namespace shelf
