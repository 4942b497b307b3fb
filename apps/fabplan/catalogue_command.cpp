// fabplan catalogue: measures the DUPLO part table (data/duplo/duplo_parts.tsv) from an LDraw
// parts library, so the table the program ships is made by a tool, not typed.

#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "duplo/catalogue_measure.hpp"
#include "exit_codes.hpp"
#include "io/file_write.hpp"
#include "ldraw/library.hpp"

namespace fabplan::app {
namespace {

struct CatalogueArgs {
  std::string library;
  std::string output;
};

std::vector<std::string> header_comment(const CatalogueArgs& a, const duplo::MeasuredCatalogue& c) {
  return {
      "DUPLO parts measured from the LDraw parts library " + c.newest_update + " (newest part update read)",
      "LDraw parts library " + c.newest_update + ", CC BY 4.0, LDraw.org contributors, https://www.ldraw.org",
      "made by: fabplan catalogue " + a.library + " -o " + a.output,
      "kind: brick, plate, baseplate (buildable); alias (planned as its target); not-buildable (known, named by title)",
  };
}

void print_counts(const duplo::MeasuredCatalogue& c, double seconds) {
  using duplo::RowKind;
  std::cout << "parts read: " << c.parts_read << "\n"
            << "buildable rows: " << c.count(RowKind::kBrick) + c.count(RowKind::kPlate) + c.count(RowKind::kBaseplate)
            << " (" << c.count(RowKind::kBrick) << " bricks, " << c.count(RowKind::kPlate) << " plates, "
            << c.count(RowKind::kBaseplate) << " base plates)\n"
            << "aliases: " << c.count(RowKind::kAlias) << "\n"
            << "known, not buildable: " << c.count(RowKind::kNotBuildable) << "\n"
            << "time: " << seconds << " s\n";
}

}  // namespace

Command add_catalogue_command(CLI::App& app) {
  auto args = std::make_shared<CatalogueArgs>();
  CLI::App* sub = app.add_subcommand("catalogue", "measure the DUPLO part table from an LDraw parts library");
  sub->add_option("library", args->library, "LDraw library root (with parts/ and p/)")->required();
  sub->add_option("-o,--output", args->output, "the table to write (TSV as data/duplo/duplo_parts.tsv)")->required();
  return [args] {
    const auto start = std::chrono::steady_clock::now();
    io::check_target(args->output);
    const ldraw::PartLibrary library(args->library);
    const duplo::MeasuredCatalogue catalogue = duplo::measure_duplo_catalogue(library);
    io::write_file(args->output, duplo::catalogue_tsv(catalogue, header_comment(*args, catalogue)));
    print_counts(catalogue, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return kExitSolved;
  };
}

}  // namespace fabplan::app
