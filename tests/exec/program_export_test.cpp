// Robot programs safe to load: whatever a cell or plan file names its robots and parts, every
// line of a KRL or URScript program is one the writer makes (checked against a grammar of those
// lines), names are identifiers from a whitelist and comments printable ASCII on one line.

#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "exec/execution.hpp"
#include "exec/program_export.hpp"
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
      "  BAS\\(#INITMOV, 0\\)|  \\$(TOOL|BASE) = " + frame_re() + "|  \\$(VEL|ACC)_AXIS\\[[1-6]\\] = \\d+|" +
      "  \\$(VEL|ACC)\\.CP = " + kNum + "|  PTP X(HOME|A\\d+|P\\d+)|  LIN X[CU]\\d+|  FP_DONE = \\d+|" +
      "  WHILE FP_COUNT\\(FP_PARTNER\\d+\\) < \\d+|    WAIT SEC 0\\.012|  ENDWHILE|  WAIT SEC " + kNum + "|" +
      "  WSG_(GRASP|RELEASE) = (TRUE|FALSE)|" +
      "DEFFCT INT FP_COUNT\\(GRAY_IN:IN\\)|  INT GRAY_IN, G, N|  G = GRAY_IN|  N = G|  WHILE G > 0|" +
      "    G = G / 2|    N = B_EXOR\\(N, G\\)|  RETURN N|ENDFCT|" +
      "  SIGNAL WSG_GRASP \\$OUT\\[1\\]|  SIGNAL WSG_RELEASE \\$OUT\\[2\\]|" +
      "  SIGNAL FP_DONE \\$OUT\\[17\\] TO \\$OUT\\[32\\]|  SIGNAL FP_PARTNER\\d+ \\$IN\\[\\d+\\] TO \\$IN\\[\\d+\\]|" +
      "  DECL E6AXIS X(HOME|A\\d+|P\\d+)=" + e6axis_re() + "|  DECL POS X[CU]\\d+=" + frame_re() + "|  |)");
  return re;
}

// The code of every line the URScript writer makes.
const std::regex& urscript_code_grammar() {
  static const std::regex re(
      "(def " + kName + "\\(\\):|" + kName + "\\(\\)|end|  end|  set_tcp\\(p\\[" + six_re() + "\\]\\)|" +
      "  movej\\(\\[" + six_re() + "\\], a=" + kNum + ", v=" + kNum + "\\)|" + "  movel\\(p\\[" + six_re() +
      "\\], a=" + kNum + ", v=" + kNum + "\\)|" + "  set_digital_out\\([01], (True|False)\\)|  sleep\\(" + kNum +
      "\\)|" + "  while fp_partner_count\\(\\) < \\d+:|    sync\\(\\)|" +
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

}  // namespace
}  // namespace fabplan::exec
