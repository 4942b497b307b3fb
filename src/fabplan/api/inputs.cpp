#include "fabplan/api/inputs.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>

#include "fabplan/core/input_error.hpp"
#include "fabplan/formats/apex_mr.hpp"
#include "fabplan/formats/detect.hpp"
#include "fabplan/io/file_read.hpp"
#include "fabplan/studgrid/builtin_models.hpp"
#include "fabplan/studgrid/scatter.hpp"

namespace fabplan::api {
namespace {

// "dir/house.ldr" -> "dir/house-scene.ldr" when that file exists.
// An APEX-MR task (assembly_tasks/NAME.json) starts from ../env_setup/env_setup_NAME.json.
std::optional<std::string> sibling_scene(const std::string& goal) {
  if (auto setup = formats::apex_env_setup_for_task(goal)) return setup;
  const std::filesystem::path path(goal);
  if (path.extension().empty()) return std::nullopt;
  std::filesystem::path scene = path;
  scene.replace_filename(path.stem().string() + "-scene" + path.extension().string());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(scene, ec)) return std::nullopt;
  return scene.string();
}

// Every model read here goes to a layout, which names the reader's bad lines with its own: one
// run shows every problem.
studgrid::LdrawReadOptions model_read_options(const studgrid::LdrawReadOptions& read) {
  studgrid::LdrawReadOptions options = read;
  options.keep_going = true;
  return options;
}

}  // namespace

studgrid::LdrawModel read_model(const std::string& path, const studgrid::LdrawReadOptions& read) {
  if (const studgrid::BuiltinModel* b = studgrid::find_builtin_model(path))
    return studgrid::parse_ldraw(b->text, path, model_read_options(read));
  if (!path.empty() && path[0] == '@') {
    throw InputError(path, 0, "no such built-in example (there are " + studgrid::builtin_model_names() + ")");
  }
  return read_model_text(io::read_input_file(path), path, read);
}

studgrid::LdrawModel read_model_text(const std::string& text, const std::string& name,
                                     const studgrid::LdrawReadOptions& read) {
  // APEX-MR and BrickGPT files are recognised by content and read as the LDraw they convert to.
  if (const auto converted = formats::convert_to_ldraw(text, name)) {
    return studgrid::parse_ldraw(converted->ldraw, name + " (as LDraw)", model_read_options(read));
  }
  return studgrid::parse_ldraw(text, name, model_read_options(read));
}

std::vector<std::string> skip_parts_or_recorded(const std::vector<std::string>& given,
                                                const plan::PlanOptions& recorded) {
  return given.empty() ? recorded.skip_parts : given;
}

studgrid::LayoutOptions layout_options(const std::vector<std::string>& skip_parts) {
  studgrid::LayoutOptions out;
  for (const std::string& name : skip_parts) {
    if (name == "unknown") {
      out.skip.unknown = true;
    } else {
      out.skip.names.push_back(name);
    }
  }
  return out;
}

std::string describe_skipped(const studgrid::Layout& layout) {
  std::string out;
  for (const studgrid::SkippedPart& p : layout.skipped) {
    out += p.file + ":" + std::to_string(p.line) + ": left out " + p.part + " (" + p.title + ")\n";
  }
  return out;
}

namespace {

// The DUPLO table, and every family's when a part is not a DUPLO brick (so a DUPLO model pays
// nothing for reading the much longer System table).
template <typename Parts, typename NameOf>
studgrid::PartCatalogue catalogue_for(const Parts& parts, NameOf name_of) {
  studgrid::PartCatalogue duplo_only = studgrid::PartCatalogue::builtin();
  const bool all_duplo =
      std::all_of(parts.begin(), parts.end(), [&](const auto& p) { return duplo_only.find(name_of(p)) != nullptr; });
  return all_duplo ? duplo_only : studgrid::PartCatalogue::builtin_families();
}

studgrid::PartCatalogue catalogue_for(const studgrid::LdrawModel& goal) {
  return catalogue_for(goal.parts, [](const studgrid::LdrawPart& p) -> const std::string& { return p.part; });
}

}  // namespace

