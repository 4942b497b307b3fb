// The APEX-MR reader: the footprint mapping worked out from APEX-MR's Lego::calc_brick_loc
// (src/lego/Lego.cpp at commit cec9c85), bad entries named by line and field, and all 13 tasks
// of tests/data/apex-mr (with their set-ups) collision-free and stud-connected.

#include "fabplan/formats/apex_mr.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "fabplan/core/input_error.hpp"
#include "fabplan/formats/detect.hpp"
#include "fabplan/io/file_read.hpp"
#include "fabplan/io/json_input.hpp"
#include "structure_check.hpp"
#include "test_paths.hpp"

namespace fabplan::formats {
namespace {

const std::string kApex = std::string(test_paths::kTestData) + "/apex-mr";

ApexLibrary library() { return read_apex_library(kApex + "/lego_library.json"); }

ApexModel task(const std::string& name) {
  const std::string path = kApex + "/assembly_tasks/" + name + ".json";
  return parse_apex_task(io::read_input_file(path), path, library());
}

std::optional<ApexModel> setup(const std::string& name) {
  const std::string path = kApex + "/env_setup/env_setup_" + name + ".json";
  if (!std::filesystem::exists(path)) return std::nullopt;
  return parse_apex_env_setup(io::read_input_file(path), path, library());
}

const ApexBrick& entry(const ApexModel& m, const std::string& key) {
  for (const ApexBrick& b : m.bricks) {
    if (b.key == key) return b;
  }
  throw std::runtime_error("no entry " + key);
}

InputError error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", 0, "");
}

TEST(ApexLibrary, ReadsHeightAndWidthPerBrickId) {
  const ApexLibrary lib = library();
  ASSERT_EQ(lib.size(), 11U);
  EXPECT_EQ(lib.at(2).height, 2);
  EXPECT_EQ(lib.at(2).width, 4);
  EXPECT_EQ(lib.at(4).height, 1);
  EXPECT_EQ(lib.at(4).width, 8);
}

// calc_brick_loc: pose = plate * topleft * T(x P, y P, z h) [* Rz(90) if ori 1] * T(centre), the
// centre (height P / 2, width P / 2), its y negated for ori 1. So ori 0 spans x .. x + height - 1
// along x and y .. y + width - 1 along y; ori 1 turns the centre offset to (width P / 2, height
// P / 2): width along x, height along y, from the same corner (x, y).
TEST(ApexTask, FootprintsAreThoseOfCalcBrickLoc) {
  const ApexModel stairs = task("stairs_rotated");  // every brick ori 1
  const StudBrick b1 = entry(stairs, "1").footprint(stairs.file);
  EXPECT_EQ(entry(stairs, "1").brick_id, 2);  // 2x4: height 2, width 4
  EXPECT_EQ(b1.x, entry(stairs, "1").x);
  EXPECT_EQ(b1.y, entry(stairs, "1").y);
  EXPECT_EQ(b1.size_x, 4);
  EXPECT_EQ(b1.size_y, 2);

  const ApexModel tower = task("tower");  // 2x4 bricks, ori 0, at (24, 24) on levels 1..5
  for (const ApexBrick& b : tower.bricks) {
    const StudBrick s = b.footprint(tower.file);
    EXPECT_EQ(s.x, 24);
    EXPECT_EQ(s.y, 24);
    EXPECT_EQ(s.size_x, 2);
    EXPECT_EQ(s.size_y, 4);
  }
  EXPECT_EQ(tower.bricks.back().level, 5);
}

TEST(ApexTask, HintsAreNotReadAndEntriesKeepFileOrder) {
  const ApexModel m = task("cliff");
  ASSERT_EQ(m.bricks.size(), 12U);
  for (std::size_t i = 0; i < m.bricks.size(); ++i) EXPECT_EQ(m.bricks[i].key, std::to_string(i + 1));
  EXPECT_EQ(m.bricks[0].line, 2);
}

TEST(ApexTask, EveryBadEntryIsNamedByLineAndField) {
  const std::string text =
      "{\n"
      "  \"1\": {\"x\": 47, \"y\": 0, \"z\": 1, \"brick_id\": 2, \"ori\": 0},\n"
      "  \"2\": {\n"
      "    \"x\": 1, \"y\": 0, \"z\": 0,\n"
      "    \"brick_id\": 2,\n"
      "    \"ori\": 3\n"
      "  },\n"
      "  \"3\": {\"x\": 1, \"y\": 0, \"z\": 1, \"brick_id\": 99, \"ori\": 0},\n"
      "  \"4\": {\"x\": \"a\", \"y\": 0, \"z\": 1, \"brick_id\": 2, \"ori\": 0},\n"
      "  \"5\": {\"x\": 0, \"y\": 0, \"z\": 1, \"brick_id\": 2, \"ori\": 1}\n"
      "}\n";
  const InputError e = error_of([&] { (void)parse_apex_task(text, "t.json", library()); });
  ASSERT_EQ(e.total(), 5U) << e.what();
  EXPECT_EQ(e.problems()[0].line, 2);  // a 2x4 at x 47, 2 studs along x: x 48 is off the plate
  EXPECT_NE(e.problems()[0].reason.find("entry 1: the 2x4 brick at x 47, y 0 leaves the 48x48 plate"),
            std::string::npos)
      << e.what();
  EXPECT_EQ(e.problems()[1].line, 4);
  EXPECT_NE(e.problems()[1].reason.find("2.z: the level must be 1"), std::string::npos) << e.what();
  EXPECT_EQ(e.problems()[2].line, 6);
  EXPECT_NE(e.problems()[2].reason.find("2.ori: expected 0 or 1"), std::string::npos) << e.what();
  EXPECT_EQ(e.problems()[3].line, 8);
  EXPECT_NE(e.problems()[3].reason.find("brick_id 99 is not in the library"), std::string::npos) << e.what();
  EXPECT_EQ(e.problems()[4].line, 9);
  EXPECT_NE(e.problems()[4].reason.find("4.x: expected a whole number, found \"a\""), std::string::npos);
}

TEST(ApexTask, NotJsonIsNamedByLine) {
  const InputError e = error_of([] { (void)parse_apex_task("{\n \"1\": {\n", "t.json", library()); });
  EXPECT_EQ(e.file(), "t.json");
  EXPECT_GE(e.line(), 2);
}

TEST(ApexEnvSetup, KeysNameTheBrickAndFixedBricksArePedestal) {
  const std::optional<ApexModel> r = setup("R");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->bricks.size(), 42U);
  const ApexBrick& b = entry(*r, "b2_5");  // x 23, y 21, z 2, ori 1, fixed
  EXPECT_TRUE(b.fixed);
  EXPECT_EQ(b.brick_id, 2);
  const StudBrick s = b.footprint(r->file);
  EXPECT_EQ(s.size_x, 4);
  EXPECT_EQ(s.size_y, 2);
  EXPECT_EQ(s.level, 2);
  int fixed = 0;
  for (const ApexBrick& x : r->bricks) fixed += x.fixed ? 1 : 0;
  EXPECT_EQ(fixed, 16);
}

