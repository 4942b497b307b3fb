// End-to-end: a LEGO System model is planned on the System grid and its plan validates; a model
// that mixes DUPLO and System parts is bad input naming a line of each.

#include <gtest/gtest.h>

#include <string>

#include "cli_helpers.hpp"

namespace {

using namespace fabplan::e2e;  // NOLINT(google-build-using-namespace): the e2e helpers

class SystemFamilyCli : public CliTest {};

TEST_F(SystemFamilyCli, PlansASystemModelOnItsOwnGridAndValidatesIt) {
  Result r = fabplan({"convert", kData + "/apex-mr/assembly_tasks/tower.json", "-o", "tower.ldr"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  r = fabplan({"plan", path("tower.ldr"), "--scatter", "1", "--json", "tower-plan.json"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  // Five 2x4 bricks stacked: levels of a plate, three to a brick.
  for (const char* level : {"level 0 (goal)", "level 3 (goal)", "level 12 (goal)"}) {
    EXPECT_NE(r.out.find(level), std::string::npos) << r.out;
  }
  r = fabplan({"validate", path("tower.ldr"), "-", path("tower-plan.json")});
  EXPECT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.out.find("VALID steps=10"), std::string::npos) << r.out;
}

TEST_F(SystemFamilyCli, MixedModelNamesALineOfEachFamily) {
  write_file(path("mixed.ldr"),
             "0 mixed\n1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n1 4 0 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n"
             "1 4 0 -96 0 1 0 0 0 1 0 0 0 1 3001.dat\n");
  const Result r = fabplan({"plan", path("mixed.ldr"), "--scatter", "1"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("mixed.ldr:4: part 3001.dat is LEGO System, but "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("mixed.ldr:2 (4268.dat) is DUPLO"), std::string::npos) << r.err;
}

}  // namespace
