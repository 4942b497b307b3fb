// Robot programs safe to load: whatever a cell or plan file names its robots and parts, every
// line of a KRL or URScript program is one the writer makes (checked against a grammar of those
// lines), names are identifiers from a whitelist and comments printable ASCII on one line.

#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "fabplan/exec/execution.hpp"
#include "fabplan/exec/program_export.hpp"
#include "fabplan/exec/program_payload.hpp"
#include "job_fixtures.hpp"

namespace fabplan::exec {
namespace {

using cell::CellDescription;
using cell::default_cell_description;
using cell::parse_cell;
using fixtures::append_pair;

const std::vector<std::string>& hostile_names() {
  static const std::vector<std::string> names{
      "left\nHALT",
      "left\r$OUT[1]=TRUE",
      "a;b\n$OUT[1]=TRUE\n",
      "$OUT[1]=TRUE",
      "x\n  socket_open(\"10.0.0.1\", 30002)\n",
      std::string("r\xc3\xb6") + "bot \xe2\x80\xa8 \xf0\x9f\xa4\x96",  // UTF-8, a line separator, an emoji
      std::string(300, 'a'),
      "",
      "END",
      "def",
      "XA1",
      "movej",
      std::string("nul\0byte", 8),
      "tab\there",
  };
  return names;
}

// A number as the writer prints it.
const std::string kNum = R"(-?\d+(\.\d+)?)";
const std::string kName = "[A-Za-z][A-Za-z0-9_]{0,23}";

std::string frame_re() {
  return "\\{X " + kNum + ", Y " + kNum + ", Z " + kNum + ", A " + kNum + ", B " + kNum + ", C " + kNum + "\\}";
}
std::string e6axis_re() {
  std::string s = "\\{";
  for (int k = 1; k <= 6; ++k) s += "A" + std::to_string(k) + " " + kNum + ", ";
  return s + "E1 0\\.0, E2 0\\.0, E3 0\\.0, E4 0\\.0, E5 0\\.0, E6 0\\.0\\}";
}
std::string six_re() { return kNum + ", " + kNum + ", " + kNum + ", " + kNum + ", " + kNum + ", " + kNum; }

// The code (the part before the comment) of every line the KRL writer makes.
const std::regex& krl_code_grammar() {
  static const std::regex re(
      "(&ACCESS RVP|&REL 1|DEF " + kName + "\\(\\)|END|DEFDAT " + kName + "|ENDDAT|" +
      "  BAS\\(#INITMOV, 0\\)|  \\$TOOL = TOOL_DATA\\[\\d+\\]|  \\$BASE = BASE_DATA\\[\\d+\\]|" + "  \\$LOAD = \\{M " +
      kNum + ", CM " + frame_re() + ", J \\{X 0\\.0, Y 0\\.0, Z 0\\.0\\}\\}|" +
      "  \\$TIMER\\[\\d+\\] = -\\d+|  \\$TIMER_STOP\\[\\d+\\] = (TRUE|FALSE)|" +
      "  WAIT FOR WSG_(HOLDS|OPENED) OR \\$TIMER_FLAG\\[\\d+\\]|  IF NOT WSG_(HOLDS|OPENED) THEN|    HALT|  ENDIF|" +
      "  \\$(VEL|ACC)_AXIS\\[[1-6]\\] = \\d+|" + "  \\$(VEL|ACC)\\.CP = " + kNum +
      "|  PTP X(HOME|A\\d+|P\\d+)|  LIN X[CU]\\d+|  FP_DONE = \\d+|" +
      "  WHILE FP_COUNT\\(FP_PARTNER\\d+\\) < \\d+|    WAIT SEC 0\\.012|  ENDWHILE|  WAIT SEC " + kNum + "|" +
      "  WSG_(GRASP|RELEASE) = (TRUE|FALSE)|" +
      "DEFFCT INT FP_COUNT\\(GRAY_IN:IN\\)|  INT GRAY_IN, G, N|  G = GRAY_IN|  N = G|  WHILE G > 0|" +
      "    G = G / 2|    N = B_EXOR\\(N, G\\)|  RETURN N|ENDFCT|" +
      "  SIGNAL WSG_(GRASP|RELEASE) \\$OUT\\[\\d+\\]|  SIGNAL WSG_(HOLDS|OPENED) \\$IN\\[\\d+\\]|" +
      "  SIGNAL FP_DONE \\$OUT\\[17\\] TO \\$OUT\\[32\\]|  SIGNAL FP_PARTNER\\d+ \\$IN\\[\\d+\\] TO \\$IN\\[\\d+\\]|" +
      "  DECL E6AXIS X(HOME|A\\d+|P\\d+)=" + e6axis_re() + "|  DECL POS X[CU]\\d+=" + frame_re() + "|  |)");
  return re;
}

// The code of every line the URScript writer makes.
const std::regex& urscript_code_grammar() {
  static const std::regex re(
      "(def " + kName + "\\(\\):|" + kName + "\\(\\)|end|  end|  set_tcp\\(p\\[" + six_re() + "\\]\\)|" +
      "  movej\\(\\[" + six_re() + "\\], a=" + kNum + ", v=" + kNum + "\\)|" + "  movel\\(p\\[" + six_re() +
      "\\], a=" + kNum + ", v=" + kNum + "\\)|" + "  set_digital_out\\([0-7], (True|False)\\)|" + "  set_payload\\(" +
      kNum + ", \\[" + kNum + ", " + kNum + ", " + kNum + "\\]\\)|" + "  fp_confirm\\([0-7], " + kNum +
      "\\)|  def fp_confirm\\(input, timeout\\):|    waited = 0|" +
      "    while not get_digital_in\\(input\\) and waited < timeout:|      sleep\\(0\\.01\\)|" +
      "      waited = waited \\+ 0\\.01|    if not get_digital_in\\(input\\):|" +
      "      popup\\(\"the gripper did not confirm its move\", title=\"fabplan\", error=True, blocking=True\\)|" +
      "      halt|" + "  while fp_partner_count\\(\\) < \\d+:|    sync\\(\\)|" +
      "  set_configurable_digital_out\\([0-7], (True|False)\\)|  def fp_partner_count\\(\\):|    n = 0|" +
      "    bit = False|    i = 7|    while i >= 0:|      bit = bit xor get_configurable_digital_in\\(i\\)|" +
      "      n = n \\* 2|      if bit:|        n = n \\+ 1|      end|      i = i - 1|    end|    return n|  |)");
  return re;
}

// Every line: code from the grammar, then at most a comment ("  ; ..." / "  # ...") of printable
// ASCII. `marker` starts a comment; the code of these programs never contains it.
void expect_only_generated_lines(const std::string& text, const std::regex& grammar, char marker,
                                 const std::string& what) {
  ASSERT_FALSE(text.empty()) << what;
  ASSERT_EQ(text.back(), '\n') << what;
  for (const char c : text) {
    ASSERT_TRUE(c == '\n' || (c >= ' ' && c <= '~')) << what << ": byte " << static_cast<int>(c);
  }
  std::istringstream lines(text);
  int n = 0;
  for (std::string line; std::getline(lines, line);) {
    ++n;
    const std::size_t comment = line.find(marker);
    std::string code = line.substr(0, comment);
    if (comment != std::string::npos) {
      // "  ; comment" after the code, or alone on its line
      EXPECT_TRUE(code.ends_with("  ")) << what << " line " << n << ": " << line;
      EXPECT_LE(line.size() - comment, kMaxCommentLength + 2) << what << " line " << n;
      code.resize(code.size() >= 2 ? code.size() - 2 : 0);
    }
    EXPECT_TRUE(std::regex_match(code, grammar)) << what << " line " << n << " is not generated code: " << line;
  }
}

// Two robots sharing two pick-and-place pairs, so that both programs wait for each other.
std::vector<Job> shared_jobs(const std::string& part) {
  std::vector<Job> jobs;
  append_pair(jobs, {-0.1, 0.1, 0.0096}, {-0.05, -0.05, 0.0096});
  append_pair(jobs, {0.1, 0.1, 0.0096}, {0.05, -0.05, 0.0096});
  jobs[2].robot = jobs[3].robot = 1;
  for (Job& j : jobs) j.parts = {part, "7"};
  return jobs;
}

CellDescription two_urs() {
  return parse_cell(R"({"schema": "fabplan.cell/1", "plate": {"xyz": [0, 0, 0]},
      "robots": [{"name": "left", "type": "ur5", "base": {"xyz": [-0.45, 0, 0]}, "gripper": {"name": "g1"}},
                 {"name": "right", "type": "ur5", "base": {"xyz": [0.45, 0, 0], "rpy_deg": [0, 0, 180]},
                  "gripper": {"name": "g2"}}]})",
                    "cell.json");
}

