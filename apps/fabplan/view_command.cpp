// fabplan view: one self-contained HTML page that shows a plan in 3D.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string_view>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "fabplan/api/inputs.hpp"
#include "fabplan/core/input_error.hpp"
#include "fabplan/io/file_write.hpp"
#include "fabplan/io/json_input.hpp"
#include "fabplan/plan/plan_reader.hpp"
#include "fabplan/view/view_model.hpp"
#include "option_checks.hpp"
#include "view_page.hpp"

#if FABPLAN_HAVE_VIEWER
namespace fabplan::embedded {
std::string_view viewer_bundle_js();
}  // namespace fabplan::embedded
#endif

namespace fabplan::app {

bool viewer_available() { return FABPLAN_HAVE_VIEWER != 0; }

std::string viewer_missing_message() {
  return "this fabplan was built without the viewer: viewer/dist/viewer.js did not exist when it was built. "
         "Run scripts/setup.sh (it runs 'npm ci' and 'npm run build' in viewer/), then build fabplan again";
}

namespace {

std::string_view bundle() {
#if FABPLAN_HAVE_VIEWER
  return embedded::viewer_bundle_js();
#else
  return {};
#endif
}

struct ViewArgs {
  PlanFileArgs file;
  std::string timeline;
  std::string out;
};

int run_view(const ViewArgs& a) {
  if (!viewer_available()) {
    std::cerr << "fabplan: " << viewer_missing_message() << "\n";
    return kExitNoViewer;
  }
  const plan::PlanDocument plan = plan::read_plan_file(a.file.plan);
  const api::Inputs in = load_plan_inputs(plan, a.file);
  nlohmann::json timeline;
  if (!a.timeline.empty()) timeline = io::read_json_file(a.timeline);
  write_view_page(in, plan, a.file.plan, a.timeline.empty() ? nullptr : &timeline, a.timeline, a.out);
  std::cout << "Viewer page: " << a.out << "\n";
  return kExitSolved;
}

}  // namespace

api::Inputs load_plan_inputs(const plan::PlanDocument& plan, const PlanFileArgs& args) {
  // What the plan was made with (--at, --parts, --skip-parts), unless the command line says otherwise.
  const plan::PlanOptions recorded = plan.options.value_or(plan::PlanOptions{});
  const std::string& plan_path = args.plan;
  const std::vector<int>& at = args.at;
  api::InputOptions options;
  options.read = ldraw_read_options();
  options.goal = api::file_named_in_plan(plan.goal_file, plan_path);
  options.parts_file = args.parts_file;
  options.skip_parts = api::skip_parts_or_recorded(args.skip_parts, recorded);
  if (!options.parts_file && recorded.parts_file)
    options.parts_file = api::file_named_in_plan(*recorded.parts_file, plan_path);
  options.at = at.size() == 2 ? std::optional<std::array<int, 2>>(std::array<int, 2>{at[0], at[1]}) : recorded.at;
  if (plan.scene_ldraw) {
    options.scene_text = *plan.scene_ldraw;
    options.scene_text_name = api::scene_ldraw_name(plan_path);
  } else if (plan.scene_file) {
    options.scene = api::file_named_in_plan(*plan.scene_file, plan_path);
  } else {
    throw InputError(plan_path, 0, "not a plan: neither scene_file nor scene_ldraw");
  }
  return api::load_inputs(options);
}

void add_plan_file_options(CLI::App& sub, PlanFileArgs& args) {
  sub.add_option("plan", args.plan, "plan file (fabplan.plan/1)")->required();
  sub.add_option("--at", args.at,
                 "stud cell I J of a plate-less goal's corner; default: as the plan records it (plan --at)")
      ->expected(2)
      ->delimiter(',');
  sub.add_option("--parts", args.parts_file,
                 "extra part catalogue rows (TSV); default: as the plan records it (plan --parts)");
  add_skip_parts_option(sub, args.skip_parts, true);
  add_run_limit_options(sub, args.limits);
}

nlohmann::json checked_view_model(const api::Inputs& in, const plan::PlanDocument& plan, const std::string& plan_source,
                                  const nlohmann::json* timeline, const std::string& timeline_source) {
  view::check_plan_for_view(plan, in.scene, in.catalogue, plan_source);
  if (timeline) view::check_timeline(*timeline, plan, timeline_source);
  view::ViewInput vi;
  vi.goal = &in.goal;
  vi.scene = &in.scene;
  vi.catalogue = &in.catalogue;
  vi.timeline = timeline;
  return view::make_view_model(plan, vi);
}

void write_view_page(const api::Inputs& in, const plan::PlanDocument& plan, const std::string& plan_source,
                     const nlohmann::json* timeline, const std::string& timeline_source, const std::string& path) {
  const nlohmann::json model = checked_view_model(in, plan, plan_source, timeline, timeline_source);
  const std::string title = "fabplan: " + plan.goal_file;
  set_phase("writing the page");
  const std::string page = view::make_view_page(model, bundle(), title);
  io::write_file(path, page);  // whole or not at all, never through a link
}

Command add_view_command(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* sub = app.add_subcommand(
      "view", "write one self-contained HTML page that shows the plan in 3D (plate, bricks, goal, robots)");
  add_plan_file_options(*sub, args->file);
  sub->add_option("--timeline", args->timeline, "timeline file (fabplan.timeline/1) whose robots drive the parts");
  sub->add_option("-o,--output", args->out, "the page to write (.html)")->required();
  return [args] {
    enforce_run_limits(args->file.limits);
    return run_view(*args);
  };
}

}  // namespace fabplan::app
