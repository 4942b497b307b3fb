#pragma once
// The shelf domain's view of one situation: where each box is and which slots are filled. The
// search loads it once per expanded situation; the skills and the filter only read it, so they
// stay const and keep nothing between calls.

#include <cstddef>
#include <vector>

#include "fabplan/core/manipulator.hpp"
#include "fabplan/core/modules.hpp"
#include "shelf_attributes.hpp"

namespace shelf {

enum class BoxPlace { kTable, kHeld, kSlot };

class ShelfModel final : public fabplan::SituationModel {
 public:
  explicit ShelfModel(const ShelfAttributes& attributes) : attributes_(&attributes) {}
  void load(const fabplan::Situation& situation) override;

  [[nodiscard]] BoxPlace place(fabplan::PartIndex box) const { return place_[index(box)]; }
  // The gripper holding `box`, or kNoManipulator.
  [[nodiscard]] fabplan::ManipulatorId holder(fabplan::PartIndex box) const { return holder_[index(box)]; }
  [[nodiscard]] bool filled(int column, int depth) const {
    return place(attributes_->box_at(column, depth)) == BoxPlace::kSlot;
  }
  // The gripper comes in from the front: it reaches a slot only while every slot in front of it
  // in the same column is empty.
  [[nodiscard]] bool reachable(fabplan::PartIndex box) const;
  [[nodiscard]] int boxes_on_table() const { return on_table_; }
  [[nodiscard]] int slots_filled() const { return filled_; }

 private:
  [[nodiscard]] static std::size_t index(fabplan::PartIndex box) { return static_cast<std::size_t>(box); }

  const ShelfAttributes* attributes_;
  std::vector<BoxPlace> place_;
  std::vector<fabplan::ManipulatorId> holder_;
  int on_table_ = 0;
  int filled_ = 0;
};

}  // namespace shelf
