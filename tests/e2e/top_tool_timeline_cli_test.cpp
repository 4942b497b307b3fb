// End-to-end: the timeline of a plan made with a top tool (insert_twist) names the tool's size in
// its gripper entry, as the cell file gives it, so the viewer draws it at that size; a jaw gripper's
// entry is as before; `fabplan view` refuses a top tool's entry without a usable size.

#include <gtest/gtest.h>

#include <string>

#include "cli_helpers.hpp"

namespace {

using namespace fabplan::e2e;  // NOLINT(google-build-using-namespace): the e2e helpers

const std::string kRing = kSource + "/examples/system/ring.ldr";

// A top tool other than the default, so that its size must come from the cell file.
const char* const kOddToolCell = R"({ "schema": "fabplan.cell/1",
  "robots": [ { "name": "robot1", "type": "kr6_r900_sixx",
    "gripper": { "name": "tool1", "type": "insert_twist",
                 "tool": { "band_studs": 3, "length": 0.08, "body": [0.012, 0.024, 0.07] } } } ] })";

class TopToolTimelineCli : public CliTest {
 protected:
  // Plans the ring in `cell` and simulates it: plan.json and timeline.json.
  void plan_and_simulate(const std::string& cell) const {
    const Result planned = fabplan({"plan", kRing, "-q", "--feeders", "auto", "--cell", cell, "--json", "plan.json"});
    ASSERT_EQ(planned.status, kExitSolved) << show(planned);
    const Result simulated = fabplan({"simulate", path("plan.json"), "--json", "timeline.json"});
    ASSERT_EQ(simulated.status, kExitSolved) << show(simulated);
  }
  // `fabplan view` of plan.json with a timeline whose first gripper is changed by `edit`.
  template <typename Edit>
  [[nodiscard]] Result view_with_gripper(Edit edit) const {
    json timeline = read_json("timeline.json");
    edit(timeline["robots"][0]["gripper"]);
    write_file(path("edited.json"), timeline.dump());
    return fabplan({"view", path("plan.json"), "--timeline", path("edited.json"), "-o", "page.html"});
  }
};

TEST_F(TopToolTimelineCli, TheGripperEntryCarriesTheCellsToolSize) {
  write_file(path("cell.json"), kOddToolCell);
  plan_and_simulate(path("cell.json"));
  const json robot = read_json("timeline.json")["robots"][0];
  const json& gripper = robot["gripper"];
  EXPECT_EQ(gripper["type"], "insert_twist");
  EXPECT_EQ(gripper["name"], "tool1");
  const json expected = {{"band_studs", 3}, {"length_m", 0.08}, {"body_m", {0.012, 0.024, 0.07}}};
  EXPECT_EQ(gripper["tool"], expected) << gripper.dump();
  // Its TCP is the tip, the tool's length out of the flange.
  EXPECT_DOUBLE_EQ(robot["tcp"][11].get<double>(), 0.08) << robot["tcp"].dump();
  // The plan says which tool and band each gripper is, for the page without a timeline.
  const json plan = read_json("plan.json");
  bool named = false;
  for (const json& m : plan["cell"]["manipulators"]) {
    if (m["kind"] != "gripper") continue;
    EXPECT_EQ(m["tool"], "insert_twist");
    EXPECT_EQ(m["band_studs"], 3);
    named = true;
  }
  EXPECT_TRUE(named);
}

TEST_F(TopToolTimelineCli, EachRobotOfATwoRobotCellHasItsTool) {
  plan_and_simulate(kCells + "/system-two-robots.json");
  const json robots = read_json("timeline.json")["robots"];
  ASSERT_EQ(robots.size(), 2U);
  for (const json& r : robots) {
    EXPECT_EQ(r["gripper"]["type"], "insert_twist");
    EXPECT_EQ(r["gripper"]["tool"]["band_studs"], 2) << r["gripper"].dump();
    EXPECT_EQ(r["gripper"]["tool"]["body_m"], json({0.016, 0.008, 0.065})) << r["gripper"].dump();
  }
}

TEST_F(TopToolTimelineCli, AJawGrippersEntryHasNoTool) {
  Result r = fabplan({"plan", "-q", "--json", "plan.json"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  r = fabplan({"simulate", path("plan.json"), "--json", "timeline.json"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const json gripper = read_json("timeline.json")["robots"][0]["gripper"];
  EXPECT_EQ(gripper, json({{"name", "gripper1"}, {"type", "wsg50"}, {"max_width_mm", 110.0}})) << gripper.dump();
}

TEST_F(TopToolTimelineCli, TheViewerTakesTheToolAndRefusesOneWithoutItsSize) {
  plan_and_simulate(kCells + "/system-one-robot.json");
  Result r = view_with_gripper([](json&) {});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(read_file(dir_ / "page.html").find(R"("tool":{"band_studs":2,"body_m":[0.016,0.008,0.065])"),
            std::string::npos);

  r = view_with_gripper([](json& g) { g.erase("tool"); });
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("robots[0].gripper.tool: an insert_twist gripper needs band_studs, length_m and body_m"),
            std::string::npos)
      << r.err;
  r = view_with_gripper([](json& g) { g["tool"]["body_m"] = {0.016, 0.0, 0.065}; });
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("robots[0].gripper.tool.body_m: needs 3 sizes"), std::string::npos) << r.err;
  r = view_with_gripper([](json& g) { g["tool"]["band_studs"] = 0; });
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("robots[0].gripper.tool.band_studs"), std::string::npos) << r.err;
  r = view_with_gripper([](json& g) { g["tool"]["length_m"] = "long"; });
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("robots[0].gripper.tool.length_m"), std::string::npos) << r.err;
  // A jaw gripper needs no tool: the same timeline with the type changed is drawn with jaws.
  r = view_with_gripper([](json& g) {
    g.erase("tool");
    g["type"] = "wsg50";
  });
  EXPECT_EQ(r.status, kExitSolved) << show(r);
}

}  // namespace
