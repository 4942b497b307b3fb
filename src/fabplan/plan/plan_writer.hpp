#pragma once
// The one writer of plan files: a PlanDocument as fabplan.plan/1 JSON. Integral
// numbers are written as integers, so poses read like LDraw lines.

#include <string>

#include <nlohmann/json.hpp>

#include "fabplan/plan/plan_document.hpp"

namespace fabplan::plan {

[[nodiscard]] nlohmann::json write_plan(const PlanDocument& plan);

// The file's text: write_plan, indented by one space a level, with a final newline.
[[nodiscard]] std::string write_plan_text(const PlanDocument& plan);

}  // namespace fabplan::plan
