// End-to-end tests of `fabplan convert` (issue 20, item 4): APEX-MR task and set-up files and
// BrickGPT text written as LDraw that the LDraw reader takes back, bricks on the stud grid;
// bad input is exit 20 naming the file, line and reason.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cli_helpers.hpp"
#include "fabplan/studgrid/ldraw.hpp"

namespace {

using namespace fabplan::e2e;  // NOLINT(google-build-using-namespace): the e2e helpers

const std::string kApex = kData + "/apex-mr";

class ConvertCli : public CliTest {};

// Every part of the written file on the System grid: x and z on half studs (10 LDU), y on brick
// heights (24 LDU); the base plate first, at the origin.
void expect_on_grid(const std::string& file, std::size_t bricks) {
  const fabplan::studgrid::LdrawModel m = fabplan::studgrid::parse_ldraw(read_file(file), file);
  ASSERT_EQ(m.parts.size(), bricks + 1) << file;
  EXPECT_EQ(m.parts[0].part, "4186.dat");
  for (const fabplan::studgrid::LdrawPart& p : m.parts) {
    EXPECT_EQ(std::fmod(p.position[0], 10.0), 0.0) << file << " " << p.part;
    EXPECT_EQ(std::fmod(p.position[1], 24.0), 0.0) << file << " " << p.part;
    EXPECT_EQ(std::fmod(p.position[2], 10.0), 0.0) << file << " " << p.part;
  }
}

TEST_F(ConvertCli, ATaskAndItsSetupBecomeLdraw) {
  Result r = fabplan({"convert", kApex + "/assembly_tasks/rss.json", "-o", "rss.ldr"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.out.find("wrote rss.ldr (APEX-MR assembly task as LDraw)"), std::string::npos) << r.out;
  expect_on_grid(path("rss.ldr"), 47 + 64);  // the task and the fixed pedestal of its set-up
  EXPECT_NE(read_file(path("rss.ldr")).find("0 // data: APEX-MR"), std::string::npos);

  r = fabplan({"convert", kApex + "/env_setup/env_setup_rss.json", "-o", "start.ldr"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  expect_on_grid(path("start.ldr"), 118);
}

TEST_F(ConvertCli, BrickGptTextToStandardOutput) {
  const Result r = fabplan({"convert", kData + "/brickgpt/car_test.txt", "-o", "-"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_EQ(r.out.rfind("0 car_test (BrickGPT text, as LDraw)\n", 0), 0U) << r.out.substr(0, 300);
  EXPECT_NE(r.out.find(" 3811.dat\n"), std::string::npos);  // 9 x 18 studs: the 32x32 plate
}

TEST_F(ConvertCli, BadLinesAreExit20WithEveryLineNamed) {
  write_file(path("bad.txt"), "2x4 (0,0,0)\n3x5 (1,1,1)\n2x4 (1,2)\n");
  const Result r = fabplan({"convert", "bad.txt", "-o", "out.ldr"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("bad.txt:2: no LEGO System brick is 3x5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.txt:3: expected a brick as HxW (x,y,z)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.ldr")));
}

TEST_F(ConvertCli, LdrawInputAndAnExistingOutputAreRefused) {
  write_file(path("m.ldr"), "0 m\n1 4 0 0 0 1 0 0 0 1 0 0 0 1 3437.dat\n");
  Result r = fabplan({"convert", "m.ldr", "-o", "out.ldr"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("m.ldr: already LDraw"), std::string::npos) << r.err;

  write_file(path("out.ldr"), "keep");
  r = fabplan({"convert", kData + "/brickgpt/car_test.txt", "-o", "out.ldr"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_EQ(read_file(path("out.ldr")), "keep");
  r = fabplan({"convert", kData + "/brickgpt/car_test.txt", "-o", "out.ldr", "--force"});
  EXPECT_EQ(r.status, kExitSolved) << show(r);
}

}  // namespace
