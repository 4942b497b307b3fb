// End-to-end tests of issue 18 (items 4 and 5): robot programs that are safe to load whatever
// the cell names its robots, and every file fabplan writes written whole, never through a
// link, a failed write reported (exit 30 with the path and the reason).

#include <sys/stat.h>
#include <unistd.h>

#include <regex>

#include "cli_helpers.hpp"

namespace fabplan::e2e {
namespace {

// Two KUKA arms facing each other across the plate, named `left` and `right` (JSON strings).
std::string two_kukas(const std::string& left, const std::string& right) {
  return R"({"schema": "fabplan.cell/1", "robots": [
      {"name": )" +
         left + R"(, "gripper": {"name": "g1"}},
      {"name": )" +
         right + R"(, "gripper": {"name": "g2"}}]})";
}

// The first words of every line of code the KRL writer makes; what follows ';' is a comment.
const std::regex kKrlCode(
    R"((&ACCESS RVP|&REL 1|DEF \w+\(\)|END|DEFDAT \w+|ENDDAT|BAS\(#INITMOV, 0\)|\$(TOOL|BASE) = (TOOL|BASE)_DATA\[\d+\]|)"
    R"(\$LOAD = \{M [\d.]+, CM \{[-\d., AXYZBC]*\}, J \{X 0\.0, Y 0\.0, Z 0\.0\}\}|\$TIMER\[\d+\] = -\d+|)"
    R"(\$TIMER_STOP\[\d+\] = (TRUE|FALSE)|WAIT FOR WSG_(HOLDS|OPENED) OR \$TIMER_FLAG\[\d+\]|)"
    R"(IF NOT WSG_(HOLDS|OPENED) THEN|HALT|ENDIF|SIGNAL WSG_(HOLDS|OPENED) \$IN\[\d+\]|)"
    R"(\$(VEL|ACC)_AXIS\[\d\] = \d+|\$(VEL|ACC)\.CP = [\d.]+|PTP X\w+|LIN X\w+|FP_DONE = \d+|)"
    R"(WHILE FP_COUNT\(FP_PARTNER\d+\) < \d+|WAIT SEC [\d.]+|ENDWHILE|WSG_(GRASP|RELEASE) = (TRUE|FALSE)|)"
    R"(DEFFCT INT FP_COUNT\(GRAY_IN:IN\)|INT GRAY_IN, G, N|G = GRAY_IN|N = G|WHILE G > 0|G = G / 2|)"
    R"(N = B_EXOR\(N, G\)|RETURN N|ENDFCT|SIGNAL WSG_GRASP \$OUT\[1\]|SIGNAL WSG_RELEASE \$OUT\[2\]|)"
    R"(SIGNAL FP_DONE \$OUT\[17\] TO \$OUT\[32\]|SIGNAL FP_PARTNER\d+ \$IN\[\d+\] TO \$IN\[\d+\]|)"
    R"(DECL (E6AXIS|POS) X\w+=\{[-\d., AEXYZBC]*\}|))");

// The same for URScript; what follows '#' is a comment.
const std::regex kUrCode(
    R"((def \w+\(\):|\w+\(\)|end|set_tcp\(p\[[-\d., ]*\]\)|movej\(\[[-\d., ]*\], a=[\d.]+, v=[\d.]+\)|)"
    R"(movel\(p\[[-\d., ]*\], a=[\d.]+, v=[\d.]+\)|set_digital_out\([0-7], (True|False)\)|sleep\([\d.]+\)|)"
    R"(set_payload\([\d.]+, \[[-\d., ]*\]\)|fp_confirm\([0-7], [\d.]+\)|def fp_confirm\(input, timeout\):|waited = 0|)"
    R"(while not get_digital_in\(input\) and waited < timeout:|waited = waited \+ 0\.01|)"
    R"(if not get_digital_in\(input\):|)"
    R"(popup\("the gripper did not confirm its move", title="fabplan", error=True, blocking=True\)|halt|)"
    R"(while fp_partner_count\(\) < \d+:|sync\(\)|set_configurable_digital_out\([0-7], (True|False)\)|)"
    R"(def fp_partner_count\(\):|n = 0|bit = False|i = 7|while i >= 0:|)"
    R"(bit = bit xor get_configurable_digital_in\(i\)|n = n \* 2|if bit:|n = n \+ 1|i = i - 1|return n|))");

// Every line of `text` is printable ASCII and its code (before `marker`, without the indent) is
// one the writer makes: nothing a name could have slipped in.
void expect_generated_lines(const std::string& text, const std::regex& code, char marker, const std::string& what) {
  ASSERT_FALSE(text.empty()) << what;
  int n = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    ++n;
    for (const char c : line) ASSERT_TRUE(c >= ' ' && c <= '~') << what << " line " << n << ": " << line;
    std::string c = line.substr(0, line.find(marker));
    c.erase(0, c.find_first_not_of(' '));
    c.erase(c.find_last_not_of(' ') + 1);
    EXPECT_TRUE(std::regex_match(c, code)) << what << " line " << n << " is not generated code: " << line;
  }
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

class ExportCli : public CliTest {
 protected:
  // plan.json for the cell in cell.json.
  void plan_for_cell(const std::string& cell) const {
    write_file(dir_ / "cell.json", cell);
    const Result r = fabplan({"plan", "-q", "--cell", "cell.json", "--json", "plan.json"});
    ASSERT_EQ(r.status, kExitSolved) << show(r);
  }
  // plan.json for the built-in cell (one KUKA arm, robot1).
  void plan_builtin() const {
    const Result r = fabplan({"plan", "-q", "--json", "plan.json"});
    ASSERT_EQ(r.status, kExitSolved) << show(r);
  }
};

// A robot name with line breaks stays in the comments and the (whitelisted) program name.
TEST_F(ExportCli, ANewlineInARobotNameAddsNoLineToTheKrlPrograms) {
  plan_for_cell(two_kukas(R"("left\nHALT")", R"("right\r\n$OUT[1]=TRUE\n")"));
  const Result r = fabplan({"export", "plan.json", "--krl", "krl"});
  ASSERT_TRUE(r.status == kExitSolved || r.status == kExitPlanInvalid || r.status == kExitBadInput) << show(r);
  if (r.status == kExitBadInput) return;  // refused with a reason: nothing to load
  const std::vector<fs::path> files = files_in(dir_ / "krl");
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0].filename(), "left_HALT.dat");
  EXPECT_EQ(files[2].filename(), "right___OUT_1__TRUE_.dat");
  for (const fs::path& f : files) expect_generated_lines(read_file(f), kKrlCode, ';', f.filename().string());
}

