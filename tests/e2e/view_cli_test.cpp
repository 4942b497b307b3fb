// End-to-end tests of `fabplan view` and `fabplan plan --view`: the page is
// written, self-contained, carries the plan, and bad plan or timeline files are
// refused with exit 20 and a message naming the file and the reason.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Outcome {
  int status = -1;
  std::string text;  // standard output and error together
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class ViewCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fabplan_view_e2e_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  // Runs fabplan with arguments (no quoting needed: the tests use plain names) in the test's folder.
  Outcome fabplan(const std::string& args) const {
    const std::string line = "cd '" + dir_.string() + "' && '" + std::string(fabplan::test_paths::kFabplanExe) + "' " +
                             args + " >out.txt 2>&1";
    const int raw = std::system(line.c_str());
    return {raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir_ / "out.txt")};
  }
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
  [[nodiscard]] std::string read(const std::string& name) const { return slurp(dir_ / name); }
  // A solved house plan in plan.json.
  void make_plan() const { ASSERT_EQ(fabplan("plan -q --json plan.json").status, 0); }
  // The smallest valid timeline for plan.json: one joint, a step per plan step.
  [[nodiscard]] json timeline() const {
    const json plan = json::parse(read("plan.json"));
    const json identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    json tl = {{"schema", "fabplan.timeline/1"},
               {"plan_file", "plan.json"},
               {"cell_file", nullptr},
               {"plate", {{"frame", identity}}},
               {"robots",
                {{{"name", "robot1"},
                  {"joints", {"a1"}},
                  {"base", identity},
                  {"flange", identity},
                  {"tcp", identity},
                  {"chain", {{{"name", "a1"}, {"origin_xyz", {0, 0, 0.4}}, {"axis", {0, 0, 1}}}}}}}},
               {"samples",
                {{{"t", 0}, {"robot", "robot1"}, {"q", {0}}, {"gripper_width_mm", 110}, {"held", json::array()}},
                 {{"t", 200}, {"robot", "robot1"}, {"q", {1}}, {"gripper_width_mm", 110}, {"held", json::array()}}}},
               {"steps", json::array()}};
    double t = 0;
    for (const json& s : plan["steps"]) {
      tl["steps"].push_back(
          {{"index", s["index"]}, {"robot", "robot1"}, {"start_s", t}, {"grip_s", t + 1}, {"end_s", t + 2}});
      t += 2;
    }
    tl["cycle_time_s"] = t;
    return tl;
  }
  fs::path dir_;
};

constexpr int kExitBadInput = 20;

