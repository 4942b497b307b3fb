// End-to-end: `fabplan bench --experiment apex-mr` runs the 12 APEX-MR tasks from the data compiled
// into the program (in a folder without the files), one robot and two; every solved plan it writes
// passes `fabplan validate` against the task file itself, and its execution figures hang together.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "cli_helpers.hpp"

namespace {

using namespace fabplan::e2e;  // NOLINT(google-build-using-namespace): the e2e helpers

class ApexMrBenchCli : public CliTest {};

const std::set<std::string> kTasks = {"R",         "S",      "big_chair", "bridge",         "cliff", "faucet",
                                      "fish_high", "guitar", "rss",       "stairs_rotated", "tower", "vessel"};
// What the System cells' top tool builds. The others are refused before any search, with the
// reason: bricks that hang from the bricks above them (APEX-MR pushes them up from below in a
// handover, which is not planned yet).
const std::set<std::string> kSolvedWithTopTool = {"R",     "big_chair", "bridge", "guitar", "stairs_rotated",
                                                  "tower", "vessel"};
const std::set<std::string> kHanging = {"S", "cliff", "faucet", "fish_high", "rss"};

std::vector<json> read_records(const std::string& text) {
  std::vector<json> records;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) records.push_back(json::parse(line));
  }
  return records;
}

TEST_F(ApexMrBenchCli, RunsEveryTaskWithOneAndTwoRobotsAndItsPlansValidate) {
  fs::create_directories(path("plans"));
  const Result r =
      fabplan({"bench", "--experiment", "apex-mr", "--runs", "1", "--jsonl", "records.jsonl", "--plans", "plans"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.out.find("APEX-MR, two arms asynchronous: 0.52"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("MIT licence, Copyright (c) 2025 Intelligent Control Lab"), std::string::npos) << r.out;

  const std::vector<json> records = read_records(read_file(path("records.jsonl")));
  std::map<std::string, std::set<int>> cells_of_task;
  for (const json& rec : records) {
    const std::string task = rec.at("task");
    const int robots = rec.at("robots");
    const std::string status = rec.at("status");
    SCOPED_TRACE(task + " with " + std::to_string(robots) + " robot(s)");
    EXPECT_TRUE(kTasks.count(task)) << rec.dump();
    EXPECT_TRUE(cells_of_task[task].insert(robots).second) << "a row twice: " << rec.dump();
    // The table shows every row.
    EXPECT_NE(r.out.find("\n" + task + " "), std::string::npos) << r.out;
    if (kSolvedWithTopTool.count(task)) {
      EXPECT_EQ(status, "solved") << rec.dump();
    } else {
      const std::string reason = rec.at("reason").get<std::string>();
      ASSERT_TRUE(kHanging.count(task)) << task;
      EXPECT_NE(reason.find("hang from the parts above them"), std::string::npos) << rec.dump();
    }
    if (status != "solved") {
      // A refusal proven by the analysis, with its reason: never a limit or a rejected plan.
      EXPECT_EQ(status, "no_plan") << rec.dump();
      EXPECT_FALSE(rec.at("reason").get<std::string>().empty()) << rec.dump();
      continue;
    }
    const std::string plan = path("plans/" + rec.at("plan_file").get<std::string>());
    const Result v = fabplan({"validate", kData + "/apex-mr/assembly_tasks/" + task + ".json", "-", plan});
    EXPECT_EQ(v.status, kExitSolved) << show(v);
    EXPECT_NE(v.out.find("VALID steps=" + std::to_string(rec.at("steps").get<int>())), std::string::npos) << v.out;
    // Single grasp: every pick is followed by its place.
    EXPECT_EQ(rec.at("steps").get<int>() % 2, 0) << rec.dump();
    const double cycle = rec.at("cycle_s");
    const double sequential = rec.at("sequential_s");
    EXPECT_GT(cycle, 0) << rec.dump();
    if (robots == 1) {
      EXPECT_NEAR(cycle, sequential, 1e-6) << "one robot runs its steps one after the other: " << rec.dump();
    } else {
      EXPECT_LT(cycle, sequential) << "two robots overlap: " << rec.dump();
      EXPECT_NEAR(rec.at("ratio").get<double>(), cycle / sequential, 1e-9) << rec.dump();
    }
  }
  for (const std::string& task : kTasks) {
    EXPECT_EQ(cells_of_task[task], (std::set<int>{1, 2})) << task;
  }
}

TEST_F(ApexMrBenchCli, RunsAloneAndItsPlansFolderMustExist) {
  Result r = fabplan({"bench", "--experiment", "apex-mr", "--experiment", "house-1", "--runs", "1"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("apex-mr runs alone"), std::string::npos) << r.err;
  r = fabplan({"bench", "--experiment", "apex-mr", "--runs", "1", "--plans", "no-such-folder"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("no-such-folder"), std::string::npos) << r.err;
  r = fabplan({"bench", "--experiment", "house-1", "--runs", "1", "--plans", "."});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("only the apex-mr experiment writes its plans"), std::string::npos) << r.err;
}

}  // namespace
