#pragma once
// The one reader of plan files: checks the whole file once (types, required
// fields, ranges, enum values) and gives the typed PlanDocument. A field that
// breaks the format throws InputError(file, 0, "steps[1].manipulators: must be a
// list of strings, not true"), naming the field as a path from the top.
// The plan's rules on a scene (plan-format.md "What makes a plan valid") are
// the checker's, not the reader's.

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "fabplan/plan/plan_document.hpp"

namespace fabplan::plan {

[[nodiscard]] PlanDocument read_plan(const nlohmann::json& plan, const std::string& file_name);
// The text of a plan file (InputError with the line when it is not JSON).
[[nodiscard]] PlanDocument read_plan_text(const std::string& text, const std::string& file_name);
[[nodiscard]] PlanDocument read_plan_file(const std::string& path);

// Only the plan's "options" (nullopt when it records none), checked as read_plan checks them:
// for commands that hand the rest of the file to the checker as it is.
[[nodiscard]] std::optional<PlanOptions> read_plan_options(const nlohmann::json& plan, const std::string& file_name);

}  // namespace fabplan::plan
