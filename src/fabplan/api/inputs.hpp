#pragma once
// Reading the goal and the scene the way every command (and the Python module) needs them: LDraw
// files, APEX-MR and BrickGPT files (or the built-in examples, named @house.ldr, @house-scene.ldr,
// @diamond.ldr, @diamond-scene.ldr), the catalogue with optional extra rows, and the goal mapped
// onto the scene's plate. Bad input throws InputError.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/plan/plan_document.hpp"
#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/ldraw.hpp"

namespace fabplan::api {

struct InputOptions {
  std::string goal = "@house.ldr";              // a file, a built-in @name, or the name of goal_text
  std::optional<std::string> goal_text;         // the goal as text (LDraw, APEX-MR or BrickGPT), named by goal
  std::optional<std::string> scene;             // default: the goal's bundled scene for built-ins
  std::optional<std::string> scene_text;        // scene given as LDraw text (a plan's scene_ldraw)
  std::string scene_text_name = "scene_ldraw";  // names it in messages
  std::optional<std::uint64_t> scatter_seed;
  bool empty_scene = false;  // the goal's plate with nothing on it (parts come from feeders)
  bool scatter_anywhere = false;
  std::optional<std::array<int, 2>> at;
  std::optional<std::string> parts_file;  // extra catalogue rows
  std::vector<std::string> skip_parts;    // --skip-parts: "unknown" and/or part names
  studgrid::LdrawReadOptions read;        // the caps on reading a model (parts, depth)
};

struct Inputs {
  studgrid::PartCatalogue catalogue;
  studgrid::Layout goal;
  studgrid::Layout scene;
  std::string goal_file;
  std::optional<std::string> scene_file;   // null for generated scenes
  std::optional<std::string> scene_ldraw;  // generated scene text
  double parse_ms = 0;
};

// A model file (LDraw, or an APEX-MR or BrickGPT file read as the LDraw it converts to) or a
// built-in @name, with every bad line named at once.
[[nodiscard]] studgrid::LdrawModel read_model(const std::string& path, const studgrid::LdrawReadOptions& read);
// The same for a model given as text; `name` names it in messages.
[[nodiscard]] studgrid::LdrawModel read_model_text(const std::string& text, const std::string& name,
                                                   const studgrid::LdrawReadOptions& read);
// The parts to leave out: as the command line gives them, else as the plan records them.
[[nodiscard]] std::vector<std::string> skip_parts_or_recorded(const std::vector<std::string>& given,
                                                              const plan::PlanOptions& recorded);
// "unknown" and part names, as --skip-parts takes them, for the layout.
[[nodiscard]] studgrid::LayoutOptions layout_options(const std::vector<std::string>& skip_parts);
// One line per part a layout left out, for the user: "farm.ldr:10: left out 31021p01.dat (Duplo Fence ...)".
[[nodiscard]] std::string describe_skipped(const studgrid::Layout& layout);
[[nodiscard]] Inputs load_inputs(const InputOptions& options);
// A file named in a plan: as given when it exists (or is a built-in @name), else beside the plan file.
[[nodiscard]] std::string file_named_in_plan(const std::string& name, const std::string& plan_path);
// How messages name a plan's scene_ldraw: "plan.json (scene_ldraw)", with the line inside it.
[[nodiscard]] std::string scene_ldraw_name(const std::string& plan_path);

// The scene a plan file starts from (the plan's own scene_ldraw when it carries
// one; a relative scene_file from the working folder, else from the plan's).
struct PlanScene {
  studgrid::PartCatalogue catalogue;
  studgrid::Layout scene;
};
[[nodiscard]] PlanScene load_plan_scene(const plan::PlanDocument& plan, const std::string& plan_path,
                                        const std::optional<std::string>& parts_file,
                                        const std::vector<std::string>& skip_parts,
                                        const studgrid::LdrawReadOptions& read);

// The cell a plan runs in: the file; else the built-in cell with `robots` robots (--robots), or
// as many as the plan's cell has. The built-in cell is one cell whichever way its robot count is
// given: with several robots each pick (and its place) goes to the robot that can start it first,
// so `simulate --robots 2` and a plan made with `plan --robots 2` run alike.
struct RunCell {
  cell::CellDescription cell;
  bool reassign = false;
};
// The built-in cell has fingers for the plan's family; a cell whose tool is not the plan's is
// refused.
[[nodiscard]] RunCell plan_cell(const plan::PlanDocument& plan, const std::string& plan_path, const PlanScene& scene,
                                const std::string& cell_file, int robots = 0);

}  // namespace fabplan::api
