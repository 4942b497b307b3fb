// The part tables measured from the LDraw library: the shipped DUPLO and LEGO System tables' rows
// agree with the part files (an excerpt of the library in tests/data/ldraw-library), and the
// catalogue reads both the measured format and the 11-column one users pass with --parts.

#include "fabplan/studgrid/catalogue_measure.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "fabplan/core/input_error.hpp"
#include "fabplan/io/file_read.hpp"
#include "fabplan/ldraw/library.hpp"
#include "fabplan/ldraw/measure.hpp"
#include "fabplan/ldraw/part_file.hpp"
#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/embedded_data.hpp"
#include "test_paths.hpp"

namespace fabplan::studgrid {
namespace {

const std::string kExcerpt = std::string(test_paths::kTestData) + "/ldraw-library";

// A table's data rows by file.
std::map<std::string, std::string> rows_by_file(const std::string& tsv) {
  std::map<std::string, std::string> rows;
  std::istringstream in{tsv};
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line.front() == '#') continue;
    rows.emplace(line.substr(0, line.find('\t')), line);
  }
  return rows;
}

std::map<std::string, std::string> shipped_rows() { return rows_by_file(std::string(embedded::duplo_parts_tsv())); }

const std::string kSystemTable = std::string(test_paths::kSourceDir) + "/data/system/system_parts.tsv";

std::string system_table() { return io::read_input_file(kSystemTable); }

std::string row_text(const CatalogueRow& row) {
  MeasuredCatalogue one;
  one.rows.push_back(row);
  const std::string tsv = catalogue_tsv(one, {});
  const std::size_t header_end = tsv.find('\n');
  return tsv.substr(header_end + 1, tsv.size() - header_end - 2);  // the row without its line break
}

TEST(CatalogueMeasure, ShippedRowsAgreeWithThePartFiles) {
  const ldraw::PartLibrary library(kExcerpt);
  const MeasuredCatalogue measured = measure_catalogue(library, duplo_family());
  // The nine DUPLO parts and the LEGO System parts 3001, 3003 and 3811 that the DUPLO table names.
  ASSERT_EQ(measured.rows.size(), 12U);
  const std::map<std::string, std::string> shipped = shipped_rows();
  for (const CatalogueRow& row : measured.rows) {
    SCOPED_TRACE(row.file);
    ASSERT_EQ(shipped.count(row.file), 1U);
    EXPECT_EQ(row_text(row), shipped.at(row.file));
  }
}

TEST(CatalogueMeasure, KindsOfTheSample) {
  const ldraw::PartLibrary library(kExcerpt);
  const MeasuredCatalogue measured = measure_catalogue(library, duplo_family());
  std::map<std::string, const CatalogueRow*> by_file;
  for (const CatalogueRow& row : measured.rows) by_file[row.file] = &row;
  EXPECT_EQ(by_file.at("3437.dat")->kind, RowKind::kBrick);
  EXPECT_EQ(by_file.at("3437pe1.dat")->kind, RowKind::kBrick);
  EXPECT_EQ(by_file.at("40666.dat")->kind, RowKind::kPlate);
  EXPECT_EQ(by_file.at("4268.dat")->kind, RowKind::kBaseplate);
  EXPECT_EQ(by_file.at("4268.dat")->top_studs.size(), 24U * 24U - 4U);
  EXPECT_EQ(by_file.at("31460.dat")->kind, RowKind::kAlias);
  EXPECT_EQ(by_file.at("31460.dat")->target, "3437.dat");
  EXPECT_EQ(by_file.at("3664.dat")->kind, RowKind::kNotBuildable);
  EXPECT_EQ(by_file.at("4066a.dat")->bbox.max.z - by_file.at("4066a.dat")->bbox.min.z, 40.0);
  EXPECT_EQ(by_file.at("3001.dat")->kind, RowKind::kNotBuildable);
  EXPECT_EQ(by_file.at("3001.dat")->reason, "it is a LEGO System part, not DUPLO");
  EXPECT_EQ(by_file.count("3020.dat"), 0U);      // a System part the DUPLO table does not name
  EXPECT_EQ(measured.newest_update, "2024-04");  // the newest file of the excerpt
}

