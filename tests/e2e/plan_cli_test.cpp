// End-to-end tests of `fabplan plan` with feeders and cells: every plan the program writes
// passes `fabplan validate` and, where ../shared has it, the outside checker
// (shared/tools/validate_plan.py).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kExe = std::string(fabplan::test_paths::kFabplanExe);
const std::string kSource = std::string(fabplan::test_paths::kSourceDir);
const std::string kCells = kSource + "/examples/cells";
const std::string kExamples = kSource + "/examples/duplo";
const std::string kPythonValidator = kSource + "/../shared/tools/validate_plan.py";

constexpr int kExitSolved = 0;

struct Result {
  int status = -1;  // exit status (WEXITSTATUS), -1 if the child did not exit normally
  std::string out;
  std::string err;
};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Why the outside checker cannot run here, if it cannot (as in cli_test.cpp).
std::optional<std::string> python_checker_missing() {
  if (!fs::exists(kPythonValidator)) return kPythonValidator + " is not here (a clone without ../shared)";
  if (std::system("python3 -c 'import json, sys' >/dev/null 2>&1") != 0) return "python3 cannot run";
  return std::nullopt;
}

// Present but unable to run is a failure, never a skip.
bool python_validator_available() {
  static const std::optional<std::string> missing = python_checker_missing();
  if (missing && fs::exists(kPythonValidator)) {
    ADD_FAILURE() << kPythonValidator << " is present but cannot run: " << *missing;
  } else if (missing) {
    std::cout << "[  NOTE    ] the outside checker is skipped: " << *missing << "\n";
  }
  return !missing;
}

Result run_shell(const fs::path& dir, const std::string& command) {
  const fs::path out = dir / "stdout.txt";
  const fs::path err = dir / "stderr.txt";
  const std::string line =
      "cd " + quote(dir.string()) + " && " + command + " >" + quote(out.string()) + " 2>" + quote(err.string());
  const int raw = std::system(line.c_str());
  Result r;
  r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

std::string args_line(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args) s += " " + quote(a);
  return s;
}

std::string show(const Result& r) {
  return "exit " + std::to_string(r.status) + "\n--- stdout ---\n" + r.out.substr(0, 4000) + "\n--- stderr ---\n" +
         r.err.substr(0, 4000);
}

class PlanCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    std::replace_if(
        name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
    dir_ = fs::temp_directory_path() / ("fabplan_plan_e2e_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  Result fabplan(const std::vector<std::string>& args) const { return run_shell(dir_, quote(kExe) + args_line(args)); }
  Result python_validate(const std::vector<std::string>& args) const {
    return run_shell(dir_, "python3 " + quote(kPythonValidator) + args_line(args));
  }
  [[nodiscard]] std::string path(const std::string& file) const { return (dir_ / file).string(); }

  // Plans the house with `args` into plan.json (exit 0), then both checkers accept it on the
  // plan's own scene.
  void expect_plan_valid(const std::vector<std::string>& args) const {
    std::vector<std::string> line{"plan", "@house.ldr", "-q", "--json", "plan.json"};
    line.insert(line.end(), args.begin(), args.end());
    const Result r = fabplan(line);
    ASSERT_EQ(r.status, kExitSolved) << show(r);
    const Result v = fabplan({"validate", "@house.ldr", "-", path("plan.json")});
    EXPECT_EQ(v.status, kExitSolved) << show(v);
    EXPECT_NE(v.out.find("VALID"), std::string::npos) << show(v);
    if (python_validator_available()) {
      const Result p = python_validate({kExamples + "/house.ldr", "-", path("plan.json")});
      EXPECT_EQ(p.status, 0) << show(p);
      EXPECT_EQ(p.out.rfind("VALID", 0), 0u) << show(p);
    }
  }

  fs::path dir_;
};

// A cell with feeders shared by two robots, and `--feeders auto` besides: the plan names every
// feeder once (its parts NAME/K would otherwise mix two feeders' counts) and is valid.
TEST_F(PlanCli, SharedCellFeedersWithAutoFeedersMakeAValidPlan) {
  expect_plan_valid({"--cell", kCells + "/two-robots-feeders.json", "--feeders", "auto"});
  const json plan = json::parse(read_file(path("plan.json")));
  std::set<std::string> names;
  for (const json& f : plan["cell"]["feeders"]) {
    EXPECT_TRUE(names.insert(f["name"].get<std::string>()).second) << "two feeders named " << f["name"];
  }
  // The cell's unlimited yellow feeders supply their parts; auto adds only for the counted red ones.
  EXPECT_TRUE(names.count("yellow-2x4"));
  EXPECT_FALSE(names.count("yellow-2x4-auto"));
  EXPECT_TRUE(names.count("red-2x2-auto"));
}

struct CellCase {
  std::string name;
  std::vector<std::string> args;
};

void PrintTo(const CellCase& c, std::ostream* os) { *os << c.name; }

std::string cell_case_name(const ::testing::TestParamInfo<CellCase>& param) { return param.param.name; }

class PlanCells : public PlanCli, public ::testing::WithParamInterface<CellCase> {};

TEST_P(PlanCells, PlanIsValid) { expect_plan_valid(GetParam().args); }

INSTANTIATE_TEST_SUITE_P(
    Cells, PlanCells,
    ::testing::Values(
        CellCase{"OneRobotOwnFeeders", {"--cell", kCells + "/one-robot-own-feeders.json"}},
        CellCase{"OneRobotOwnFeedersAuto", {"--cell", kCells + "/one-robot-own-feeders.json", "--feeders", "auto"}},
        CellCase{"TwoRobotsFeeders", {"--cell", kCells + "/two-robots-feeders.json"}},
        CellCase{"TwoRobotsOwnFeedersAuto", {"--cell", kCells + "/two-robots-own-feeders.json", "--feeders", "auto"}},
        CellCase{"TwoBuiltInRobotsAuto", {"--robots", "2", "--feeders", "auto"}},
        CellCase{"TwoBuiltInRobotsScatter", {"--robots", "2", "--scatter", "3"}}),
    cell_case_name);

}  // namespace
