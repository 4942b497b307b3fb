// End-to-end: LEGO System models of examples/system/ with the System cells' insert-and-twist top
// tool (examples/cells/system-*.json). The closed ring and the 2x2 block plan with the top tool
// and are refused with the side jaws, with the reason; each plan validates and runs in the cell
// without issues; APEX-MR tasks the tools cannot build are refused before any search, with why.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_helpers.hpp"

namespace {

using namespace fabplan::e2e;  // NOLINT(google-build-using-namespace): the e2e helpers
using nlohmann::json;

const std::string kSystem = kSource + "/examples/system";

class SystemTopTool : public CliTest {
 protected:
  // Plans MODEL from feeders in CELL (empty: the built-in cell) into NAME.json.
  Result plan(const std::string& model, const std::string& cell, const std::string& name) {
    std::vector<std::string> args{"plan", kSystem + "/" + model, "--feeders", "auto", "--json", path(name + ".json")};
    if (!cell.empty()) args.insert(args.end(), {"--cell", kCells + "/" + cell});
    return fabplan(args);
  }
};

TEST_F(SystemTopTool, RingAndBlockPlanWithTheTopToolValidateAndRun) {
  for (const std::string model : {"ring", "block", "mixed"}) {
    for (const std::string cell : {"system-one-robot.json", "system-two-robots.json"}) {
      SCOPED_TRACE(model + " " + cell);
      Result r = plan(model + ".ldr", cell, model);
      ASSERT_EQ(r.status, kExitSolved) << show(r);
      EXPECT_NE(r.out.find("studs at low"), std::string::npos) << r.out;  // the tool holds a band of studs
      const json doc = json::parse(read_file(path(model + ".json")));
      for (const json& m : doc["cell"]["manipulators"]) {
        if (m["kind"] == "gripper") {
          EXPECT_EQ(m["tool"], "insert_twist") << m;
          EXPECT_EQ(m["band_studs"], 2) << m;
        }
      }
      for (const json& s : doc["steps"]) EXPECT_TRUE(s["grip"].contains("press")) << s;
      r = fabplan({"validate", kSystem + "/" + model + ".ldr", "-", path(model + ".json")});
      EXPECT_EQ(r.status, kExitSolved) << show(r);
      r = fabplan({"simulate", path(model + ".json"), "--cell", kCells + "/" + cell});
      EXPECT_EQ(r.status, kExitSolved) << show(r);
      EXPECT_NE(r.out.find("Issues: 0."), std::string::npos) << r.out;
    }
  }
}

TEST_F(SystemTopTool, ValidateRefusesAPressOverNothing) {
  ASSERT_EQ(plan("mixed.ldr", "system-one-robot.json", "mixed").status, kExitSolved);
  json doc = json::parse(read_file(path("mixed.json")));
  // The 2x4 plate on top stands half over the 2x2 brick: only its low end may be pressed.
  bool flipped = false;
  for (json& s : doc["steps"]) {
    if (s["action"] != "place" || s["poses"].begin()->at("position")[1] != -64) continue;
    ASSERT_EQ(s["grip"]["press"], "low") << s;
    s["grip"]["press"] = "high";
    flipped = true;
  }
  ASSERT_TRUE(flipped) << doc.dump(1);
  write_file(path("pressed-over-nothing.json"), doc.dump());
  const Result r = fabplan({"validate", kSystem + "/mixed.ldr", "-", path("pressed-over-nothing.json")});
  EXPECT_EQ(r.status, kExitPlanInvalid) << show(r);
  EXPECT_NE(r.out.find("with nothing under it"), std::string::npos) << r.out;
}

TEST_F(SystemTopTool, RingAndBlockAreRefusedWithTheSideJawsWithTheReason) {
  for (const std::string model : {"ring", "block"}) {
    SCOPED_TRACE(model);
    const Result r = plan(model + ".ldr", "", model);
    EXPECT_EQ(r.status, kExitNoPlan) << show(r);
    EXPECT_NE(r.out.find("no order of single-part insertions builds the goal"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("no free strip beside it for the gripper's fingers"), std::string::npos) << r.out;
  }
  // Bricks and plates mixed build with either tool.
  EXPECT_EQ(plan("mixed.ldr", "", "mixed").status, kExitSolved);
}

TEST_F(SystemTopTool, APlanOfTheTopToolDoesNotRunOnSideJaws) {
  ASSERT_EQ(plan("block.ldr", "system-one-robot.json", "block").status, kExitSolved);
  const Result r = fabplan({"simulate", path("block.json"), "--robots", "1"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("the plan was made for an insert_twist top tool, but gripper gripper1 of the built-in cell"),
            std::string::npos)
      << r.err;
}

TEST_F(SystemTopTool, ExportWritesNoProgramForTheTopTool) {
  ASSERT_EQ(plan("block.ldr", "system-one-robot.json", "block").status, kExitSolved);
  const Result r =
      fabplan({"export", path("block.json"), "--cell", kCells + "/system-one-robot.json", "--krl", path("krl")});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("gripper tool1 is an insert_twist top tool: KRL and URScript are written for the WSG 50 only"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("krl")));  // nothing written
}

TEST_F(SystemTopTool, SideJawsWithDuploFingersAreRefusedForASystemModel) {
  write_file(path("duplo-fingers.json"),
             R"({"schema": "fabplan.cell/1", "robots": [{"name": "r", "gripper": {"name": "g", "type": "wsg50"}}]})");
  const Result r = fabplan({"plan", kSystem + "/mixed.ldr", "--feeders", "auto", "--cell", path("duplo-fingers.json")});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("gripper g has the \"duplo\" finger set, but the model is LEGO System: give it \"fingers\": "
                       "{\"set\": \"system\"}"),
            std::string::npos)
      << r.err;
}

TEST_F(SystemTopTool, ApexTasksTheToolsCannotBuildSayWhyBeforeSearching) {
  const std::string cell = kCells + "/system-two-robots.json";
  Result r = fabplan({"plan", kData + "/apex-mr/assembly_tasks/S.json", "--cell", cell});
  EXPECT_EQ(r.status, kExitNoPlan) << show(r);
  EXPECT_NE(r.out.find("1 goal part(s) hang from the parts above them"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Expanded 0 situation(s)"), std::string::npos) << r.out;
  r = fabplan({"plan", kData + "/apex-mr/assembly_tasks/guitar.json", "--cell", cell});
  EXPECT_EQ(r.status, kExitNoPlan) << show(r);
  EXPECT_NE(r.out.find("the top tool presses the 2 rows of studs at one end of a part, and for 2 goal part(s) "
                       "neither end stands wholly over support"),
            std::string::npos)
      << r.out;
}

TEST_F(SystemTopTool, BigChairPlansWithOneAndTwoRobots) {
  for (const std::string cell : {"system-one-robot.json", "system-two-robots.json"}) {
    SCOPED_TRACE(cell);
    Result r = fabplan({"plan", kData + "/apex-mr/assembly_tasks/big_chair.json", "--feeders", "auto", "--cell",
                        kCells + "/" + cell, "--json", path("chair.json")});
    ASSERT_EQ(r.status, kExitSolved) << show(r);
    EXPECT_NE(r.out.find("Plan: solved, 516 step(s)"), std::string::npos) << r.out;
    r = fabplan({"validate", kData + "/apex-mr/assembly_tasks/big_chair.json", "-", path("chair.json")});
    EXPECT_EQ(r.status, kExitSolved) << show(r);
  }
}

}  // namespace
