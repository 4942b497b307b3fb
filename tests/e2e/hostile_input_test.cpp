// End-to-end tests of issue 18's reproducers: input an adversarial user would give, each with the
// message the user now gets. None may crash fabplan, make it fail internally (exit 30), read
// forever or answer wrongly: each is bad input (exit 20) naming the file, line and reason, or a
// limit (exit 11) naming what the command was doing.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "test_paths.hpp"

namespace fabplan::e2e {
namespace {

const std::string kWall = std::string(::fabplan::test_paths::kTestData) + "/walls/wall-2000.ldr";

class Hostile : public CliTest {
 protected:
  // A plan of the house, written by fabplan itself, as JSON to mutate.
  nlohmann::json house_plan() const {
    const Result r = fabplan({"plan", "-q", "--json", path("house.json")});
    EXPECT_EQ(r.status, kExitSolved) << show(r);
    return nlohmann::json::parse(read_file(path("house.json")));
  }
  void expect_bad_input(const std::vector<std::string>& args, const std::string& message) const {
    const Result r = fabplan(args);
    EXPECT_EQ(r.status, kExitBadInput) << show(r);
    EXPECT_NE(r.err.find(message), std::string::npos) << "wanted: " << message << "\n" << show(r);
  }
};

TEST_F(Hostile, APlanNestedDeepIsBadInputForEveryCommandThatReadsIt) {
  nlohmann::json plan = house_plan();
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  std::string text = plan.dump();
  text.replace(text.find("\"goal_file\":") + 12, 0, deep + ", \"x\":");  // {"goal_file": [[[...]]], "x": "@house.ldr"
  write_file(path("deep.json"), text);
  const std::string message = "deep.json:1: JSON nested deeper than 64 levels (no fabplan file needs that)";
  expect_bad_input({"validate", "@house.ldr", "-", "deep.json"}, message);
  expect_bad_input({"simulate", "deep.json"}, message);
  expect_bad_input({"export", "deep.json", "--krl", "krl"}, message);
  expect_bad_input({"view", "deep.json", "-o", "page.html"}, message);
  expect_bad_input({"instructions", "deep.json", "-o", "manual"}, message);
}

TEST_F(Hostile, ANumberOutOfRangeNamesItsField) {
  std::string text = house_plan().dump(1);
  const std::size_t at = text.find("\"search_ms\":");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find(',', at) - at, "\"search_ms\": 1e999");
  write_file(path("big.json"), text);
  expect_bad_input({"validate", "@house.ldr", "-", "big.json"}, "stats.search_ms: the number is out of range");
  write_file(path("cell.json"), R"({"schema": "fabplan.cell/1", "robots": [{"name": "r", "base": [0, 0, 1e999]}]})");
  expect_bad_input({"plan", "--cell", "cell.json"}, "cell.json:1: robots[0].base[2]: the number is out of range");
}

TEST_F(Hostile, OnlyRegularFilesAreRead) {
  fs::create_directory(path("folder"));
  const std::string message = "folder: is a directory, not a file";
  expect_bad_input({"plan", "folder"}, message);  // was "solved, 0 steps", exit 0
  expect_bad_input({"plan", "--parts", "folder"}, message);
  expect_bad_input({"plan", "--cell", "folder"}, message);
  expect_bad_input({"validate", "@house.ldr", "-", "folder"}, message);
  expect_bad_input({"simulate", "folder"}, message);
  (void)house_plan();
  expect_bad_input({"view", "house.json", "--timeline", "folder", "-o", "page.html"}, message);
  // A device would be read forever, a FIFO would wait for a writer.
  expect_bad_input({"plan", "/dev/zero"}, "/dev/zero: is a character device, not a file");
  ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0600), 0);
  expect_bad_input({"plan", "pipe"}, "pipe: is a FIFO (named pipe), not a file");
}

TEST_F(Hostile, AGoalNameTooLongForTheSystemIsBadInput) {
  nlohmann::json plan = house_plan();
  plan["goal_file"] = std::string(300, 'g') + ".ldr";
  write_file(path("long.json"), plan.dump());
  expect_bad_input({"view", "long.json", "-o", "page.html"}, "cannot read the file: File name too long");
  expect_bad_input({"instructions", "long.json", "-o", "manual"}, "cannot read the file: File name too long");
}

