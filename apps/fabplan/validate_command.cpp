// fabplan validate: replay a plan file on the world model and report VALID or
// the first broken rule.

#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/input_error.hpp"
#include "exit_codes.hpp"
#include "inputs.hpp"
#include "sim/plan_checker.hpp"

namespace fabplan::app {
namespace {

struct ValidateArgs {
  std::string goal;
  std::string scene;
  std::string plan;
  bool single_grasp = false;
  std::optional<std::string> parts_file;
};

int run_validate(const ValidateArgs& a) {
  const nlohmann::json plan = read_json_file(a.plan);
  InputOptions options;
  options.goal = a.goal;
  options.parts_file = a.parts_file;
  if (a.scene == "-") {
    if (!plan.contains("scene_ldraw") || !plan["scene_ldraw"].is_string()) {
      throw InputError(a.plan, 0, "no scene file given ('-') and the plan carries no scene_ldraw");
    }
    options.scene_text = plan["scene_ldraw"].get<std::string>();
  } else {
    options.scene = a.scene;
  }
  const Inputs in = load_inputs(options);
  sim::CheckOptions check;
  check.single_grasp = a.single_grasp;
  const sim::CheckResult result = sim::check_plan(in.goal, in.scene, plan, in.catalogue, check);
  if (result.valid) {
    std::cout << result.message << "\n";
    return kExitSolved;
  }
  std::cout << "INVALID: " << result.message << "\n";
  return kExitPlanInvalid;
}

}  // namespace

Command add_validate_command(CLI::App& app) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* sub = app.add_subcommand(
      "validate", "replay a plan on the world model: prints VALID (exit 0) or the first broken rule (exit 1)");
  sub->add_option("goal", args->goal, "goal model (.ldr/.mpd or @house.ldr)")->required();
  sub->add_option("scene", args->scene, "initial scene, or '-' for the plan's own scene_ldraw")->required();
  sub->add_option("plan", args->plan, "plan file (fabplan.plan/1)")->required();
  sub->add_flag("--single-grasp", args->single_grasp, "also require that every pick lifts exactly one part");
  sub->add_option("--parts", args->parts_file, "extra part catalogue rows (TSV)");
  return [args] { return run_validate(*args); };
}

}  // namespace fabplan::app
