// fabplan instructions: building instructions like a LEGO manual, one SVG
// picture per placement step and an index page.

#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "fabplan/api/inputs.hpp"
#include "fabplan/core/input_error.hpp"
#include "fabplan/io/file_write.hpp"
#include "fabplan/plan/plan_reader.hpp"
#include "fabplan/view/instructions.hpp"
#include "run_limits.hpp"
#include "view_page.hpp"

namespace fabplan::app {
namespace {

struct InstructionsArgs {
  PlanFileArgs file;
  std::string dir;
};

// The page is made into memory (linear in the plan), then written whole or not at all, never
// through a link.
void write_file(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  std::ostringstream out;
  write(out);
  io::write_file(path.string(), out.view());
}

int run_instructions(const InstructionsArgs& a) {
  const plan::PlanDocument plan = plan::read_plan_file(a.file.plan);
  const api::Inputs in = load_plan_inputs(plan, a.file);
  const nlohmann::json model = checked_view_model(in, plan, a.file.plan, nullptr, "");
  set_phase("drawing the instructions");
  io::make_folder(a.dir);
  const std::filesystem::path dir(a.dir);
  std::size_t pictures = 0;
  write_file(dir / "index.html",
             [&](std::ostream& out) { pictures = view::write_instructions(out, model, plan).size(); });
  std::cout << "Instructions: " << pictures << " pictures, " << (dir / "index.html").string() << "\n";
  return kExitSolved;
}

}  // namespace

Command add_instructions_command(CLI::App& app) {
  auto args = std::make_shared<InstructionsArgs>();
  CLI::App* sub =
      app.add_subcommand("instructions", "write building instructions: index.html with one picture per placement step");
  add_plan_file_options(*sub, args->file);
  sub->add_option("-o,--output", args->dir, "the folder to write (created when missing)")->required();
  return [args] {
    enforce_run_limits(args->file.limits);
    return run_instructions(*args);
  };
}

}  // namespace fabplan::app