TEST(CatalogueMeasure, SystemRowsAgreeWithThePartFiles) {
  const ldraw::PartLibrary library(kExcerpt);
  const MeasuredCatalogue measured = measure_catalogue(library, system_family());
  // 3001, 3001pt1, 3003, 3020, 3023 (moved), 3023b, 3039, 3068b, 3811, 3867, 11203; not the DUPLO
  // parts filed under Brick (3011, 3437, ...).
  ASSERT_EQ(measured.rows.size(), 11U);
  const std::map<std::string, std::string> shipped = rows_by_file(system_table());
  for (const CatalogueRow& row : measured.rows) {
    SCOPED_TRACE(row.file);
    ASSERT_EQ(shipped.count(row.file), 1U);
    EXPECT_EQ(row_text(row), shipped.at(row.file));
  }
}

TEST(CatalogueMeasure, SystemKindsOfTheSample) {
  const ldraw::PartLibrary library(kExcerpt);
  const MeasuredCatalogue measured = measure_catalogue(library, system_family());
  std::map<std::string, const CatalogueRow*> by_file;
  for (const CatalogueRow& row : measured.rows) by_file[row.file] = &row;
  EXPECT_EQ(by_file.at("3001.dat")->kind, RowKind::kBrick);
  EXPECT_EQ(by_file.at("3001.dat")->top_studs.size(), 8U);
  EXPECT_EQ(by_file.at("3001pt1.dat")->kind, RowKind::kBrick);
  EXPECT_EQ(by_file.at("3003.dat")->kind, RowKind::kBrick);
  EXPECT_EQ(by_file.at("3020.dat")->kind, RowKind::kPlate);
  EXPECT_EQ(by_file.at("3023b.dat")->kind, RowKind::kPlate);
  EXPECT_EQ(by_file.at("3023.dat")->kind, RowKind::kAlias);  // "~Moved To 3023b"
  EXPECT_EQ(by_file.at("3023.dat")->target, "3023b.dat");
  EXPECT_EQ(by_file.at("3811.dat")->kind, RowKind::kBaseplate);
  EXPECT_EQ(by_file.at("3811.dat")->top_studs.size(), 32U * 32U);
  EXPECT_EQ(by_file.at("3867.dat")->kind, RowKind::kBaseplate);
  EXPECT_EQ(by_file.at("3068b.dat")->kind, RowKind::kNotBuildable);
  EXPECT_EQ(by_file.at("3068b.dat")->reason, "it has no studs on top");
  EXPECT_EQ(by_file.at("3039.dat")->kind, RowKind::kNotBuildable);   // a slope
  EXPECT_EQ(by_file.at("11203.dat")->kind, RowKind::kNotBuildable);  // an inverted tile: studs on top, none below
  EXPECT_EQ(by_file.at("11203.dat")->reason, "its underside is closed: it takes no studs");
  EXPECT_EQ(by_file.count("3011.dat"), 0U);  // DUPLO, though filed under Brick
}

TEST(CatalogueMeasure, SystemTableReadsInSystemLevels) {
  const PartCatalogue catalogue = PartCatalogue::from_tsv(system_table(), kSystemTable, system_family());
  const PartShape* brick = catalogue.find("3001.dat");
  ASSERT_NE(brick, nullptr);
  EXPECT_EQ(brick->kind, PartKind::kBrick);
  EXPECT_EQ(brick->studs_x, 4);
  EXPECT_EQ(brick->studs_z, 2);
  EXPECT_EQ(brick->height_levels, system_family().brick_levels());
  EXPECT_EQ(brick->height_levels, 3);
  EXPECT_EQ(describe_shape(*brick), "2x4 brick");
  EXPECT_EQ(describe_shape(*catalogue.find("14716.dat")), "1x1x3 brick");      // Brick 1 x 1 x 3: 9 levels
  EXPECT_EQ(describe_shape(*catalogue.find("86996.dat")), "1x1x0.667 brick");  // Plate 1 x 1 x 0.667: 2 levels
  const PartShape* plate = catalogue.find("3020.dat");
  ASSERT_NE(plate, nullptr);
  EXPECT_EQ(plate->kind, PartKind::kPlate);
  EXPECT_EQ(plate->height_levels, 1);
  const PartShape* base = catalogue.find("4186.dat");
  ASSERT_NE(base, nullptr);
  EXPECT_EQ(base->kind, PartKind::kBaseplate);
  EXPECT_EQ(base->studs_x, 48);
  EXPECT_FALSE(base->studless_corners);
  EXPECT_EQ(catalogue.find("3023")->canonical, "3023b.dat");
  EXPECT_EQ(catalogue.find("3001p99.dat"), brick);  // a print the table lacks: its base part
  EXPECT_EQ(catalogue.find("3068b.dat"), nullptr);
  EXPECT_EQ(catalogue.known_title("3068b.dat"), "Tile  2 x  2 with Groove");
  // Read on the DUPLO grid, a System brick's box and studs contradict its kind.
  EXPECT_THROW((void)PartCatalogue::from_tsv(system_table(), kSystemTable, duplo_family()), InputError);
}

