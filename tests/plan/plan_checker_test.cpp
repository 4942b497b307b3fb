#include "fabplan/plan/plan_checker.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fabplan/plan/plan_reader.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/ldraw.hpp"
#include "test_paths.hpp"

namespace fabplan::plan {
namespace {

using nlohmann::json;
using studgrid::Brick;
using studgrid::GridPose;
using studgrid::Layout;
using studgrid::PartKind;
using studgrid::PartShape;

const PartShape kBrick2x2{"3437.dat", "Duplo Brick  2 x  2", "3437.dat", PartKind::kBrick, 2, 2, 2, false};
const PartShape kBrick2x4{"3011.dat", "Duplo Brick  2 x  4", "3011.dat", PartKind::kBrick, 4, 2, 2, false};
const PartShape kBrick2x4Alias{"31459.dat", "Duplo Brick  2 x  4 (alias)", "3011.dat", PartKind::kBrick, 4, 2, 2,
                               false};
const PartShape kPlate24{"4268.dat", "Duplo Baseplate 24 x 24", "4268.dat", PartKind::kBaseplate, 24, 24, 0, true};

constexpr int kN = 24;  // plate size in cells

Layout make_layout(std::vector<Brick> bricks) {
  Layout l;
  l.path = "test.ldr";
  l.plate.id = "1";
  l.plate.line = 1;
  l.plate.shape = &kPlate24;
  l.plate.nx = kN;
  l.plate.nz = kN;
  l.plate.position = {0, 0, 0};
  l.plate.matrix = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  l.bricks = std::move(bricks);
  return l;
}

Brick brick(const std::string& id, const PartShape& shape, int colour, int i, int j, int level, int rot = 0) {
  Brick b;
  b.id = id;
  b.file = "test.ldr";
  b.line = std::stoi(id.substr(0, id.find('/')));
  b.shape = &shape;
  b.part = shape.canonical.empty() ? shape.file : shape.canonical;
  b.colour = colour;
  b.pose = GridPose{i, j, level, rot};
  return b;
}

// The LDraw pose (scene frame, plate at the origin unturned) of a part at a grid pose.
json pose(const PartShape& shape, int i, int j, int level, int rot = 0) {
  const bool odd = rot % 2 != 0;
  const int ex = odd ? shape.studs_z : shape.studs_x;
  const int ez = odd ? shape.studs_x : shape.studs_z;
  static const std::array<std::array<int, 9>, 4> kTurns{{{1, 0, 0, 0, 1, 0, 0, 0, 1},
                                                         {0, 0, 1, 0, 1, 0, -1, 0, 0},
                                                         {-1, 0, 0, 0, 1, 0, 0, 0, -1},
                                                         {0, 0, -1, 0, 1, 0, 1, 0, 0}}};
  const auto& m = kTurns[static_cast<std::size_t>(rot % 4)];
  return json{
      {"position", {-20 * kN + 40 * i + 20 * ex, -24 * (level + shape.height_levels), -20 * kN + 40 * j + 20 * ez}},
      {"matrix", json(std::vector<int>(m.begin(), m.end()))}};
}

json base_plan() {
  return json{
      {"schema", "fabplan.plan/1"},
      {"goal_file", "goal.ldr"},
      {"scene_file", "scene.ldr"},
      {"status", "solved"},
      {"reason", nullptr},
      {"cell",
       {{"manipulators", json::array({{{"name", "robot1"}, {"kind", "robot"}},
                                      {{"name", "gripper1"}, {"kind", "gripper"}, {"mounted_on", "robot1"}}})}}},
      {"parts", json::array()},
      {"steps", json::array()}};
}

void add_pick(json& plan, const std::string& part, const std::string& axis, std::vector<std::string> parts) {
  auto& steps = plan["steps"];
  steps.push_back({{"index", steps.size() + 1},
                   {"action", "pick"},
                   {"manipulators", {"robot1", "gripper1"}},
                   {"grip", {{"part", part}, {"axis", axis}}},
                   {"parts", parts}});
}

void add_feeder_pick(json& plan, const std::string& feeder, const std::string& part) {
  auto& steps = plan["steps"];
  steps.push_back({{"index", steps.size() + 1},
                   {"action", "pick"},
                   {"feeder", feeder},
                   {"manipulators", {"robot1", "gripper1"}},
                   {"grip", {{"part", part}, {"axis", "x"}}},
                   {"parts", {part}}});
}

void add_place(json& plan, const std::string& part, const std::string& axis, const std::map<std::string, json>& poses,
               const std::string& target = "goal") {
  auto& steps = plan["steps"];
  json p = json::object();
  json ids = json::array();
  for (const auto& [id, ps] : poses) {
    p[id] = ps;
    ids.push_back(id);
  }
  steps.push_back({{"index", steps.size() + 1},
                   {"action", "place"},
                   {"manipulators", {"robot1", "gripper1"}},
                   {"grip", {{"part", part}, {"axis", axis}}},
                   {"parts", ids},
                   {"target", target},
                   {"poses", p}});
}

// A small catalogue in the format of duplo_parts.tsv, for the feeders.
const studgrid::PartCatalogue& test_catalogue() {
  static const studgrid::PartCatalogue kCatalogue = studgrid::PartCatalogue::from_tsv(
      "file\ttitle\tcategory\tbbox_x\tbbox_y\tbbox_z\tn_top_studs\ttop_stud_y\ttop_stud_x\ttop_stud_z\tn_tubes\n"
      "3437.dat\tDuplo Brick  2 x  2\tBrick\t[-40,40]\t[-11,48]\t[-40,40]\t4\t[0.0]\t[-20.0, 20.0]\t[-20.0, 20.0]\t1\n"
      "3011.dat\tDuplo Brick  2 x  4\tBrick\t[-80,80]\t[-11,48]\t[-40,40]\t8\t[0.0]\t[-60.0, -20.0, 20.0, 60.0]\t"
      "[-20.0, 20.0]\t3\n",
      "test_parts.tsv");
  return kCatalogue;
}

// With FABPLAN_PLAN_CHECKER_DUMP=DIR every checked case is also written to DIR as
// LDraw scene and goal files, the plan and the expected verdict, so that
// shared/tools/validate_plan.py can be run on the same cases.
std::string ldraw_text(const Layout& layout) {
  std::map<int, std::string> lines{{1, "1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat"}};
  for (const Brick& b : layout.bricks) {
    const json p = pose(*b.shape, b.pose.i, b.pose.j, b.pose.level, b.pose.rot);
    std::string line = "1 " + std::to_string(b.colour);
    for (const auto& v : p["position"]) line += " " + v.dump();
    for (const auto& v : p["matrix"]) line += " " + v.dump();
    lines[std::stoi(b.id)] = line + " " + b.shape->file;
  }
  std::string text;
  for (int n = 1; n <= lines.rbegin()->first; ++n) text += (lines.count(n) ? lines[n] : "0") + "\n";
  return text;
}

void dump_case(const Layout& goal, const Layout& scene, const json& plan, const CheckOptions& options,
               const CheckResult& r) {
  const char* dir = std::getenv("FABPLAN_PLAN_CHECKER_DUMP");
  if (dir == nullptr) return;
  static int counter = 0;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string base =
      std::string(dir) + "/" + info->test_suite_name() + "." + info->name() + "." + std::to_string(++counter);
  std::ofstream(base + ".scene.ldr") << ldraw_text(scene);
  std::ofstream(base + ".goal.ldr") << ldraw_text(goal);
  std::ofstream(base + ".plan.json") << plan.dump(1);
  std::ofstream(base + ".expected.txt") << (options.single_grasp ? "--single-grasp\n" : "\n")
                                        << (r.valid ? "" : "INVALID: ") << r.message << "\n";
}

// The cases are written as plan files, read by the one reader (which checks their shape,
// tests/plan/plan_reader_test.cpp) and then checked against the rules.
PlanDocument read(const json& plan) { return read_plan(plan, "plan.json"); }

CheckResult check(const Layout& goal, const Layout& scene, const json& plan, const CheckOptions& options = {}) {
  const CheckResult r = check_plan(goal, scene, read(plan), test_catalogue(), options);
  dump_case(goal, scene, plan, options, r);
  return r;
}

void expect_invalid(const CheckResult& r, int step, const std::string& message) {
  EXPECT_FALSE(r.valid) << r.message;
  EXPECT_EQ(r.step, step) << r.message;
  EXPECT_EQ(r.message, message);
}

// Two bricks on the plate, moved into a small goal: a 2x4 on the plate and a
// 2x2 on top of it.
struct TwoBricks : ::testing::Test {
  Layout scene = make_layout({brick("2", kBrick2x4, 4, 2, 2, 0), brick("3", kBrick2x2, 1, 2, 8, 0)});
  Layout goal = make_layout({brick("5", kBrick2x4, 4, 10, 10, 0), brick("6", kBrick2x2, 1, 11, 10, 2)});
  json plan = base_plan();
  void SetUp() override {
    add_pick(plan, "2", "x", {"2"});
    add_place(plan, "2", "x", {{"2", pose(kBrick2x4, 10, 10, 0)}});
    add_pick(plan, "3", "z", {"3"});
    add_place(plan, "3", "z", {{"3", pose(kBrick2x2, 11, 10, 2)}});
  }
};

TEST_F(TwoBricks, ValidPlanIsAccepted) {
  const auto r = check(goal, scene, plan);
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_EQ(r.step, 0);
  EXPECT_EQ(r.message, "VALID steps=4 picks=2 places=2 moved=2");
  EXPECT_EQ(r.steps, 4);
  EXPECT_EQ(r.picks, 2);
  EXPECT_EQ(r.places, 2);
  EXPECT_EQ(r.moved, 2);
}

TEST_F(TwoBricks, GoalNotFilled) {
  plan["steps"].erase(plan["steps"].begin() + 2, plan["steps"].end());
  expect_invalid(check(goal, scene, plan), 0,
                 "goal brick 3437.dat colour 1 at cells [(11, 10, 2), (11, 10, 3)]... is not filled");
}

TEST_F(TwoBricks, GoalFilledByTheWrongColour) {
  Layout green_goal = goal;
  green_goal.bricks[1].colour = 2;
  expect_invalid(check(green_goal, scene, plan), 0, "goal brick 3437.dat/2 is filled by part 3 = ('3437.dat', 1)");
}

TEST_F(TwoBricks, AliasFillsItsCanonicalShape) {
  Layout alias_goal = goal;
  alias_goal.bricks[0].shape = &kBrick2x4Alias;
  EXPECT_TRUE(check(alias_goal, scene, plan).valid);
}

TEST_F(TwoBricks, PlanEndingWithPartsHeld) {
  plan["steps"].erase(plan["steps"].end() - 1);
  expect_invalid(check(goal, scene, plan), 0, "the plan ends with parts still held");
}

TEST_F(TwoBricks, StatusAndSchema) {
  json p = plan;
  p["status"] = "no_plan";
  p["reason"] = "search exhausted";
  expect_invalid(check(goal, scene, p), 0, "status no_plan: search exhausted");
  // A file with another schema does not read; a document built in memory may still say one.
  PlanDocument doc = read(plan);
  doc.schema = "fabplan.plan/0";
  expect_invalid(check_plan(goal, scene, doc, test_catalogue()), 0, "schema is not fabplan.plan/1");
}

TEST_F(TwoBricks, PickOfANonStandingPart) {
  plan["steps"][2]["grip"]["part"] = "9";
  expect_invalid(check(goal, scene, plan), 3, "step 3: grip part 9 is not standing");
}

TEST_F(TwoBricks, GripperAlreadyHolding) {
  plan["steps"].erase(plan["steps"].begin() + 1);  // pick 2, pick 3, place 3
  expect_invalid(check(goal, scene, plan), 2, "step 2: gripper gripper1 already holds parts");
}

TEST_F(TwoBricks, PlaceOfPartsNotHeld) {
  plan["steps"][1]["parts"] = {"3"};
  expect_invalid(check(goal, scene, plan), 2, "step 2: place of ['3'] but the gripper holds ['2']");
}

TEST_F(TwoBricks, PlaceWithEmptyGripper) {
  plan["steps"].erase(plan["steps"].begin());
  expect_invalid(check(goal, scene, plan), 1, "step 1: gripper gripper1 holds nothing");
}

TEST_F(TwoBricks, PlaceCollision) {
  plan["steps"][3]["poses"]["3"] = pose(kBrick2x2, 11, 10, 0);  // into the 2x4
  expect_invalid(check(goal, scene, plan), 4, "step 4: placed parts collide with part 2");
}

TEST_F(TwoBricks, PlaceNotConnected) {
  plan["steps"][3]["poses"]["3"] = pose(kBrick2x2, 11, 10, 4);  // floating above the 2x4
  expect_invalid(check(goal, scene, plan), 4, "step 4: parts ['3'] stand unconnected to the plate");
}

TEST_F(TwoBricks, PlaceOnAStudlessCornerIsNotConnected) {
  plan["steps"][3]["poses"]["3"] = pose(kBrick2x2, -1, -1, 0);  // only cell (0, 0) on the plate
  expect_invalid(check(goal, scene, plan), 4, "step 4: parts ['3'] stand unconnected to the plate");
}

TEST_F(TwoBricks, BadPoseTilted) {
  plan["steps"][1]["poses"]["2"]["matrix"] = {1, 0, 0, 0, 0, -1, 0, 1, 0};
  expect_invalid(check(goal, scene, plan), 2, "step 2: part 2: bad pose (not upright on the plate grid)");
}

TEST_F(TwoBricks, BadPoseOffGridAndBelowThePlate) {
  json p = plan;
  p["steps"][1]["poses"]["2"]["position"][0] = 10.0;
  expect_invalid(check(goal, scene, p), 2, "step 2: part 2: bad pose (off the stud grid)");
  p = plan;
  p["steps"][1]["poses"]["2"] = pose(kBrick2x4, 10, 10, 0);
  p["steps"][1]["poses"]["2"]["position"][1] = 0;
  expect_invalid(check(goal, scene, p), 2, "step 2: part 2: bad pose (below the plate)");
}

// Well-formed fields that break a rule (the malformed ones are the reader's, plan_reader_test.cpp).
TEST_F(TwoBricks, WellFormedFieldsThatBreakARule) {
  json p = plan;
  p["steps"][1]["poses"] = json::object();
  expect_invalid(check(goal, scene, p), 2, "step 2: no pose for part 2");
  p = plan;
  p["steps"][0]["manipulators"] = json::array({"robot1"});
  expect_invalid(check(goal, scene, p), 1, "step 1: expected one gripper among ['robot1']");
  p = plan;
  p["cell"]["manipulators"].erase(1);
  expect_invalid(check(goal, scene, p), 0, "cell lists no gripper");
}

// A tower of 2x2s on the plate: 2 on the plate, 3 on 2, 4 on 3.
struct Tower : ::testing::Test {
  Layout scene = make_layout(
      {brick("2", kBrick2x2, 14, 5, 5, 0), brick("3", kBrick2x2, 4, 5, 5, 2), brick("4", kBrick2x2, 1, 5, 5, 4)});
  Layout goal = make_layout({});
  json plan = base_plan();
};

TEST_F(Tower, PickListsWhatComesUp) {
  // Picking the middle of the tower lifts it with what stands on it.
  add_pick(plan, "3", "x", {"3"});
  expect_invalid(check(goal, scene, plan), 1, "step 1: pick lifts ['3', '4'] but the plan says ['3']");
  // A bridge on two posts comes up alone: gripping it cuts it from the posts.
  Layout bridge = make_layout(
      {brick("2", kBrick2x2, 1, 5, 5, 0), brick("3", kBrick2x2, 1, 7, 5, 0), brick("4", kBrick2x4, 4, 5, 5, 2)});
  json p = base_plan();
  add_pick(p, "4", "z", {"2", "3", "4"});
  expect_invalid(check(goal, bridge, p), 1, "step 1: pick lifts ['4'] but the plan says ['2', '3', '4']");
}

TEST_F(Tower, MultiGraspPickTearingAPartOffThePlate) {
  // Two towers, (5, 2) at i = 5 and (6, 3) at i = 7, joined by the 2x4 bridge 4
  // on top. Gripping 2 lifts 4 (on 2), then 3 (under 4, and 4 is not the gripped
  // part), then 6 (under 3), which stands on the plate.
  Layout s = make_layout({brick("2", kBrick2x2, 1, 5, 5, 2), brick("5", kBrick2x2, 1, 5, 5, 0),
                          brick("3", kBrick2x2, 1, 7, 5, 2), brick("6", kBrick2x2, 1, 7, 5, 0),
                          brick("4", kBrick2x4, 4, 5, 5, 4)});
  add_pick(plan, "2", "z", {"2", "3", "4", "6"});
  expect_invalid(check(goal, s, plan), 1, "step 1: lifting 2 would tear part 6 off the base plate");
}

TEST_F(Tower, PartAboveTheLiftedOne) {
  // 4 is a 2x4 over 3's column but standing on another pile, not on 3.
  Layout s = make_layout({brick("2", kBrick2x2, 1, 5, 5, 0), brick("3", kBrick2x2, 1, 7, 5, 0),
                          brick("5", kBrick2x2, 1, 9, 5, 0), brick("6", kBrick2x2, 1, 9, 5, 2),
                          brick("4", kBrick2x4, 4, 7, 5, 4)});
  // 3 at level 0-1, 4 at level 4-5 above it (resting on 6): 4 blocks the way up.
  add_pick(plan, "3", "z", {"3"});
  expect_invalid(check(goal, s, plan), 1, "step 1: part 4 lies above the lifted parts");
}

TEST_F(Tower, PartsLosingConnectionToThePlate) {
  // 2 on the plate at its edge, the 2x4 3 on 2 overhanging the edge, and 5 off the
  // plate, hanging under the overhang.
  Layout s = make_layout(
      {brick("2", kBrick2x2, 1, 0, 10, 0), brick("3", kBrick2x4, 4, -2, 10, 2), brick("5", kBrick2x2, 1, -2, 10, 0)});
  // Gripping 3 cuts it from the parts below it: 5 stays behind with nothing to hold it.
  add_pick(plan, "3", "z", {"3"});
  expect_invalid(check(goal, s, plan), 1, "step 1: parts ['5'] lose their connection to the plate");
}

// The support check after a pick searches from the parts left below the lifted ones: here the
// way to the plate goes up and down again. 5 stands on 4, a 2x4 off the plate, which holds up
// the 2x4 3 (on 4 and on 2, at the plate's edge). Lifting 5 leaves 4 hanging from 3.
TEST_F(Tower, PickLeavesAPartConnectedTheLongWayRound) {
  Layout s = make_layout({brick("2", kBrick2x2, 1, 0, 10, 0), brick("4", kBrick2x4, 4, -4, 10, 0),
                          brick("3", kBrick2x4, 4, -2, 10, 2), brick("5", kBrick2x2, 1, -4, 10, 2)});
  add_pick(plan, "5", "z", {"5"});
  add_place(plan, "5", "z", {{"5", pose(kBrick2x2, 12, 12, 0)}}, "intermediate");
  const auto r = check(goal, s, plan);
  EXPECT_TRUE(r.valid) << r.message;
  // Without 2 nothing holds them up: the scene itself stands unconnected (a scene need not be
  // connected), and the first support check names every loose part, not only those near the pick.
  Layout loose = make_layout(
      {brick("4", kBrick2x4, 4, -4, 10, 0), brick("3", kBrick2x4, 4, -2, 10, 2), brick("5", kBrick2x2, 1, -4, 10, 2)});
  expect_invalid(check(goal, loose, plan), 1, "step 1: parts ['3', '4'] lose their connection to the plate");
}

// A scene part floating from the start is reported by the first support check, wherever the step is.
TEST_F(Tower, APartLooseInTheSceneIsReportedByTheFirstStep) {
  Layout s = make_layout({brick("2", kBrick2x2, 1, 5, 5, 0), brick("9", kBrick2x2, 4, 15, 15, 4)});
  add_pick(plan, "2", "x", {"2"});
  expect_invalid(check(goal, s, plan), 1, "step 1: parts ['9'] lose their connection to the plate");
}

// Parts placed together are connected through each other, or not at all.
TEST_F(Tower, MultiPartPlaceInTheAirIsUnconnected) {
  add_pick(plan, "3", "x", {"3", "4"});
  add_place(plan, "3", "x", {{"3", pose(kBrick2x2, 12, 12, 6)}, {"4", pose(kBrick2x2, 12, 12, 8)}}, "intermediate");
  expect_invalid(check(goal, scene, plan), 2, "step 2: parts ['3', '4'] stand unconnected to the plate");
}

TEST_F(Tower, SingleGraspRejectsAMultiPartPick) {
  add_pick(plan, "3", "x", {"3", "4"});
  CheckOptions single;
  single.single_grasp = true;
  expect_invalid(check(goal, scene, plan, single), 1, "step 1: single grasp, but 2 parts come up");
}

TEST_F(Tower, NonRigidMultiPartPlace) {
  add_pick(plan, "3", "x", {"3", "4"});
  add_place(plan, "3", "x", {{"3", pose(kBrick2x2, 12, 12, 0)}, {"4", pose(kBrick2x2, 13, 12, 2)}});
  expect_invalid(check(goal, scene, plan), 2, "step 2: placed parts are not a rigid move of what was picked");
}

TEST_F(Tower, QuarterTurnRigidPlaceIsAccepted) {
  // 2x4 (3) on the 2x2 (2) overhanging along X; 4 (2x2) on the far end of 3.
  Layout s = make_layout(
      {brick("2", kBrick2x2, 14, 5, 5, 0), brick("3", kBrick2x4, 4, 5, 5, 2), brick("4", kBrick2x2, 1, 7, 5, 4)});
  Layout g = make_layout({brick("2", kBrick2x2, 14, 5, 5, 0), brick("7", kBrick2x4, 4, 12, 12, 0, 1),
                          brick("8", kBrick2x2, 1, 12, 14, 2)});
  add_pick(plan, "3", "z", {"3", "4"});
  // Turned by a quarter: cells (x, z) -> (-z, x); the 2x4 now runs along Z.
  add_place(plan, "3", "x", {{"3", pose(kBrick2x4, 12, 12, 0, 1)}, {"4", pose(kBrick2x2, 12, 14, 2)}});
  const auto r = check(g, s, plan);
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_EQ(r.message, "VALID steps=2 picks=1 places=1 moved=2");
  // The 2x2 on the other end is a rigid move too (three quarters), but not the goal.
  json other = base_plan();
  add_pick(other, "3", "z", {"3", "4"});
  add_place(other, "3", "x", {{"3", pose(kBrick2x4, 12, 12, 0, 1)}, {"4", pose(kBrick2x2, 12, 12, 2)}});
  expect_invalid(check(g, s, other), 0,
                 "goal brick 3437.dat colour 1 at cells [(12, 14, 2), (12, 14, 3)]... is not filled");
  // Off both ends it is no rigid move.
  json bad = base_plan();
  add_pick(bad, "3", "z", {"3", "4"});
  add_place(bad, "3", "x", {{"3", pose(kBrick2x4, 12, 12, 0, 1)}, {"4", pose(kBrick2x2, 13, 12, 2)}});
  expect_invalid(check(g, s, bad), 2, "step 2: placed parts are not a rigid move of what was picked");
}

TEST_F(Tower, PlaceWithSomethingAbove) {
  // The 2x4 bridge 5 (i 11..14, level 2) on two posts, 6 (i 10..11) and 7 (i 14..15),
  // leaves cells 12..13 free under it: placing 4 into that gap has 5 above it.
  Layout s = make_layout({brick("2", kBrick2x2, 14, 5, 5, 0), brick("3", kBrick2x2, 4, 5, 5, 2),
                          brick("4", kBrick2x2, 1, 5, 5, 4), brick("6", kBrick2x2, 1, 10, 10, 0),
                          brick("7", kBrick2x2, 1, 14, 10, 0), brick("5", kBrick2x4, 4, 11, 10, 2)});
  add_pick(plan, "4", "x", {"4"});
  add_place(plan, "4", "z", {{"4", pose(kBrick2x2, 12, 10, 0)}}, "intermediate");
  expect_invalid(check(goal, s, plan), 2, "step 2: part 5 lies above the placed parts (no way down)");
}

// Finger strips: a brick with a neighbour next to its X faces or its Z faces.
struct Fingers : ::testing::Test {
  // 2 (2x2) at (5, 5) with 3 next to its +X face; 5 and 6 elsewhere on the plate.
  Layout scene = make_layout({brick("2", kBrick2x2, 14, 5, 5, 0), brick("3", kBrick2x2, 4, 7, 5, 0),
                              brick("5", kBrick2x2, 1, 5, 12, 0), brick("6", kBrick2x2, 1, 12, 12, 0)});
  Layout goal = make_layout({});
  json plan = base_plan();
};

TEST_F(Fingers, PickStripBlockedAlongX) {
  add_pick(plan, "2", "x", {"2"});
  expect_invalid(check(goal, scene, plan), 1, "step 1: pick 2: finger strip blocked by part 3");
}

TEST_F(Fingers, PickStripBlockedAlongZ) {
  Layout s = make_layout({brick("2", kBrick2x2, 14, 5, 5, 0), brick("3", kBrick2x2, 4, 6, 7, 0)});
  add_pick(plan, "2", "z", {"2"});
  expect_invalid(check(goal, s, plan), 1, "step 1: pick 2: finger strip blocked by part 3");
  // Along X the same brick is free.
  json p = base_plan();
  add_pick(p, "2", "x", {"2"});
  add_place(p, "2", "x", {{"2", pose(kBrick2x2, 5, 5, 0)}});
  EXPECT_TRUE(check(goal, s, p).valid) << check(goal, s, p).message;
}

TEST_F(Fingers, PickStripFreeBelowTheGrippedLevel) {
  // 3 stands next to 2 but lower: 2 sits on a post, 3 is on the plate beside the post.
  Layout s = make_layout(
      {brick("7", kBrick2x2, 1, 5, 5, 0), brick("2", kBrick2x2, 14, 5, 5, 2), brick("3", kBrick2x2, 4, 7, 5, 0)});
  add_pick(plan, "2", "x", {"2"});
  add_place(plan, "2", "x", {{"2", pose(kBrick2x2, 5, 5, 2)}});
  EXPECT_TRUE(check(goal, s, plan).valid) << check(goal, s, plan).message;
}

TEST_F(Fingers, PlaceStripBlockedAlongX) {
  add_pick(plan, "2", "z", {"2"});
  add_place(plan, "2", "x", {{"2", pose(kBrick2x2, 10, 12, 0)}});  // 6 is at i = 12, next to the +X face
  expect_invalid(check(goal, scene, plan), 2, "step 2: place 2: finger strip blocked by part 6");
}

TEST_F(Fingers, PlaceStripBlockedAlongZ) {
  add_pick(plan, "2", "z", {"2"});
  add_place(plan, "2", "z", {{"2", pose(kBrick2x2, 5, 10, 0)}});  // 5 is at j = 12, next to the +Z face
  expect_invalid(check(goal, scene, plan), 2, "step 2: place 2: finger strip blocked by part 5");
  // Along X at the same spot the strip is free.
  json p = base_plan();
  add_pick(p, "2", "z", {"2"});
  add_place(p, "2", "x", {{"2", pose(kBrick2x2, 5, 10, 0)}});
  EXPECT_TRUE(check(goal, scene, p).valid) << check(goal, scene, p).message;
}

TEST_F(Fingers, OffThePlateTheStripIsFree) {
  Layout s = make_layout({brick("2", kBrick2x2, 14, 0, 5, 0)});
  add_pick(plan, "2", "x", {"2"});
  add_place(plan, "2", "x", {{"2", pose(kBrick2x2, 22, 5, 0)}});
  EXPECT_TRUE(check(goal, s, plan).valid) << check(goal, s, plan).message;
}

// Feeders.
struct Feeders : ::testing::Test {
  Layout scene = make_layout({});
  Layout goal = make_layout({brick("5", kBrick2x4, 4, 10, 10, 0), brick("6", kBrick2x4, 4, 10, 10, 2)});
  json plan = base_plan();
  void SetUp() override {
    plan["cell"]["feeders"] = json::array({{{"name", "red-2x4"}, {"part", "3011.dat"}, {"color", 4}, {"count", 2}}});
    add_feeder_pick(plan, "red-2x4", "red-2x4/1");
    add_place(plan, "red-2x4/1", "z", {{"red-2x4/1", pose(kBrick2x4, 10, 10, 0)}});
    add_feeder_pick(plan, "red-2x4", "red-2x4/2");
    add_place(plan, "red-2x4/2", "z", {{"red-2x4/2", pose(kBrick2x4, 10, 10, 2)}});
  }
};

TEST_F(Feeders, FeederPlanIsValid) {
  const auto r = check(goal, scene, plan);
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_EQ(r.message, "VALID steps=4 picks=2 places=2 moved=2");
}

TEST_F(Feeders, QuarterTurnedFeederPart) {
  Layout g = make_layout({brick("5", kBrick2x4, 4, 10, 10, 0, 1), brick("6", kBrick2x4, 4, 10, 10, 2, 1)});
  plan["steps"][1]["poses"]["red-2x4/1"] = pose(kBrick2x4, 10, 10, 0, 1);
  plan["steps"][3]["poses"]["red-2x4/2"] = pose(kBrick2x4, 10, 10, 2, 3);
  const auto r = check(g, scene, plan);
  EXPECT_TRUE(r.valid) << r.message;
}

TEST_F(Feeders, CountExhausted) {
  plan["cell"]["feeders"][0]["count"] = 1;
  expect_invalid(check(goal, scene, plan), 3, "step 3: feeder red-2x4 is empty");
}

TEST_F(Feeders, WrongIdentityAndUnknownFeeder) {
  json p = plan;
  p["steps"][2]["parts"] = {"red-2x4/1"};
  p["steps"][2]["grip"]["part"] = "red-2x4/1";
  expect_invalid(check(goal, scene, p), 3, "step 3: a feeder pick takes part red-2x4/2, the plan says ['red-2x4/1']");
  p = plan;
  p["steps"][0]["feeder"] = "blue";
  expect_invalid(check(goal, scene, p), 1, "step 1: unknown feeder 'blue'");
}

// A feeder part whose id a standing scene part has takes that part's place unchecked: what
// stood on it is found loose by the next support check.
TEST_F(Feeders, AFeederIdOfAStandingPartLeavesWhatStoodOnItLoose) {
  Layout s = make_layout(
      {brick("2", kBrick2x2, 1, 5, 5, 0), brick("3/1", kBrick2x2, 1, 5, 5, 2), brick("4", kBrick2x2, 1, 5, 5, 4)});
  json p = base_plan();
  p["cell"]["feeders"] = json::array({{{"name", "3"}, {"part", "3437.dat"}, {"color", 1}, {"count", nullptr}}});
  add_feeder_pick(p, "3", "3/1");
  add_place(p, "3/1", "x", {{"3/1", pose(kBrick2x2, 12, 12, 0)}}, "intermediate");
  expect_invalid(check(make_layout({}), s, p), 2, "step 2: parts ['4'] stand unconnected to the plate");
}

// Issue 17.2: a plan the program is about to write must pass the checker; one that does not is
// the program's bug (exit 30), named with the file and the broken rule. Here the feeder picks
// taken in another order than their ids say, as simulate --plan-out wrote them before 17.1.
TEST_F(Feeders, APlanToWriteThatBreaksARuleIsAnInternalError) {
  EXPECT_NO_THROW(require_valid_plan_to_write(goal, scene, read(plan), test_catalogue(), "q.json"));
  json swapped = plan;
  std::swap(swapped["steps"][0], swapped["steps"][2]);
  std::swap(swapped["steps"][1], swapped["steps"][3]);
  try {
    require_valid_plan_to_write(goal, scene, read(swapped), test_catalogue(), "q.json");
    ADD_FAILURE() << "no error";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(),
                 "q.json: the plan to write breaks a rule of the plan format, so it is not written: step 1: a feeder "
                 "pick takes part red-2x4/1, the plan says ['red-2x4/2']");
  }
}

// The diamond fixture through the real reader and layouts: yellow on the plate at
// the centre, red and blue overhanging it left and right one level up, green on
// top bridging them. Scene cells (README grid: centre X = -460 + 40 i): yellow
// (2, 8), red (14, 15), blue (6, 3), green (7, 18); goal cells yellow (11, 11),
// red (10, 11) and blue (12, 11) on level 2, green (11, 11) on level 4.
TEST(Diamond, HandWrittenPlanIsValid) {
  const std::string dir = std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/";
  const auto catalogue = studgrid::PartCatalogue::builtin();
  const Layout scene = studgrid::make_scene_layout(studgrid::read_ldraw_file(dir + "diamond-scene.ldr"), catalogue);
  const Layout goal =
      studgrid::make_goal_layout(studgrid::read_ldraw_file(dir + "diamond.ldr"), catalogue, scene.plate);
  const auto at = [](double x, double y, double z) {
    return json{{"position", {x, y, z}}, {"matrix", {1, 0, 0, 0, 1, 0, 0, 0, 1}}};
  };
  json plan = base_plan();
  add_pick(plan, "8", "x", {"8"});  // yellow
  add_place(plan, "8", "x", {{"8", at(0, -48, 0)}});
  add_pick(plan, "9", "x", {"9"});  // red
  add_place(plan, "9", "x", {{"9", at(-40, -96, 0)}});
  add_pick(plan, "10", "x", {"10"});  // blue: along X red would be in the finger strip
  add_place(plan, "10", "z", {{"10", at(40, -96, 0)}});
  add_pick(plan, "11", "x", {"11"});  // green
  add_place(plan, "11", "x", {{"11", at(0, -144, 0)}});
  const auto r = check_plan(goal, scene, read(plan), catalogue);
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_EQ(r.message, "VALID steps=8 picks=4 places=4 moved=4");

  plan["steps"][5]["grip"]["axis"] = "x";
  const auto blocked = check_plan(goal, scene, read(plan), catalogue);
  EXPECT_EQ(blocked.step, 6);
  EXPECT_EQ(blocked.message, "step 6: place 10: finger strip blocked by part 9");
}

}  // namespace
}  // namespace fabplan::plan
