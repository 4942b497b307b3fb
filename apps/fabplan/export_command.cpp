// fabplan export: robot programs for a plan, from its simulation in the cell:
// KUKA KRL (.src + .dat per robot) and URScript.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/input_error.hpp"
#include "exec/program_export.hpp"
#include "exit_codes.hpp"
#include "inputs.hpp"
#include "run_limits.hpp"
#include "plan/plan_reader.hpp"
#include "sim/simulation.hpp"

namespace fabplan::app {
namespace {

struct ExportArgs {
  RunLimits limits;
  std::string plan;
  std::string cell_file;
  std::string krl_dir;
  std::string urscript;
  std::optional<std::string> parts_file;
};

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path.string(), 0, "cannot write the file");
  out << text;
  std::cout << "Wrote " << path.string() << "\n";
}

int run_export(const ExportArgs& a) {
  if (a.krl_dir.empty() && a.urscript.empty()) throw InputError("export", 0, "give --krl DIR and/or --urscript FILE");
  const plan::PlanDocument plan = plan::read_plan(read_json_file(a.plan), a.plan);
  // What the plan was made with (--parts, --cell), unless the command line says otherwise.
  const plan::PlanOptions recorded = plan.options.value_or(plan::PlanOptions{});
  std::optional<std::string> parts_file = a.parts_file;
  if (!parts_file && recorded.parts_file) parts_file = file_named_in_plan(*recorded.parts_file, a.plan);
  std::string cell_file = a.cell_file;
  if (cell_file.empty() && recorded.cell_file) cell_file = file_named_in_plan(*recorded.cell_file, a.plan);
  const PlanScene scene = load_plan_scene(plan, a.plan, parts_file);
  const RunCell run_cell = plan_cell(plan, cell_file);
  const cell::CellDescription& cell = run_cell.cell;
  const sim::Simulation simulation =
      sim::simulate_plan(plan, a.plan, scene.scene, scene.catalogue, cell, run_cell.reassign);
  const exec::Execution& e = simulation.execution;
  for (const exec::Issue& i : e.issues) std::cerr << "fabplan: warning: step " << i.step << ": " << i.what << "\n";
  int written = 0;
  for (std::size_t r = 0; r < cell.robots.size(); ++r) {
    const bool kuka = cell.robots[r].model.opw.has_value();
    if (kuka && !a.krl_dir.empty()) {
      const exec::RobotProgram p = exec::krl_program(cell, r, simulation.cell_from_plate, simulation.jobs, e, a.plan);
      std::filesystem::create_directories(a.krl_dir);
      write_text(std::filesystem::path(a.krl_dir) / (p.name + ".src"), p.source);
      write_text(std::filesystem::path(a.krl_dir) / (p.name + ".dat"), p.data);
      ++written;
    }
    if (!kuka && !a.urscript.empty()) {
      const exec::RobotProgram p =
          exec::urscript_program(cell, r, simulation.cell_from_plate, simulation.jobs, e, a.plan);
      std::filesystem::path file(a.urscript);
      if (cell.robots.size() > 1)
        file.replace_filename(file.stem().string() + "-" + p.name + file.extension().string());
      write_text(file, p.source);
      ++written;
    }
  }
  if (written == 0) {
    throw InputError(
        cell_file.empty() ? "the built-in cell" : cell_file, 0,
        "no robot of the cell takes the requested program (--krl is for KUKA arms, --urscript for UR arms)");
  }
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
  add_run_limit_options(*sub, args->limits);
  return [args] {
    enforce_run_limits(args->limits);
    return run_export(*args);
  };
}

}  // namespace fabplan::app
