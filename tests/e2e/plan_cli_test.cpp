// End-to-end tests of `fabplan plan` with feeders and cells: every plan the program writes
// passes `fabplan validate` and, where ../shared has it, the outside checker
// (shared/tools/validate_plan.py).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "test_paths.hpp"

namespace {

using namespace fabplan::e2e;  // NOLINT(google-build-using-namespace): the e2e helpers

class PlanCli : public CliTest {
 protected:
  // Plans the house with `args` into plan.json (exit 0), then both checkers accept it on the
  // plan's own scene.
  void expect_plan_valid(const std::vector<std::string>& args) const {
    std::vector<std::string> line{"plan", "@house.ldr", "-q", "--json", "plan.json"};
    line.insert(line.end(), args.begin(), args.end());
    const Result r = fabplan(line);
    ASSERT_EQ(r.status, kExitSolved) << show(r);
    const Result v = fabplan({"validate", "@house.ldr", "-", path("plan.json")});
    EXPECT_EQ(v.status, kExitSolved) << show(v);
    EXPECT_NE(v.out.find("VALID"), std::string::npos) << show(v);
    if (python_validator_available()) {
      const Result p = python_validate({kExamples + "/house.ldr", "-", path("plan.json")});
      EXPECT_EQ(p.status, 0) << show(p);
      EXPECT_EQ(p.out.rfind("VALID", 0), 0u) << show(p);
    }
  }
};

// A white 2x4 brick and a white 2x4 plate (found by the fuzzer): two automatic feeders whose
// short names would be the same, "white-2x4"; the plate's keeps its kind.
TEST_F(PlanCli, AutoFeedersOfABrickAndAPlateOfOneSizeAndColourHaveTheirOwnNames) {
  const std::string goal = kSource + "/fuzz/regressions/plan_pipeline/brick-and-plate-of-one-name-and-colour.mpd";
  const Result r = fabplan({"plan", goal, "--feeders", "auto", "-q", "--json", "plan.json"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  std::set<std::string> names;
  const json plan = read_json("plan.json");
  for (const json& f : plan["cell"]["feeders"]) names.insert(f["name"].get<std::string>());
  EXPECT_EQ(names, (std::set<std::string>{"white-2x4", "white-2x4-plate"})) << show(r);
  const Result v = fabplan({"validate", goal, "-", path("plan.json")});
  EXPECT_EQ(v.status, kExitSolved) << show(v);
}

// A cell with feeders shared by two robots, and `--feeders auto` besides: the plan names every
// feeder once (its parts NAME/K would otherwise mix two feeders' counts) and is valid.
TEST_F(PlanCli, SharedCellFeedersWithAutoFeedersMakeAValidPlan) {
  expect_plan_valid({"--cell", kCells + "/two-robots-feeders.json", "--feeders", "auto"});
  const json plan = json::parse(read_file(path("plan.json")));
  std::set<std::string> names;
  for (const json& f : plan["cell"]["feeders"]) {
    EXPECT_TRUE(names.insert(f["name"].get<std::string>()).second) << "two feeders named " << f["name"];
  }
  // The cell's unlimited yellow feeders supply their parts; auto adds only for the counted red ones.
  EXPECT_TRUE(names.count("yellow-2x4"));
  EXPECT_FALSE(names.count("yellow-2x4-auto"));
  EXPECT_TRUE(names.count("red-2x2-auto"));
}

struct CellCase {
  std::string name;
  std::vector<std::string> args;
};

void PrintTo(const CellCase& c, std::ostream* os) { *os << c.name; }

std::string cell_case_name(const ::testing::TestParamInfo<CellCase>& param) { return param.param.name; }

class PlanCells : public PlanCli, public ::testing::WithParamInterface<CellCase> {};

TEST_P(PlanCells, PlanIsValid) { expect_plan_valid(GetParam().args); }

INSTANTIATE_TEST_SUITE_P(
    Cells, PlanCells,
    ::testing::Values(
        CellCase{"OneRobotOwnFeeders", {"--cell", kCells + "/one-robot-own-feeders.json"}},
        CellCase{"OneRobotOwnFeedersAuto", {"--cell", kCells + "/one-robot-own-feeders.json", "--feeders", "auto"}},
        CellCase{"TwoRobotsFeeders", {"--cell", kCells + "/two-robots-feeders.json"}},
        CellCase{"TwoRobotsOwnFeedersAuto", {"--cell", kCells + "/two-robots-own-feeders.json", "--feeders", "auto"}},
        CellCase{"TwoBuiltInRobotsAuto", {"--robots", "2", "--feeders", "auto"}},
        CellCase{"TwoBuiltInRobotsScatter", {"--robots", "2", "--scatter", "3"}}),
    cell_case_name);

}  // namespace
