// End-to-end tests of the fabplan command line: the program is run as a user
// runs it (a child process), and its exit code, its text and its plan files are
// checked against ARCHITECTURE.md ("The program") and plan-format.md.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "test_paths.hpp"

namespace {

using namespace fabplan::e2e;  // NOLINT(google-build-using-namespace): the e2e helpers

const std::string kE2e = kData + "/e2e";

class Cli : public CliTest {
 protected:
  // Both checkers (the Python one where ../shared has it) accept `file` as a plan of the house on its scene.
  void expect_valid_house_plan(const std::string& file) const;
};

void Cli::expect_valid_house_plan(const std::string& file) const {
  const Result v = fabplan({"validate", "@house.ldr", "@house-scene.ldr", path(file)});
  EXPECT_EQ(v.status, kExitSolved) << show(v);
  if (python_validator_available()) {
    const Result p =
        python_validate({kExamples + "/house.ldr", kExamples + "/house-scene.ldr", path(file), "--single-grasp"});
    EXPECT_EQ(p.status, 0) << show(p);
  }
}

// The checks every solved plan file must pass.
void expect_solved_plan(const json& plan, std::size_t steps) {
  ASSERT_TRUE(plan.is_object());
  EXPECT_EQ(plan.value("schema", ""), "fabplan.plan/1");
  EXPECT_EQ(plan.value("status", ""), "solved");
  ASSERT_TRUE(plan.contains("steps") && plan["steps"].is_array());
  EXPECT_EQ(plan["steps"].size(), steps);
  for (std::size_t k = 0; k < plan["steps"].size(); ++k) {
    const json& s = plan["steps"][k];
    EXPECT_EQ(s.value("index", -1), static_cast<int>(k + 1)) << "step " << k + 1;
    EXPECT_EQ(s.value("action", ""), k % 2 == 0 ? "pick" : "place") << "step " << k + 1;
  }
  ASSERT_TRUE(plan.contains("stats") && plan["stats"].is_object());
  ASSERT_TRUE(plan["stats"].contains("expanded") && plan["stats"]["expanded"].is_number());
  EXPECT_GT(plan["stats"]["expanded"].get<double>(), 0);
}

// ---------------------------------------------------------------------------
// 1. The examples in both configurations, checked by `fabplan validate` and by
//    the independent Python checker.

struct ExampleCase {
  std::string model;
  std::string config;
  std::size_t steps;
};

std::string example_name(const ::testing::TestParamInfo<ExampleCase>& info) {
  return info.param.model + "_" + info.param.config;
}

class ExamplePlan : public Cli, public ::testing::WithParamInterface<ExampleCase> {};

TEST_P(ExamplePlan, SolvesAndValidates) {
  const ExampleCase& c = GetParam();
  const std::string goal = kExamples + "/" + c.model + ".ldr";
  const std::string scene = kExamples + "/" + c.model + "-scene.ldr";
  const Result r = fabplan({"plan", goal, "--scene", scene, "--config", c.config, "--json", "plan.json", "-q"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  expect_solved_plan(read_json("plan.json"), c.steps);

  const Result v = fabplan({"validate", goal, scene, path("plan.json")});
  EXPECT_EQ(v.status, kExitSolved) << show(v);
  EXPECT_EQ(v.out.rfind("VALID", 0), 0u) << show(v);
  const Result v1 = fabplan({"validate", goal, scene, path("plan.json"), "--single-grasp"});
  EXPECT_EQ(v1.status, kExitSolved) << show(v1);
  EXPECT_EQ(v1.out.rfind("VALID", 0), 0u) << show(v1);
}

TEST_P(ExamplePlan, PythonValidatorAgrees) {
  if (!python_validator_available()) GTEST_SKIP() << *python_checker_missing();
  const ExampleCase& c = GetParam();
  const std::string goal = kExamples + "/" + c.model + ".ldr";
  const std::string scene = kExamples + "/" + c.model + "-scene.ldr";
  const Result r = fabplan({"plan", goal, "--scene", scene, "--config", c.config, "--json", "plan.json", "-q"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const Result p = python_validate({goal, scene, path("plan.json"), "--single-grasp"});
  EXPECT_EQ(p.status, 0) << show(p);
  EXPECT_EQ(p.out.rfind("VALID steps=" + std::to_string(c.steps) + " ", 0), 0u) << show(p);
}

INSTANTIATE_TEST_SUITE_P(Examples, ExamplePlan,
                         ::testing::Values(ExampleCase{"house", "fast", 52}, ExampleCase{"house", "paper", 52},
                                           ExampleCase{"diamond", "fast", 8}, ExampleCase{"diamond", "paper", 8}),
                         example_name);

// A plan that breaks a rule is caught by validate (exit 1): drop the last place.
TEST_F(Cli, ValidateRejectsATruncatedPlan) {
  const std::string goal = kExamples + "/diamond.ldr";
  const std::string scene = kExamples + "/diamond-scene.ldr";
  ASSERT_EQ(fabplan({"plan", goal, "--scene", scene, "--json", "plan.json", "-q"}).status, kExitSolved);
  json plan = read_json("plan.json");
  plan["steps"].erase(plan["steps"].size() - 1);
  write_file(dir_ / "truncated.json", plan.dump(1));
  const Result v = fabplan({"validate", goal, scene, path("truncated.json")});
  EXPECT_EQ(v.status, kExitPlanInvalid) << show(v);
  EXPECT_EQ(v.out.rfind("INVALID: ", 0), 0u) << show(v);
}

// ---------------------------------------------------------------------------
// 2. No arguments beyond `plan`: the bundled house.

TEST_F(Cli, PlanWithoutArgumentsPlansTheBuiltInHouse) {
  const Result r = fabplan({"plan", "--json", "plan.json"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.out.find("Expanded"), std::string::npos) << show(r);
  EXPECT_NE(r.out.find("Search time"), std::string::npos) << show(r);
  expect_solved_plan(read_json("plan.json"), 52);
}

TEST_F(Cli, PlanWithoutArgumentsPrintsStatistics) {
  const Result r = fabplan({"plan"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.out.find("Expanded"), std::string::npos) << show(r);
  EXPECT_NE(r.out.find("Search time"), std::string::npos) << show(r);
}

// ---------------------------------------------------------------------------
// 3. Generated scenes.

class Scatter : public Cli, public ::testing::WithParamInterface<int> {};

TEST_P(Scatter, HouseOnScatteredScene) {
  const std::string seed = std::to_string(GetParam());
  const std::string goal = kExamples + "/house.ldr";
  const Result r = fabplan({"plan", goal, "--scatter", seed, "--config", "fast", "--json", "plan.json", "-q"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const json plan = read_json("plan.json");
  expect_solved_plan(plan, 52);
  ASSERT_TRUE(plan.contains("scene_file"));
  EXPECT_TRUE(plan["scene_file"].is_null());
  ASSERT_TRUE(plan.contains("scene_ldraw") && plan["scene_ldraw"].is_string());
  EXPECT_NE(plan["scene_ldraw"].get<std::string>().find("3437"), std::string::npos);

  const Result v = fabplan({"validate", goal, "-", path("plan.json")});
  EXPECT_EQ(v.status, kExitSolved) << show(v);
  EXPECT_EQ(v.out.rfind("VALID", 0), 0u) << show(v);
}

INSTANTIATE_TEST_SUITE_P(Seeds, Scatter, ::testing::Range(1, 21));

TEST_F(Cli, ScatterIsReproducible) {
  const std::string goal = kExamples + "/house.ldr";
  ASSERT_EQ(fabplan({"plan", goal, "--scatter", "7", "--json", "a.json", "-q"}).status, kExitSolved);
  ASSERT_EQ(fabplan({"plan", goal, "--scatter", "7", "--json", "b.json", "-q"}).status, kExitSolved);
  ASSERT_EQ(fabplan({"plan", goal, "--scatter", "8", "--json", "c.json", "-q"}).status, kExitSolved);
  const json a = read_json("a.json");
  const json b = read_json("b.json");
  const json c = read_json("c.json");
  ASSERT_TRUE(a["scene_ldraw"].is_string() && b["scene_ldraw"].is_string() && c["scene_ldraw"].is_string());
  EXPECT_EQ(a["scene_ldraw"].get<std::string>(), b["scene_ldraw"].get<std::string>());
  EXPECT_NE(a["scene_ldraw"].get<std::string>(), c["scene_ldraw"].get<std::string>()) << "seeds 7 and 8 give one scene";
}

TEST_F(Cli, PythonValidatorOnScatteredScenes) {
  if (!python_validator_available()) GTEST_SKIP() << *python_checker_missing();
  const std::string goal = kExamples + "/house.ldr";
  for (int seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Result r = fabplan({"plan", goal, "--scatter", std::to_string(seed), "--json", "plan.json", "-q"});
    ASSERT_EQ(r.status, kExitSolved) << show(r);
    const Result p = python_validate({goal, "-", path("plan.json"), "--single-grasp"});
    EXPECT_EQ(p.status, 0) << show(p);
    EXPECT_EQ(p.out.rfind("VALID steps=52 ", 0), 0u) << show(p);
  }
}

TEST_F(Cli, WriteSceneWritesTheScatteredScene) {
  const std::string goal = kExamples + "/house.ldr";
  const Result r = fabplan({"plan", goal, "--scatter", "3", "--write-scene", "scene.ldr", "--json", "plan.json", "-q"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const json plan = read_json("plan.json");
  ASSERT_TRUE(plan["scene_ldraw"].is_string());
  EXPECT_EQ(read_file(dir_ / "scene.ldr"), plan["scene_ldraw"].get<std::string>());
  const Result v = fabplan({"validate", goal, path("scene.ldr"), path("plan.json")});
  EXPECT_EQ(v.status, kExitSolved) << show(v);
  // The same plan replayed on a different scene breaks a rule (exit 1, not 0 or 20).
  const Result w = fabplan({"validate", goal, kExamples + "/house-scene.ldr", path("plan.json")});
  EXPECT_EQ(w.status, kExitPlanInvalid) << show(w);
  EXPECT_EQ(w.out.rfind("INVALID: ", 0), 0u) << show(w);
}

TEST_F(Cli, ValidateDashNeedsSceneLdrawInThePlan) {
  ASSERT_EQ(fabplan({"plan", "@diamond.ldr", "--json", "plan.json", "-q"}).status, kExitSolved);
  const Result v = fabplan({"validate", "@diamond.ldr", "-", path("plan.json")});
  EXPECT_EQ(v.status, kExitBadInput) << show(v);
  EXPECT_NE(v.all().find("scene_ldraw"), std::string::npos) << show(v);
}

TEST_F(Cli, SceneAndScatterExcludeEachOther) {
  const Result r = fabplan({"plan", "@diamond.ldr", "--scatter", "1", "--scene", "@diamond-scene.ldr"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  const Result n = fabplan({"plan", "@diamond.ldr", "--scatter", "-1"});
  EXPECT_EQ(n.status, kExitBadInput) << show(n);
  // A seed too large for its type is refused, not read as another seed.
  const Result big = fabplan({"plan", "@diamond.ldr", "--scatter", "9223372036854775808"});
  EXPECT_EQ(big.status, kExitBadInput) << show(big);
  EXPECT_NE(big.err.find("--scatter: must be a non-negative integer below 2^63"), std::string::npos) << show(big);
  EXPECT_EQ(fabplan({"plan", "@diamond.ldr", "--scatter", "9223372036854775807", "-q"}).status, kExitSolved);
}

// --scatter-anywhere: "bricks may also lie on the goal's footprint (the plan clears the site)".
TEST_F(Cli, ScatterAnywhereClearsTheSite) {
  for (const char* seed : {"1", "2", "5", "8"}) {
    const Result r = fabplan(
        {"plan", kExamples + "/house.ldr", "--scatter", seed, "--scatter-anywhere", "--json", "plan.json", "-q"});
    ASSERT_EQ(r.status, kExitSolved) << "seed " << seed << "\n" << show(r);
    const json plan = read_json("plan.json");
    ASSERT_GE(plan["steps"].size(), 52u) << "seed " << seed;
    bool aside = false;
    for (const json& s : plan["steps"]) aside = aside || s.value("target", "") == "intermediate";
    EXPECT_TRUE(aside) << "seed " << seed << ": nothing set aside";
    const Result v = fabplan({"validate", kExamples + "/house.ldr", "-", path("plan.json"), "--single-grasp"});
    EXPECT_EQ(v.status, kExitSolved) << "seed " << seed << "\n" << show(v);
  }
}

// --grasp multi: "a pick may lift a sub-assembly ... later moved into the structure as a whole".
TEST_F(Cli, MultiGraspMovesASubAssemblyWhole) {
  const std::string goal = kExamples + "/diamond.ldr";
  const std::string scene = kExamples + "/diamond-scene.ldr";
  const Result r = fabplan({"plan", goal, "--scene", scene, "--grasp", "multi", "--config", "paper", "--no-bottom-up",
                            "--json", "plan.json", "-q"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const json plan = read_json("plan.json");
  std::size_t most = 0;
  for (const json& s : plan["steps"]) most = std::max(most, s["parts"].size());
  EXPECT_EQ(most, 4u) << "the finished diamond should move in one pick";
  EXPECT_EQ(fabplan({"validate", goal, scene, path("plan.json")}).status, kExitSolved);
  EXPECT_EQ(fabplan({"validate", goal, scene, path("plan.json"), "--single-grasp"}).status, kExitPlanInvalid);
  if (python_validator_available()) {
    const Result p = python_validate({goal, scene, path("plan.json")});
    EXPECT_EQ(p.status, 0) << show(p);
  }
  EXPECT_EQ(fabplan({"plan", goal, "--grasp", "double"}).status, kExitBadInput);
}

// ---------------------------------------------------------------------------
// 4. Every example with a -scene partner.

TEST_F(Cli, EveryExampleWithASceneIsSolvedAndValid) {
  std::vector<std::string> models;
  for (const auto& entry : fs::directory_iterator(kExamples)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".ldr" || name.find("-scene") != std::string::npos) continue;
    const std::string stem = entry.path().stem().string();
    if (fs::exists(fs::path(kExamples) / (stem + "-scene.ldr"))) models.push_back(stem);
  }
  std::sort(models.begin(), models.end());
  EXPECT_NE(std::find(models.begin(), models.end(), "house"), models.end());
  EXPECT_NE(std::find(models.begin(), models.end(), "diamond"), models.end());
  for (const std::string& m : models) {
    SCOPED_TRACE(m);
    const std::string goal = kExamples + "/" + m + ".ldr";
    const std::string scene = kExamples + "/" + m + "-scene.ldr";
    const std::string plan_file = m + ".json";
    const Result r = fabplan({"plan", goal, "--scene", scene, "--json", plan_file, "-q"});
    ASSERT_EQ(r.status, kExitSolved) << show(r);
    const json plan = read_json(plan_file);
    EXPECT_EQ(plan.value("status", ""), "solved");
    EXPECT_EQ(plan["steps"].size() % 2, 0u);
    const Result v = fabplan({"validate", goal, scene, path(plan_file)});
    EXPECT_EQ(v.status, kExitSolved) << show(v);
    EXPECT_EQ(v.out.rfind("VALID", 0), 0u) << show(v);
    if (python_validator_available()) {
      const Result p = python_validate({goal, scene, path(plan_file)});
      EXPECT_EQ(p.status, 0) << show(p);
    }
  }
}

// ---------------------------------------------------------------------------
// 5. Bad input: exit 20, naming the file, the line and the reason.

struct BadCase {
  std::string name;
  std::vector<std::string> args;
  std::string file;    // the file the message must name
  int line;            // its line (0: the message must not name a line)
  std::string reason;  // a regex the message must contain (case-insensitive)
};

std::string bad_name(const ::testing::TestParamInfo<BadCase>& info) { return info.param.name; }

class BadInput : public Cli, public ::testing::WithParamInterface<BadCase> {};

TEST_P(BadInput, ExitsTwentyNamingFileLineAndReason) {
  const BadCase& c = GetParam();
  const Result r = fabplan(c.args);
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  const std::string text = r.all();
  if (c.line > 0) {
    EXPECT_NE(text.find(c.file + ":" + std::to_string(c.line) + ":"), std::string::npos)
        << "expected '" << c.file << ":" << c.line << ":' in\n"
        << show(r);
  } else {
    EXPECT_NE(text.find(c.file), std::string::npos) << show(r);
    EXPECT_EQ(text.find(c.file + ":"), text.find(c.file + ": ")) << "a line number where none exists\n" << show(r);
  }
  EXPECT_TRUE(std::regex_search(text, std::regex(c.reason, std::regex::icase)))
      << "reason /" << c.reason << "/ not in\n"
      << show(r);
}

std::vector<BadCase> bad_cases() {
  const std::string diamond = kExamples + "/diamond.ldr";
  const std::string house_scene = kExamples + "/house-scene.ldr";
  auto scene = [&](const std::string& name, int line, const std::string& reason) {
    const std::string file = kE2e + "/" + name + ".ldr";
    return BadCase{name, {"plan", diamond, "--scene", file}, file, line, reason};
  };
  const std::string leocad = kData + "/ldraw/leocad_tutorial1.ldr";
  return {
      scene("unknown_part", 3, "unknown part 99999.dat"),
      // A LEGO System goal on a DUPLO scene: the families differ.
      BadCase{"system_model_on_duplo_scene",
              {"plan", leocad, "--scene", house_scene},
              leocad,
              2,
              "the goal's parts are LEGO System, the scene's base plate 4268.dat \\(line 6\\) is DUPLO"},
      scene("tilted_part", 9, "tilt|rotat|vertical|turn"),
      scene("off_grid_part", 9, "grid|stud"),
      scene("overlapping_parts", 9, "overlap"),
      scene("floating_part", 9, "float|not connected|support"),
      scene("short_type1_line", 9, "malformed|fields|tokens|short|expected"),
      BadCase{"missing_file",
              {"plan", kE2e + "/no_such_model.ldr", "--scene", house_scene},
              kE2e + "/no_such_model.ldr",
              0,
              "cannot (open|read)"},
      BadCase{"missing_scene_file",
              {"plan", diamond, "--scene", kE2e + "/no_such_scene.ldr"},
              kE2e + "/no_such_scene.ldr",
              0,
              "cannot (open|read)"},
      scene("no_base_plate", 0, "no base plate"),
      scene("two_base_plates", 7, "overlaps the base plate at line 6"),  // two plates in one place
      BadCase{"unknown_config", {"plan", "@diamond.ldr", "--config", "nonsense"}, "--config", 0, "nonsense"},
      BadCase{"malformed_plan_json",
              {"validate", diamond, kExamples + "/diamond-scene.ldr", kE2e + "/malformed_plan.json"},
              kE2e + "/malformed_plan.json",
              3,
              "JSON"},
      BadCase{"unknown_built_in", {"plan", "@castle.ldr"}, "@castle.ldr", 0, "built-in"},
  };
}

INSTANTIATE_TEST_SUITE_P(Files, BadInput, ::testing::ValuesIn(bad_cases()), bad_name);

// A goal part off the grid is reported in the goal file, too.
TEST_F(Cli, BadGoalNamesTheGoalFile) {
  const std::string goal = kE2e + "/off_grid_part.ldr";
  const Result r = fabplan({"plan", goal, "--scene", kExamples + "/diamond-scene.ldr"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.all().find(goal + ":9:"), std::string::npos) << show(r);
}

// validate reads its inputs with the same checks (exit 20, not 1).
TEST_F(Cli, ValidateWithBadSceneExitsTwenty) {
  const std::string goal = kExamples + "/diamond.ldr";
  ASSERT_EQ(fabplan({"plan", goal, "--scene", kExamples + "/diamond-scene.ldr", "--json", "plan.json", "-q"}).status,
            kExitSolved);
  const std::string scene = kE2e + "/overlapping_parts.ldr";
  const Result v = fabplan({"validate", goal, scene, path("plan.json")});
  EXPECT_EQ(v.status, kExitBadInput) << show(v);
  EXPECT_NE(v.all().find(scene + ":9:"), std::string::npos) << show(v);
}

TEST_F(Cli, ValidateMissingPlanFileExitsTwenty) {
  const Result v =
      fabplan({"validate", kExamples + "/diamond.ldr", kExamples + "/diamond-scene.ldr", path("none.json")});
  EXPECT_EQ(v.status, kExitBadInput) << show(v);
  EXPECT_NE(v.all().find("none.json"), std::string::npos) << show(v);
}

// ---------------------------------------------------------------------------
// 6. No plan (exit 10), with the reason, reported quickly.

TEST_F(Cli, RingThatFingersCannotCloseHasNoPlan) {
  const std::string goal = kE2e + "/ring_pinwheel_goal.ldr";
  const Result r = fabplan({"plan", goal, "--scene", kE2e + "/ring_pinwheel_scene.ldr", "--json", "plan.json"});
  EXPECT_EQ(r.status, kExitNoPlan) << show(r);
  EXPECT_LT(r.seconds, 10.0) << "no plan must be reported quickly";
  const std::string text = r.all();
  EXPECT_NE(text.find("goal line"), std::string::npos) << show(r);
  for (int line : {7, 8, 9, 10}) {
    EXPECT_TRUE(std::regex_search(text, std::regex("\\b" + std::to_string(line) + "\\b")))
        << "ring brick at goal line " << line << " not named\n"
        << show(r);
  }
  const json plan = read_json("plan.json");
  EXPECT_EQ(plan.value("status", ""), "no_plan");
  ASSERT_TRUE(plan.contains("reason") && plan["reason"].is_string());
  EXPECT_NE(plan["reason"].get<std::string>().find("goal line"), std::string::npos);
}

// Eight 2x2 bricks round a 2x2 hole: every edge brick can be gripped across the
// ring (one finger in the hole), so by plan-format.md's rules this ring is buildable.
TEST_F(Cli, RingOfEightTwoByTwoIsBuildableThroughTheHole) {
  const std::string goal = kE2e + "/ring8_goal.ldr";
  const std::string scene = kE2e + "/ring8_scene.ldr";
  const Result r = fabplan({"plan", goal, "--scene", scene, "--json", "plan.json", "-q"});
  EXPECT_LT(r.seconds, 10.0);
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  expect_solved_plan(read_json("plan.json"), 16);
  const Result v = fabplan({"validate", goal, scene, path("plan.json")});
  EXPECT_EQ(v.status, kExitSolved) << show(v);
  if (python_validator_available()) {
    const Result p = python_validate({goal, scene, path("plan.json"), "--single-grasp"});
    EXPECT_EQ(p.status, 0) << show(p);
  }
}

TEST_F(Cli, GoalNeedingABrickTheSceneLacksHasNoPlan) {
  const Result r = fabplan(
      {"plan", kExamples + "/diamond.ldr", "--scene", kE2e + "/missing_brick_scene.ldr", "--json", "plan.json"});
  EXPECT_EQ(r.status, kExitNoPlan) << show(r);
  EXPECT_LT(r.seconds, 10.0);
  // The missing part is the green (colour 2) 2x2 brick, 3437.
  const std::regex missing("green 2x2|3437", std::regex::icase);
  EXPECT_TRUE(std::regex_search(r.all(), missing)) << show(r);
  const json plan = read_json("plan.json");
  EXPECT_EQ(plan.value("status", ""), "no_plan");
  ASSERT_TRUE(plan["reason"].is_string());
  EXPECT_TRUE(std::regex_search(plan["reason"].get<std::string>(), missing)) << plan["reason"];
}

// ---------------------------------------------------------------------------
// 7. Limits (exit 11).

TEST_F(Cli, MaxStatesLimitExitsEleven) {
  const Result r = fabplan({"plan", kExamples + "/house.ldr", "--scene", kExamples + "/house-scene.ldr", "--config",
                            "paper", "--max-states", "5", "--json", "plan.json"});
  EXPECT_EQ(r.status, kExitLimit) << show(r);
  const json plan = read_json("plan.json");
  EXPECT_EQ(plan.value("schema", ""), "fabplan.plan/1");
  EXPECT_EQ(plan.value("status", ""), "limit_reached");
  ASSERT_TRUE(plan.contains("reason") && plan["reason"].is_string()) << plan.dump(1).substr(0, 1000);
  EXPECT_FALSE(plan["reason"].get<std::string>().empty());
}

// A search that runs for a minute and takes gigabytes without the limits: the paper's
// configuration without its deadlock prediction and bottom-up preference, on a scattered house.
const std::vector<std::string> kLongSearch = {"plan",           "--config",  "paper", "--no-deadlock-prediction",
                                              "--no-bottom-up", "--scatter", "1"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST_F(Cli, TimeLimitStopsTheSearchWithThePlanSoFar) {
  const Result r = fabplan(with(kLongSearch, {"--time-limit", "2", "--json", "plan.json"}));
  EXPECT_EQ(r.status, kExitLimit) << show(r);
  const json plan = read_json("plan.json");
  EXPECT_EQ(plan.value("status", ""), "limit_reached");
  ASSERT_TRUE(plan.contains("reason") && plan["reason"].is_string());
  EXPECT_FALSE(plan["reason"].get<std::string>().empty());
}

TEST_F(Cli, TimeLimitHoldsFromTheFirstByteRead) {
  // Over before the search begins: the command stops where it is, saying so, and writes nothing.
  const Result r = fabplan({"plan", "@house.ldr", "--time-limit", "0.000001", "--json", "plan.json"});
  EXPECT_EQ(r.status, kExitLimit) << show(r);
  EXPECT_NE(r.err.find("time limit of 1e-06 s reached (exit 11, while "), std::string::npos) << show(r);
  EXPECT_FALSE(std::filesystem::exists("plan.json"));
}

TEST_F(Cli, MemoryLimitStopsTheSearchWithinTheLimit) {
  const Result r = fabplan(with(kLongSearch, {"--max-memory", "100", "--json", "plan.json"}));
  EXPECT_EQ(r.status, kExitLimit) << show(r);
  EXPECT_EQ(read_json("plan.json").value("status", ""), "limit_reached");
  EXPECT_NE(r.out.find("memory"), std::string::npos) << show(r);
}

// ---------------------------------------------------------------------------
// 8. The plan on standard output.

TEST_F(Cli, JsonToStandardOutput) {
  const Result r = fabplan({"plan", "@diamond.ldr", "--json", "-"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const json plan = json::parse(r.out, nullptr, false);
  ASSERT_FALSE(plan.is_discarded()) << "stdout is not JSON:\n" << show(r);
  expect_solved_plan(plan, 8);
  EXPECT_NE(r.err.find("Expanded"), std::string::npos) << show(r);
}

// ---------------------------------------------------------------------------
// 9. modules, help, unknown options.

TEST_F(Cli, ModulesListsPickupAndConfigs) {
  const Result r = fabplan({"modules"});
  EXPECT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.out.find("stud-grid.pickup"), std::string::npos) << show(r);
  EXPECT_TRUE(std::regex_search(r.out, std::regex("\\bfast\\b"))) << show(r);
  EXPECT_TRUE(std::regex_search(r.out, std::regex("\\bpaper\\b"))) << show(r);
  EXPECT_NE(r.out.find("duplo: DUPLO, stud pitch 40 LDU, levels of 24 LDU (a brick is 2)\n"), std::string::npos)
      << show(r);
  EXPECT_NE(r.out.find("system: LEGO System, stud pitch 20 LDU, levels of 8 LDU (a brick is 3)\n"), std::string::npos)
      << show(r);
}

TEST_F(Cli, HelpExitsZero) {
  const Result r = fabplan({"--help"});
  EXPECT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.all().find("plan"), std::string::npos) << show(r);
  const Result p = fabplan({"plan", "--help"});
  EXPECT_EQ(p.status, kExitSolved) << show(p);
  EXPECT_NE(p.all().find("--scatter"), std::string::npos) << show(p);
}

TEST_F(Cli, UnknownOptionExitsTwenty) {
  const Result r = fabplan({"plan", "--no-such-option"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.all().find("--no-such-option"), std::string::npos) << show(r);
  const Result n = fabplan({});
  EXPECT_EQ(n.status, kExitBadInput) << show(n);
  const Result u = fabplan({"frobnicate"});
  EXPECT_EQ(u.status, kExitBadInput) << show(u);
}

// ---------------------------------------------------------------------------
// 10. The MPD sample as a goal.

TEST_F(Cli, MpdCornerOnItsScene) {
  const std::string goal = kData + "/ldraw/duplo_corner.mpd";
  const std::string scene = kE2e + "/duplo_corner_scene.ldr";
  const Result r = fabplan({"plan", goal, "--scene", scene, "--json", "plan.json"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const json plan = read_json("plan.json");
  expect_solved_plan(plan, 10);
  // Every goal part of the MPD (five, two from each use of the submodel) is filled.
  std::vector<int> goal_lines;
  for (const json& p : plan["parts"]) goal_lines.push_back(p.value("goal_line", -1));
  EXPECT_EQ(goal_lines.size(), 5u) << plan["parts"].dump();
  const Result v = fabplan({"validate", goal, scene, path("plan.json")});
  EXPECT_EQ(v.status, kExitSolved) << show(v);
  EXPECT_EQ(v.out.rfind("VALID", 0), 0u) << show(v);
  // The Python checker is not asked: it does not know the DUPLO plate 40666
  // ("INVALID: scene part 40666 unknown to this checker").
}

// goal_line is the line of the goal brick's type-1 line, which two uses of one
// submodel share; goal_id (the chain of line numbers, like scene ids) tells them apart.
TEST_F(Cli, MpdGoalIdsTellSubmodelUsesApart) {
  const std::string goal = kData + "/ldraw/duplo_corner.mpd";
  const Result r = fabplan({"plan", goal, "--scene", kE2e + "/duplo_corner_scene.ldr", "--json", "plan.json", "-q"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  std::vector<std::string> ids;
  const json plan = read_json("plan.json");
  for (const json& p : plan["parts"]) ids.push_back(p["goal_id"].get<std::string>());
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end());
  EXPECT_NE(std::find(ids.begin(), ids.end(), "11/6"), ids.end());
}

// A goal NAME.ldr without --scene is planned on NAME-scene.ldr beside it.
TEST_F(Cli, SiblingSceneIsFound) {
  const Result r = fabplan({"plan", kExamples + "/diamond.ldr", "-q"});
  EXPECT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.all().find("diamond-scene.ldr"), std::string::npos) << show(r);
  EXPECT_NE(r.all().find("8 step(s)"), std::string::npos) << show(r);
}

// fabplan bench: a few runs of two experiments in both configurations, with
// records; every plan is replayed by the checker inside the bench.
TEST_F(Cli, BenchRunsExperimentsAndWritesRecords) {
  const Result r =
      fabplan({"bench", "--experiment", "diamond", "--experiment", "house-1", "--runs", "3", "--jsonl", "bench.jsonl"});
  EXPECT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.out.find("house-1   paper"), std::string::npos) << show(r);
  EXPECT_NE(r.out.find("diamond   fast"), std::string::npos) << show(r);
  std::istringstream records(read_file(path("bench.jsonl")));
  int count = 0;
  for (std::string line; std::getline(records, line); ++count) {
    const json j = json::parse(line);
    EXPECT_EQ(j["status"], "solved") << line;
    EXPECT_TRUE(j.contains("time_ms") && j.contains("expanded") && j.contains("cpu")) << line;
  }
  EXPECT_EQ(count, 12);  // 2 experiments x 2 configurations x 3 seeds
}

TEST_F(Cli, BenchUnknownExperimentIsBadInput) {
  EXPECT_EQ(fabplan({"bench", "--experiment", "nope"}).status, kExitBadInput);
}

// Counts and limits say what they want (CLI11's own check printed "not in range 0.000000 to 1797693...").
TEST_F(Cli, CountsAndLimitsOutOfRangeSayWhatTheyWant) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  for (const Case& c :
       {Case{{"bench", "--runs", "0"}, "--runs: must be a whole number from 1 to 2147483647, not '0'"},
        Case{{"bench", "--runs", "2.5"}, "--runs: must be a whole number from 1 to 2147483647, not '2.5'"},
        Case{{"bench", "--time-limit", "0"}, "--time-limit: must be a positive number, not '0'"},
        Case{{"plan", "--max-states", "99999999999999999999"}, "--max-states: must be a whole number from 1 to"},
        Case{{"plan", "--max-memory", "-1"}, "--max-memory: must be a positive number, not '-1'"}}) {
    const Result r = fabplan(c.args);
    EXPECT_EQ(r.status, kExitBadInput) << show(r);
    EXPECT_NE(r.err.find(c.message), std::string::npos) << show(r);
  }
}

// The scale series plans every generated structure and checks every plan.
TEST_F(Cli, BenchScaleSeriesSolvesEveryStructure) {
  const Result r = fabplan({"bench", "--experiment", "scale"});
  EXPECT_EQ(r.status, kExitSolved) << show(r);
  int exponents = 0;
  for (std::size_t at = r.out.find("growth exponent"); at != std::string::npos;
       at = r.out.find("growth exponent", at + 1)) {
    ++exponents;
  }
  EXPECT_EQ(exponents, 4) << show(r);  // walls, towers, pyramids, random
  EXPECT_EQ(r.out.find("limit_reached"), std::string::npos) << show(r);
  EXPECT_EQ(r.out.find("no_plan"), std::string::npos) << show(r);
  EXPECT_NE(r.out.find("    500 solved"), std::string::npos) << show(r);
}

// --feeders auto without a scene: every part comes from a feeder onto an empty plate.
TEST_F(Cli, HouseFromFeedersIsValid) {
  const Result r = fabplan({"plan", "@house.ldr", "--feeders", "auto", "-q", "--json", "plan.json"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const json plan = read_json("plan.json");
  ASSERT_EQ(plan["steps"].size(), 52u);
  EXPECT_EQ(plan["cell"]["feeders"].size(), 4u);  // yellow and red, 2x2 and 2x4
  int from_feeders = 0;
  for (const json& s : plan["steps"]) from_feeders += s.contains("feeder");
  EXPECT_EQ(from_feeders, 26);
  const Result v = fabplan({"validate", "@house.ldr", "-", path("plan.json")});
  EXPECT_EQ(v.status, kExitSolved) << show(v);
}

// A cell file: two named robots and counted feeders; the plan names them.
TEST_F(Cli, CellFileNamesRobotsAndFeeders) {
  const Result r = fabplan({"plan", "@house.ldr", "--cell", kSource + "/examples/cells/two-robots-feeders.json", "-q",
                            "--json", "plan.json"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const json plan = read_json("plan.json");
  EXPECT_EQ(plan["cell"]["manipulators"][0]["name"], "left");
  EXPECT_EQ(plan["cell"]["feeders"].size(), 4u);
  const Result v = fabplan({"validate", "@house.ldr", "-", path("plan.json")});
  EXPECT_EQ(v.status, kExitSolved) << show(v);
  const Result bad = fabplan({"plan", "--cell", kData + "/e2e/malformed_plan.json"});
  EXPECT_EQ(bad.status, kExitBadInput) << show(bad);
}

// ---- The robot cell: simulate (docs/timeline-format.md) ----

// Forward kinematics the way a viewer does it, from the timeline's URDF joints:
// cell <- TCP of robot `r` at joint values q.
Eigen::Isometry3d timeline_tcp(const json& robot, const std::vector<double>& q) {
  auto frame = [](const json& m) {
    Eigen::Matrix4d t;
    for (int k = 0; k < 16; ++k) t(k / 4, k % 4) = m[static_cast<std::size_t>(k)].get<double>();
    return Eigen::Isometry3d(t);
  };
  Eigen::Isometry3d t = frame(robot["base"]);
  for (std::size_t k = 0; k < 6; ++k) {
    const json& j = robot["chain"][k];
    const Eigen::Vector3d xyz(j["origin_xyz"][0].get<double>(), j["origin_xyz"][1].get<double>(),
                              j["origin_xyz"][2].get<double>());
    const Eigen::Vector3d rpy(j["origin_rpy"][0].get<double>(), j["origin_rpy"][1].get<double>(),
                              j["origin_rpy"][2].get<double>());
    const Eigen::Vector3d axis(j["axis"][0].get<double>(), j["axis"][1].get<double>(), j["axis"][2].get<double>());
    t = t * Eigen::Translation3d(xyz) * Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()) *
        Eigen::AngleAxisd(q[k], axis);
  }
  return t * frame(robot["flange"]) * frame(robot["tcp"]);
}

// The joint values of robot `name` at time t (samples are kept at motion boundaries, so grip times are samples).
std::vector<double> joints_at(const json& timeline, const std::string& name, double t) {
  const json* best = nullptr;
  for (const json& sample : timeline["samples"]) {
    if (sample["robot"] != name) continue;
    if (!best || std::abs(sample["t"].get<double>() - t) < std::abs((*best)["t"].get<double>() - t)) best = &sample;
  }
  return best ? (*best)["q"].get<std::vector<double>>() : std::vector<double>{};
}

TEST_F(Cli, SimulateHouseWritesATimelineWhoseJointsReachThePlacedBricks) {
  ASSERT_EQ(fabplan({"plan", "-q", "--json", "plan.json"}).status, kExitSolved);
  const Result r = fabplan({"simulate", path("plan.json"), "--json", "timeline.json"});
  const json tl = read_json("timeline.json");
  // Every step reached, no joint limit or speed exceeded, nothing hit (the housing passes over the walls).
  EXPECT_TRUE(tl["issues"].empty()) << tl["issues"].dump(1);
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.out.find("Cycle time: "), std::string::npos) << show(r);
  EXPECT_EQ(tl["schema"], "fabplan.timeline/1");
  ASSERT_EQ(tl["robots"].size(), 1u);
  EXPECT_EQ(tl["robots"][0]["type"], "kr6_r900_sixx");
  EXPECT_EQ(tl["robots"][0]["gripper"]["type"], "wsg50");
  ASSERT_EQ(tl["steps"].size(), 52u);
  // Samples (plan-format.md): increasing times, at most 0.04 s apart while moving, the whole plan covered.
  const json& samples = tl["samples"];
  ASSERT_GT(samples.size(), 52u);
  for (std::size_t k = 1; k < samples.size(); ++k) {
    ASSERT_GT(samples[k]["t"].get<double>(), samples[k - 1]["t"].get<double>());
    ASSERT_EQ(samples[k]["q"].size(), 6u);
    ASSERT_TRUE(samples[k]["gripper_width_mm"].is_number());
    ASSERT_TRUE(samples[k]["held"].is_array());
  }
  const double cycle = tl["cycle_time_s"].get<double>();
  EXPECT_NEAR(samples.back()["t"].get<double>(), cycle, 1e-9);
  EXPECT_DOUBLE_EQ(tl["sequential_time_s"].get<double>(), cycle);  // one robot
  EXPECT_EQ(tl["robots"][0]["joints"].size(), 6u);
  EXPECT_GT(cycle, tl["steps"].back()["end_s"].get<double>());  // the way home after the last step
  // Between a pick's grip and its place's grip the gripper holds the picked parts.
  const double held_at = 0.5 * (tl["steps"][0]["grip_s"].get<double>() + tl["steps"][1]["grip_s"].get<double>());
  for (const json& sample : samples) {
    if (std::abs(sample["t"].get<double>() - held_at) < 0.05) {
      EXPECT_EQ(sample["held"], tl["steps"][0]["parts"]);
    }
  }
  // At each place's grip time the TCP is where the plan puts the brick (x, y of its centre),
  // with the plate frame of the timeline: LDraw (x, y, z) LDU -> 0.0004 (x, z, -y).
  const json plan = read_json("plan.json");
  Eigen::Matrix4d pf;
  for (int k = 0; k < 16; ++k) pf(k / 4, k % 4) = tl["plate"]["frame"][static_cast<std::size_t>(k)].get<double>();
  const Eigen::Isometry3d cell_from_plate(pf);
  int places = 0;
  for (std::size_t k = 0; k < plan["steps"].size(); ++k) {
    const json& step = plan["steps"][k];
    if (step["action"] != "place") continue;
    const json& pos = step["poses"][step["grip"]["part"].get<std::string>()]["position"];
    const Eigen::Vector3d brick =
        0.0004 * Eigen::Vector3d(pos[0].get<double>(), pos[2].get<double>(), -pos[1].get<double>());
    const Eigen::Vector3d tcp =
        cell_from_plate.inverse() *
        timeline_tcp(tl["robots"][0], joints_at(tl, "robot1", tl["steps"][k]["grip_s"].get<double>())).translation();
    EXPECT_NEAR(tcp.x(), brick.x(), 1e-4) << "step " << k + 1;
    EXPECT_NEAR(tcp.y(), brick.y(), 1e-4) << "step " << k + 1;
    EXPECT_LT(tcp.z(), brick.z()) << "step " << k + 1 << ": the TCP is between the jaws, below the brick's top";
    EXPECT_GT(tcp.z(), brick.z() - 0.0192) << "step " << k + 1;
    ++places;
  }
  EXPECT_EQ(places, 26);
}

// Two robots in parallel: the schedule may take up commuting steps ahead of the plan's order;
// the plan it writes, in execution order, is still valid for both checkers, and the timeline
// written beside it numbers its steps as that plan does (the viewer pairs them by number).
TEST_F(Cli, SimulateTwoRobotsWritesAValidScheduledPlan) {
  ASSERT_EQ(fabplan({"plan", "-q", "--json", "plan.json"}).status, kExitSolved);
  const Result r =
      fabplan({"simulate", path("plan.json"), "--robots", "2", "--plan-out", "plan2.json", "--json", "timeline.json"});
  EXPECT_EQ(r.status, kExitSolved) << show(r);  // no collision, no step out of reach
  EXPECT_NE(r.out.find("with 2 robots the makespan"), std::string::npos) << show(r);
  const json plan = read_json("plan2.json");
  ASSERT_EQ(plan["steps"].size(), 52u);
  double last_start = 0;
  std::set<std::string> robots;
  for (std::size_t k = 0; k < plan["steps"].size(); ++k) {
    const json& step = plan["steps"][k];
    EXPECT_EQ(step["index"], k + 1);
    EXPECT_GE(step["start_s"].get<double>(), last_start);
    last_start = step["start_s"].get<double>();
    robots.insert(step["manipulators"][0].get<std::string>());
  }
  EXPECT_EQ(robots.size(), 2u);
  const json original = read_json("plan.json");
  const json timeline = read_json("timeline.json");
  EXPECT_EQ(timeline["plan_file"], "plan2.json");
  std::map<long long, json> timed;
  for (const json& s : timeline["steps"]) timed[s["index"].get<long long>()] = s;
  int moved = 0;
  for (std::size_t k = 0; k < plan["steps"].size(); ++k) {
    const json& step = plan["steps"][k];
    ASSERT_TRUE(timed.count(step["index"].get<long long>())) << k;
    const json& t = timed[step["index"].get<long long>()];
    EXPECT_EQ(t["robot"], step["manipulators"][0]) << k;
    EXPECT_EQ(t["action"], step["action"]) << k;
    EXPECT_DOUBLE_EQ(t["start_s"].get<double>(), step["start_s"].get<double>()) << k;
    EXPECT_DOUBLE_EQ(t["end_s"].get<double>(), step["end_s"].get<double>()) << k;
    moved += step["parts"] != original["steps"][k]["parts"] || step["action"] != original["steps"][k]["action"];
  }
  EXPECT_GT(moved, 0) << "the schedule kept the plan's order: nothing here is renumbered";
  expect_valid_house_plan("plan2.json");
}

// A plan made for two robots (the search has one robot lift its first brick and hold it while the
// other builds): the schedule defers that pick to just before its place, so both robots build,
// about as fast as from a plan made for one robot, and the scheduled plan stays valid.
TEST_F(Cli, SimulateAPlanMadeForTwoRobotsSharesTheWork) {
  ASSERT_EQ(fabplan({"plan", "-q", "--robots", "2", "--json", "plan.json"}).status, kExitSolved);
  const Result r =
      fabplan({"simulate", path("plan.json"), "--robots", "2", "--plan-out", "plan2.json", "--json", "timeline.json"});
  EXPECT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.out.find("Issues: 0."), std::string::npos) << show(r);
  ASSERT_EQ(fabplan({"plan", "-q", "--json", "plan1.json"}).status, kExitSolved);
  ASSERT_EQ(fabplan({"simulate", path("plan1.json"), "--json", "timeline1.json"}).status, kExitSolved);
  const double one_robot = read_json("timeline1.json")["cycle_time_s"].get<double>();
  const double makespan = read_json("timeline.json")["cycle_time_s"].get<double>();
  EXPECT_LT(makespan, 0.85 * one_robot) << "one robot idles, holding a brick";  // 0.98 before the deferral
  const json scheduled = read_json("plan2.json");
  std::map<std::string, int> steps_of;
  for (const json& step : scheduled["steps"]) ++steps_of[step["manipulators"][0].get<std::string>()];
  EXPECT_GE(steps_of["robot1"], 16);
  EXPECT_GE(steps_of["robot2"], 16);
  expect_valid_house_plan("plan2.json");
}

// Each robot with magazines of its own beside the plate: the two share the work and never clash.
TEST_F(Cli, SimulateTwoRobotsWithFeedersOfTheirOwn) {
  const std::string cell = kSource + "/examples/cells/two-robots-own-feeders.json";
  ASSERT_EQ(fabplan({"plan", "-q", "--cell", cell, "--json", "plan.json"}).status, kExitSolved);
  const Result r = fabplan({"simulate", path("plan.json"), "--cell", cell, "--reassign", "--plan-out", "plan2.json",
                            "--json", "timeline.json"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const json tl = read_json("timeline.json");
  EXPECT_LT(tl["cycle_time_s"].get<double>(), 0.7 * tl["sequential_time_s"].get<double>());
  const Result v = fabplan({"validate", "@house.ldr", "-", path("plan2.json")});
  EXPECT_EQ(v.status, kExitSolved) << show(v);
}

TEST_F(Cli, SimulateBadInputExitsTwenty) {
  EXPECT_EQ(fabplan({"simulate", path("missing.json")}).status, kExitBadInput);
  ASSERT_EQ(fabplan({"plan", "-q", "--robots", "2", "--json", "plan.json"}).status, kExitSolved);
  {
    std::ofstream cell(path("cell.json"));
    cell << R"({"schema": "fabplan.cell/1", "robots": [{"name": "left", "gripper": {"name": "lg"}}]})";
  }
  const Result r = fabplan({"simulate", path("plan.json"), "--cell", path("cell.json")});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("is a robot or gripper of the cell"), std::string::npos) << show(r);
}

// A plan that breaks a rule of the plan format is not simulated or exported (its motions would
// mean nothing): the message names the file and the step, as validate would.
TEST_F(Cli, SimulateAndExportRefuseAPlanThatBreaksARule) {
  ASSERT_EQ(fabplan({"plan", "-q", "--json", "plan.json"}).status, kExitSolved);
  json plan = read_json("plan.json");
  json& place = plan["steps"][3];  // the second place
  ASSERT_EQ(place["action"], "place");
  const std::string part = place["parts"][0].get<std::string>();
  place["poses"][part]["position"][1] = -240;  // five levels up, in the air
  write_file(dir_ / "floating.json", plan.dump(1));
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"simulate", path("floating.json")},
        std::vector<std::string>{"export", path("floating.json"), "--krl", path("krl")}}) {
    const Result r = fabplan(args);
    EXPECT_EQ(r.status, kExitBadInput) << show(r);
    EXPECT_NE(r.err.find("floating.json: the plan breaks a rule of the plan format: step 4: parts ['" + part +
                         "'] stand unconnected to the plate"),
              std::string::npos)
        << show(r);
  }
  EXPECT_FALSE(fs::exists(dir_ / "krl"));
}

// Fields of the wrong type in a plan file are bad input that names the field, never an internal error.
TEST_F(Cli, SimulateNamesAPlanFieldOfTheWrongType) {
  ASSERT_EQ(fabplan({"plan", "-q", "--json", "plan.json"}).status, kExitSolved);
  const json plan = read_json("plan.json");
  struct Case {
    std::string field, value, message;
  };
  for (const Case& c : {Case{"/steps/1/manipulators/0", "true", "steps[1].manipulators: must be a string, not true"},
                        Case{"/parts/0/id", "7", "parts[0].id: must be a string, not 7"},
                        Case{"/steps/4/index", "\"5\"", "steps[4].index: must be a step number, not \"5\""},
                        Case{"/schema", "1", "schema: must be \"fabplan.plan/1\""}}) {
    json broken = plan;
    broken[json::json_pointer(c.field)] = json::parse(c.value);
    write_file(dir_ / "broken.json", broken.dump(1));
    const Result r = fabplan({"simulate", path("broken.json")});
    EXPECT_EQ(r.status, kExitBadInput) << c.field << "\n" << show(r);
    EXPECT_NE(r.err.find("broken.json"), std::string::npos) << show(r);
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.field << "\n" << show(r);
  }
}

// A plate partly out of reach: the plan says which bricks which robot cannot reach.
TEST_F(Cli, PlanWithAPlateOutOfReachNamesTheUnreachableBricks) {
  {
    std::ofstream cell(path("far.json"));
    cell << R"({"schema": "fabplan.cell/1", "plate": {"xyz": [0.78, 0, 0]},
                "robots": [{"name": "robot1", "base": {"xyz": [0, 0, 0]}, "gripper": {"name": "gripper1"}}]})";
  }
  const Result r = fabplan({"plan", "-q", "--cell", path("far.json")});
  EXPECT_NE(r.out.find("Reach: robot1 cannot reach red 2x4 brick (scene line 28) at cell 21,0 level 0"),
            std::string::npos)
      << show(r);
  EXPECT_EQ(r.status, kExitNoPlan) << show(r);
  const Result reach = fabplan({"plan", "-q", "--reach", "--json", "plan.json"});
  ASSERT_EQ(reach.status, kExitSolved) << show(reach);
  EXPECT_NE(reach.out.find("Reachability: 0 unreachable part pose(s)"), std::string::npos) << show(reach);
}

TEST_F(Cli, ExportWritesKrlForTheKukaAndRefusesUrScript) {
  ASSERT_EQ(fabplan({"plan", "-q", "--json", "plan.json"}).status, kExitSolved);
  const Result r = fabplan({"export", path("plan.json"), "--krl", path("krl")});
  EXPECT_TRUE(r.status == kExitSolved || r.status == kExitPlanInvalid) << show(r);
  const std::string src = read_file(dir_ / "krl" / "robot1.src");
  const std::string dat = read_file(dir_ / "krl" / "robot1.dat");
  EXPECT_NE(src.find("DEF robot1()"), std::string::npos);
  EXPECT_NE(dat.find("DEFDAT robot1"), std::string::npos);
  EXPECT_EQ(std::count(src.begin(), src.end(), '\n') > 52 * 5, true);
  const Result ur = fabplan({"export", path("plan.json"), "--urscript", path("plan.script")});
  EXPECT_EQ(ur.status, kExitBadInput) << show(ur);
  EXPECT_NE(ur.err.find("--urscript for UR arms"), std::string::npos) << show(ur);
}

// Issue 17.1: two robots taking from the same feeders. The schedule's order takes the
// feeders' parts in another order than the plan did; the plan it writes numbers them again
// (NAME/K is the K-th part taken from NAME in the written order), so both checkers accept it.
TEST_F(Cli, SimulateTwoRobotsRenumbersFeederPartsInTheScheduledOrder) {
  ASSERT_EQ(fabplan({"plan", "@house.ldr", "--feeders", "auto", "-q", "--json", "p.json"}).status, kExitSolved);
  const Result r = fabplan({"simulate", path("p.json"), "--robots", "2", "--plan-out", "q.json"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const json before = read_json("p.json");
  const json after = read_json("q.json");
  ASSERT_EQ(after["steps"].size(), before["steps"].size());
  std::map<std::string, int> taken;
  int reordered = 0;
  for (std::size_t k = 0; k < after["steps"].size(); ++k) {
    const json& step = after["steps"][k];
    reordered += step["parts"] != before["steps"][k]["parts"];
    if (!step.contains("feeder")) continue;
    const std::string id = step["feeder"].get<std::string>() + "/" + std::to_string(++taken[step["feeder"]]);
    EXPECT_EQ(step["grip"]["part"], id) << "step " << k + 1;
    EXPECT_EQ(step["parts"], json::array({id})) << "step " << k + 1;
  }
  EXPECT_GT(reordered, 0) << "the schedule kept the plan's order: nothing here is renumbered";
  std::set<std::string> listed;
  for (const json& p : after["parts"]) listed.insert(p["id"].get<std::string>());
  for (const json& step : after["steps"]) {
    for (const json& id : step["parts"]) EXPECT_TRUE(listed.count(id.get<std::string>())) << id;
    if (step.contains("poses")) {
      for (const json& id : step["parts"]) EXPECT_TRUE(step["poses"].contains(id.get<std::string>())) << id;
    }
  }
  const Result v = fabplan({"validate", "@house.ldr", "-", path("q.json")});
  EXPECT_EQ(v.status, kExitSolved) << show(v);
  EXPECT_NE(v.out.find("VALID"), std::string::npos) << show(v);
  if (python_validator_available()) {
    const Result p = python_validate({kExamples + "/house.ldr", "-", path("q.json")});
    EXPECT_EQ(p.status, 0) << show(p);
  }
}

// Issue 17.4: the built-in cell is one cell whichever way its robot count is given: a plan
// made for two robots runs the same without --robots (the count from the plan's cell) as with
// --robots 2, and so does the export's simulation.
TEST_F(Cli, BuiltInCellIsTheSameWhicheverWayTheRobotCountIsGiven) {
  ASSERT_EQ(fabplan({"plan", "-q", "--robots", "2", "--json", "plan.json"}).status, kExitSolved);
  const Result counted = fabplan({"simulate", path("plan.json"), "--json", "counted.json"});
  ASSERT_EQ(counted.status, kExitSolved) << show(counted);
  const Result given = fabplan({"simulate", path("plan.json"), "--robots", "2", "--json", "given.json"});
  ASSERT_EQ(given.status, kExitSolved) << show(given);
  const json a = read_json("counted.json");
  const json b = read_json("given.json");
  EXPECT_EQ(a["robots"].size(), 2u);
  EXPECT_DOUBLE_EQ(a["cycle_time_s"].get<double>(), b["cycle_time_s"].get<double>());
  EXPECT_DOUBLE_EQ(a["sequential_time_s"].get<double>(), b["sequential_time_s"].get<double>());
  EXPECT_EQ(a["steps"], b["steps"]);
  EXPECT_LT(a["cycle_time_s"].get<double>(), 0.8 * a["sequential_time_s"].get<double>()) << "both robots build";
}

// Issue 17.3: one vocabulary. simulate's text says what the timeline file says: the cycle time
// is the end of the last motion (the makespan with several robots), the sequential time all
// steps one after the other, and a ratio says against what; the figures are the file's.
TEST_F(Cli, SimulateSaysCycleAndSequentialTimeAsTheTimelineDoes) {
  ASSERT_EQ(fabplan({"plan", "-q", "--json", "plan.json"}).status, kExitSolved);
  for (const int robots : {1, 2}) {
    const Result r =
        fabplan({"simulate", path("plan.json"), "--robots", std::to_string(robots), "--json", "timeline.json"});
    ASSERT_EQ(r.status, kExitSolved) << show(r);
    const json tl = read_json("timeline.json");
    char cycle[64];
    char sequential[64];
    std::snprintf(cycle, sizeof cycle, "%.2f", tl["cycle_time_s"].get<double>());
    std::snprintf(sequential, sizeof sequential, "%.2f", tl["sequential_time_s"].get<double>());
    const std::string n = std::to_string(robots);
    if (robots == 1) {
      EXPECT_NE(r.out.find("Cycle time: " + std::string(cycle) + " s (the end of the last motion).\n"),
                std::string::npos)
          << show(r);
    } else {
      char ratio[64];
      std::snprintf(ratio, sizeof ratio, "%.3f",
                    tl["cycle_time_s"].get<double>() / tl["sequential_time_s"].get<double>());
      EXPECT_NE(r.out.find("Cycle time: " + std::string(cycle) +
                           " s (the end of the last motion; with 2 robots the "
                           "makespan, " +
                           ratio + " of the sequential time).\n"),
                std::string::npos)
          << show(r);
    }
    EXPECT_NE(r.out.find("Sequential time: " + std::string(sequential) + " s (all steps one after the other, " + n +
                         (robots == 1 ? " robot).\n" : " robots).\n")),
              std::string::npos)
        << show(r);
    EXPECT_EQ(r.out.find("Makespan"), std::string::npos) << show(r);
    EXPECT_EQ(r.out.find("of the cycle time"), std::string::npos) << show(r);
  }
}

// The plan records the options it was made with that change the problem (docs/plan-format.md),
// so validate needs no --at for a goal without a base plate; a command-line option still wins.
TEST_F(Cli, ThePlanRecordsItsOptionsAndValidateUsesThem) {
  const std::string goal = kE2e + "/no_base_plate.ldr";
  ASSERT_EQ(fabplan({"plan", goal, "--feeders", "auto", "--at", "3,4", "-q", "--json", "at.json"}).status, kExitSolved);
  const json plan = read_json("at.json");
  EXPECT_EQ(plan["options"]["at"], json::array({3, 4}));
  EXPECT_EQ(plan["options"]["grasp"], "single");
  EXPECT_EQ(plan["options"]["feeders"], "auto");
  EXPECT_EQ(plan["options"]["robots"], 1);
  const Result v = fabplan({"validate", goal, "-", path("at.json")});
  EXPECT_EQ(v.status, kExitSolved) << show(v);
  const Result other = fabplan({"validate", goal, "-", path("at.json"), "--at", "0,0"});
  EXPECT_EQ(other.status, kExitPlanInvalid) << show(other);
  EXPECT_NE(other.out.find("is not filled"), std::string::npos) << show(other);
  const Result sim = fabplan({"simulate", path("at.json")});
  EXPECT_EQ(sim.status, kExitSolved) << show(sim);
  // instructions (and view) draw the goal where the plan put it, as with --at given again.
  const Result recorded = fabplan({"instructions", path("at.json"), "-o", path("recorded")});
  ASSERT_EQ(recorded.status, kExitSolved) << show(recorded);
  const Result given = fabplan({"instructions", path("at.json"), "--at", "3,4", "-o", path("given")});
  ASSERT_EQ(given.status, kExitSolved) << show(given);
  EXPECT_EQ(read_file(dir_ / "recorded" / "index.html"), read_file(dir_ / "given" / "index.html"));
  EXPECT_FALSE(read_file(dir_ / "recorded" / "index.html").empty());
}

// The version is the project's (CMakeLists.txt), the same in --version and in the plans written.
TEST_F(Cli, TheVersionIsTheProjectsInTheProgramAndItsPlans) {
  Result r = fabplan({"--version"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const std::string version = r.out.substr(0, r.out.find('\n'));
  EXPECT_TRUE(std::regex_match(version, std::regex(R"(fabplan \d+\.\d+\.\d+)"))) << version;
  r = fabplan({"plan", "-q", "--json", path("plan.json")});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_EQ(nlohmann::json::parse(read_file(path("plan.json")))["generator"], version);
}

}  // namespace
