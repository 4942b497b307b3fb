// The models of examples/editors, in the styles LDraw editors write, run as their README says:
// each plans to a plan that `fabplan validate` and the outside checker accept, or fails with the
// message the user needs.
#include <sstream>

#include "cli_helpers.hpp"

namespace fabplan::e2e {
namespace {

const std::string kEditors = kSource + "/examples/editors";

std::string model(const std::string& name) { return kEditors + "/" + name; }

// What a plan does, without what names its inputs (goal_file, the scene's title) or times it.
json what_the_plan_does(const json& plan) {
  return json{{"status", plan["status"]}, {"cell", plan["cell"]}, {"parts", plan["parts"]}, {"steps", plan["steps"]}};
}

// A copy of `goal` with the given lines turned into comments (the line numbers stay): what
// --skip-parts leaves out, for the outside checker, which has no such option.
std::string without_lines(const std::string& goal, const std::vector<int>& lines) {
  std::istringstream in(read_file(goal));
  std::string out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const bool drop = std::find(lines.begin(), lines.end(), number) != lines.end();
    out += (drop ? "0 left out: " + line : line) + "\n";
  }
  return out;
}

struct Planned {
  std::string goal;                          // the goal file
  std::vector<std::string> options;          // plan's options besides the goal
  std::string scene = "-";                   // for validate: a scene file, or '-' for the plan's scene_ldraw
  std::string outside_goal;                  // the goal the outside checker reads (default: goal)
  std::optional<std::string> outside_skips;  // why the outside checker cannot check this plan
};

Planned planned(const std::string& goal, std::vector<std::string> options) {
  Planned p;
  p.goal = goal;
  p.options = std::move(options);
  return p;
}

class EditorModels : public CliTest {
 protected:
  // Plans, expects a solved plan, and has it checked by `validate` and the outside checker.
  json plan_and_check(const Planned& p) {
    std::vector<std::string> args{"plan", p.goal};
    args.insert(args.end(), p.options.begin(), p.options.end());
    args.insert(args.end(), {"--json", path("plan.json")});
    const Result r = fabplan(args);
    EXPECT_EQ(r.status, kExitSolved) << show(r);
    const Result v = fabplan({"validate", p.goal, p.scene, path("plan.json")});
    EXPECT_EQ(v.status, kExitSolved) << show(v);
    if (p.outside_skips) {
      std::cout << "[  NOTE    ] the outside checker is not run: " << *p.outside_skips << "\n";
    } else if (python_validator_available()) {
      const Result o = python_validate({p.outside_goal.empty() ? p.goal : p.outside_goal, p.scene, path("plan.json")});
      EXPECT_EQ(o.status, 0) << show(o);
    }
    return read_json("plan.json");
  }
};

TEST_F(EditorModels, PackedMpdPlansLikeTheSameModelUnpacked) {
  const json packed = plan_and_check(planned(model("packed-house.mpd"), {"--scatter", "1"}));
  const Result r = fabplan({"plan", kExamples + "/house.ldr", "--scatter", "1", "--json", path("unpacked.json")});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_EQ(packed["steps"].size(), 52U);
  EXPECT_EQ(what_the_plan_does(packed), what_the_plan_does(read_json("unpacked.json")));
}

TEST_F(EditorModels, LeocadSubmodelsInAnyOrderPlan) {
  const json plan = plan_and_check(planned(model("garden-shed.mpd"), {"--scatter", "2"}));
  EXPECT_EQ(plan["steps"].size(), 16U);  // 8 bricks: two walls of three, two roof bricks
}

TEST_F(EditorModels, TwoBasePlatesSideBySidePlanAsOneRegion) {
  Planned p = planned(model("two-plates.ldr"), {});
  p.scene = model("two-plates-scene.ldr");
  p.outside_skips = "it reads exactly one base plate per model";
  const json plan = plan_and_check(p);
  EXPECT_EQ(plan["steps"].size(), 16U);  // 8 bricks, one of them bridging the seam
}

TEST_F(EditorModels, PrintedVariantsPlanAsTheirBaseShapesUnderTheirOwnNames) {
  const json plan = plan_and_check(planned(model("printed.ldr"), {"--scatter", "3"}));
  std::vector<std::string> names;
  for (const json& part : plan["parts"]) names.push_back(part["part"].get<std::string>());
  for (const char* name : {"3011pt1.dat", "3437pe1.dat", "3437p02.dat", "31111p01.dat", "3011p99.dat"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name << " is not in the plan's parts";
  }
}

TEST_F(EditorModels, StudioFloatNoiseSnapsOntoTheGrid) {
  plan_and_check(planned(model("studio-noise.ldr"), {"--scatter", "4"}));
}

TEST_F(EditorModels, LddNamesAndAliasesAreRead) { plan_and_check(planned(model("ldd-names.ldr"), {"--scatter", "5"})); }

TEST_F(EditorModels, DecorativePartsAreNamedByTheirTitles) {
  const Result r = fabplan({"plan", model("farm.ldr"), "--scatter", "6"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("farm.ldr:10: 31021p01.dat Duplo Fence  1 x  6 x  2"), std::string::npos) << show(r);
  EXPECT_NE(r.err.find("farm.ldr:11: 74587.dat Duplo Plant Bush"), std::string::npos) << show(r);
}

TEST_F(EditorModels, SkipPartsUnknownLeavesThemOutAndSaysSo) {
  write_file(dir_ / "farm-kept.ldr", without_lines(model("farm.ldr"), {10, 11}));
  Planned p = planned(model("farm.ldr"), {"--scatter", "6", "--skip-parts", "unknown"});
  p.outside_goal = path("farm-kept.ldr");  // it has no --skip-parts: it reads the goal without those lines
  const json plan = plan_and_check(p);
  EXPECT_EQ(plan["steps"].size(), 12U);  // the six bricks of the stable
  EXPECT_EQ(plan["options"]["skip_parts"], json::array({"unknown"}));
  const Result r = fabplan({"plan", model("farm.ldr"), "--scatter", "6", "--skip-parts", "unknown"});
  EXPECT_NE(r.all().find("31021p01.dat"), std::string::npos) << show(r);
  EXPECT_NE(r.all().find("74587.dat"), std::string::npos) << show(r);
  // The plan records the option: the commands that read it need not be told again.
  for (const std::string& out : {std::string("view.html"), std::string("instructions")}) {
    const std::string command = out == "view.html" ? "view" : "instructions";
    const Result v = fabplan({command, path("plan.json"), "-o", path(out)});
    EXPECT_EQ(v.status, kExitSolved) << command << "\n" << show(v);
  }
  const Result s = fabplan({"simulate", path("plan.json")});
  EXPECT_EQ(s.status, kExitSolved) << show(s);
}

TEST_F(EditorModels, TenBadLinesAreNamedAtOnce) {
  const Result r = fabplan({"plan", model("ten-bad-lines.ldr"), "--scatter", "7"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  for (int line = 5; line <= 14; ++line) {
    EXPECT_NE(r.err.find("ten-bad-lines.ldr:" + std::to_string(line) + ":"), std::string::npos)
        << "line " << line << " is not named\n"
        << show(r);
  }
}

TEST_F(EditorModels, PlateWiderThanTheJawsIsNamedWithTheNumbers) {
  const Result r = fabplan({"plan", model("big-plate.ldr"), "--feeders", "auto"});
  EXPECT_EQ(r.status, kExitNoPlan) << show(r);
  EXPECT_NE(r.all().find("128 mm"), std::string::npos) << show(r);
  EXPECT_NE(r.all().find("110 mm"), std::string::npos) << show(r);
  EXPECT_EQ(r.all().find("free strip"), std::string::npos) << show(r);
}

TEST_F(EditorModels, GoalWithOnlyABasePlateIsBadInput) {
  const Result r = fabplan({"plan", model("plate-only.ldr"), "--scatter", "9"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("nothing to place"), std::string::npos) << show(r);
}

TEST_F(EditorModels, EmptyGoalFileIsBadInput) {
  write_file(dir_ / "empty.ldr", "0 An empty model\n0 Name: empty.ldr\n");
  const Result r = fabplan({"plan", path("empty.ldr"), "--feeders", "auto"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("empty.ldr"), std::string::npos) << show(r);
}

}  // namespace
}  // namespace fabplan::e2e
