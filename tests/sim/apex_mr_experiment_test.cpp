// The APEX-MR bench: its compiled-in tasks, the cell hook (a cell file instead of the built-in
// cell), and the table's ratios.
#include "fabplan/sim/apex_mr_experiment.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace fabplan::sim {
namespace {

ApexMrExperiment only(const std::string& task, std::vector<ApexCellChoice> cells) {
  ApexMrExperiment e = apex_mr_experiment();
  std::erase_if(e.tasks, [&](const ApexTask& t) { return t.name != task; });
  e.cells = std::move(cells);
  return e;
}

ApexOptions one_run() {
  ApexOptions o;
  o.runs = 1;
  return o;
}

TEST(ApexMrExperiment, HoldsTheTwelveTasksAndTheLicence) {
  const ApexMrExperiment& e = apex_mr_experiment();
  ASSERT_EQ(e.tasks.size(), 12u);
  for (const ApexTask& t : e.tasks) {
    EXPECT_FALSE(t.task_json.empty()) << t.name;
    // tower alone has no start layout; it and big_chair take the rest from feeders.
    EXPECT_EQ(t.env_setup_json.has_value(), t.name != "tower") << t.name;
    EXPECT_EQ(t.feeders, t.name == "tower" || t.name == "big_chair") << t.name;
  }
  EXPECT_NE(apex_mr_licence().find("MIT License"), std::string_view::npos);
}

TEST(ApexMrExperiment, TowerFromFeedersWithOneAndTwoRobotsOfTheBuiltInCell) {
  const ApexSeries s = run_apex_mr(only("tower", {{1, "", {}}, {2, "", {}}}), one_run());
  ASSERT_EQ(s.rows.size(), 2u);
  for (const ApexRow& r : s.rows) {
    SCOPED_TRACE(r.cell.robots);
    ASSERT_EQ(r.status, "solved") << r.reason;
    EXPECT_EQ(r.goal_bricks, 5u);
    EXPECT_EQ(r.steps, 10u);  // five bricks, each picked from its feeder and placed
    ASSERT_TRUE(r.plan && r.plan->options);
    EXPECT_EQ(r.plan->options->robots, r.cell.robots);
    EXPECT_EQ(r.plan->options->feeders, "auto");
    EXPECT_TRUE(r.plan->scene_ldraw.has_value());  // validates without the task's files
    ASSERT_TRUE(r.ratio());
  }
  EXPECT_NEAR(*s.rows[0].ratio(), 1.0, 1e-9);
  EXPECT_LT(*s.rows[1].ratio(), 1.0);
}

TEST(ApexMrExperiment, ACellFileIsOneValueOfTheExperiment) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "fabplan_apex_two_robots.json";
  std::ofstream(file) << R"({"schema": "fabplan.cell/1", "robots": [
    {"name": "left", "type": "kr6_r900_sixx", "gripper": {"name": "left-gripper", "type": "wsg50", "fingers": {"set": "system"}}},
    {"name": "right", "type": "kr6_r900_sixx", "gripper": {"name": "right-gripper", "type": "wsg50", "fingers": {"set": "system"}}}]})";
  const ApexSeries s = run_apex_mr(only("tower", {{2, file.string(), {}}}), one_run());
  std::filesystem::remove(file);
  ASSERT_EQ(s.rows.size(), 1u);
  const ApexRow& r = s.rows.front();
  ASSERT_EQ(r.status, "solved") << r.reason;
  ASSERT_TRUE(r.plan && r.plan->options);
  EXPECT_EQ(r.plan->options->cell_file, file.string());
  EXPECT_FALSE(r.plan->options->robots.has_value());
  std::set<std::string> robots;
  for (const plan::PlanManipulator& m : r.plan->manipulators) robots.insert(m.name);
  EXPECT_TRUE(robots.count("left") && robots.count("right")) << "the file's robots plan";
  EXPECT_TRUE(r.cycle_s.has_value());
}

TEST(ApexMrExperiment, TableSetsTwoRobotsAgainstSequentialAndAgainstOneRobot) {
  ApexSeries s;
  s.runs = 3;
  ApexRow one;
  one.task = "bridge";
  one.cell = {1, "", {}};
  one.status = "solved";
  one.cycle_s = 100;
  one.sequential_s = 100;
  ApexRow two = one;
  two.cell = {2, "", {}};
  two.cycle_s = 60;
  two.sequential_s = 120;
  ApexRow refused;
  refused.task = "R";
  refused.cell = {1, "", {}};
  refused.status = "no_plan";
  refused.reason = "no order builds the goal: goal line 4 (a); goal line 6 (b)";
  ApexRow refused_too = refused;
  refused_too.cell = {2, "", {}};
  s.rows = {refused, refused_too, one, two};
  const std::string table = apex_mr_to_table(s, apex_mr_experiment());
  EXPECT_NE(table.find("two arms asynchronous: 0.52"), std::string::npos) << table;
  EXPECT_NE(table.find("median of 3 run(s)"), std::string::npos) << table;
  // Two robots: 60 s of 120 s sequential, 0.6 of the one-robot plan's 100 s.
  std::istringstream in(table);
  std::string two_robot_line;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("bridge", 0) == 0 && line.find(" 2 solved") != std::string::npos) two_robot_line = line;
  }
  EXPECT_NE(two_robot_line.find("0.500  0.600"), std::string::npos) << table;
  EXPECT_NE(table.find("mean ratio with several robots 0.500 over 1 task(s)"), std::string::npos) << table;
  // A refusal the same in both cells is named once, to its first item.
  const std::string reason = "  R: no_plan: no order builds the goal: goal line 4 (a); ...\n";
  const std::size_t at = table.find(reason);
  ASSERT_NE(at, std::string::npos) << table;
  EXPECT_EQ(table.find(reason, at + 1), std::string::npos) << table;
}

}  // namespace
}  // namespace fabplan::sim
