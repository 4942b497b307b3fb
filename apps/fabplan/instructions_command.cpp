// fabplan instructions: building instructions like a LEGO manual, one SVG
// picture per placement step and an index page.

#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/input_error.hpp"
#include "exit_codes.hpp"
#include "inputs.hpp"
#include "plan/plan_reader.hpp"
#include "view/instructions.hpp"
#include "view_page.hpp"

namespace fabplan::app {
namespace {

struct InstructionsArgs {
  PlanFileArgs file;
  std::string dir;
};

// The page is written in pieces as it is made (view::write_instructions), not held whole.
void write_file(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path.string(), 0, "cannot write the file");
  write(out);
  if (!out) throw InputError(path.string(), 0, "cannot write the file");
}

int run_instructions(const InstructionsArgs& a) {
  const plan::PlanDocument plan = plan::read_plan(read_json_file(a.file.plan), a.file.plan);
  const Inputs in = load_plan_inputs(plan, a.file.plan, a.file.at, a.file.parts_file);
  const nlohmann::json model = checked_view_model(in, plan, a.file.plan, nullptr, "");
  std::error_code ec;
  std::filesystem::create_directories(a.dir, ec);
  if (ec) throw InputError(a.dir, 0, "cannot create the folder: " + ec.message());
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
  return [args] { return run_instructions(*args); };
}

}  // namespace fabplan::app
