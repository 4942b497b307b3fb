#pragma once
// The subcommands of the fabplan program, each set up on a CLI11 app.

#include <CLI/CLI.hpp>
#include <functional>

namespace fabplan::app {

// Registers the subcommand; the returned function runs it and gives the exit code.
using Command = std::function<int()>;
Command add_plan_command(CLI::App& app);
Command add_validate_command(CLI::App& app);
Command add_modules_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_view_command(CLI::App& app);
Command add_instructions_command(CLI::App& app);
Command add_simulate_command(CLI::App& app);
Command add_export_command(CLI::App& app);
Command add_catalogue_command(CLI::App& app);
Command add_convert_command(CLI::App& app);
Command add_batch_command(CLI::App& app);

}  // namespace fabplan::app