TEST(ViewCliPlain, HelpNamesTheCommand) {
  const int raw = std::system(
      (std::string("'") + std::string(fabplan::test_paths::kFabplanExe) + "' view --help >/dev/null 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(raw), 0);
}

TEST_F(ViewCli, PlanWithViewWritesOneSelfContainedPageAndEndsWithItsPath) {
  const Outcome r = fabplan("plan -q --json plan.json --view plan.html");
  ASSERT_EQ(r.status, 0) << r.text;
  EXPECT_EQ(r.text.substr(r.text.rfind("Viewer page:")), "Viewer page: plan.html\n");
  const std::string page = read("plan.html");
  EXPECT_NE(page.find("<script type=\"application/json\" id=\"fabplan-data\">"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos) << "the page must not load scripts";
  EXPECT_EQ(page.find("<link"), std::string::npos) << "the page must not load style sheets";
  EXPECT_GT(page.size(), 100000U) << "three.js is bundled in";
  // The data holds the plan as written and the scene and goal bricks.
  const std::string start = "id=\"fabplan-data\">";
  const std::size_t a = page.find(start) + start.size();
  const json data = json::parse(page.substr(a, page.find("</script>", a) - a));
  EXPECT_EQ(data["plan"], json::parse(read("plan.json")));
  EXPECT_EQ(data["scene"].size(), 26U);
  EXPECT_EQ(data["goal"].size(), 26U);
  EXPECT_EQ(data["colours"]["14"]["rgb"], "#FAC80A");
  EXPECT_EQ(data["shapes"]["3437.dat"]["studs_x"], 2);
}

// Strings from the plan go into the page's script element as JSON: none may end the element or
// turn it into a comment ("<!--<script>" makes a later "</script>" not end it, and the page is blank).
TEST_F(ViewCli, HostileStringsInThePlanStayInsideTheScriptElement) {
  ASSERT_EQ(fabplan("plan -q --scatter 1 --json plan.json").status, 0);
  const std::string hostile = "a<!--<script>b</script>c & d > e \xE2\x80\xA8 f \xE2\x80\xA9 g";
  json plan = json::parse(read("plan.json"));
  plan["scene_file"] = hostile + ".ldr";
  plan["scene_ldraw"] = plan["scene_ldraw"].get<std::string>() + "0 " + hostile + "\n";  // a comment line
  write("hostile.json", plan.dump(1));
  const Outcome r = fabplan("view hostile.json -o page.html");
  ASSERT_EQ(r.status, 0) << r.text;
  const std::string page = read("page.html");
  const std::string start = "<script type=\"application/json\" id=\"fabplan-data\">";
  const std::size_t a = page.find(start);
  ASSERT_NE(a, std::string::npos);
  const std::size_t from = a + start.size();
  const std::string text = page.substr(from, page.find("</script>", from) - from);
  for (const char* raw : {"<", ">", "&", "\xE2\x80\xA8", "\xE2\x80\xA9"}) {
    EXPECT_EQ(text.find(raw), std::string::npos) << "raw " << raw << " in the embedded JSON";
  }
  const json data = json::parse(text);  // the element holds all the JSON, intact
  EXPECT_EQ(data["plan"]["scene_file"], hostile + ".ldr");
  EXPECT_NE(data["plan"]["scene_ldraw"].get<std::string>().find("0 " + hostile + "\n"), std::string::npos);
  EXPECT_EQ(data["plan"], plan);
  // The viewer's own script follows the data element.
  EXPECT_NE(page.find("</script>\n<script>", from), std::string::npos);
}

TEST_F(ViewCli, ViewReadsThePlanAndTheTimeline) {
  make_plan();
  write("timeline.json", timeline().dump());
  const Outcome r = fabplan("view plan.json --timeline timeline.json -o page.html");
  ASSERT_EQ(r.status, 0) << r.text;
  EXPECT_NE(r.text.find("Viewer page: page.html"), std::string::npos);
  EXPECT_NE(read("page.html").find("\"fabplan.timeline/1\""), std::string::npos);
}

TEST_F(ViewCli, MissingOrMalformedPlanIsBadInputNamingTheFile) {
  Outcome r = fabplan("view nothing.json -o page.html");
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_NE(r.text.find("nothing.json"), std::string::npos) << r.text;
  write("broken.json", "{\n \"schema\": \"fabplan.plan/1\",\n oops\n}\n");
  r = fabplan("view broken.json -o page.html");
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_NE(r.text.find("broken.json:3"), std::string::npos) << r.text;
  write("other.json", R"({"schema": "something/1", "goal_file": "@house.ldr", "scene_file": "@house-scene.ldr"})");
  r = fabplan("view other.json -o page.html");
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_NE(r.text.find("schema"), std::string::npos) << r.text;
  EXPECT_FALSE(fs::exists(dir_ / "page.html"));
}

TEST_F(ViewCli, PlanWithAPlaceWithoutPoseIsRefused) {
  make_plan();
  json plan = json::parse(read("plan.json"));
  plan["steps"][1].erase("poses");
  write("plan2.json", plan.dump());
  const Outcome r = fabplan("view plan2.json -o page.html");
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_NE(r.text.find("steps[1].poses"), std::string::npos) << r.text;
}

TEST_F(ViewCli, BadTimelinesAreRefusedWithTheReason) {
  make_plan();
  struct Case {
    std::string name;
    std::function<void(json&)> spoil;
    std::string reason;
  };
  const std::vector<Case> cases = {
      {"schema", [](json& tl) { tl["schema"] = "fabplan.timeline/0"; }, "schema"},
      {"frame",
       [](json& tl) {
         tl["plate"]["frame"] = {1, 2, 3};
       },
       "plate.frame"},
      {"chain", [](json& tl) { tl["robots"][0]["chain"][0].erase("axis"); }, "robots[0].chain[0].axis"},
      {"width",
       [](json& tl) {
         tl["samples"][1]["q"] = {1, 2};
       },
       "samples[1].q"},
      {"time", [](json& tl) { tl["samples"][1]["t"] = -1; }, "samples[1].t"},
      {"robot", [](json& tl) { tl["samples"][0]["robot"] = "robot9"; }, "samples[0].robot"},
      {"order", [](json& tl) { tl["steps"][0]["grip_s"] = 99; }, "start_s <= grip_s <= end_s"},
      {"missing step", [](json& tl) { tl["steps"].erase(tl["steps"].size() - 1); }, "no timed step for plan step 52"},
  };
  for (const Case& c : cases) {
    json tl = timeline();
    c.spoil(tl);
    write("tl.json", tl.dump());
    const Outcome r = fabplan("view plan.json --timeline tl.json -o page.html");
    EXPECT_EQ(r.status, kExitBadInput) << c.name;
    EXPECT_NE(r.text.find("tl.json"), std::string::npos) << c.name << ": " << r.text;
    EXPECT_NE(r.text.find(c.reason), std::string::npos) << c.name << ": " << r.text;
  }
  write("tl.json", "[1, 2");
  EXPECT_EQ(fabplan("view plan.json --timeline tl.json -o page.html").status, kExitBadInput);
}

TEST_F(ViewCli, UnwritablePageIsBadInput) {
  make_plan();
  const Outcome r = fabplan("view plan.json -o no/such/dir/page.html");
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_NE(r.text.find("no/such/dir/page.html"), std::string::npos) << r.text;
}

TEST_F(ViewCli, InstructionsWriteAPicturePerPlacementAndAnIndex) {
  make_plan();
  const Outcome r = fabplan("instructions plan.json -o manual");
  ASSERT_EQ(r.status, 0) << r.text;
  EXPECT_NE(r.text.find("26 pictures"), std::string::npos) << r.text;
  // One page: the pictures share their drawings (src/fabplan/view/picture_chain.hpp).
  const std::string index = read("manual/index.html");
  for (int k = 1; k <= 26; ++k) {
    EXPECT_NE(index.find("<figure id=\"step-" + std::to_string(k) + "\"><svg "), std::string::npos) << k;
  }
  EXPECT_EQ(index.find("<figure id=\"step-27\""), std::string::npos);
  EXPECT_NE(index.find("class=\"new\""), std::string::npos);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "manual"), fs::directory_iterator{}), 1) << "index.html alone";
  EXPECT_EQ(fabplan("instructions missing.json -o manual").status, kExitBadInput);
  write("blocker", "a file where the folder should be");
  const Outcome blocked = fabplan("instructions plan.json -o blocker/manual");
  EXPECT_EQ(blocked.status, kExitBadInput);
  EXPECT_NE(blocked.text.find("blocker/manual"), std::string::npos) << blocked.text;
}

}  // namespace
