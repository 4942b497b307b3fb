#pragma once
// The shelf domain put together: the cell, the attributes and one of each module, owned here,
// and a PlanningProblem that points at them (the problem owns nothing, so the domain must
// outlive every search on it).

#include <vector>

#include "back_first_filter.hpp"
#include "fabplan/core/manipulator.hpp"
#include "fabplan/core/planning_problem.hpp"
#include "free_gripper_module.hpp"
#include "shelf_attributes.hpp"
#include "shelf_model.hpp"
#include "shelf_skills.hpp"

namespace shelf {

class ShelfDomain {
 public:
  ShelfDomain(ShelfSize size, int robots);
  ShelfDomain(const ShelfDomain&) = delete;
  ShelfDomain& operator=(const ShelfDomain&) = delete;

  // Every box on the table to every box in its slot, with the pick and place skills, the
  // free-gripper module and the back-first filter.
  [[nodiscard]] fabplan::PlanningProblem problem();

  [[nodiscard]] const ShelfAttributes& attributes() const { return attributes_; }
  [[nodiscard]] const std::vector<fabplan::Manipulator>& manipulators() const { return manipulators_; }

 private:
  // In this order: each is built from the ones above it.
  std::vector<fabplan::Manipulator> manipulators_;
  ShelfAttributes attributes_;
  ShelfModel model_;
  PickSkill pick_;
  PlaceSkill place_;
  FreeGripperModule grippers_;
  BackFirstFilter filter_;
};

}  // namespace shelf
