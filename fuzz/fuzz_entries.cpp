#include "fuzz_entries.hpp"

#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/cell/robot_gripper_module.hpp"
#include "fabplan/core/input_error.hpp"
#include "fabplan/formats/apex_mr.hpp"
#include "fabplan/formats/brickgpt.hpp"
#include "fabplan/formats/detect.hpp"
#include "fabplan/io/json_input.hpp"
#include "fabplan/plan/plan_checker.hpp"
#include "fabplan/plan/plan_reader.hpp"
#include "fabplan/plan/plan_writer.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/sim/plan_file.hpp"
#include "fabplan/studgrid/builtin_models.hpp"
#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/ldraw.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "fabplan/view/view_model.hpp"

namespace fabplan::fuzz {
namespace {

constexpr const char* kLdrawName = "fuzz.ldr";
constexpr const char* kJsonName = "fuzz.json";
constexpr std::array<int, 2> kGoalCorner{3, 5};  // a plate-less goal put with `--at 3,5`

// InputError is the readers' clean answer to bad input; everything else propagates.
template <typename Body>
Outcome guarded(Body&& body) {
  try {
    std::forward<Body>(body)();
    return Outcome::kAccepted;
  } catch (const InputError&) {
    return Outcome::kRejected;
  }
}

// A broken invariant: a finding, not bad input.
[[noreturn]] void finding(const std::string& what) { throw std::logic_error("fuzz finding: " + what); }

const studgrid::PartCatalogue& catalogue() {
  static const studgrid::PartCatalogue instance = studgrid::PartCatalogue::builtin_families();
  return instance;
}

studgrid::LdrawModel builtin_model(std::string_view name) {
  const studgrid::BuiltinModel* model = studgrid::find_builtin_model(name);
  if (!model) finding("no built-in model " + std::string(name));
  return studgrid::parse_ldraw(model->text, std::string(name));
}

const studgrid::Layout& house_scene() {
  static const studgrid::Layout instance = studgrid::make_scene_layout(builtin_model("@house-scene.ldr"), catalogue());
  return instance;
}

// The plate a goal with a base plate of its own starts on, as `plan --feeders auto` without a
// scene makes it (src/fabplan/api/inputs.cpp): that plate part, with nothing on it.
studgrid::LdrawPart empty_plate_part(const studgrid::LdrawModel& goal) {
  studgrid::LdrawPart plate;
  plate.part = "4268.dat";
  for (const studgrid::LdrawPart& p : goal.parts) {
    const studgrid::PartShape* shape = catalogue().find(p.part);
    if (shape && shape->kind == studgrid::PartKind::kBaseplate) plate.part = shape->file;
  }
  plate.colour = 71;
  plate.matrix = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  return plate;
}

bool has_base_plate(const studgrid::LdrawModel& model) {
  for (const studgrid::LdrawPart& p : model.parts) {
    const studgrid::PartShape* shape = catalogue().find(p.part);
    if (shape && shape->kind == studgrid::PartKind::kBaseplate) return true;
  }
  return false;
}

// write_ldraw carries generated scenes of catalogue parts in plan files: what it writes of such
// parts must read back. (Parts outside the catalogue, even with names that normalise to nothing,
// never reach it: the layouts refuse them first.)
void check_ldraw_round_trip(const studgrid::LdrawModel& model) {
  for (const studgrid::LdrawPart& p : model.parts) {
    if (!catalogue().find(p.part)) return;
  }
  try {
    const studgrid::LdrawModel again = studgrid::parse_ldraw(studgrid::write_ldraw(model.parts, "fuzz"), "written.ldr");
    if (again.parts.size() != model.parts.size()) finding("write_ldraw then parse_ldraw changed the part count");
  } catch (const InputError& e) {
    finding(std::string("parse_ldraw refused what write_ldraw wrote: ") + e.what());
  }
}

}  // namespace

Outcome run_ldraw_reader(std::string_view input) {
  return guarded([&] {
    const studgrid::LdrawModel model = studgrid::parse_ldraw(input, kLdrawName);
    check_ldraw_round_trip(model);
    // A model may be a good goal and a bad scene, or the reverse: try each on its own.
    guarded([&] {
      const studgrid::Layout scene = studgrid::make_scene_layout(model, catalogue());
      static_cast<void>(studgrid::make_goal_layout(model, catalogue(), scene.plate));
    });
    guarded([&] { static_cast<void>(studgrid::make_goal_layout(model, catalogue(), house_scene().plate)); });
    guarded(
        [&] { static_cast<void>(studgrid::make_goal_layout(model, catalogue(), house_scene().plate, kGoalCorner)); });
  });
}

namespace {

// A goal, the scene it is planned on and its plan, as `fabplan plan` makes them.
struct PlanJob {
  studgrid::Layout goal;
  studgrid::Layout scene;
  std::optional<plan::PlanDocument> document;  // when solved
};

constexpr std::uint64_t kPipelineMaxStates = 2000;
constexpr double kPipelineTimeLimitS = 1.0;

// A goal with its own base plate is planned on that plate, empty, with feeders; one without
// on the house scene's plate, with feeders for what the scene lacks (`plan --feeders auto`).
PlanJob plan_job(const studgrid::LdrawModel& goal_model) {
  PlanJob job;
  sim::PlanFileInfo info;
  info.goal_file = goal_model.path;
  if (has_base_plate(goal_model)) {
    const studgrid::LdrawPart plate = empty_plate_part(goal_model);
    job.scene = studgrid::make_scene_layout(studgrid::LdrawModel{"empty plate", {plate}}, catalogue());
    info.scene_ldraw = studgrid::write_ldraw({plate}, "empty plate for " + goal_model.path);
  } else {
    job.scene = house_scene();
    info.scene_file = "@house-scene.ldr";
  }
  job.goal = studgrid::make_goal_layout(goal_model, catalogue(), job.scene.plate);
  studgrid::StudGridOptions options;
  options.cell = cell::default_cell(1);
  options.feeders = studgrid::feeders_for(job.goal);
  search::SearchLimits limits;
  limits.max_states = kPipelineMaxStates;
  limits.time_limit_s = kPipelineTimeLimitS;
  limits.max_memory_bytes = std::size_t{256} << 20;
  const studgrid::PlanRun run =
      studgrid::plan_stud_grid(job.goal, job.scene, *search::find_config("fast"), limits, options);
  if (run.plan.status != studgrid::PlanStatus::kSolved) return job;
  plan::PlanOptions recorded;
  recorded.grasp = "single";
  recorded.feeders = "auto";
  recorded.robots = 1;
  info.options = recorded;
  job.document = sim::make_plan_document(*run.problem, run.plan, info);
  return job;
}

// What `plan --json` writes, read back as `validate` reads it: the same document, and valid.
void check_written_plan(const PlanJob& job) {
  plan::CheckOptions single;
  single.single_grasp = true;
  plan::require_valid_plan_to_write(job.goal, job.scene, *job.document, catalogue(), kJsonName, single);
  const std::string text = plan::write_plan_text(*job.document);
  plan::PlanDocument back;
  try {
    back = plan::read_plan_text(text, kJsonName);
  } catch (const InputError& e) {
    finding(std::string("the plan reader refused a plan the writer wrote: ") + e.what());
  }
  if (plan::write_plan_text(back) != text) finding("a written plan read back writes differently");
  const plan::CheckResult check = plan::check_plan(job.goal, job.scene, back, catalogue(), single);
  if (!check.valid) finding("a plan read back fails the checker: " + check.message);
}

}  // namespace

Outcome run_plan_pipeline(std::string_view input) {
  if (input.size() > kMaxPipelineBytes) return Outcome::kRejected;
  return guarded([&] {
    const studgrid::LdrawModel model = studgrid::parse_ldraw(input, kLdrawName);
    if (model.parts.size() > kMaxPipelineParts) return;
    const PlanJob job = plan_job(model);
    if (job.document) check_written_plan(job);
  });
}

namespace {

// The goal and scene a plan file names, as `validate` and `view` load them: a built-in goal
// (else the house), the plan's own scene_ldraw, else the goal's built-in scene (else the house's).
struct PlanScene {
  studgrid::Layout goal;
  studgrid::Layout scene;
};

PlanScene plan_scene(const plan::PlanDocument& document) {
  const studgrid::BuiltinModel* builtin = studgrid::find_builtin_model(document.goal_file);
  const std::string goal_name = builtin && !builtin->scene.empty() ? document.goal_file : "@house.ldr";
  const studgrid::BuiltinModel* goal = studgrid::find_builtin_model(goal_name);
  PlanScene out;
  if (document.scene_ldraw) {
    out.scene = studgrid::make_scene_layout(studgrid::parse_ldraw(*document.scene_ldraw, "scene_ldraw"), catalogue());
  } else {
    out.scene = studgrid::make_scene_layout(builtin_model(goal->scene), catalogue());
  }
  const std::optional<std::array<int, 2>> at = document.options ? document.options->at : std::nullopt;
  out.goal = studgrid::make_goal_layout(builtin_model(goal_name), catalogue(), out.scene.plate, at);
  return out;
}

void check_plan_round_trip(const plan::PlanDocument& document) {
  const std::string text = plan::write_plan_text(document);
  try {
    if (!(plan::read_plan_text(text, "written.json") == document)) finding("a plan read, written and read changed");
  } catch (const InputError& e) {
    finding(std::string("the plan reader refused what the writer wrote of a plan it read: ") + e.what());
  }
}

nlohmann::json view_model(const plan::PlanDocument& document, const PlanScene& scene, const nlohmann::json* timeline) {
  view::ViewInput in;
  in.goal = &scene.goal;
  in.scene = &scene.scene;
  in.catalogue = &catalogue();
  in.timeline = timeline;
  return view::make_view_model(document, in);
}

}  // namespace

Outcome run_plan_reader(std::string_view input) {
  return guarded([&] {
    const plan::PlanDocument document = plan::read_plan_text(std::string(input), kJsonName);
    check_plan_round_trip(document);
    const PlanScene scene = plan_scene(document);
    static_cast<void>(plan::check_plan(scene.goal, scene.scene, document, catalogue()));
    view::check_plan_for_view(document, scene.scene, catalogue(), kJsonName);
    static_cast<void>(view_model(document, scene, nullptr).dump());
  });
}

Outcome run_cell_reader(std::string_view input) {
  return guarded([&] {
    const cell::CellDescription cell = cell::parse_cell(std::string(input), kJsonName);
    if (cell.robots.size() != cell.grippers.size()) finding("a cell's robots and grippers differ in number");
    for (const cell::GripperSpec& gripper : cell.grippers) static_cast<void>(gripper.tcp());
  });
}

namespace {

// The plan the timelines of fuzz/corpus/timeline_reader/ were simulated from: the built-in
// diamond on an empty plate with feeders, planned as run_plan_pipeline plans.
struct TimelinePlan {
  PlanJob job;
  PlanScene scene;
};

const TimelinePlan& timeline_plan() {
  static const TimelinePlan instance = [] {
    TimelinePlan out{plan_job(builtin_model("@diamond.ldr")), {}};
    if (!out.job.document) finding("the built-in diamond has no plan");
    out.scene = PlanScene{out.job.goal, out.job.scene};
    return out;
  }();
  return instance;
}

}  // namespace

Outcome run_timeline_reader(std::string_view input) {
  return guarded([&] {
    const nlohmann::json timeline = io::parse_json_text(input, kJsonName);  // as read_json_file does
    const TimelinePlan& plan = timeline_plan();
    view::check_timeline(timeline, *plan.job.document, kJsonName);
    static_cast<void>(view_model(*plan.job.document, plan.scene, &timeline).dump());
  });
}

namespace {

// APEX-MR's brick library (the sizes of its lego_library.json, tests/data/apex-mr/, MIT): the
// fuzzed tasks look their brick_id up in it.
constexpr const char* kApexLibrary =
    R"({"2":{"height":2,"width":4},"3":{"height":2,"width":6},"4":{"height":1,"width":8},"5":{"height":1,"width":4},"6":{"height":1,"width":6},"7":{"height":1,"width":4},"8":{"height":1,"width":4},"9":{"height":1,"width":2},"10":{"height":1,"width":1},"11":{"height":1,"width":2},"12":{"height":2,"width":2}})";

// What a converter wrote must read back as LDraw: its own output is never bad input.
void read_back(const std::string& ldraw) {
  try {
    static_cast<void>(studgrid::parse_ldraw(ldraw, "converted.ldr"));
  } catch (const InputError& e) {
    finding(std::string("parse_ldraw refused what a converter wrote: ") + e.what());
  }
}

}  // namespace

Outcome run_model_formats(std::string_view input) {
  return guarded([&] {
    static const formats::ApexLibrary library = formats::parse_apex_library(kApexLibrary, "lego_library.json");
    switch (formats::detect_model_format(input, kJsonName)) {
      case formats::ModelFormat::kApexMrTask: {
        const formats::ApexModel task = formats::parse_apex_task(input, kJsonName, library);
        read_back(formats::structure_ldraw(formats::apex_goal_structure(task, nullptr), {"fuzzed task"}));
        break;
      }
      case formats::ModelFormat::kApexMrEnvSetup: {
        const formats::ApexModel setup = formats::parse_apex_env_setup(input, kJsonName, library);
        read_back(formats::structure_ldraw(formats::apex_setup_structure(setup), {"fuzzed set-up"}));
        break;
      }
      case formats::ModelFormat::kBrickGpt: {
        const auto bricks = formats::parse_brickgpt(input, "fuzz.txt");
        read_back(formats::structure_ldraw(formats::brickgpt_structure(bricks, "fuzz.txt"), {"fuzzed text"}));
        break;
      }
      case formats::ModelFormat::kLdraw:
        break;  // the ldraw_reader target's
    }
  });
}

std::span<const FuzzTarget> fuzz_targets() {
  static constexpr std::array<FuzzTarget, 6> kTargets{{
      {"ldraw_reader", run_ldraw_reader},
      {"plan_reader", run_plan_reader},
      {"cell_reader", run_cell_reader},
      {"timeline_reader", run_timeline_reader},
      {"plan_pipeline", run_plan_pipeline},
      {"model_formats", run_model_formats},
  }};
  return kTargets;
}

}  // namespace fabplan::fuzz
