// End-to-end: LEGO System models of examples/system/ with the System cells' insert-and-twist top
// tool (examples/cells/system-*.json). The closed ring and the 2x2 block plan with the top tool
// and are refused with the side jaws, with the reason; each plan validates and runs in the cell
// without issues; APEX-MR tasks the tools cannot build are refused before any search, with why.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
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
  // Validates plan DOC of mixed.ldr, written as NAME.
  Result validate_mixed(const json& doc, const std::string& name) {
    write_file(path(name), doc.dump());
    return fabplan({"validate", kSystem + "/mixed.ldr", "-", path(name)});
  }
};

TEST_F(SystemTopTool, RingAndBlockPlanWithTheTopToolValidateAndRun) {
  for (const std::string model : {"ring", "block", "mixed"}) {
    for (const std::string cell : {"system-one-robot.json", "system-two-robots.json"}) {
      SCOPED_TRACE(model + " " + cell);
      Result r = plan(model + ".ldr", cell, model);
      ASSERT_EQ(r.status, kExitSolved) << show(r);
      EXPECT_NE(r.out.find("studs 1-2 along"), std::string::npos) << r.out;  // the tool holds a strip of studs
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

// The steps that pick and place the 2x4 plate on top of mixed.ldr (it stands half over a 2x2
// brick), with the strip the plan presses it by.
struct PlateSteps {
  json* pick = nullptr;
  json* place = nullptr;
};
PlateSteps top_plate_steps(json& doc) {
  PlateSteps out;
  json* last_pick = nullptr;
  for (json& s : doc["steps"]) {
    if (s["action"] == "pick") last_pick = &s;
    if (s["action"] == "place" && s["poses"].begin()->at("position")[1] == -64) {
      out.pick = last_pick;
      out.place = &s;
    }
  }
  return out;
}

TEST_F(SystemTopTool, ValidateRefusesAPressOverNothingAndAStripTheToolDidNotTake) {
  ASSERT_EQ(plan("mixed.ldr", "system-one-robot.json", "mixed").status, kExitSolved);
  json doc = json::parse(read_file(path("mixed.json")));
  const PlateSteps steps = top_plate_steps(doc);
  ASSERT_TRUE(steps.pick && steps.place) << doc.dump(1);
  // The plan takes the plate from its feeder and presses it by one strip: two studs at the end of
  // its long side (z) that stands over the brick, which lay along x at the feeder.
  const json press = (*steps.place)["grip"]["press"];
  const json picked = (*steps.pick)["grip"]["press"];
  ASSERT_EQ((*steps.place)["grip"]["axis"], "z");
  ASSERT_EQ((*steps.pick)["grip"]["axis"], "x");
  ASSERT_EQ((*steps.pick)["grip"]["press"]["offset"], press["offset"]);
  // The other end's studs stand over nothing: taken and pressed there, the plan is invalid.
  const int other = 2 - press["offset"].get<int>();
  for (json* s : {steps.pick, steps.place}) (*s)["grip"]["press"]["offset"] = other;
  Result r = validate_mixed(doc, "pressed-over-nothing.json");
  EXPECT_EQ(r.status, kExitPlanInvalid) << show(r);
  EXPECT_NE(r.out.find("with nothing under any of them"), std::string::npos) << r.out;
  // Taken by one strip and pressed by another: the tool holds the part by the studs it engaged.
  (*steps.pick)["grip"]["press"] = picked;
  (*steps.place)["grip"]["press"] = press;
  (*steps.place)["grip"]["press"]["offset"] = 1;
  r = validate_mixed(doc, "strip-moved.json");
  EXPECT_EQ(r.status, kExitPlanInvalid) << show(r);
  EXPECT_NE(r.out.find("cannot press another strip (it holds the part by the studs it engaged)"), std::string::npos)
      << r.out;
  // The same strip seen from the part's other end (the part turned half round on the way) is the
  // strip it holds; refused only because that end stands over nothing.
  (*steps.place)["grip"]["press"] = {{"edge", press["edge"] == "low" ? "high" : "low"}, {"offset", other}};
  r = validate_mixed(doc, "turned-half-round.json");
  EXPECT_EQ(r.status, kExitPlanInvalid) << show(r);  // that end stands over nothing
  EXPECT_NE(r.out.find("with nothing under any of them"), std::string::npos) << r.out;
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

TEST_F(SystemTopTool, PartsTheToolCannotPressSayWhyBeforeSearching) {
  const std::string cell = kCells + "/system-two-robots.json";
  Result r = fabplan({"plan", kData + "/apex-mr/assembly_tasks/S.json", "--cell", cell});
  EXPECT_EQ(r.status, kExitNoPlan) << show(r);
  EXPECT_NE(r.out.find("1 goal part(s) hang from the parts above them"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Expanded 0 situation(s)"), std::string::npos) << r.out;
  // A 4x4 plate centred on a 2x2 brick: no stud on its edges stands over anything.
  write_file(path("plate-on-a-post.ldr"),
             "0 a 4x4 plate centred on a 2x2 brick\n"
             "1 71 0 0 0 1 0 0 0 1 0 0 0 1 3867.dat\n"
             "1 4 0 -24 0 1 0 0 0 1 0 0 0 1 3003.dat\n"
             "1 15 0 -32 0 1 0 0 0 1 0 0 0 1 3031.dat\n");
  r = fabplan({"plan", path("plate-on-a-post.ldr"), "--feeders", "auto", "--cell", cell});
  EXPECT_EQ(r.status, kExitNoPlan) << show(r);
  EXPECT_NE(r.out.find("the top tool presses a strip of 2 studs along an edge of a part's top, and for 1 goal "
                       "part(s) no edge has a stud over support"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("goal line 4 (white 4x4 plate"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Expanded 0 situation(s)"), std::string::npos) << r.out;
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

// With a cell file of two robots, simulate shares the steps between them (the search gives them
// to a robot that can do them, not to the one free first); --keep-robots runs the plan's own.
TEST_F(SystemTopTool, TwoRobotsOfACellFileShareTheSteps) {
  const std::string cell = kCells + "/system-two-robots.json";
  Result r =
      fabplan({"plan", kData + "/apex-mr/assembly_tasks/bridge.json", "--cell", cell, "--json", path("bridge.json")});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const auto robots_used = [&](const std::string& timeline) {
    const json doc = json::parse(read_file(path(timeline)));
    std::set<std::string> used;
    for (const json& s : doc["steps"]) used.insert(s["robot"].get<std::string>());
    return used;
  };
  r = fabplan({"simulate", path("bridge.json"), "--json", path("shared.json")});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.out.find("Issues: 0."), std::string::npos) << r.out;
  EXPECT_EQ(robots_used("shared.json"), (std::set<std::string>{"robot1", "robot2"}));
  r = fabplan({"simulate", path("bridge.json"), "--keep-robots", "--json", path("kept.json")});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const json doc = json::parse(read_file(path("bridge.json")));
  std::set<std::string> planned;
  for (const json& s : doc["steps"]) planned.insert(s["manipulators"][0].get<std::string>());
  EXPECT_EQ(robots_used("kept.json"), planned);
}