TEST(StudGridFamily, TheTwoFamilies) {
  EXPECT_EQ(find_stud_grid_family("duplo"), &duplo_family());
  EXPECT_EQ(find_stud_grid_family("system"), &system_family());
  EXPECT_EQ(find_stud_grid_family("quatro"), nullptr);
  EXPECT_EQ(duplo_family().brick_levels(), 2);
  EXPECT_TRUE(duplo_family().selects("Duplo Brick  2 x  2", "Brick"));
  EXPECT_FALSE(duplo_family().selects("Brick  2 x  2", "Brick"));
  EXPECT_TRUE(system_family().selects("Brick  2 x  2", "Brick"));
  EXPECT_TRUE(system_family().selects("Tile  2 x  2", "Tile"));
  EXPECT_FALSE(system_family().selects("Duplo Brick  2 x  2", "Brick"));
  EXPECT_FALSE(system_family().selects("Minifig Torso", "Minifig Torso"));
}

TEST(CatalogueMeasure, ShapesOfTheMeasuredTable) {
  const PartCatalogue catalogue = PartCatalogue::builtin();
  const PartShape* tall = catalogue.find("31111.dat");
  ASSERT_NE(tall, nullptr);
  EXPECT_EQ(tall->kind, PartKind::kBrick);
  EXPECT_EQ(tall->studs_x, 4);
  EXPECT_EQ(tall->studs_z, 2);
  EXPECT_EQ(tall->height_levels, 4);
  const PartShape* narrow = catalogue.find("4066a");
  ASSERT_NE(narrow, nullptr);
  EXPECT_EQ(narrow->studs_x, 2);
  EXPECT_EQ(narrow->studs_z, 1);
  const PartShape* plate = catalogue.find("4268.dat");
  ASSERT_NE(plate, nullptr);
  EXPECT_EQ(plate->kind, PartKind::kBaseplate);
  EXPECT_TRUE(plate->studless_corners);
  const PartShape* moved = catalogue.find("4672.dat");  // "~Moved to 4672a"
  ASSERT_NE(moved, nullptr);
  EXPECT_EQ(moved->canonical, "4672a.dat");
}

TEST(CatalogueMeasure, VariantsFallBackToTheirBasePart) {
  const PartCatalogue catalogue = PartCatalogue::builtin();
  const PartShape* b22 = catalogue.find("3437.dat");
  const PartShape* b24 = catalogue.find("3011.dat");
  ASSERT_NE(b22, nullptr);
  ASSERT_NE(b24, nullptr);
  EXPECT_EQ(catalogue.find("3437pe1.dat")->file, "3437pe1.dat");  // in the table: its own row
  EXPECT_EQ(catalogue.find("3437p9z.dat"), b22);                  // not in the table: the base
  EXPECT_EQ(catalogue.find("3011p01"), b24);
  EXPECT_EQ(catalogue.find("3011D01.DAT"), b24);
  EXPECT_EQ(catalogue.find("3011p01d01.dat"), b24);
  EXPECT_EQ(catalogue.find("4066bp0a.dat")->file, "4066bp0a.dat");
  EXPECT_EQ(catalogue.find("4066bpx9.dat"), catalogue.find("4066b.dat"));
  EXPECT_EQ(catalogue.find("3011"), b24);
  EXPECT_EQ(catalogue.find("parts\\3011.dat"), b24);
  EXPECT_EQ(catalogue.find("parts/s/3011.dat"), nullptr);  // a subpart folder
  EXPECT_EQ(catalogue.find("3011x01.dat"), nullptr);       // no LDraw variant suffix
  EXPECT_EQ(catalogue.find("3664p99.dat"), nullptr);       // the base is not buildable
  EXPECT_EQ(catalogue.known_title("3664p99.dat"), catalogue.known_title("3664.dat"));
}