Inputs load_inputs(const InputOptions& options) {
  const studgrid::LayoutOptions layout = layout_options(options.skip_parts);
  const auto start = std::chrono::steady_clock::now();
  Inputs in;
  in.goal_file = options.goal;
  const studgrid::LdrawModel goal_model = options.goal_text
                                              ? read_model_text(*options.goal_text, options.goal, options.read)
                                              : read_model(options.goal, options.read);
  in.catalogue = catalogue_for(goal_model);
  if (options.parts_file) {
    in.catalogue.merge(
        studgrid::PartCatalogue::from_tsv(io::read_input_file(*options.parts_file), *options.parts_file));
  }

  if (options.scatter_seed || options.empty_scene) {
    // The generated scene's plates: the goal's own, else the 24x24 plate.
    const std::vector<studgrid::LdrawPart> plates = studgrid::plates_for_goal(goal_model, in.catalogue);
    const studgrid::Layout plate_only =
        studgrid::make_scene_layout(studgrid::LdrawModel{"scatter", plates}, in.catalogue);
    in.goal = studgrid::make_goal_layout(goal_model, in.catalogue, plate_only.plate, options.at, layout);
    if (!options.scatter_seed) {
      in.scene = plate_only;
      in.scene_ldraw = studgrid::write_ldraw(plates, "empty plate for " + options.goal);
      in.parse_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      return in;
    }
    const auto parts = studgrid::scatter_scene(in.goal, *options.scatter_seed, options.scatter_anywhere);
    const std::string name = "scatter-" + std::to_string(*options.scatter_seed) + ".ldr";
    in.scene_ldraw = studgrid::write_ldraw(
        parts, "fabplan scatter scene, seed " + std::to_string(*options.scatter_seed) + ", for " + options.goal);
    in.scene = studgrid::make_scene_layout(studgrid::parse_ldraw(*in.scene_ldraw, name), in.catalogue);
  } else {
    studgrid::LdrawModel scene_model;
    if (options.scene_text) {
      scene_model =
          studgrid::parse_ldraw(*options.scene_text, options.scene_text_name, model_read_options(options.read));
    } else {
      std::string scene = options.scene.value_or("");
      if (scene.empty()) {
        // A built-in model's scene, or NAME-scene.ldr beside NAME.ldr.
        const studgrid::BuiltinModel* b = studgrid::find_builtin_model(options.goal);
        if (b && !b->scene.empty()) {
          scene = std::string(b->scene);
        } else if (const auto sibling = sibling_scene(options.goal)) {
          scene = *sibling;
        } else {
          throw InputError(options.goal, 0, "no scene given: use --scene FILE or --scatter SEED");
        }
      }
      in.scene_file = scene;
      scene_model = read_model(scene, options.read);
    }
    in.scene = studgrid::make_scene_layout(scene_model, in.catalogue, layout);
    in.goal = studgrid::make_goal_layout(goal_model, in.catalogue, in.scene.plate, options.at, layout);
  }
  in.parse_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return in;
}

std::string file_named_in_plan(const std::string& name, const std::string& plan_path) {
  // error_code: a name the system cannot take (too long, say) is then not found, and reading it
  // says why; it is not an internal error.
  std::error_code ec;
  if (name.empty() || name.front() == '@' || std::filesystem::exists(name, ec)) return name;
  const std::filesystem::path other = std::filesystem::path(plan_path).parent_path() / name;
  return std::filesystem::exists(other, ec) ? other.string() : name;
}

std::string scene_ldraw_name(const std::string& plan_path) { return plan_path + " (scene_ldraw)"; }

PlanScene load_plan_scene(const plan::PlanDocument& plan, const std::string& plan_path,
                          const std::optional<std::string>& parts_file, const std::vector<std::string>& skip_parts,
                          const studgrid::LdrawReadOptions& read) {
  const studgrid::LayoutOptions layout = layout_options(skip_parts);
  if (plan.status != plan::PlanStatus::kSolved) {
    throw InputError(plan_path, 0,
                     std::string("status: the plan is not solved (\"") + plan::to_string(plan.status) + "\")");
  }
  PlanScene out;
  out.catalogue = catalogue_for(plan.parts, [](const plan::PlanPart& p) -> const std::string& { return p.part; });
  if (parts_file) out.catalogue.merge(studgrid::PartCatalogue::from_tsv(io::read_input_file(*parts_file), *parts_file));
  if (plan.scene_ldraw) {
    out.scene = studgrid::make_scene_layout(
        studgrid::parse_ldraw(*plan.scene_ldraw, scene_ldraw_name(plan_path), model_read_options(read)), out.catalogue,
        layout);
    return out;
  }
  if (!plan.scene_file) {
    throw InputError(plan_path, 0, "scene_file: the plan names no scene and carries no scene_ldraw");
  }
  const std::string scene = file_named_in_plan(*plan.scene_file, plan_path);
  out.scene = studgrid::make_scene_layout(read_model(scene, read), out.catalogue, layout);
  return out;
}

namespace {

// A plan made with one tool is not run with the other: its grips would not fit.
void check_plan_tools(const plan::PlanDocument& plan, const std::string& plan_path, const cell::CellDescription& cell,
                      const std::string& cell_name) {
  const bool top = std::any_of(plan.manipulators.begin(), plan.manipulators.end(), [](const plan::PlanManipulator& m) {
    return m.tool == plan::GripperTool::kInsertTwist;
  });
  for (const cell::GripperSpec& g : cell.grippers) {
    if (g.top_tool() == top) continue;
    throw InputError(plan_path, 0,
                     std::string("the plan was made for ") + (top ? "an insert_twist top tool" : "side jaws") +
                         ", but gripper " + g.name + " of " + cell_name + " is " +
                         (g.top_tool() ? "an insert_twist top tool" : "a WSG 50 with side jaws"));
  }
}

}  // namespace

RunCell plan_cell(const plan::PlanDocument& plan, const std::string& plan_path, const PlanScene& scene,
                  const std::string& cell_file, int robots) {
  RunCell out;
  if (!cell_file.empty()) {
    out.cell = cell::read_cell_file(cell_file);
  } else {
    if (robots <= 0) {
      robots = static_cast<int>(
          std::count_if(plan.manipulators.begin(), plan.manipulators.end(),
                        [](const plan::PlanManipulator& m) { return m.kind == ManipulatorKind::kRobot; }));
      robots = std::max(1, robots);
    }
    // The built-in cell, with fingers for the plan's family.
    out.cell = cell::default_cell_description(robots, scene.scene.plate.shape->family->name);
  }
  // The search gives a step to a robot that can do it, not to the one free first: with several
  // robots, each pick (and its place) goes to the one that can start it first.
  out.reassign = out.cell.robots.size() > 1;
  check_plan_tools(plan, plan_path, out.cell, cell_file.empty() ? "the built-in cell" : cell_file);
  return out;
}

}  // namespace fabplan::api
