// fabplan: from a construction plan to a checked robot assembly process.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <new>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "fabplan/core/heap_tuning.hpp"
#include "fabplan/core/input_error.hpp"
#include "fabplan/core/printable.hpp"
#include "fabplan/core/version.hpp"
#include "fabplan/io/file_write.hpp"

int main(int argc, char** argv) {
  using namespace fabplan::app;
  fabplan::keep_freed_memory_for_reuse();
  CLI::App app{"fabplan: turns a construction plan (LDraw model) into a checked robot assembly plan"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fabplan::kProgramAndVersion);
  std::vector<std::pair<CLI::App*, Command>> commands;
  auto add = [&](Command (*make)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    Command run = make(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(run));
  };
  add(add_plan_command);
  add(add_validate_command);
  add(add_modules_command);
  add(add_bench_command);
  add(add_view_command);
  add(add_instructions_command);
  add(add_simulate_command);
  add(add_export_command);
  add(add_catalogue_command);
  add(add_convert_command);
  add(add_batch_command);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "fabplan: " << fabplan::printable(e.what()) << "\n(run 'fabplan --help' for usage)\n";
    return kExitBadInput;
  }
  try {
    for (auto& [sub, run] : commands) {
      if (sub->parsed()) return run();
    }
    return kExitBadInput;
  } catch (const fabplan::InputError& e) {
    // what() is printable already, one problem a line: its line breaks are kept.
    std::cerr << "fabplan: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const fabplan::io::WriteError& e) {
    std::cerr << "fabplan: error: " << e.what() << "\n";  // a full disk, no permission: not a bug
    return kExitInternal;
  } catch (const std::bad_alloc&) {
    std::cerr << "fabplan: internal error: out of memory (lower --max-memory)\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "fabplan: internal error: " << fabplan::printable(e.what()) << "\n";
    return kExitInternal;
  }
}
