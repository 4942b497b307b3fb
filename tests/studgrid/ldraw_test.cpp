#include "fabplan/studgrid/ldraw.hpp"

#include <gtest/gtest.h>

#include <string>

#include "fabplan/core/input_error.hpp"
#include "test_paths.hpp"

namespace fabplan::studgrid {
namespace {

const std::string kData = std::string(fabplan::test_paths::kTestData) + "/ldraw/";

using Mat3 = std::array<double, 9>;
constexpr Mat3 kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};
constexpr Mat3 kTurn1{0, 0, 1, 0, 1, 0, -1, 0, 0};
constexpr Mat3 kTurn2{-1, 0, 0, 0, 1, 0, 0, 0, -1};
constexpr Mat3 kTurn3{0, 0, -1, 0, 1, 0, 1, 0, 0};

// The error parsing throws (a line of -1 when it does not throw).
InputError parse_error(const std::string& text, const std::string& name = "x.ldr") {
  try {
    (void)parse_ldraw(text, name);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return InputError(name, -1, "no error");
}

TEST(Ldraw, ReadsPlainFileWithIdsAndLines) {
  const LdrawModel model = read_ldraw_file(kData + "duplo_wall_on_baseplate.ldr");
  ASSERT_EQ(model.parts.size(), 13u);
  const LdrawPart& plate = model.parts[0];
  EXPECT_EQ(plate.id, "7");
  EXPECT_EQ(plate.line, 7);
  EXPECT_EQ(plate.part, "4268.dat");
  EXPECT_EQ(plate.colour, 2);
  const LdrawPart& rotated = model.parts[11];
  EXPECT_EQ(rotated.id, "22");
  EXPECT_EQ(rotated.part, "3011.dat");
  EXPECT_EQ(rotated.position, (std::array<double, 3>{-360, -48, 200}));
  EXPECT_EQ(rotated.matrix, kTurn1);
  EXPECT_EQ(rotated.file, kData + "duplo_wall_on_baseplate.ldr");
}

TEST(Ldraw, EditorStyleNoiseSnaps) {
  const LdrawModel clean = read_ldraw_file(kData + "duplo_wall_on_baseplate.ldr");
  const LdrawModel noisy = read_ldraw_file(kData + "duplo_wall_editor_style.ldr");
  ASSERT_EQ(noisy.parts.size(), clean.parts.size());
  EXPECT_EQ(noisy.parts[0].part, "4268.dat");  // upper-case .DAT normalised
  for (std::size_t k = 0; k < clean.parts.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(noisy.parts[k].part, clean.parts[k].part);
    EXPECT_EQ(noisy.parts[k].colour, clean.parts[k].colour);
    EXPECT_EQ(noisy.parts[k].position, clean.parts[k].position);
    EXPECT_EQ(noisy.parts[k].matrix, clean.parts[k].matrix);
  }
  EXPECT_EQ(noisy.parts[1].line, 7);
}

TEST(Ldraw, MpdSubmodelsComposeAndInheritColour) {
  const LdrawModel model = read_ldraw_file(kData + "duplo_corner.mpd");
  ASSERT_EQ(model.parts.size(), 6u);
  const auto& p = model.parts;
  EXPECT_EQ(p[0].id, "7");
  EXPECT_EQ(p[0].part, "6851.dat");
  // First use of "wall segment.ldr" (line 11, colour 16 at top level stays 16).
  EXPECT_EQ(p[1].id, "11/6");
  EXPECT_EQ(p[1].line, 25);
  EXPECT_EQ(p[1].file, kData + "duplo_corner.mpd");
  EXPECT_EQ(p[1].colour, 16);
  EXPECT_EQ(p[1].position, (std::array<double, 3>{-80, -48, -160}));
  EXPECT_EQ(p[1].matrix, kIdentity);
  EXPECT_EQ(p[2].id, "11/8");
  EXPECT_EQ(p[2].line, 27);
  EXPECT_EQ(p[2].colour, 14);
  EXPECT_EQ(p[2].position, (std::array<double, 3>{-80, -96, -160}));
  EXPECT_EQ(p[2].matrix, kTurn2);
  // Second use, line 13, red and turned a quarter: colour 16 inside becomes 4.
  EXPECT_EQ(p[3].id, "13/6");
  EXPECT_EQ(p[3].colour, 4);
  EXPECT_EQ(p[3].position, (std::array<double, 3>{120, -48, 40}));
  EXPECT_EQ(p[3].matrix, kTurn1);
  EXPECT_EQ(p[4].id, "13/8");
  EXPECT_EQ(p[4].colour, 14);
  EXPECT_EQ(p[4].position, (std::array<double, 3>{120, -96, 40}));
  EXPECT_EQ(p[4].matrix, kTurn3);
  EXPECT_EQ(p[5].id, "16");
  EXPECT_EQ(p[5].part, "40666.dat");
}

TEST(Ldraw, WhitespaceDirectoriesAndGeometryLines) {
  const std::string text =
      "0 a model\r\n"
      "\r\n"
      "2 24 0 0 0 1 1 1\r\n"
      "3 16 0 0 0 1 1 1 2 2 2\r\n"
      "1   14\t0 -48 0  1 0 0 0 1 0 0 0 1   parts\\3437.DAT  \r\n"
      "1 4 0 -96 0 1 0 0 0 1 0 0 0 1 s/FOO.dat\r\n";
  const LdrawModel model = parse_ldraw(text, "mem.ldr");
  ASSERT_EQ(model.parts.size(), 2u);
  EXPECT_EQ(model.parts[0].part, "3437.dat");
  EXPECT_EQ(model.parts[0].line, 5);
  EXPECT_EQ(model.parts[1].part, "foo.dat");
  EXPECT_EQ(model.path, "mem.ldr");
}

TEST(Ldraw, SubmodelNamesIgnoreCaseAndSlash) {
  const std::string text =
      "0 FILE main.ldr\n"
      "1 16 0 0 0 1 0 0 0 1 0 0 0 1 Sub\\Part One.LDR\n"
      "0 FILE sub/part one.ldr\n"
      "1 16 40 0 0 1 0 0 0 1 0 0 0 1 3437.dat\n";
  const LdrawModel model = parse_ldraw(text, "m.mpd");
  ASSERT_EQ(model.parts.size(), 1u);
  EXPECT_EQ(model.parts[0].id, "2/2");
  EXPECT_EQ(model.parts[0].line, 4);
  EXPECT_EQ(model.parts[0].position[0], 40);
}

TEST(Ldraw, ShortLine) {
  const InputError e = parse_error("0 x\n1 16 0 0 0 1 0 0 0 1 0 0 0 1 3437.dat\n1 16 0 0 0 1 0 0 3437.dat\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find("x.ldr:3: malformed part line"), std::string::npos) << e.what();
}

TEST(Ldraw, NonNumericField) {
  const InputError e = parse_error("0 x\n\n1 16 0 zero 0 1 0 0 0 1 0 0 0 1 3437.dat\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find("'zero' is not a number"), std::string::npos) << e.what();
  EXPECT_EQ(parse_error("1 red 0 0 0 1 0 0 0 1 0 0 0 1 3437.dat\n").line(), 1);
}

TEST(Ldraw, MissingSubmodel) {
  const InputError e = parse_error("0 FILE a.ldr\n0 x\n1 16 0 0 0 1 0 0 0 1 0 0 0 1 b.ldr\n", "m.mpd");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find("submodel 'b.ldr' not found"), std::string::npos) << e.what();
}

TEST(Ldraw, SubmodelCycle) {
  const std::string text =
      "0 FILE a.ldr\n"
      "1 16 0 0 0 1 0 0 0 1 0 0 0 1 b.ldr\n"
      "0 NOFILE\n"
      "0 FILE b.ldr\n"
      "1 16 0 0 0 1 0 0 0 1 0 0 0 1 3437.dat\n"
      "1 16 0 0 0 1 0 0 0 1 0 0 0 1 a.ldr\n";
  const InputError e = parse_error(text, "m.mpd");
  EXPECT_EQ(e.line(), 6);
  EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos) << e.what();
}

TEST(Ldraw, TooDeep) {
  std::string text;
  for (int k = 0; k < 40; ++k) {
    text += "0 FILE m" + std::to_string(k) + ".ldr\n";
    text += "1 16 0 -48 0 1 0 0 0 1 0 0 0 1 m" + std::to_string(k + 1) + ".ldr\n";
  }
  text += "0 FILE m40.ldr\n1 16 0 0 0 1 0 0 0 1 0 0 0 1 3437.dat\n";
  const InputError e = parse_error(text, "deep.mpd");
  EXPECT_NE(std::string(e.what()).find("deeper than 32"), std::string::npos) << e.what();
}

TEST(Ldraw, UnreadableFile) {
  try {
    (void)read_ldraw_file(kData + "no-such-file.ldr");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos);
  }
}

TEST(Ldraw, WriteRoundTrips) {
  for (const char* name : {"duplo_corner.mpd", "duplo_wall_editor_style.ldr", "leocad_tutorial1.ldr"}) {
    SCOPED_TRACE(name);
    const LdrawModel model = read_ldraw_file(kData + name);
    const std::string text = write_ldraw(model.parts, "round trip");
    EXPECT_EQ(text.rfind("0 round trip\n0 Name: round trip\n", 0), 0u);
    const LdrawModel again = parse_ldraw(text, "again.ldr");
    ASSERT_EQ(again.parts.size(), model.parts.size());
    for (std::size_t k = 0; k < model.parts.size(); ++k) {
      EXPECT_EQ(again.parts[k].part, model.parts[k].part);
      EXPECT_EQ(again.parts[k].colour, model.parts[k].colour);
      EXPECT_EQ(again.parts[k].position, model.parts[k].position);
      EXPECT_EQ(again.parts[k].matrix, model.parts[k].matrix);
    }
  }
  LdrawPart part;
  part.part = "3437.dat";
  part.colour = 14;
  part.position = {-80, -48, 40.5};
  part.matrix = kTurn1;
  EXPECT_NE(write_ldraw({part}, "t").find("\n1 14 -80 -48 40.5 0 0 1 0 1 0 -1 0 0 3437.dat\n"), std::string::npos);
}

// Submodel k uses submodel k+1 ten times; the last holds one brick: 10^levels parts in a few KB.
std::string mpd_bomb(int levels) {
  std::string text;
  for (int k = 0; k < levels; ++k) {
    text += "0 FILE m" + std::to_string(k) + ".ldr\n";
    for (int use = 0; use < 10; ++use) text += "1 16 0 0 0 1 0 0 0 1 0 0 0 1 m" + std::to_string(k + 1) + ".ldr\n";
  }
  return text + "0 FILE m" + std::to_string(levels) + ".ldr\n1 4 0 0 0 1 0 0 0 1 0 0 0 1 3011.dat\n";
}

TEST(Ldraw, ExpansionIsCappedAsItExpandsNotAfter) {
  const InputError e = parse_error(mpd_bomb(9));  // 10^9 parts if nothing stopped it
  EXPECT_NE(std::string(e.what()).find("expands to more than 100000 parts"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("--max-parts"), std::string::npos) << e.what();
  EXPECT_GT(e.line(), 0);
}

TEST(Ldraw, ExpansionCapIsAnOption) {
  EXPECT_EQ(parse_ldraw(mpd_bomb(3), "x.mpd").parts.size(), 1000U);
  LdrawReadOptions tight;
  tight.max_parts = 500;
  EXPECT_THROW((void)parse_ldraw(mpd_bomb(3), "x.mpd", tight), InputError);
}

TEST(Ldraw, ManySubmodelsAreFoundByName) {
  // 20,000 submodels, each used once by the main model: a lookup by hash, not a scan per use.
  constexpr int kSubmodels = 20000;
  std::string text = "0 FILE main.ldr\n";
  for (int k = 0; k < kSubmodels; ++k) text += "1 16 0 0 0 1 0 0 0 1 0 0 0 1 S" + std::to_string(k) + ".ldr\n";
  for (int k = 0; k < kSubmodels; ++k) {
    text +=
        "0 FILE s" + std::to_string(k) + ".LDR\n1 4 0 " + std::to_string(-24 * k) + " 0 1 0 0 0 1 0 0 0 1 3011.dat\n";
  }
  const LdrawModel model = parse_ldraw(text, "many.mpd");
  ASSERT_EQ(model.parts.size(), static_cast<std::size_t>(kSubmodels));
  EXPECT_EQ(model.parts.back().position[1], -24.0 * (kSubmodels - 1));
}

TEST(Ldraw, ADirectoryIsRefusedByName) {
  try {
    (void)read_ldraw_file(kData);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory, not a file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fabplan::studgrid