const std::string kHostilePlan = "plan\n$OUT[1]=TRUE\r\nHALT.json";

TEST(ProgramNames, AreIdentifiersFromTheWhitelist) {
  const std::regex identifier("[A-Za-z][A-Za-z0-9_]{0,23}");
  for (const std::string& name : hostile_names()) {
    for (const ProgramLanguage language : {ProgramLanguage::kKrl, ProgramLanguage::kUrScript}) {
      const std::string p = program_name(name, language);
      EXPECT_TRUE(std::regex_match(p, identifier)) << "'" << p << "' from '" << name << "'";
    }
  }
  EXPECT_EQ(program_name("robot1", ProgramLanguage::kKrl), "robot1");
  EXPECT_EQ(program_name("a-b", ProgramLanguage::kKrl), "a_b");
  EXPECT_EQ(program_name("a_b", ProgramLanguage::kKrl), "a_b");
  EXPECT_EQ(program_name("", ProgramLanguage::kKrl), "r_");
  EXPECT_EQ(program_name("1st", ProgramLanguage::kKrl), "r_1st");
  EXPECT_EQ(program_name("_x", ProgramLanguage::kUrScript), "r__x");
  EXPECT_EQ(program_name("$OUT[1]=TRUE", ProgramLanguage::kKrl), "r__OUT_1__TRUE");
  EXPECT_EQ(program_name("left\nHALT", ProgramLanguage::kKrl), "left_HALT");
  EXPECT_EQ(program_name(std::string("r\xc3\xb6") + "bot", ProgramLanguage::kKrl), "r__bot");
  EXPECT_EQ(program_name(std::string(300, 'a'), ProgramLanguage::kKrl), std::string(24, 'a'));
  EXPECT_EQ(program_name("r" + std::string(30, 'b'), ProgramLanguage::kKrl).size(), 24u);
  // Keywords and the programs' own names, in any case.
  EXPECT_EQ(program_name("end", ProgramLanguage::kKrl), "r_end");
  EXPECT_EQ(program_name("XA1", ProgramLanguage::kKrl), "r_XA1");
  EXPECT_EQ(program_name("xhome", ProgramLanguage::kKrl), "r_xhome");
  EXPECT_EQ(program_name("FP_DONE", ProgramLanguage::kKrl), "r_FP_DONE");
  EXPECT_EQ(program_name("xray", ProgramLanguage::kKrl), "xray");
  EXPECT_EQ(program_name("def", ProgramLanguage::kUrScript), "r_def");
  EXPECT_EQ(program_name("True", ProgramLanguage::kUrScript), "r_True");
  EXPECT_EQ(program_name("movej", ProgramLanguage::kUrScript), "r_movej");
  EXPECT_EQ(program_name("movej", ProgramLanguage::kKrl), "movej");
}

