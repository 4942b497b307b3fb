// fabplan validate: replay a plan file on the world model and report VALID or
// the first broken rule.

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/input_error.hpp"
#include "exit_codes.hpp"
#include "inputs.hpp"
#include "plan/plan_checker.hpp"
#include "plan/plan_reader.hpp"
#include "run_limits.hpp"

namespace fabplan::app {
namespace {

struct ValidateArgs {
  RunLimits limits;
  std::string goal;
  std::string scene;
  std::string plan;
  bool single_grasp = false;
  std::optional<std::string> parts_file;
  std::vector<int> at;
  std::vector<std::string> skip_parts;
};

int run_validate(const ValidateArgs& a) {
  // The file's shape is the reader's (exit 20 naming the field); the rules on the scene are the checker's.
  const plan::PlanDocument plan = plan::read_plan_file(a.plan);
  // What the plan was made with, unless the command line says otherwise.
  const plan::PlanOptions recorded = plan.options.value_or(plan::PlanOptions{});
  InputOptions options;
  options.goal = a.goal;
  options.parts_file = a.parts_file;
  if (!options.parts_file && recorded.parts_file) options.parts_file = file_named_in_plan(*recorded.parts_file, a.plan);
  options.skip_parts = skip_parts_or_recorded(a.skip_parts, recorded);
  if (a.at.size() == 2) {
    options.at = std::array<int, 2>{a.at[0], a.at[1]};
  } else {
    options.at = recorded.at;
  }
  if (a.scene == "-") {
    if (!plan.scene_ldraw) throw InputError(a.plan, 0, "no scene file given ('-') and the plan carries no scene_ldraw");
    options.scene_text = *plan.scene_ldraw;
    options.scene_text_name = scene_ldraw_name(a.plan);
  } else {
    options.scene = a.scene;
  }
  const Inputs in = load_inputs(options);
  plan::CheckOptions check;
  check.single_grasp = a.single_grasp || recorded.grasp == "single";
  const plan::CheckResult result = plan::check_plan(in.goal, in.scene, plan, in.catalogue, check);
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
  sub->add_flag("--single-grasp", args->single_grasp,
                "also require that every pick lifts exactly one part (default: as the plan was made, --grasp)");
  sub->add_option("--parts", args->parts_file, "extra part catalogue rows (TSV); default: the plan's own options");
  sub->add_option("--at", args->at,
                  "stud cell I J of the minimum corner of a goal without a base plate; default: the plan's own options")
      ->expected(2)
      ->delimiter(',');
  add_skip_parts_option(*sub, args->skip_parts, true);
  add_run_limit_options(*sub, args->limits);
  return [args] {
    enforce_run_limits(args->limits);
    return run_validate(*args);
  };
}

}  // namespace fabplan::app
