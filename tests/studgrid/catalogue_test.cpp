#include "fabplan/studgrid/catalogue.hpp"

#include <gtest/gtest.h>

#include "fabplan/core/input_error.hpp"
#include "fabplan/studgrid/colours.hpp"

namespace fabplan::studgrid {
namespace {

TEST(PartCatalogue, NormalisesNames) {
  EXPECT_EQ(normalise_part_name("3437.dat"), "3437.dat");
  EXPECT_EQ(normalise_part_name("3437.DAT"), "3437.dat");
  EXPECT_EQ(normalise_part_name("parts\\3437.DAT"), "3437.dat");
  EXPECT_EQ(normalise_part_name("parts/s/3437s01.dat"), "3437s01.dat");
  EXPECT_EQ(normalise_part_name("  S\\Foo.dat "), "foo.dat");
}

TEST(PartCatalogue, BuiltinBricksAndPlates) {
  const PartCatalogue catalogue = PartCatalogue::builtin();
  const PartShape* b22 = catalogue.find("3437.dat");
  ASSERT_NE(b22, nullptr);
  EXPECT_EQ(b22->kind, PartKind::kBrick);
  EXPECT_EQ(b22->studs_x, 2);
  EXPECT_EQ(b22->studs_z, 2);
  EXPECT_EQ(b22->height_levels, 2);
  EXPECT_EQ(b22->symmetry_period(), 1);
  EXPECT_EQ(b22->canonical, "3437.dat");
  EXPECT_EQ(describe_shape(*b22), "2x2 brick");

  const PartShape* b24 = catalogue.find("PARTS\\3011.DAT");
  ASSERT_NE(b24, nullptr);
  EXPECT_EQ(b24->studs_x, 4);
  EXPECT_EQ(b24->studs_z, 2);
  EXPECT_EQ(b24->symmetry_period(), 2);
  EXPECT_EQ(describe_shape(*b24), "2x4 brick");

  const PartShape* tall = catalogue.find("31110.dat");
  ASSERT_NE(tall, nullptr);
  EXPECT_EQ(tall->height_levels, 4);
  EXPECT_EQ(describe_shape(*tall), "2x2x2 brick");
  const PartShape* narrow = catalogue.find("4066a.dat");
  ASSERT_NE(narrow, nullptr);
  EXPECT_EQ(narrow->studs_x, 2);
  EXPECT_EQ(narrow->studs_z, 1);
  EXPECT_EQ(describe_shape(*narrow), "1x2x2 brick");

  const PartShape* plate = catalogue.find("40666.dat");
  ASSERT_NE(plate, nullptr);
  EXPECT_EQ(plate->kind, PartKind::kPlate);
  EXPECT_EQ(plate->height_levels, 1);
  EXPECT_EQ(describe_shape(*plate), "2x4 plate");
  const PartShape* big = catalogue.find("4196.dat");  // stud columns as a range
  ASSERT_NE(big, nullptr);
  EXPECT_EQ(big->studs_x, 12);
  EXPECT_EQ(big->studs_z, 6);
}

TEST(PartCatalogue, BuiltinBasePlates) {
  const PartCatalogue catalogue = PartCatalogue::builtin();
  struct Expected {
    const char* file;
    int nx;
    int nz;
    const char* description;
    bool studless_corners;
  };
  // The table's stud counts are nx * nz - 4 for all four plates, so all have studless corners.
  for (const Expected& e :
       {Expected{"4268.dat", 24, 24, "24x24 base plate", true}, Expected{"6475.dat", 24, 16, "16x24 base plate", true},
        Expected{"6851.dat", 16, 12, "12x16 base plate", true},
        Expected{"31043.dat", 12, 8, "8x12 base plate", true}}) {
    SCOPED_TRACE(e.file);
    const PartShape* shape = catalogue.find(e.file);
    ASSERT_NE(shape, nullptr);
    EXPECT_EQ(shape->kind, PartKind::kBaseplate);
    EXPECT_EQ(shape->height_levels, 0);
    EXPECT_EQ(shape->studs_x, e.nx);
    EXPECT_EQ(shape->studs_z, e.nz);
    EXPECT_EQ(shape->studless_corners, e.studless_corners);
    EXPECT_EQ(describe_shape(*shape), e.description);
  }
}

TEST(PartCatalogue, AliasesAndSkippedSystemParts) {
  const PartCatalogue catalogue = PartCatalogue::builtin();
  ASSERT_NE(catalogue.find("31460.dat"), nullptr);
  EXPECT_EQ(catalogue.find("31460.dat")->canonical, "3437.dat");
  EXPECT_EQ(catalogue.find("31459.dat")->canonical, "3011.dat");
  for (const char* system : {"3001.dat", "3003.dat", "3022.dat", "3811.dat"}) {
    EXPECT_EQ(catalogue.find(system), nullptr) << system;
  }
  EXPECT_EQ(catalogue.find("nonsense.dat"), nullptr);
}

constexpr const char* kHeader =
    "file\ttitle\tcategory\tbbox_x\tbbox_y\tbbox_z\tn_top_studs\ttop_stud_y\ttop_stud_x\ttop_stud_z\tn_tubes\n";

TEST(PartCatalogue, FromTsvAndMerge) {
  const std::string extra = std::string(kHeader) +
                            "99999.dat\tDuplo Brick  2 x  2 Test\tBrick\t[-40,40]\t[-11,48]\t[-40,40]\t4\t[0.0]\t"
                            "[-20.0, 20.0]\t[-20.0, 20.0]\t1\r\n"
                            "3437.dat\tDuplo Brick  2 x  2 Replaced\tBrick\t[-40,40]\t[-11,96]\t[-40,40]\t4\t[0.0]\t"
                            "[-20.0, 20.0]\t[-20.0, 20.0]\t1\n";
  PartCatalogue catalogue = PartCatalogue::builtin();
  const std::size_t before = catalogue.shapes().size();
  catalogue.merge(PartCatalogue::from_tsv(extra, "more.tsv"));
  EXPECT_EQ(catalogue.shapes().size(), before + 1);
  ASSERT_NE(catalogue.find("99999.DAT"), nullptr);
  EXPECT_EQ(catalogue.find("3437.dat")->height_levels, 4);
  // The alias names its target by file (the measured table's target column), so it follows the
  // replaced part.
  EXPECT_EQ(catalogue.find("31460.dat")->canonical, "3437.dat");
  EXPECT_EQ(catalogue.find("31460.dat")->height_levels, 4);
}

TEST(PartCatalogue, MalformedRowNamesTheLine) {
  const std::string bad =
      std::string(kHeader) +
      "1.dat\tx\tBrick\t[-40,40]\t[-11,48]\t[-40,40]\t4\t[0.0]\t[-20.0, 20.0]\t[-20.0, 20.0]\t1\n"
      "2.dat\tx\tBrick\t[-40,forty]\t[-11,48]\t[-40,40]\t4\t[0.0]\t[-20.0, 20.0]\t[-20.0, 20.0]\t1\n";
  try {
    (void)PartCatalogue::from_tsv(bad, "more.tsv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "more.tsv");
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("bbox_x"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)PartCatalogue::from_tsv(std::string(kHeader) + "1.dat\tx\n", "t.tsv"), InputError);
}

TEST(Colours, KnownAndUnknown) {
  EXPECT_EQ(ldraw_colour(14).name, "Yellow");
  EXPECT_EQ(ldraw_colour(14).rgb, "#FAC80A");
  EXPECT_EQ(colour_name(7), "light grey");
  EXPECT_EQ(colour_name(4), "red");
  EXPECT_EQ(ldraw_colour(987654).name, "colour 987654");
  EXPECT_EQ(ldraw_colour(987654).rgb, "#808080");
  EXPECT_EQ(&ldraw_colour(987654), &ldraw_colour(987654));
}

}  // namespace
}  // namespace fabplan::studgrid