TEST(ProgramComments, ArePrintableAsciiOnOneLine) {
  EXPECT_EQ(comment_text("a\nb\rc\td"), "a?b?c?d");
  EXPECT_EQ(comment_text("r\xc3\xb6"
                         "bot"),
            "r??bot");
  EXPECT_EQ(comment_text(std::string("a\0b", 3)), "a?b");
  EXPECT_EQ(comment_text("plain; text # too"), "plain; text # too");
  const std::string cut = comment_text(std::string(300, 'c'));
  EXPECT_EQ(cut.size(), kMaxCommentLength);
  EXPECT_TRUE(cut.ends_with("..."));
}

TEST(ProgramNames, TwoRobotsWithOneProgramNameClash) {
  CellDescription cell = default_cell_description(2);
  EXPECT_EQ(program_name_clash(cell, ProgramLanguage::kKrl), std::nullopt);
  cell.robots[0].name = "a-b";
  cell.robots[1].name = "a_b";
  const std::optional<std::string> clash = program_name_clash(cell, ProgramLanguage::kKrl);
  ASSERT_TRUE(clash);
  EXPECT_NE(clash->find("\"a-b\""), std::string::npos) << *clash;
  EXPECT_NE(clash->find("\"a_b\""), std::string::npos) << *clash;
  EXPECT_NE(clash->find("a_b"), std::string::npos) << *clash;
  // KRL and file names on many systems ignore case; the KUKA arms are no UR arms.
  cell.robots[0].name = "Left";
  cell.robots[1].name = "LEFT";
  EXPECT_TRUE(program_name_clash(cell, ProgramLanguage::kKrl));
  EXPECT_FALSE(program_name_clash(cell, ProgramLanguage::kUrScript));
  CellDescription urs = two_urs();
  urs.robots[0].name = "x\n";
  urs.robots[1].name = "x\r";
  EXPECT_TRUE(program_name_clash(urs, ProgramLanguage::kUrScript));
}

