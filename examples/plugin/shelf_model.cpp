#include "shelf_model.hpp"

namespace shelf {

void ShelfModel::load(const fabplan::Situation& situation) {
  // assign() keeps the vectors' storage: a load per expansion allocates nothing after the first.
  const auto boxes = static_cast<std::size_t>(attributes_->boxes());
  place_.assign(boxes, BoxPlace::kTable);
  holder_.assign(boxes, fabplan::kNoManipulator);
  on_table_ = 0;
  filled_ = 0;
  const fabplan::AttributeTable& table = attributes_->table();
  for (fabplan::AttributeId id : situation.ids()) {
    const fabplan::AttributeKey& key = table.key(id);
    if (key.part_a < 0 || key.part_a >= attributes_->boxes()) continue;  // the fixpoints
    const std::size_t box = index(key.part_a);
    if (key.type == attributes_->on_table_type()) {
      place_[box] = BoxPlace::kTable;
      ++on_table_;
    } else if (key.type == attributes_->in_slot_type()) {
      place_[box] = BoxPlace::kSlot;
      ++filled_;
    } else if (key.type == attributes_->held_type()) {
      place_[box] = BoxPlace::kHeld;
      holder_[box] = static_cast<fabplan::ManipulatorId>(key.data[0]);
    }
  }
}

bool ShelfModel::reachable(fabplan::PartIndex box) const {
  const int column = attributes_->column_of(box);
  for (int depth = attributes_->depth_of(box) + 1; depth < attributes_->size().rows; ++depth) {
    if (filled(column, depth)) return false;
  }
  return true;
}

}  // namespace shelf
