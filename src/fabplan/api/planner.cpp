#include "fabplan/api/planner.hpp"

#include "fabplan/core/input_error.hpp"
#include "fabplan/plan/plan_checker.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/sim/plan_file.hpp"
#include "fabplan/studgrid/cell_options.hpp"

namespace fabplan::api {
namespace {

void tell(const PlanRequest& request, const char* phase) {
  if (request.on_phase) request.on_phase(phase);
}

search::SearchConfig config_of(const PlanRequest& request) {
  const search::SearchConfig* base = search::find_config(request.config);
  if (!base) throw InputError("--config", 0, "unknown configuration '" + request.config + "' (known: fast, paper)");
  search::SearchConfig config = *base;
  if (!request.deadlock_prediction) config.deadlock_prediction = false;
  if (!request.bottom_up) config.bottom_up = false;
  return config;
}

void check_choices(const PlanRequest& request) {
  if (!request.feeders.empty() && request.feeders != "auto") {
    throw InputError("--feeders", 0, "unknown feeder set-up '" + request.feeders + "' (known: auto)");
  }
  if (request.grasp != "single" && request.grasp != "multi") {
    throw InputError("--grasp", 0, "unknown grasp '" + request.grasp + "' (known: single, multi)");
  }
  if (request.cell_file.empty() && (request.robots < 1 || request.robots > 8)) {
    throw InputError("--robots", 0, "the built-in cell has 1 to 8 robots, not " + std::to_string(request.robots));
  }
}

}  // namespace

std::unique_ptr<PlannedModel> plan_model(PlanRequest request) {
  check_choices(request);
  auto out = std::make_unique<PlannedModel>();
  out->config = config_of(request);
  out->multi_grasp = request.grasp == "multi";
  std::optional<cell::CellDescription> cell_file;
  if (!request.cell_file.empty()) cell_file = cell::read_cell_file(request.cell_file);
  // Feeders and no scene: every part comes from a feeder onto an empty plate.
  InputOptions& input = request.input;
  const bool any_feeders = !request.feeders.empty() || (cell_file && !cell_file->feeders.empty());
  if (any_feeders && !input.scene && !input.scene_text && !input.scatter_seed) input.empty_scene = true;

  tell(request, "reading the inputs");
  out->inputs = load_inputs(input);
  const Inputs& in = out->inputs;
  studgrid::StudGridOptions options;
  options.multi_grasp = out->multi_grasp;
  // Without a cell file, the built-in cell with fingers for the model's family.
  const studgrid::StudGridFamily& family = *in.scene.plate.shape->family;
  out->cell = cell_file ? *cell_file : cell::default_cell_description(request.robots, family.name);
  studgrid::apply_cell(out->cell, cell_file ? request.cell_file : "the built-in cell", in.catalogue, family, options);
  if (request.feeders == "auto") studgrid::add_auto_feeders(in.goal, options.feeders);
  // Reachability: on with a cell file (its kinematics), with `reach` for the built-in cell.
  const bool reach = request.cell_file.empty() ? request.reach : !request.no_reach;
  if (reach) options.robot_cell = &out->cell;
  tell(request, "searching");
  const search::SearchLimits limits =
      request.limits_at_search ? request.limits_at_search(request.limits) : request.limits;
  out->run = studgrid::plan_stud_grid(in.goal, in.scene, out->config, limits, options);
  return out;
}

plan::PlanDocument plan_document(const PlannedModel& planned, const PlanRequest& request, const std::string& name) {
  const Inputs& in = planned.inputs;
  sim::PlanFileInfo info{in.goal_file, in.scene_file, in.scene_ldraw, in.parse_ms, std::nullopt};
  // The options that change the problem travel with the plan (docs/plan-format.md).
  plan::PlanOptions recorded;
  recorded.at = request.input.at;
  recorded.parts_file = request.input.parts_file;
  recorded.skip_parts = request.input.skip_parts;
  recorded.grasp = request.grasp;
  if (!request.feeders.empty()) recorded.feeders = request.feeders;
  if (!request.cell_file.empty()) {
    recorded.cell_file = request.cell_file;
  } else {
    recorded.robots = request.robots;
  }
  info.options = recorded;
  plan::PlanDocument document = sim::make_plan_document(*planned.run.problem, planned.plan(), info);
  if (planned.solved()) {
    plan::CheckOptions check;
    check.single_grasp = !planned.multi_grasp;
    plan::require_valid_plan_to_write(in.goal, in.scene, document, in.catalogue, name, check);
  }
  return document;
}

}  // namespace fabplan::api