TEST_F(ExportCli, ANewlineInARobotNameAddsNoLineToTheUrScript) {
  plan_for_cell(R"({"schema": "fabplan.cell/1", "robots": [
      {"name": "ur\n  socket_open(\"10.0.0.1\", 30002)\nhalt", "type": "ur5", "gripper": {"name": "g"}}]})");
  const Result r = fabplan({"export", "plan.json", "--urscript", "ur.script"});
  ASSERT_TRUE(r.status == kExitSolved || r.status == kExitPlanInvalid) << show(r);
  const std::string script = read_file(dir_ / "ur.script");
  EXPECT_EQ(script.rfind("def ur___socket_open__10_0_0():\n", 0), 0u) << script.substr(0, 200);
  expect_generated_lines(script, kUrCode, '#', "ur.script");
}

// The README's URScript command: the UR5 cell of examples/cells, planned and exported as written.
TEST_F(ExportCli, TheUr5CellOfTheExamplesGivesAUrScriptProgram) {
  Result r = fabplan({"plan", "--cell", kCells + "/ur5.json", "--json", "ur.json", "-q"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  r = fabplan({"export", "ur.json", "--urscript", "plan.script"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const std::string script = read_file(dir_ / "plan.script");
  expect_generated_lines(script, kUrCode, '#', "plan.script");
  EXPECT_NE(script.find("  set_payload(1.2000, "), std::string::npos);
  EXPECT_NE(script.find("  set_digital_out(0, True)\n  fp_confirm(0, 2.0000)"), std::string::npos);
}

TEST_F(ExportCli, TwoRobotsWhoseProgramNamesClashAreRefusedByName) {
  plan_for_cell(two_kukas(R"("a-b")", R"("a_b")"));
  const Result r = fabplan({"export", "plan.json", "--krl", "krl"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("\"a-b\""), std::string::npos) << show(r);
  EXPECT_NE(r.err.find("\"a_b\""), std::string::npos) << show(r);
  EXPECT_FALSE(fs::exists(dir_ / "krl")) << "a program was written before the clash was found";
}

TEST_F(ExportCli, AnExistingProgramIsReplacedOnlyWithForce) {
  plan_builtin();
  ASSERT_EQ(fabplan({"export", "plan.json", "--krl", "krl"}).status, kExitSolved);
  write_file(dir_ / "krl" / "robot1.src", "mine\n");
  const Result refused = fabplan({"export", "plan.json", "--krl", "krl"});
  EXPECT_EQ(refused.status, kExitBadInput) << show(refused);
  EXPECT_NE(refused.err.find("robot1.src"), std::string::npos) << show(refused);
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << show(refused);
  EXPECT_EQ(read_file(dir_ / "krl" / "robot1.src"), "mine\n");
  const Result forced = fabplan({"export", "plan.json", "--krl", "krl", "--force"});
  EXPECT_EQ(forced.status, kExitSolved) << show(forced);
  EXPECT_EQ(read_file(dir_ / "krl" / "robot1.src").rfind("&ACCESS RVP\n", 0), 0u);
  EXPECT_EQ(files_in(dir_ / "krl").size(), 2u) << "a temporary file was left behind";
}

TEST_F(ExportCli, AProgramIsNeverWrittenThroughASymbolicLink) {
  plan_builtin();
  fs::create_directories(dir_ / "krl");
  write_file(dir_ / "precious.txt", "precious\n");
  fs::create_symlink(dir_ / "precious.txt", dir_ / "krl" / "robot1.src");
  for (const bool force : {false, true}) {
    std::vector<std::string> args{"export", "plan.json", "--krl", "krl"};
    if (force) args.push_back("--force");
    const Result r = fabplan(args);
    EXPECT_EQ(r.status, kExitBadInput) << show(r);
    EXPECT_NE(r.err.find("symbolic link"), std::string::npos) << show(r);
    EXPECT_EQ(read_file(dir_ / "precious.txt"), "precious\n");
    EXPECT_FALSE(fs::exists(dir_ / "krl" / "robot1.dat")) << "written before the link was refused";
  }
}

// A place that cannot be (a file where the folder should be) is bad input, as view's page.
TEST_F(ExportCli, AFileWhereTheFolderShouldBeIsBadInput) {
  plan_builtin();
  write_file(dir_ / "file", "x");
  const Result krl = fabplan({"export", "plan.json", "--krl", "file/krl"});
  EXPECT_EQ(krl.status, kExitBadInput) << show(krl);
  EXPECT_NE(krl.err.find("file/krl"), std::string::npos) << show(krl);
  EXPECT_NE(krl.err.find("Not a directory"), std::string::npos) << show(krl);
  const Result onto = fabplan({"export", "plan.json", "--krl", "file"});
  EXPECT_EQ(onto.status, kExitBadInput) << show(onto);
  EXPECT_NE(onto.err.find("file: is not a folder"), std::string::npos) << show(onto);
  EXPECT_EQ(read_file(dir_ / "file"), "x");
}

TEST_F(ExportCli, AReadOnlyFolderIsExit30WithTheReason) {
  plan_builtin();
  fs::create_directories(dir_ / "ro");
  fs::permissions(dir_ / "ro", fs::perms(0555));
  if (::access((dir_ / "ro").c_str(), W_OK) == 0) {
    // Root writes into read-only folders, but not into /sys: the system refuses, as it would.
    fs::permissions(dir_ / "ro", fs::perms::owner_all);
    const Result r = fabplan({"export", "plan.json", "--krl", "/sys/fabplan-e2e-krl"});
    EXPECT_EQ(r.status, kExitInternal) << show(r);
    EXPECT_NE(r.err.find("cannot write /sys/fabplan-e2e-krl: "), std::string::npos) << show(r);
    return;
  }
  const Result r = fabplan({"export", "plan.json", "--krl", "ro"});
  fs::permissions(dir_ / "ro", fs::perms::owner_all);
  EXPECT_EQ(r.status, kExitInternal) << show(r);
  EXPECT_NE(r.err.find("cannot write ro/robot1.src: Permission denied"), std::string::npos) << show(r);
  EXPECT_TRUE(files_in(dir_ / "ro").empty());
}

TEST_F(ExportCli, AFullDiskIsNoticed) {
  const Result plan = fabplan({"plan", "-q", "--json", "/dev/full"});
  EXPECT_EQ(plan.status, kExitInternal) << show(plan);
  EXPECT_NE(plan.err.find("cannot write /dev/full: No space left on device"), std::string::npos) << show(plan);
  const Result out =
      run_shell(dir_, "{ " + quote(::fabplan::test_paths::kFabplanExe) + " plan -q --json - >/dev/full; }");
  EXPECT_EQ(out.status, kExitInternal) << show(out);
  EXPECT_NE(out.err.find("cannot write standard output: No space left on device"), std::string::npos) << show(out);
  plan_builtin();
  const Result sim = fabplan({"simulate", "plan.json", "--json", "/dev/full"});
  EXPECT_EQ(sim.status, kExitInternal) << show(sim);
  EXPECT_NE(sim.err.find("No space left on device"), std::string::npos) << show(sim);
  const Result null = fabplan({"simulate", "plan.json", "--json", "/dev/null", "--plan-out", "/dev/null"});
  EXPECT_EQ(null.status, kExitSolved) << show(null);
}

// The plan file a user names is replaced as before, but whole and never through a link.
TEST_F(ExportCli, ThePlanFileIsReplacedButNotThroughALink) {
  write_file(dir_ / "plan.json", "old");
  plan_builtin();
  EXPECT_TRUE(read_file(dir_ / "plan.json").starts_with('{'));
  write_file(dir_ / "precious.txt", "precious\n");
  fs::create_symlink(dir_ / "precious.txt", dir_ / "link.json");
  const Result r = fabplan({"plan", "-q", "--json", "link.json"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("link.json: is a symbolic link"), std::string::npos) << show(r);
  EXPECT_EQ(read_file(dir_ / "precious.txt"), "precious\n");
}

// A UR5 and two KUKA arms: plan accepts the cell; a URScript program reads one partner's count,
// so its export is refused with the reason (and nothing written), the KRL programs are made.
TEST_F(ExportCli, AUr5WithTwoOtherRobotsGetsTheReasonNotAnInternalError) {
  plan_for_cell(R"({"schema": "fabplan.cell/1", "robots": [
      {"name": "ur", "type": "ur5", "gripper": {"name": "g1"}},
      {"name": "k1", "gripper": {"name": "g2"}}, {"name": "k2", "gripper": {"name": "g3"}}]})");
  const Result ur = fabplan({"export", "plan.json", "--urscript", "ur.script", "--krl", "krl"});
  EXPECT_EQ(ur.status, kExitBadInput) << show(ur);
  EXPECT_NE(ur.err.find("keeps in step with one other robot"), std::string::npos) << show(ur);
  EXPECT_NE(ur.err.find("at most two robots"), std::string::npos) << show(ur);
  for (const fs::path& f : files_in(dir_)) EXPECT_NE(f.extension(), ".script") << f;
  EXPECT_FALSE(fs::exists(dir_ / "krl"));
  const Result krl = fabplan({"export", "plan.json", "--krl", "krl"});
  EXPECT_TRUE(krl.status == kExitSolved || krl.status == kExitPlanInvalid) << show(krl);
  EXPECT_EQ(files_in(dir_ / "krl").size(), 4u) << show(krl);
}

}  // namespace
}  // namespace fabplan::e2e