TEST(CatalogueMeasure, AliasesResolveToTheirTarget) {
  const PartCatalogue catalogue = PartCatalogue::builtin();
  const PartShape* alias = catalogue.find("31460");
  ASSERT_NE(alias, nullptr);
  EXPECT_EQ(alias->file, "31460.dat");
  EXPECT_EQ(alias->canonical, "3437.dat");
  EXPECT_EQ(alias->studs_x, 2);
  EXPECT_EQ(alias->height_levels, 2);
}

TEST(CatalogueMeasure, NotBuildablePartsAreKnownByTitleOnly) {
  const PartCatalogue catalogue = PartCatalogue::builtin();
  EXPECT_EQ(catalogue.find("3664.dat"), nullptr);
  EXPECT_EQ(catalogue.known_title("3664.dat"), "Duplo Brick  2 x  2 x  2 with Curved Top");
  EXPECT_EQ(catalogue.find("31021p01.dat"), nullptr);
  EXPECT_EQ(catalogue.known_title("31021p01.dat"), "Duplo Fence  1 x  6 x  2 with Red Stripes Pattern");
  EXPECT_EQ(catalogue.find("3001.dat"), nullptr);  // LEGO System
  EXPECT_EQ(catalogue.known_title("3001.dat"), "Brick  2 x  4");
  // A not-buildable row never becomes a shape, even with a grid box and a full top.
  const std::string table =
      "file\ttitle\tcategory\tbbox_x\tbbox_y\tbbox_z\tn_top_studs\ttop_stud_y\ttop_stud_x\ttop_stud_z\tn_tubes\tkind"
      "\ttarget\treason\n"
      "9999.dat\tDuplo Box\tBrick\t[-40,40]\t[-11,48]\t[-40,40]\t4\t[0]\t[-20, 20]\t[-20, "
      "20]\t1\tnot-buildable\t-\tx\n";
  const PartCatalogue one = PartCatalogue::from_tsv(table, "t.tsv");
  EXPECT_EQ(one.find("9999.dat"), nullptr);
  EXPECT_EQ(one.known_title("9999.dat"), "Duplo Box");
}

TEST(CatalogueMeasure, ElevenColumnTablesStillRead) {
  const std::string path = std::string(test_paths::kTestData) + "/duplo_parts_11col.tsv";
  const PartCatalogue old = PartCatalogue::from_tsv(io::read_input_file(path), path);
  const PartCatalogue builtin = PartCatalogue::builtin();
  ASSERT_EQ(old.shapes().size(), 25U);
  for (const PartShape& shape : old.shapes()) {  // the measured table gives every old part the same shape
    SCOPED_TRACE(shape.file);
    const PartShape* now = builtin.find(shape.file);
    ASSERT_NE(now, nullptr);
    EXPECT_EQ(now->title, shape.title);
    EXPECT_EQ(now->canonical, shape.canonical);
    EXPECT_EQ(now->kind, shape.kind);
    EXPECT_EQ(now->studs_x, shape.studs_x);
    EXPECT_EQ(now->studs_z, shape.studs_z);
    EXPECT_EQ(now->height_levels, shape.height_levels);
    EXPECT_EQ(now->studless_corners, shape.studless_corners);
  }
  EXPECT_EQ(old.find("31460.dat")->canonical, "3437.dat");
  EXPECT_EQ(old.find("3001.dat"), nullptr);
  EXPECT_EQ(old.known_title("3001.dat"), "Brick  2 x  4");
}

