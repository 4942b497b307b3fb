#pragma once
// The shelf domain's vocabulary: its parts, its attribute types and every attribute it can ever
// use, interned once at construction so the modules never write to the table during a search.
//
// Parts: boxes 0..n-1, then the table and the shelf (both fixpoints). Box k belongs in slot k;
// slot k is column k / rows, depth k % rows, depth 0 at the back.
//
//   shelf.fixed(p)              fixpoint: the table and the shelf stand in the world
//   shelf.on-table(box, table)  structural, counted: where every box starts
//   shelf.in-slot(box, shelf)   structural, counted: the goal facts (data: column, depth)
//   shelf.held(box)             not structural, counted, occupies the gripper (data: gripper)

#include <cstddef>
#include <string>
#include <vector>

#include "fabplan/core/attribute.hpp"
#include "fabplan/core/manipulator.hpp"
#include "fabplan/core/situation.hpp"

namespace shelf {

struct ShelfSize {
  int columns = 3;
  int rows = 2;  // slots one behind the other in a column
  [[nodiscard]] int slots() const { return columns * rows; }
};

class ShelfAttributes {
 public:
  ShelfAttributes(ShelfSize size, const std::vector<fabplan::Manipulator>& manipulators);
  ShelfAttributes(const ShelfAttributes&) = delete;  // the modules point at this table
  ShelfAttributes& operator=(const ShelfAttributes&) = delete;

  [[nodiscard]] const ShelfSize& size() const { return size_; }
  [[nodiscard]] int boxes() const { return size_.slots(); }
  [[nodiscard]] fabplan::PartIndex table_part() const { return boxes(); }
  [[nodiscard]] fabplan::PartIndex shelf_part() const { return boxes() + 1; }
  [[nodiscard]] std::size_t part_count() const { return static_cast<std::size_t>(boxes() + 2); }

  [[nodiscard]] int column_of(fabplan::PartIndex box) const { return box / size_.rows; }
  [[nodiscard]] int depth_of(fabplan::PartIndex box) const { return box % size_.rows; }
  [[nodiscard]] fabplan::PartIndex box_at(int column, int depth) const { return column * size_.rows + depth; }
  // "column 2, back row": what a person looking at the shelf calls the slot of `box`.
  [[nodiscard]] std::string slot_name(fabplan::PartIndex box) const;

  [[nodiscard]] fabplan::AttributeId on_table(fabplan::PartIndex box) const { return on_table_.at(index(box)); }
  [[nodiscard]] fabplan::AttributeId in_slot(fabplan::PartIndex box) const { return in_slot_.at(index(box)); }
  // kMissing when `gripper` is not a gripper of the cell.
  [[nodiscard]] fabplan::AttributeId held(fabplan::PartIndex box, fabplan::ManipulatorId gripper) const;

  [[nodiscard]] fabplan::AttributeType on_table_type() const { return on_table_type_; }
  [[nodiscard]] fabplan::AttributeType in_slot_type() const { return in_slot_type_; }
  [[nodiscard]] fabplan::AttributeType held_type() const { return held_type_; }

  // Every box on the table, the shelf empty; and every box in its slot, nothing held.
  [[nodiscard]] fabplan::Situation initial() const;
  [[nodiscard]] fabplan::Situation goal() const;

  [[nodiscard]] fabplan::AttributeTable& table() { return table_; }
  [[nodiscard]] const fabplan::AttributeTable& table() const { return table_; }

 private:
  [[nodiscard]] static std::size_t index(fabplan::PartIndex box) { return static_cast<std::size_t>(box); }

  ShelfSize size_;
  std::size_t manipulator_count_;
  fabplan::AttributeTable table_;
  fabplan::AttributeType on_table_type_ = 0;
  fabplan::AttributeType in_slot_type_ = 0;
  fabplan::AttributeType held_type_ = 0;
  std::vector<fabplan::AttributeId> fixed_;  // the table's and the shelf's
  std::vector<fabplan::AttributeId> on_table_;
  std::vector<fabplan::AttributeId> in_slot_;
  std::vector<fabplan::AttributeId> held_;  // box * manipulators + gripper; kMissing for robots
};

}  // namespace shelf
