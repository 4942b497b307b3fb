#pragma once
// Checks of command-line values whose messages say what the option wants (CLI11's
// own read "Value 0 not in range 0.000000 to 1797693134862315708145274237...").

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace fabplan::app {

// A finite number above zero (seconds, MiB).
extern const CLI::Validator kPositiveNumber;

// A seed: a whole number from 0 to 2^63 - 1 (a larger one would be read as another seed).
extern const CLI::Validator kSeed;

// A whole number from 1 to `most`.
[[nodiscard]] CLI::Validator whole_number_up_to(std::uint64_t most);

// --skip-parts on a command; `from_plan`: a command that reads a plan, whose recorded list is the default.
void add_skip_parts_option(CLI::App& sub, std::vector<std::string>& skip_parts, bool from_plan);

}  // namespace fabplan::app
