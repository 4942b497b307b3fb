// fabplan convert: a model in an outside format (an APEX-MR task or set-up, BrickGPT text) written
// as LDraw, so any LDraw editor opens what fabplan reads from it (docs/formats.md).

#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "fabplan/core/input_error.hpp"
#include "fabplan/formats/detect.hpp"
#include "fabplan/io/file_read.hpp"
#include "fabplan/io/file_write.hpp"

namespace fabplan::app {
namespace {

struct ConvertArgs {
  std::string input;
  std::string output;
  bool force = false;
};

}  // namespace

Command add_convert_command(CLI::App& app) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* sub = app.add_subcommand(
      "convert", "write an APEX-MR task or set-up, or BrickGPT text, as LDraw (the format is read from the content)");
  sub->add_option("model", args->input, "the model file (APEX-MR .json, BrickGPT .txt)")->required();
  sub->add_option("-o,--output", args->output, "the LDraw file to write ('-': standard output)")->required();
  sub->add_flag("--force", args->force, "replace an existing output file");
  return [args] {
    io::WriteOptions options;
    options.overwrite = args->force;
    options.how_to_overwrite = "give --force to replace it";
    if (args->output != io::kStandardOutput) io::check_target(args->output, options);
    const std::string text = io::read_input_file(args->input);
    const auto converted = formats::convert_to_ldraw(text, args->input);
    if (!converted) {
      throw InputError(args->input, 0, "already LDraw (convert reads APEX-MR task and set-up files and BrickGPT text)");
    }
    if (args->output == io::kStandardOutput) {
      io::write_standard_output(converted->ldraw);
    } else {
      io::write_file(args->output, converted->ldraw, options);
      std::cout << "wrote " << args->output << " (" << formats::format_name(converted->format) << " as LDraw)\n";
    }
    return kExitSolved;
  };
}

}  // namespace fabplan::app
