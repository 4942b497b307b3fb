// fabplan catalogue: measures a stud-grid family's part table (data/duplo/duplo_parts.tsv,
// data/system/system_parts.tsv) from an LDraw parts library, so the tables the program ships are
// made by a tool, not typed.

#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "fabplan/io/file_write.hpp"
#include "fabplan/ldraw/library.hpp"
#include "fabplan/studgrid/catalogue_measure.hpp"

namespace fabplan::app {
namespace {

struct CatalogueArgs {
  std::string family = "duplo";
  std::string library;
  std::string output;
};

std::vector<std::string> header_comment(const CatalogueArgs& a, const studgrid::StudGridFamily& family,
                                        const studgrid::MeasuredCatalogue& c) {
  // The default family is not named, so the DUPLO table's header reads as it did before families.
  const std::string family_option = a.family == studgrid::duplo_family().name ? "" : "--family " + a.family + " ";
  return {
      family.display_name + " parts measured from the LDraw parts library " + c.newest_update +
          " (newest part update read)",
      "LDraw parts library " + c.newest_update + ", CC BY 4.0, LDraw.org contributors, https://www.ldraw.org",
      "made by: fabplan catalogue " + family_option + a.library + " -o " + a.output,
      "kind: brick, plate, baseplate (buildable); alias (planned as its target); not-buildable (known, named by title)",
  };
}

void print_counts(const studgrid::MeasuredCatalogue& c, double seconds) {
  using studgrid::RowKind;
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
  CLI::App* sub =
      app.add_subcommand("catalogue", "measure a stud-grid family's part table from an LDraw parts library");
  std::vector<std::string> names;
  for (const studgrid::StudGridFamily* f : studgrid::stud_grid_families()) names.push_back(f->name);
  sub->add_option("--family", args->family, "the part family to measure (default duplo)")->check(CLI::IsMember(names));
  sub->add_option("library", args->library, "LDraw library root (with parts/ and p/)")->required();
  sub->add_option("-o,--output", args->output, "the table to write (TSV as data/duplo/duplo_parts.tsv)")->required();
  return [args] {
    const auto start = std::chrono::steady_clock::now();
    const studgrid::StudGridFamily& family = *studgrid::find_stud_grid_family(args->family);
    io::check_target(args->output);
    const ldraw::PartLibrary library(args->library);
    const studgrid::MeasuredCatalogue catalogue = studgrid::measure_catalogue(library, family);
    io::write_file(args->output, studgrid::catalogue_tsv(catalogue, header_comment(*args, family, catalogue)));
    print_counts(catalogue, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return kExitSolved;
  };
}

}  // namespace fabplan::app
