#include "shelf_domain.hpp"

namespace shelf {

ShelfDomain::ShelfDomain(ShelfSize size, int robots)
    : manipulators_(shelf_cell(robots)),
      attributes_(size, manipulators_),
      model_(attributes_),
      pick_(attributes_, model_),
      place_(attributes_, model_),
      grippers_(manipulators_),
      filter_(attributes_, model_) {}

fabplan::PlanningProblem ShelfDomain::problem() {
  fabplan::PlanningProblem p;
  p.attributes = &attributes_.table();
  p.part_count = attributes_.part_count();
  p.manipulators = manipulators_;
  p.initial = attributes_.initial();
  p.goal = attributes_.goal();
  p.model = &model_;
  p.skills = {&pick_, &place_};
  p.manipulator_module = &grippers_;
  p.filters = {&filter_};
  return p;
}

}  // namespace shelf
