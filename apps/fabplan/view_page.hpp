#pragma once
// Writing the viewer page (fabplan view, fabplan plan --view) and reading the
// inputs a plan file names (also for fabplan instructions).

#include <CLI/CLI.hpp>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fabplan/api/inputs.hpp"
#include "fabplan/plan/plan_document.hpp"
#include "run_limits.hpp"

namespace fabplan::app {

// True when the viewer's bundle (viewer/dist/viewer.js) was built into the program.
[[nodiscard]] bool viewer_available();

// The goal and scene a plan file names (goal_file; scene_ldraw or scene_file, found
// as given or beside the plan file), read as fabplan plan read them.
// The arguments of the commands that read a plan file (view, instructions).
struct PlanFileArgs {
  std::string plan;
  RunLimits limits;
  std::vector<int> at;
  std::optional<std::string> parts_file;
  std::vector<std::string> skip_parts;
};
[[nodiscard]] api::Inputs load_plan_inputs(const plan::PlanDocument& plan, const PlanFileArgs& args);
void add_plan_file_options(CLI::App& sub, PlanFileArgs& args);

// The viewer's model of a plan (and a timeline, may be null), after checking both.
[[nodiscard]] nlohmann::json checked_view_model(const api::Inputs& in, const plan::PlanDocument& plan,
                                                const std::string& plan_source, const nlohmann::json* timeline,
                                                const std::string& timeline_source);

// Writes the self-contained page for a plan (and a timeline, may be null) to path.
// Throws InputError for a plan or timeline the viewer cannot show, or an unwritable path.
void write_view_page(const api::Inputs& in, const plan::PlanDocument& plan, const std::string& plan_source,
                     const nlohmann::json* timeline, const std::string& timeline_source, const std::string& path);

// The message for a program built without the viewer (exit kExitNoViewer).
[[nodiscard]] std::string viewer_missing_message();

}  // namespace fabplan::app