// big_chair's set-up names two restocking places per brick type: b5_station1, b5_station2...
TEST(ApexEnvSetup, StationKeysNameTheirBrick) {
  const std::optional<ApexModel> chair = setup("big_chair");
  ASSERT_TRUE(chair);
  ASSERT_EQ(chair->bricks.size(), 12U);
  EXPECT_EQ(chair->bricks[0].key, "b5_station1");
  EXPECT_EQ(chair->bricks[0].brick_id, 5);
  EXPECT_EQ(chair->bricks[0].size.width, 4);
}

TEST(ApexEnvSetup, ABadKeyIsNamed) {
  const std::string text = "{\n \"b2_1\": {\"x\": 0, \"y\": 0, \"z\": 1, \"ori\": 0},\n \"brick\": {}\n}\n";
  const InputError e = error_of([&] { (void)parse_apex_env_setup(text, "e.json", library()); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.reason().find("b<brick_id>_<name>"), std::string::npos) << e.what();
}

const std::vector<std::string> kTasks{"R",      "S",   "big_chair",      "bridge", "cliff", "faucet", "fish_high",
                                      "guitar", "rss", "stairs_rotated", "test",   "tower", "vessel"};

// The brick counts of the README of tests/data/apex-mr (and test, 2).
const std::map<std::string, std::size_t> kBricks{
    {"R", 21},      {"S", 13},         {"big_chair", 258}, {"bridge", 38}, {"cliff", 12},
    {"faucet", 14}, {"fish_high", 29}, {"guitar", 24},     {"rss", 47},    {"stairs_rotated", 14},
    {"test", 2},    {"tower", 5},      {"vessel", 36}};

TEST(ApexAllTasks, GoalsAreCollisionFreeAndStudConnected) {
  for (const std::string& name : kTasks) {
    const ApexModel t = task(name);
    EXPECT_EQ(t.bricks.size(), kBricks.at(name)) << name;
    const std::optional<ApexModel> s = setup(name);
    const test::CheckResult c = test::check_structure(apex_goal_structure(t, s ? &*s : nullptr));
    EXPECT_TRUE(c.collisions.empty()) << name << ": " << c.collisions.front();
    EXPECT_TRUE(c.off_plate.empty()) << name;
    EXPECT_TRUE(c.unreached.empty()) << name << ": " << c.unreached.size() << " bricks, first " << c.unreached.front();
  }
}

// Five tasks stand on their set-up's fixed pedestal: without it nothing of them touches the plate.
TEST(ApexAllTasks, FiveTasksStandOnTheirSetupsFixedBricks) {
  for (const char* name : {"R", "S", "faucet", "fish_high", "rss"}) {
    const ApexModel t = task(name);
    const test::CheckResult alone = test::check_structure(apex_goal_structure(t, nullptr));
    EXPECT_EQ(alone.unreached.size(), t.bricks.size()) << name;
  }
}

// Bricks in each set-up, and how many of them are fixed (the pedestal its task stands on).
struct SetupCounts {
  std::size_t bricks;
  int fixed;
};
const std::map<std::string, SetupCounts> kSetups{{"R", {42, 16}},         {"S", {40, 16}},
                                                 {"big_chair", {12, 0}},  {"bridge", {38, 0}},
                                                 {"cliff", {13, 0}},      {"faucet", {34, 14}},
                                                 {"fish_high", {50, 14}}, {"guitar", {26, 0}},
                                                 {"rss", {118, 64}},      {"stairs_rotated", {16, 0}},
                                                 {"test", {2, 0}},        {"vessel", {39, 0}}};

TEST(ApexAllTasks, StartLayoutsAreCollisionFreeAndStudConnected) {
  int setups = 0;
  for (const std::string& name : kTasks) {
    const std::optional<ApexModel> s = setup(name);
    if (!s) continue;
    ++setups;
    int fixed = 0;
    for (const ApexBrick& b : s->bricks) fixed += b.fixed ? 1 : 0;
    EXPECT_EQ(s->bricks.size(), kSetups.at(name).bricks) << name;
    EXPECT_EQ(fixed, kSetups.at(name).fixed) << name;
    const test::CheckResult c = test::check_structure(apex_setup_structure(*s));
    EXPECT_TRUE(c.sound()) << name << ": " << c.collisions.size() << " collisions, " << c.unreached.size()
                           << " unreached, " << c.off_plate.size() << " off the plate";
  }
  EXPECT_EQ(setups, 12);  // every task but tower has one
}

// The check tells mappings apart: height along y at ori 0 (the other reading) breaks most tasks.
TEST(ApexAllTasks, TheSwappedReadingIsNotSound) {
  int broken = 0;
  for (const std::string& name : kTasks) {
    ApexModel t = task(name);
    std::optional<ApexModel> s = setup(name);
    auto swap = [](ApexModel& m) {
      for (ApexBrick& b : m.bricks) std::swap(b.size.height, b.size.width);
    };
    swap(t);
    if (s) swap(*s);
    broken += test::check_structure(apex_goal_structure(t, s ? &*s : nullptr)).sound() ? 0 : 1;
  }
  EXPECT_EQ(broken, 11);  // all but tower and test, whose stacks of one size read the same either way
}

// APEX-MR's own hints, which fabplan does not read, as a second witness of the mapping: the stud
// their tool presses (press_x, press_y) lies on the brick's footprint, for every brick of every
// task; with height and width swapped, 139 of the 513 would not.
TEST(ApexAllTasks, TheirPressStudsLieOnTheFootprints) {
  int bricks = 0, off = 0, off_swapped = 0;
  for (const std::string& name : kTasks) {
    const std::string path = kApex + "/assembly_tasks/" + name + ".json";
    const nlohmann::json raw = io::read_json_file(path);
    for (const ApexBrick& b : task(name).bricks) {
      const int px = raw.at(b.key).at("press_x").get<int>();
      const int py = raw.at(b.key).at("press_y").get<int>();
      StudBrick s = b.footprint(path);
      ++bricks;
      off += s.covers(px, py) ? 0 : 1;
      std::swap(s.size_x, s.size_y);
      off_swapped += s.covers(px, py) ? 0 : 1;
    }
  }
  EXPECT_EQ(bricks, 513);
  EXPECT_EQ(off, 0);
  EXPECT_EQ(off_swapped, 139);
}

TEST(ApexLdraw, TaskIsWrittenOnThe48PlateWithItsPedestal) {
  const std::string path = kApex + "/assembly_tasks/R.json";
  const auto converted = convert_to_ldraw(io::read_input_file(path), path);
  ASSERT_TRUE(converted);
  EXPECT_EQ(converted->format, ModelFormat::kApexMrTask);
  const std::string& l = converted->ldraw;
  EXPECT_EQ(l.rfind("0 R (APEX-MR assembly task, as LDraw)\n", 0), 0U);
  EXPECT_NE(l.find("MIT licence"), std::string::npos);
  EXPECT_NE(l.find("\n1 71 0 0 0 1 0 0 0 1 0 0 0 1 4186.dat\n"), std::string::npos);
  // b2_1 of env_setup_R: 2x4 at x 23, y 21, level 1, height along x: centre (24, 23) studs,
  // i.e. (0, -20) LDU from the plate's centre, top at -24; long along z, so turned.
  EXPECT_NE(l.find("\n1 71 0 -24 -20 0 0 1 0 1 0 -1 0 0 3001.dat\n"), std::string::npos) << l.substr(0, 800);
  EXPECT_EQ(l.find("press"), std::string::npos);
  EXPECT_EQ(l.find("brick_seq"), std::string::npos);
  std::size_t type1 = 0;
  for (std::size_t at = l.find("\n1 "); at != std::string::npos; at = l.find("\n1 ", at + 1)) ++type1;
  EXPECT_EQ(type1, 1U + 21U + 16U);
}

TEST(ApexLdraw, WithoutALibraryTheFileIsRefused) {
  const auto dir = std::filesystem::temp_directory_path() / "fabplan-formats-nolib";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "t.json").string();
  const InputError e = error_of(
      [&] { (void)convert_to_ldraw("{\"1\": {\"x\": 0, \"y\": 0, \"z\": 1, \"brick_id\": 2, \"ori\": 0}}", path); });
  EXPECT_NE(e.reason().find("lego_library.json"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace fabplan::formats