TEST_F(Hostile, AnMpdBombIsRefusedAsItExpands) {
  // 3.5 KB: submodel k uses submodel k+1 ten times, nine levels down: 10^9 parts.
  std::string text;
  for (int k = 0; k < 9; ++k) {
    text += "0 FILE m" + std::to_string(k) + ".ldr\n";
    for (int use = 0; use < 10; ++use) text += "1 16 0 0 0 1 0 0 0 1 0 0 0 1 m" + std::to_string(k + 1) + ".ldr\n";
  }
  text += "0 FILE m9.ldr\n1 4 0 0 0 1 0 0 0 1 0 0 0 1 3011.dat\n";
  write_file(path("bomb.mpd"), text);
  expect_bad_input({"plan", "bomb.mpd"},
                   "bomb.mpd:96: the model expands to more than 100000 parts and submodel references");
  expect_bad_input({"plan", "bomb.mpd", "--max-parts", "1000"}, "more than 1000 parts");
}

TEST_F(Hostile, ATowerTallerThanThePlannerHandlesIsBadInputNotNoPlan) {
  std::string text = "1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n";
  for (int k = 1; k <= 70; ++k) text += "1 4 0 " + std::to_string(-48 * k) + " 0 1 0 0 0 1 0 0 0 1 3437.dat\n";
  write_file(path("tower.ldr"), text);
  expect_bad_input({"plan", "tower.ldr", "--feeders", "auto"},
                   "tower.ldr:66: part 3437.dat stands too high: its top is on level 130, and fabplan plans up to "
                   "level 128");
}

TEST_F(Hostile, AFileOverTheSizeCapIsRefusedBeforeItIsRead) {
  write_file(path("big.ldr"), std::string(3 << 20, '\n'));
  expect_bad_input({"plan", "big.ldr", "--max-file-size", "2"},
                   "big.ldr: the file is 3 MiB, more than the cap of 2 MiB (raise it with --max-file-size MIB)");
}

TEST_F(Hostile, ControlCharactersAreEscapedInMessages) {
  const Result r = fabplan({"plan", "no-such\x1b[2J.ldr"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << show(r);
  EXPECT_NE(r.err.find("no-such\\x1B[2J.ldr"), std::string::npos) << show(r);
}

TEST_F(Hostile, AnErrorInAPlansOwnSceneNamesThePlanAndTheLineInIt) {
  nlohmann::json plan = house_plan();
  const Result scattered = fabplan({"plan", "-q", "--scatter", "2", "--json", path("scattered.json")});
  ASSERT_EQ(scattered.status, kExitSolved) << show(scattered);
  plan = nlohmann::json::parse(read_file(path("scattered.json")));
  std::string scene = plan["scene_ldraw"].get<std::string>();
  scene.insert(scene.find('\n', scene.find('\n') + 1) + 1, "1 4 0 0 0 1 0 0 0 1 0 0 0\n");  // line 3: a field short
  plan["scene_ldraw"] = scene;
  write_file(path("broken.json"), plan.dump());
  const std::string message = "broken.json (scene_ldraw):3: malformed part line";
  expect_bad_input({"validate", "@house.ldr", "-", "broken.json"}, message);
  expect_bad_input({"simulate", "broken.json"}, message);
  expect_bad_input({"view", "broken.json", "-o", "page.html"}, message);
}

TEST_F(Hostile, MaxMemoryHoldsOverTheWholeCommandOnA2000BrickWall) {
  // The plan is made without a limit; each command then runs under 50 MiB: it finishes, or it
  // stops with exit 11 saying so, and its peak (measured by the system, through a small Python
  // wrapper, as /usr/bin/time -v would) stays within 10 % of the limit.
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the sanitizers' shadow memory leaves no system memory cap to test (the release run tests it)";
#endif
  const Result made = fabplan({"plan", kWall, "--feeders", "auto", "-q", "--json", "wall.json"});
  ASSERT_EQ(made.status, kExitSolved) << show(made);
  const std::string peak_of =
      "python3 -c 'import resource, subprocess, sys; code = subprocess.run(sys.argv[1:]).returncode; "
      "open(\"peak.txt\", \"w\").write(str(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)); "
      "sys.exit(code)' " +
      quote(::fabplan::test_paths::kFabplanExe);
  for (const std::string& command :
       {"plan " + quote(kWall) + " --feeders auto -q --json limited.json",
        std::string("simulate wall.json --json timeline.json"), std::string("export wall.json --krl krl"),
        std::string("instructions wall.json -o manual")}) {
    const Result r = run_shell(dir_, peak_of + " " + command + " --max-memory 50");
    EXPECT_TRUE(r.status == kExitSolved || r.status == kExitPlanInvalid || r.status == kExitLimit) << command << "\n"
                                                                                                   << show(r);
    if (r.status == kExitLimit) {
      EXPECT_NE(r.err.find("memory limit of 50 MiB reached"), std::string::npos) << show(r);
    }
    EXPECT_LE(std::stod(read_file(path("peak.txt"))) / 1024.0, 55.0) << command;
  }
}

}  // namespace
}  // namespace fabplan::e2e
