#pragma once
// Deadlock prediction for the shelf: boxes only ever go from the table into the shelf, never
// back, so a box placed in front of an empty slot walls that slot off for good. The filter drops
// such a situation as soon as it is generated instead of letting the search explore it.

#include <string_view>

#include "fabplan/core/modules.hpp"
#include "shelf_attributes.hpp"
#include "shelf_model.hpp"

namespace shelf {

class BackFirstFilter final : public fabplan::SituationFilter {
 public:
  BackFirstFilter(const ShelfAttributes& attributes, const ShelfModel& model)
      : attributes_(&attributes), model_(&model) {}
  [[nodiscard]] std::string_view name() const override { return "shelf.back-first"; }
  [[nodiscard]] bool rejects(const fabplan::Situation& parent, const fabplan::ProcessAction& action,
                             const fabplan::Situation& child) const override;

 private:
  const ShelfAttributes* attributes_;
  const ShelfModel* model_;  // loaded with the parent when the search asks
};

}  // namespace shelf