TEST(ProgramExportSafety, KrlWithHostileNamesHasOnlyGeneratedLines) {
  for (const std::string& name : hostile_names()) {
    CellDescription cell = default_cell_description(2);
    cell.robots[0].name = name;
    cell.robots[1].name = "partner " + name;
    const auto jobs = shared_jobs(name);
    const Execution e = execute(cell, cell.plate, jobs);
    std::string both;  // the handshake is there: a robot waits for the other
    for (std::size_t r = 0; r < 2; ++r) {
      const RobotProgram p = krl_program(cell, r, cell.plate, jobs, e, kHostilePlan + name);
      EXPECT_EQ(p.name, program_name(cell.robots[r].name, ProgramLanguage::kKrl));
      EXPECT_EQ(p.source.rfind("&ACCESS RVP\n&REL 1\nDEF " + p.name + "()\n", 0), 0u);
      EXPECT_EQ(p.data.rfind("&ACCESS RVP\n&REL 1\nDEFDAT " + p.name + "\n", 0), 0u);
      both += p.source;
      expect_only_generated_lines(p.source, krl_code_grammar(), ';', p.name + ".src");
      expect_only_generated_lines(p.data, krl_code_grammar(), ';', p.name + ".dat");
    }
    EXPECT_NE(both.find("WHILE FP_COUNT(FP_PARTNER1)"), std::string::npos);
  }
}

TEST(ProgramExportSafety, UrScriptWithHostileNamesHasOnlyGeneratedLines) {
  for (const std::string& name : hostile_names()) {
    CellDescription cell = two_urs();
    cell.robots[0].name = name;
    cell.robots[1].name = "partner " + name;
    const auto jobs = shared_jobs(name);
    const Execution e = execute(cell, cell.plate, jobs);
    std::string both;
    for (std::size_t r = 0; r < 2; ++r) {
      const RobotProgram p = urscript_program(cell, r, cell.plate, jobs, e, kHostilePlan + name);
      EXPECT_EQ(p.name, program_name(cell.robots[r].name, ProgramLanguage::kUrScript));
      EXPECT_EQ(p.source.rfind("def " + p.name + "():\n", 0), 0u);
      EXPECT_TRUE(p.source.ends_with("end\n" + p.name + "()\n"));
      both += p.source;
      expect_only_generated_lines(p.source, urscript_code_grammar(), '#', p.name + ".script");
    }
    EXPECT_NE(both.find("while fp_partner_count() < "), std::string::npos);
  }
}

// The grammar is strict enough to catch what the injection would have written.
TEST(ProgramExportSafety, TheGrammarRejectsInjectedLines) {
  for (const std::string line : {"HALT", "$OUT[1]=TRUE", "  $OUT[1]=TRUE", "DEF x()y", "  PTP XHOME HALT"}) {
    EXPECT_FALSE(std::regex_match(line, krl_code_grammar())) << line;
  }
  for (const std::string line : {"  socket_open(\"10.0.0.1\", 30002)", "halt", "  movej([1, 2, 3, 4, 5, 6])x"}) {
    EXPECT_FALSE(std::regex_match(line, urscript_code_grammar())) << line;
  }
}

// A URScript program reads one partner's count: with a UR arm and two others it is refused with
// the reason, never half made.
TEST(ProgramExportSafety, AUrArmWithTwoPartnersIsRefusedWithTheReason) {
  const CellDescription cell = parse_cell(R"({"schema": "fabplan.cell/1",
      "robots": [{"name": "ur", "type": "ur5", "gripper": {"name": "g1"}},
                 {"name": "k1", "gripper": {"name": "g2"}}, {"name": "k2", "gripper": {"name": "g3"}}]})",
                                          "cell.json");
  std::vector<Job> jobs;
  append_pair(jobs, {-0.1, 0.1, 0.0096}, {-0.05, -0.05, 0.0096});
  const Execution e = execute(cell, cell.plate, jobs);
  try {
    (void)urscript_program(cell, 0, cell.plate, jobs, e, "plan.json");
    FAIL() << "a URScript program for a UR arm with two partners";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("keeps in step with one other robot"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("the cell has 2 others"), std::string::npos) << error.what();
  }
  // The KUKA arms' programs are made: they read the UR arm's count like any partner's.
  EXPECT_NO_THROW((void)krl_program(cell, 1, cell.plate, jobs, e, "plan.json"));
}

