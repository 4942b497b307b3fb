// fabplan export: robot programs for a plan, from its simulation in the cell:
// KUKA KRL (.src + .dat per robot) and URScript.

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "fabplan/api/plan_files.hpp"
#include "fabplan/core/input_error.hpp"
#include "fabplan/exec/program_export.hpp"
#include "fabplan/io/file_write.hpp"
#include "fabplan/plan/plan_reader.hpp"
#include "fabplan/sim/simulation.hpp"
#include "option_checks.hpp"
#include "run_limits.hpp"

namespace fabplan::app {
namespace {

struct ExportArgs {
  RunLimits limits;
  std::string plan;
  std::string cell_file;
  std::string krl_dir;
  std::string urscript;
  std::optional<std::string> parts_file;
  std::vector<std::string> skip_parts;
  bool force = false;
};

// One file of a robot's program, made before any is written.
struct ProgramFile {
  std::filesystem::path path;
  std::string text;
  std::size_t robot;
  bool in_krl_folder = false;
};

struct ExportScene {
  const cell::CellDescription& cell;
  const sim::Simulation& simulation;
  const std::string& plan_file;
  std::string cell_name;  // for messages: the cell file, or "the built-in cell"
};

// The robot's files for the requested languages (none when it takes neither).
void add_program_files(const ExportArgs& a, const ExportScene& s, std::size_t r, std::vector<ProgramFile>& files) {
  const cell::CellDescription& cell = s.cell;
  const sim::Simulation& sim = s.simulation;
  const bool kuka = cell.robots[r].model.opw.has_value();
  if (kuka && !a.krl_dir.empty()) {
    const exec::RobotProgram p = exec::krl_program(cell, r, sim.cell_from_plate, sim.jobs, sim.execution, s.plan_file);
    files.push_back({std::filesystem::path(a.krl_dir) / (p.name + ".src"), p.source, r, true});
    files.push_back({std::filesystem::path(a.krl_dir) / (p.name + ".dat"), p.data, r, true});
  }
  if (!kuka && !a.urscript.empty()) {
    const exec::RobotProgram p =
        exec::urscript_program(cell, r, sim.cell_from_plate, sim.jobs, sim.execution, s.plan_file);
    std::filesystem::path file(a.urscript);
    if (cell.robots.size() > 1) file.replace_filename(file.stem().string() + "-" + p.name + file.extension().string());
    files.push_back({file, p.source, r});
  }
}

// Every program made, or none: a cell the programs cannot serve is bad input, said before any file is written.
std::vector<ProgramFile> make_program_files(const ExportArgs& a, const ExportScene& s) {
  const auto clash = [&](exec::ProgramLanguage language) {
    if (auto reason = exec::program_name_clash(s.cell, language)) throw InputError(s.cell_name, 0, *reason);
  };
  if (!a.krl_dir.empty()) clash(exec::ProgramLanguage::kKrl);
  if (!a.urscript.empty()) clash(exec::ProgramLanguage::kUrScript);
  std::vector<ProgramFile> files;
  try {
    for (std::size_t r = 0; r < s.cell.robots.size(); ++r) add_program_files(a, s, r, files);
  } catch (const std::invalid_argument& e) {
    throw InputError(s.cell_name, 0, e.what());
  }
  return files;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Two robots' programs never share a file, not even on a file system that ignores case
// (say --urscript DIR/r.src beside --krl DIR and a KUKA arm named r).
void require_distinct_files(const std::vector<ProgramFile>& files, const ExportScene& s) {
  std::map<std::string, const ProgramFile*> seen;
  for (const ProgramFile& f : files) {
    const auto [at, fresh] = seen.emplace(lower(f.path.lexically_normal().string()), &f);
    if (fresh) continue;
    throw InputError(s.cell_name, 0,
                     "robots " + exec::shown_name(s.cell.robots[at->second->robot].name) + " and " +
                         exec::shown_name(s.cell.robots[f.robot].name) + " would both write " + f.path.string() +
                         ": give them names that differ in letters or digits, or --urscript another folder");
  }
}

// All targets are checked before the first is written: a refused one leaves every file as it was
// (the KRL folder may have been made).
void write_program_files(const std::vector<ProgramFile>& files, const ExportArgs& a) {
  io::WriteOptions options;
  options.overwrite = a.force;
  options.how_to_overwrite = "give --force to replace it";
  if (std::any_of(files.begin(), files.end(), [](const ProgramFile& f) { return f.in_krl_folder; })) {
    io::make_folder(a.krl_dir);
  }
  for (const ProgramFile& f : files) io::check_target(f.path.string(), options);
  for (const ProgramFile& f : files) {
    io::write_file(f.path.string(), f.text, options);
    std::cout << "Wrote " << f.path.string() << "\n";
  }
}

// The programs drive a WSG 50 by its two signals. The insert_twist tool has none: it takes and
// leaves a part by a tilt of the wrist, which the motions do not make yet. A program that sets
// WSG signals on it would not free a part, so none is written.
void refuse_top_tool(const cell::CellDescription& cell, const std::string& cell_name) {
  for (const cell::GripperSpec& g : cell.grippers) {
    if (!g.top_tool()) continue;
    throw InputError(cell_name, 0,
                     "gripper " + g.name +
                         " is an insert_twist top tool: KRL and URScript are written for the WSG 50 only (the "
                         "tool's twist is not a motion of the programs yet); simulate and view take the plan");
  }
}

int run_export(const ExportArgs& a) {
  if (a.krl_dir.empty() && a.urscript.empty()) throw InputError("export", 0, "give --krl DIR and/or --urscript FILE");
  const plan::PlanDocument plan = plan::read_plan_file(a.plan);
  // What the plan was made with (--parts, --cell), unless the command line says otherwise.
  api::SimulateRequest request;
  request.read = ldraw_read_options();
  request.cell_file = a.cell_file;
  request.parts_file = a.parts_file;
  request.skip_parts = a.skip_parts;
  set_phase("simulating");
  const api::SimulatedPlan simulated = api::simulate_plan(plan, a.plan, request);
  const cell::CellDescription& cell = simulated.cell;
  const std::string& cell_file = simulated.cell_file;
  const sim::Simulation& simulation = simulated.simulation;
  refuse_top_tool(cell, cell_file.empty() ? "the built-in cell" : cell_file);
  set_phase("writing the programs");
  const exec::Execution& e = simulation.execution;
  for (const exec::Issue& i : e.issues) std::cerr << "fabplan: warning: step " << i.step << ": " << i.what << "\n";
  const ExportScene export_scene{cell, simulation, a.plan, cell_file.empty() ? "the built-in cell" : cell_file};
  const std::vector<ProgramFile> files = make_program_files(a, export_scene);
  if (files.empty()) {
    throw InputError(
        export_scene.cell_name, 0,
        "no robot of the cell takes the requested program (--krl is for KUKA arms, --urscript for UR arms)");
  }
  require_distinct_files(files, export_scene);
  write_program_files(files, a);
  return e.issues.empty() ? kExitSolved : kExitPlanInvalid;
}

}  // namespace

Command add_export_command(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* sub = app.add_subcommand(
      "export", "robot programs for a plan: KUKA KRL (.src/.dat) and URScript, with the simulated poses");
  sub->add_option("plan", args->plan, "plan file (fabplan.plan/1)")->required();
  sub->add_option("--cell", args->cell_file,
                  "cell file (fabplan.cell/1); default: the plan's own (plan --cell), else the built-in cell");
  sub->add_option("--krl", args->krl_dir, "write ROBOT.src and ROBOT.dat for each KUKA arm into this folder");
  sub->add_option("--urscript", args->urscript, "write the URScript program of the UR arm here");
  sub->add_option("--parts", args->parts_file, "extra part catalogue rows (TSV); default: the plan's own options");
  add_skip_parts_option(*sub, args->skip_parts, true);
  sub->add_flag("--force", args->force, "replace program files that exist already (without it they are refused)");
  add_run_limit_options(*sub, args->limits);
  return [args] {
    enforce_run_limits(args->limits);
    return run_export(*args);
  };
}

}  // namespace fabplan::app
