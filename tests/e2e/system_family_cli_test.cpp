// End-to-end: a LEGO System model is read on the System grid, but `fabplan plan` refuses it with
// its reason until a cell has a gripper for System bricks (issue 20); a model that mixes DUPLO and
// System parts is bad input naming a line of each.

#include <gtest/gtest.h>

#include <string>

#include "cli_helpers.hpp"

namespace {

using namespace fabplan::e2e;  // NOLINT(google-build-using-namespace): the e2e helpers

class SystemFamilyCli : public CliTest {};

TEST_F(SystemFamilyCli, PlanRefusesASystemModelWithItsReason) {
  Result r = fabplan({"convert", kData + "/apex-mr/assembly_tasks/tower.json", "-o", "tower.ldr"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  // Refused before its scene is read: on a scattered scene or its own.
  for (const bool scatter : {true, false}) {
    r = fabplan({"plan", path("tower.ldr"), scatter ? "--scatter" : "--scene", scatter ? "1" : path("tower.ldr")});
    EXPECT_EQ(r.status, kExitBadInput) << show(r);
    EXPECT_NE(r.err.find("tower.ldr: LEGO System models are read and converted, but not planned yet"),
              std::string::npos)
        << r.err;
  }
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
