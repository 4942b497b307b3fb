// fabplan validate: replay a plan file on the world model and report VALID or
// the first broken rule.

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "fabplan/api/plan_files.hpp"
#include "fabplan/core/input_error.hpp"
#include "fabplan/plan/plan_checker.hpp"
#include "fabplan/plan/plan_reader.hpp"
#include "option_checks.hpp"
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
  api::ValidateRequest request;
  request.read = ldraw_read_options();
  request.goal = a.goal;
  request.scene = a.scene;  // "-": the plan's own scene_ldraw
  request.parts_file = a.parts_file;
  if (a.at.size() == 2) request.at = std::array<int, 2>{a.at[0], a.at[1]};
  request.skip_parts = a.skip_parts;
  request.single_grasp = a.single_grasp;
  const plan::CheckResult result = api::validate_plan(plan, a.plan, request);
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
