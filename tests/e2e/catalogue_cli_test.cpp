// End-to-end tests of `fabplan catalogue`: it measures an LDraw library (the excerpt in
// tests/data/ldraw-library) into a table fabplan reads with --parts, for the DUPLO family (the
// default) or LEGO System, and refuses a folder that is no library.

#include <gtest/gtest.h>

#include <string>

#include "cli_helpers.hpp"

namespace {

using namespace fabplan::e2e;  // NOLINT(google-build-using-namespace): the e2e helpers

const std::string kLibrary = kData + "/ldraw-library";

class CatalogueCli : public CliTest {};

TEST_F(CatalogueCli, MeasuresTheLibraryIntoATablePlanCanRead) {
  const Result r = fabplan({"catalogue", kLibrary, "-o", "parts.tsv"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.out.find("parts read: 20\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("buildable rows: 7 (5 bricks, 1 plates, 1 base plates)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("aliases: 1\n"), std::string::npos) << r.out;
  // 3664 (curved top) and the System parts 3001, 3003 and 3811 that the DUPLO table names.
  EXPECT_NE(r.out.find("known, not buildable: 4\n"), std::string::npos) << r.out;
  const std::string table = read_file(path("parts.tsv"));
  EXPECT_NE(table.find("# LDraw parts library 2024-04, CC BY 4.0, LDraw.org contributors, https://www.ldraw.org"),
            std::string::npos);
  EXPECT_NE(table.find("# DUPLO parts measured from"), std::string::npos);
  EXPECT_NE(table.find("# made by: fabplan catalogue " + kLibrary), std::string::npos);
  // The table it wrote is one the planner takes.
  const Result plan = fabplan({"plan", "-q", "--parts", "parts.tsv"});
  EXPECT_EQ(plan.status, kExitSolved) << show(plan);
}

TEST_F(CatalogueCli, MeasuresTheSystemFamily) {
  const Result r = fabplan({"catalogue", "--family", "system", kLibrary, "-o", "system.tsv"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  // 3001, 3001pt1, 3003; 3020, 3023b; 3811, 3867; 3023 moved to 3023b; a tile, an inverted tile
  // and a slope.
  EXPECT_NE(r.out.find("buildable rows: 7 (3 bricks, 2 plates, 2 base plates)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("aliases: 1\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("known, not buildable: 3\n"), std::string::npos) << r.out;
  const std::string table = read_file(path("system.tsv"));
  EXPECT_NE(table.find("# LEGO System parts measured from"), std::string::npos);
  EXPECT_NE(table.find("# made by: fabplan catalogue --family system " + kLibrary), std::string::npos);
  EXPECT_EQ(table.find("Duplo"), std::string::npos);
}

TEST_F(CatalogueCli, AnUnknownFamilyIsRefused) {
  const Result r = fabplan({"catalogue", "--family", "quatro", kLibrary, "-o", "parts.tsv"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("quatro not in {duplo,system}"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("parts.tsv")));
}

TEST_F(CatalogueCli, AFolderThatIsNoLibraryIsBadInput) {
  const Result r = fabplan({"catalogue", dir_.string(), "-o", "parts.tsv"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("is not an LDraw library: it has no parts/ and p/ folders"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("parts.tsv")));
}

}  // namespace