// The numbers in the lines of `text` that start with `prefix` (after the indent), in order.
std::vector<double> numbers_after(const std::string& text, const std::string& prefix) {
  std::vector<double> out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t at = line.find(prefix);
    if (at != std::string::npos && line.find_first_not_of(' ') == at) {
      out.push_back(std::stod(line.substr(at + prefix.size())));
    }
  }
  return out;
}

std::vector<Job> one_pair() {
  std::vector<Job> jobs;
  append_pair(jobs, {-0.1, 0.1, 0.0096}, {-0.05, -0.05, 0.0096});
  return jobs;
}

// The payload a program declares: the gripper, plus the part from its grasp until it lets go
// (the fixture's part: 31.8 x 31.8 x 19.2 mm at kPartEnvelopeDensity, 8.9 g).
constexpr double kFixturePartKg = kPartEnvelopeDensity * 0.0318 * 0.0318 * 0.0192;

TEST(ProgramGripper, KrlDeclaresThePayloadAndWaitsForTheGrippersConfirmation) {
  const CellDescription cell = default_cell_description(1);
  const auto jobs = one_pair();
  const Execution e = execute(cell, cell.plate, jobs);
  const RobotProgram p = krl_program(cell, 0, cell.plate, jobs, e, "plan.json");
  EXPECT_NE(p.source.find("  $TOOL = TOOL_DATA[1]  ; calibrated to fabplan's TCP"), std::string::npos) << p.source;
  EXPECT_NE(p.source.find("  $BASE = BASE_DATA[1]  ; calibrated to the plate frame"), std::string::npos);
  const std::vector<double> loads = numbers_after(p.source, "$LOAD = {M ");
  ASSERT_EQ(loads.size(), 3u) << p.source;  // the gripper, then with the part, then without
  EXPECT_NEAR(loads[0], 1.2, 1e-9);
  EXPECT_NEAR(loads[1], 1.2 + kFixturePartKg, 1e-3);
  EXPECT_NEAR(loads[2], 1.2, 1e-9);
  // Each jaw move is confirmed on its input within the timeout, or the program halts.
  const std::size_t grasp = p.source.find("  WSG_GRASP = TRUE\n");
  ASSERT_NE(grasp, std::string::npos);
  EXPECT_EQ(p.source.find("  $TIMER[1] = -2000  ; the confirmation's timeout, ms\n  $TIMER_STOP[1] = FALSE\n"
                          "  WAIT FOR WSG_HOLDS OR $TIMER_FLAG[1]\n  $TIMER_STOP[1] = TRUE\n"
                          "  IF NOT WSG_HOLDS THEN\n    HALT",
                          grasp),
            grasp + std::string("  WSG_GRASP = TRUE\n").size());
  EXPECT_NE(p.source.find("  WAIT FOR WSG_OPENED OR $TIMER_FLAG[1]\n"), std::string::npos);
  EXPECT_EQ(p.source.find("WAIT SEC 0.1"), std::string::npos) << "no fixed wait for the jaws";
  EXPECT_NE(p.data.find("  SIGNAL WSG_HOLDS $IN[1]"), std::string::npos);
  EXPECT_NE(p.data.find("  SIGNAL WSG_OPENED $IN[2]"), std::string::npos);
  expect_only_generated_lines(p.source, krl_code_grammar(), ';', "robot1.src");
}

TEST(ProgramGripper, TheCellFileNamesTheControllersNumbers) {
  const CellDescription cell = parse_cell(R"({"schema": "fabplan.cell/1",
      "robots": [{"name": "r", "gripper": {"name": "g", "mass_kg": 0.9},
                  "controller": {"close_output": 5, "open_output": 6, "closed_input": 7, "opened_input": 8,
                                 "confirm_timeout_s": 3.5, "tool_data": 4, "base_data": 2, "timer": 3}}]})",
                                          "cell.json");
  const auto jobs = one_pair();
  const Execution e = execute(cell, cell.plate, jobs);
  const RobotProgram p = krl_program(cell, 0, cell.plate, jobs, e, "plan.json");
  for (const std::string line : {"  SIGNAL WSG_GRASP $OUT[5]", "  SIGNAL WSG_RELEASE $OUT[6]",
                                 "  SIGNAL WSG_HOLDS $IN[7]", "  SIGNAL WSG_OPENED $IN[8]"}) {
    EXPECT_NE(p.data.find(line), std::string::npos) << line;
  }
  for (const std::string line : {"  $TOOL = TOOL_DATA[4]", "  $BASE = BASE_DATA[2]", "  $TIMER[3] = -3500",
                                 "  WAIT FOR WSG_HOLDS OR $TIMER_FLAG[3]", "  $LOAD = {M 0.900,"}) {
    EXPECT_NE(p.source.find(line), std::string::npos) << line;
  }
}

