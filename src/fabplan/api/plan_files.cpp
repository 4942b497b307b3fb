#include "fabplan/api/plan_files.hpp"

#include "fabplan/core/input_error.hpp"

namespace fabplan::api {

plan::CheckResult validate_plan(const plan::PlanDocument& plan, const std::string& plan_path,
                                const ValidateRequest& request) {
  const plan::PlanOptions recorded = plan.options.value_or(plan::PlanOptions{});
  InputOptions options;
  options.read = request.read;
  options.goal = request.goal.empty() ? file_named_in_plan(plan.goal_file, plan_path) : request.goal;
  options.parts_file = request.parts_file;
  if (!options.parts_file && recorded.parts_file)
    options.parts_file = file_named_in_plan(*recorded.parts_file, plan_path);
  options.skip_parts = skip_parts_or_recorded(request.skip_parts, recorded);
  options.at = request.at ? request.at : recorded.at;
  const bool own_scene = !request.scene || *request.scene == "-";
  if (own_scene && plan.scene_ldraw) {
    options.scene_text = *plan.scene_ldraw;
    options.scene_text_name = scene_ldraw_name(plan_path);
  } else if (own_scene && request.scene) {
    throw InputError(plan_path, 0, "no scene file given ('-') and the plan carries no scene_ldraw");
  } else if (own_scene) {
    if (!plan.scene_file)
      throw InputError(plan_path, 0, "scene_file: the plan names no scene and carries no scene_ldraw");
    options.scene = file_named_in_plan(*plan.scene_file, plan_path);
  } else {
    options.scene = *request.scene;
  }
  const Inputs in = load_inputs(options);
  plan::CheckOptions check;
  check.single_grasp = request.single_grasp || recorded.grasp == "single";
  return plan::check_plan(in.goal, in.scene, plan, in.catalogue, check);
}

SimulatedPlan simulate_plan(const plan::PlanDocument& plan, const std::string& plan_path,
                            const SimulateRequest& request) {
  const plan::PlanOptions recorded = plan.options.value_or(plan::PlanOptions{});
  std::optional<std::string> parts_file = request.parts_file;
  if (!parts_file && recorded.parts_file) parts_file = file_named_in_plan(*recorded.parts_file, plan_path);
  SimulatedPlan out;
  out.cell_file = request.cell_file;
  if (out.cell_file.empty() && recorded.cell_file && request.robots == 0) {
    out.cell_file = file_named_in_plan(*recorded.cell_file, plan_path);
  }
  out.scene =
      load_plan_scene(plan, plan_path, parts_file, skip_parts_or_recorded(request.skip_parts, recorded), request.read);
  RunCell run_cell = plan_cell(plan, plan_path, out.scene, out.cell_file, request.robots);
  out.cell = std::move(run_cell.cell);
  const bool reassign = (request.reassign || run_cell.reassign) && !request.keep_robots;
  out.simulation = sim::simulate_plan(plan, plan_path, out.scene.scene, out.scene.catalogue, out.cell, reassign);
  return out;
}

}  // namespace fabplan::api
