// The bench's table states a speed-up against the paper only for the paper's own search.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "fabplan/sim/experiments.hpp"

namespace fabplan::sim {
namespace {

ExperimentSummary solved_house(const std::string& config) {
  ExperimentSummary s;
  s.experiment = "house-1";
  s.config = config;
  s.runs = 1;
  s.solved = 1;
  s.steps = {52};
  s.avg_ms = 1.0;
  s.states_avg = 52;
  s.states_min = 52;
  s.states_max = 52;
  return s;
}

std::string row_of(const std::string& table, const std::string& config) {
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("house-1", 0) == 0 && line.find(" " + config + " ") != std::string::npos) return line;
  }
  return "";
}

TEST(ExperimentTable, SpeedUpOnlyForThePapersSearch) {
  const std::string table = summaries_to_table({solved_house("paper"), solved_house("fast")});
  const std::string paper = row_of(table, "paper");
  const std::string fast = row_of(table, "fast");
  ASSERT_FALSE(paper.empty()) << table;
  ASSERT_FALSE(fast.empty()) << table;
  EXPECT_NE(paper.find("281x"), std::string::npos) << paper;  // the paper's 281 ms against 1 ms
  EXPECT_NE(fast.find("other search"), std::string::npos) << fast;
  EXPECT_EQ(fast.find("281x"), std::string::npos) << fast;
}

}  // namespace
}  // namespace fabplan::sim