TEST(CatalogueMeasure, KindThatContradictsTheGeometryIsBadInput) {
  const std::string table =
      "file\ttitle\tcategory\tbbox_x\tbbox_y\tbbox_z\tn_top_studs\ttop_stud_y\ttop_stud_x\ttop_stud_z\tn_tubes\tkind"
      "\ttarget\n"
      "9999.dat\tDuplo Box\tBrick\t[-40,40]\t[-11,48]\t[-40,40]\t4\t[0]\t[-20, 20]\t[-20, 20]\t1\tplate\t-\n";
  EXPECT_THROW((void)PartCatalogue::from_tsv(table, "t.tsv"), InputError);
}

TEST(CatalogueMeasure, BadLibraryAndMissingSubfileAreBadInput) {
  EXPECT_THROW(ldraw::PartLibrary("/nonexistent/ldraw"), InputError);
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "fabplan-ldraw-missing-subfile";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "parts");
  std::filesystem::create_directories(root / "p");
  std::ofstream(root / "parts" / "9999.dat") << "0 Duplo Test\n1 16 0 0 0 1 0 0 0 1 0 0 0 1 s\\missing.dat\n";
  const ldraw::PartLibrary library(root.string());
  ldraw::PartMeasurer measurer(library, duplo_family().primitives);
  try {
    (void)measurer.measure("9999.dat");
    ADD_FAILURE() << "a missing subfile was not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.reason().find("s/missing.dat"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(root);
}

TEST(LdrawMeasure, ComposesTransformsAndFindsStuds) {
  const ldraw::PartLibrary library(kExcerpt);
  ldraw::PartMeasurer measurer(library, duplo_family().primitives);
  const ldraw::PartMeasurement m = measurer.measure("3011.DAT");
  EXPECT_EQ(m.header.title, "Duplo Brick  2 x  4");
  EXPECT_EQ(m.header.category, "Brick");
  EXPECT_EQ(m.header.ldraw_org, "Part");
  EXPECT_DOUBLE_EQ(m.bbox.min.x, -80.0);
  EXPECT_DOUBLE_EQ(m.bbox.max.y, 48.0);
  int up = 0;
  int down = 0;
  for (const ldraw::StudPlacement& s : m.studs) {
    if (s.role == ldraw::StudRole::kStud && s.axis.y < -0.99) ++up;
    if (s.role == ldraw::StudRole::kAntiStud) ++down;
  }
  EXPECT_EQ(up, 8);
  EXPECT_EQ(down, 3);
  EXPECT_EQ(measurer.measure("31460.dat").header.ldraw_org, "Part Alias");
}

TEST(LdrawMeasure, MalformedLineAndSelfReferenceAreBadInput) {
  try {
    (void)ldraw::parse_part_file("0 t\n3 16 0 0 0 1 x 0 0 0 1\n", "bad.dat");
    ADD_FAILURE() << "a malformed triangle was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
  }
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "fabplan-ldraw-cycle";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "parts" / "s");
  std::filesystem::create_directories(root / "p");
  std::ofstream(root / "parts" / "9999.dat") << "0 Duplo Loop\n1 16 0 0 0 1 0 0 0 1 0 0 0 1 s\\9999s01.dat\n";
  std::ofstream(root / "parts" / "s" / "9999s01.dat") << "0 ~Loop\n1 16 0 0 0 1 0 0 0 1 0 0 0 1 9999.dat\n";
  const ldraw::PartLibrary library(root.string());
  ldraw::PartMeasurer measurer(library, duplo_family().primitives);
  EXPECT_THROW((void)measurer.measure("9999.dat"), InputError);
  std::filesystem::remove_all(root);
}

TEST(LdrawMeasure, RotatedSubfileMovesItsBoxAndStuds) {
  const ldraw::PartLibrary library(kExcerpt);
  ldraw::PartMeasurer measurer(library, duplo_family().primitives);
  const ldraw::PartMeasurement brick = measurer.measure("4066a.dat");  // 1 x 2: 80 along X, 40 along Z
  EXPECT_DOUBLE_EQ(brick.bbox.max.x - brick.bbox.min.x, 80.0);
  EXPECT_DOUBLE_EQ(brick.bbox.max.z - brick.bbox.min.z, 40.0);
  for (const ldraw::StudPlacement& s : brick.studs) EXPECT_DOUBLE_EQ(s.position.z, 0.0);
}

}  // namespace
}  // namespace fabplan::studgrid