TEST(ProgramGripper, GripperWiresAmongTheHandshakesAreRefused) {
  CellDescription cell = default_cell_description(2);
  cell.robots[0].controller.closed_input = 17;  // the first partner's count starts at $IN[17]
  const auto jobs = shared_jobs("p");
  const Execution e = execute(cell, cell.plate, jobs);
  try {
    (void)krl_program(cell, 0, cell.plate, jobs, e, "plan.json");
    FAIL() << "a gripper input among the partner's count";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(
        std::string(error.what()).find("controller.closed_input lies among the wires that keep the robots in step"),
        std::string::npos)
        << error.what();
  }
  EXPECT_NO_THROW((void)krl_program(cell, 1, cell.plate, jobs, e, "plan.json"));
}

TEST(ProgramGripper, UrScriptSetsThePayloadAndConfirmsTheJaws) {
  const CellDescription cell = parse_cell(R"({"schema": "fabplan.cell/1", "plate": {"xyz": [0.45, 0, 0]},
      "robots": [{"name": "ur", "type": "ur5", "gripper": {"name": "g"},
                  "controller": {"closed_input": 4, "opened_input": 5, "confirm_timeout_s": 1.5}}]})",
                                          "cell.json");
  std::vector<Job> jobs;
  append_pair(jobs, {-0.1, 0.1, 0.0096}, {-0.05, -0.05, 0.0096});
  const Execution e = execute(cell, cell.plate, jobs);
  const RobotProgram p = urscript_program(cell, 0, cell.plate, jobs, e, "plan.json");
  const std::vector<double> loads = numbers_after(p.source, "set_payload(");
  ASSERT_EQ(loads.size(), 3u) << p.source;
  EXPECT_NEAR(loads[0], 1.2, 1e-9);
  EXPECT_NEAR(loads[1], 1.2 + kFixturePartKg, 1e-3);
  EXPECT_NEAR(loads[2], 1.2, 1e-9);
  EXPECT_NE(p.source.find("  set_digital_out(0, True)\n  fp_confirm(4, 1.5000)"), std::string::npos) << p.source;
  EXPECT_NE(p.source.find("  set_digital_out(1, True)\n  fp_confirm(5, 1.5000)"), std::string::npos);
  EXPECT_EQ(p.source.find("sleep(0.1"), std::string::npos) << "no fixed wait for the jaws";
  expect_only_generated_lines(p.source, urscript_code_grammar(), '#', "ur.script");
}

TEST(ProgramGripper, BadControllerNumbersAreRefusedWithTheKey) {
  const auto refused = [](const std::string& robot, const std::string& reason) {
    try {
      (void)parse_cell(R"({"schema": "fabplan.cell/1", "robots": [)" + robot + "]}", "cell.json");
      ADD_FAILURE() << robot;
    } catch (const std::exception& error) {
      EXPECT_NE(std::string(error.what()).find(reason), std::string::npos) << error.what();
    }
  };
  refused(R"({"name": "u", "type": "ur5", "gripper": {"name": "g"}, "controller": {"tool_data": 2}})",
          "robots[0].controller.tool_data: is a KUKA controller's entry; this robot is a UR arm");
  refused(R"({"name": "u", "type": "ur5", "gripper": {"name": "g"}, "controller": {"close_output": 8}})",
          "robots[0].controller.close_output: must be at most 7");
  refused(R"({"name": "k", "gripper": {"name": "g"}, "controller": {"close_output": 2}})",
          "robots[0].controller.open_output: must differ from close_output");
  refused(R"({"name": "k", "gripper": {"name": "g"}, "controller": {"closed_input": 0}})",
          "robots[0].controller.closed_input: must be a whole number of at least 1");
  refused(R"({"name": "k", "gripper": {"name": "g"}, "controller": {"tool_data": 17}})",
          "robots[0].controller.tool_data: must be at most 16");
  refused(R"({"name": "k", "gripper": {"name": "g"}, "controller": {"wires": 1}})",
          "robots[0].controller: unknown key \"wires\"");
  refused(R"({"name": "k", "gripper": {"name": "g", "mass_kg": 0}})", "robots[0].gripper.mass_kg: must be a number");
}

}  // namespace
}  // namespace fabplan::exec
