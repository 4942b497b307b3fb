#pragma once
// Helpers for end-to-end tests that run the built fabplan as a user does (a child process in a
// folder of its own) and look at its exit code, its text and the files it writes.
// (cli_test.cpp keeps its own copies of these for now.)

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_paths.hpp"

namespace fabplan::e2e {

namespace fs = std::filesystem;

inline constexpr int kExitSolved = 0;
inline constexpr int kExitPlanInvalid = 1;
inline constexpr int kExitBadInput = 20;
inline constexpr int kExitInternal = 30;  // also: a write the system fails

struct Result {
  int status = -1;  // exit status (WEXITSTATUS), -1 if the child did not exit normally
  std::string out;  // standard output
  std::string err;  // standard error
  [[nodiscard]] std::string all() const { return out + err; }
};

// `s` in single quotes for the shell.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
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
  const int raw = std::system(line.c_str());
  Result r;
  r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

inline std::string show(const Result& r) {
  return "exit " + std::to_string(r.status) + "\n--- stdout ---\n" + r.out.substr(0, 4000) + "\n--- stderr ---\n" +
         r.err.substr(0, 4000);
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
    std::string line = quote(::fabplan::test_paths::kFabplanExe);
    for (const std::string& a : args) line += " " + quote(a);
    return run_shell(dir_, line);
  }
  [[nodiscard]] std::string path(const std::string& file) const { return (dir_ / file).string(); }

  fs::path dir_;
};

}  // namespace fabplan::e2e
