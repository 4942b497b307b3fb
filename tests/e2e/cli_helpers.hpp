#pragma once
// Helpers for end-to-end tests that run the built fabplan as a user does (a child process in a
// folder of its own) and look at its exit code, its text and the files it writes.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "test_paths.hpp"

namespace fabplan::e2e {

namespace fs = std::filesystem;
using nlohmann::json;

inline const std::string kExe = std::string(::fabplan::test_paths::kFabplanExe);
inline const std::string kSource = std::string(::fabplan::test_paths::kSourceDir);
inline const std::string kData = std::string(::fabplan::test_paths::kTestData);
inline const std::string kExamples = kSource + "/examples/duplo";
inline const std::string kCells = kSource + "/examples/cells";
inline const std::string kPythonValidator = kSource + "/../shared/tools/validate_plan.py";

inline constexpr int kExitSolved = 0;
inline constexpr int kExitPlanInvalid = 1;
inline constexpr int kExitNoPlan = 10;
inline constexpr int kExitLimit = 11;
inline constexpr int kExitBadInput = 20;
inline constexpr int kExitInternal = 30;  // also: a write the system fails

struct Result {
  int status = -1;     // exit status (WEXITSTATUS), -1 if the child did not exit normally
  std::string out;     // standard output
  std::string err;     // standard error
  double seconds = 0;  // wall time
  [[nodiscard]] std::string all() const { return out + err; }
};

// `s` in single quotes for the shell.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string args_line(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args) s += " " + quote(a);
  return s;
}

inline std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// Runs `command` (a shell command line) in `dir`, capturing standard output and error.
inline Result run_shell(const fs::path& dir, const std::string& command) {
  const fs::path out = dir / "stdout.txt";
  const fs::path err = dir / "stderr.txt";
  const std::string line =
      "cd " + quote(dir.string()) + " && " + command + " >" + quote(out.string()) + " 2>" + quote(err.string());
  const auto start = std::chrono::steady_clock::now();
  const int raw = std::system(line.c_str());
  Result r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

inline std::string show(const Result& r) {
  return "exit " + std::to_string(r.status) + "\n--- stdout ---\n" + r.out.substr(0, 4000) + "\n--- stderr ---\n" +
         r.err.substr(0, 4000);
}

// Why the outside checker (shared/tools/validate_plan.py) cannot run here, if it cannot.
inline std::optional<std::string> python_checker_missing() {
  if (!fs::exists(kPythonValidator)) return kPythonValidator + " is not here (a clone without ../shared)";
  if (std::system("python3 -c 'import json, sys' >/dev/null 2>&1") != 0) return "python3 cannot run";
  return std::nullopt;
}

// The outside checker is a second opinion wherever ../shared is at hand (CI has it; a fresh clone
// may not, and then the check is skipped with that reason). Present but unable to run is a
// failure, never a skip.
inline bool python_validator_available() {
  static const std::optional<std::string> missing = python_checker_missing();
  if (missing && fs::exists(kPythonValidator)) {
    ADD_FAILURE() << kPythonValidator << " is present but cannot run: " << *missing;
  } else if (missing) {
    std::cout << "[  NOTE    ] the outside checker is skipped: " << *missing << "\n";
  }
  return !missing;
}

// A fresh folder per test (kept when the test fails, to look at), and fabplan run in it.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    std::replace_if(
        name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
    dir_ = fs::temp_directory_path() / ("fabplan_e2e_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) {
      std::error_code ec;
      fs::remove_all(dir_, ec);
    }
  }

  [[nodiscard]] Result fabplan(const std::vector<std::string>& args) const {
    return run_shell(dir_, quote(kExe) + args_line(args));
  }
  [[nodiscard]] Result python_validate(const std::vector<std::string>& args) const {
    return run_shell(dir_, "python3 " + quote(kPythonValidator) + args_line(args));
  }
  [[nodiscard]] std::string path(const std::string& file) const { return (dir_ / file).string(); }
  [[nodiscard]] json read_json(const std::string& file) const {
    const std::string text = read_file(dir_ / file);
    json j = json::parse(text, nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << file << " is not valid JSON:\n" << text.substr(0, 2000);
    return j;
  }

  fs::path dir_;
};

}  // namespace fabplan::e2e
