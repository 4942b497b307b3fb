#include "back_first_filter.hpp"

#include "shelf_skills.hpp"

namespace shelf {

bool BackFirstFilter::rejects(const fabplan::Situation& /*parent*/, const fabplan::ProcessAction& action,
                              const fabplan::Situation& /*child*/) const {
  // Only a place fills a slot. The parent passed this filter, so no slot was walled off before:
  // the child is doomed exactly when the new box has an empty slot behind it (whose box, which
  // belongs there and nowhere else, is then not placed yet either).
  if (action.kind != kPlace) return false;
  const fabplan::PartIndex box = action.parameters<BoxParameters>().box;
  const int column = attributes_->column_of(box);
  for (int depth = 0; depth < attributes_->depth_of(box); ++depth) {
    if (!model_->filled(column, depth)) return true;
  }
  return false;
}

}  // namespace shelf
