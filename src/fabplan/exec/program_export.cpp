#include "fabplan/exec/program_export.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <iomanip>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

#include "fabplan/exec/program_payload.hpp"
#include "fabplan/exec/schedule_handshake.hpp"

namespace fabplan::exec {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

bool ascii_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool ascii_word_character(char c) { return ascii_letter(c) || (c >= '0' && c <= '9') || c == '_'; }

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// KRL (KSS 8) keywords, data types and the names its programs here declare themselves.
const std::set<std::string, std::less<>>& krl_reserved() {
  static const std::set<std::string, std::less<>> names{
      "AND", "ANIN", "ANOUT", "AXIS", "B_AND", "B_EXOR", "B_NOT", "B_OR", "BAS", "BOOL", "BRAKE", "CASE", "CHAR",
      "CIRC", "CIRC_REL", "CONST", "CONTINUE", "DECL", "DEF", "DEFAULT", "DEFDAT", "DEFFCT", "DELAY", "DO", "E6AXIS",
      "E6POS", "ELSE", "END", "ENDDAT", "ENDFCT", "ENDFOR", "ENDIF", "ENDLOOP", "ENDSPLINE", "ENDSWITCH", "ENDWHILE",
      "ENUM", "EXIT", "EXOR", "EXT", "EXTFCT", "FALSE", "FOR", "FRAME", "GLOBAL", "GOTO", "HALT", "IF", "IMPORT", "INT",
      "INTERRUPT", "IS", "LIN", "LIN_REL", "LOOP", "MAXIMUM", "MINIMUM", "NOT", "OR", "POS", "PRIO", "PTP", "PTP_REL",
      "PUBLIC", "REAL", "REPEAT", "RESUME", "RETURN", "SCIRC", "SEC", "SIGNAL", "SLIN", "SPLINE", "SPTP", "STRUC",
      "SWITCH", "THEN", "TO", "TRIGGER", "TRUE", "UNTIL", "WAIT", "WHEN", "WHILE",
      // the programs' own names (besides XA1.., FP_*, WSG_*: reserved by pattern)
      "XHOME", "GRAY_IN", "G", "N", "TOOL_DATA", "BASE_DATA"};
  return names;
}

// URScript keywords and the functions and variables its programs here use, upper case.
const std::set<std::string, std::less<>>& urscript_reserved() {
  static const std::set<std::string, std::less<>> names{
      "AND", "BREAK", "CONTINUE", "DEF", "ELIF", "ELSE", "END", "FALSE", "FOR", "GLOBAL", "HALT", "IF", "JOIN", "KILL",
      "LOCAL", "NONE", "NOT", "OR", "RETURN", "RUN", "SEC", "THREAD", "TRUE", "WHILE", "XOR",
      // what the programs call and declare
      "MOVEJ", "MOVEL", "SET_TCP", "SET_DIGITAL_OUT", "SET_CONFIGURABLE_DIGITAL_OUT", "GET_CONFIGURABLE_DIGITAL_IN",
      "SLEEP", "SYNC", "FP_PARTNER_COUNT", "N", "BIT", "I", "SET_PAYLOAD", "GET_DIGITAL_IN", "POPUP", "FP_CONFIRM",
      "WAITED"};
  return names;
}

// XA1, XC2, XU3, XP4: the taught poses of the KRL programs.
bool krl_pose_name(std::string_view upper_name) {
  return upper_name.size() > 2 && upper_name[0] == 'X' &&
         std::string_view("ACUP").find(upper_name[1]) != std::string_view::npos &&
         std::all_of(upper_name.begin() + 2, upper_name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool reserved(std::string_view name, ProgramLanguage language) {
  const std::string u = upper(name);
  if (language == ProgramLanguage::kUrScript) return urscript_reserved().contains(u);
  return krl_reserved().contains(u) || krl_pose_name(u) || u.starts_with("FP_") || u.starts_with("WSG_");
}

// Where a step that makes room for the other robots leaves its robot (not home) ...
std::string park_place(const Waypoints& w) {
  return w.parked_at == Waypoints::ParkedAt::kAboveNextPick ? "above the next pick" : "aside";
}

// ... and why (a pick that parks waits there with its parts until their place can go in).
std::string park_note(const Waypoints& w, bool pick) {
  return park_place(w) + (pick ? ", holding the part(s) until their place" : ", out of the other robots' way");
}

// The comment on a move home that makes room for the other robots.
std::string home_note(bool pick) {
  return pick ? "wait at home holding the part(s) until their place" : "leave the plate to the other robots";
}

std::string e6axis(const robot::Joints& q) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(4) << "{A1 " << q[0] * kDeg << ", A2 " << q[1] * kDeg << ", A3 " << q[2] * kDeg
    << ", A4 " << q[3] * kDeg << ", A5 " << q[4] * kDeg << ", A6 " << q[5] * kDeg
    << ", E1 0.0, E2 0.0, E3 0.0, E4 0.0, E5 0.0, E6 0.0}";
  return s.str();
}

std::string frame(const Eigen::Isometry3d& t) {
  Eigen::Vector3d p = t.translation() * 1000.0;
  for (double& v : p) v = std::abs(v) < 5e-7 ? 0.0 : v;
  const Eigen::Vector3d abc = kuka_abc_deg(t.linear());
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << "{X " << p.x() << ", Y " << p.y() << ", Z " << p.z() << ", A " << abc.x()
    << ", B " << abc.y() << ", C " << abc.z() << "}";
  return s.str();
}

std::string ur_pose(const Eigen::Isometry3d& t) {
  const Eigen::AngleAxisd aa(t.linear());
  const Eigen::Vector3d r = aa.axis() * aa.angle();
  std::ostringstream s;
  s << std::fixed << std::setprecision(6) << "p[" << t.translation().x() << ", " << t.translation().y() << ", "
    << t.translation().z() << ", " << r.x() << ", " << r.y() << ", " << r.z() << "]";
  return s.str();
}

std::string ur_joints(const robot::Joints& q) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(6) << "[" << q[0] << ", " << q[1] << ", " << q[2] << ", " << q[3] << ", " << q[4]
    << ", " << q[5] << "]";
  return s.str();
}

// Where the schedule has the step start: other robots' programs must be kept in step with it.
std::string schedule_note(const Execution& execution, std::size_t k) {
  if (execution.tracks.size() < 2) return "";
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << ", at " << execution.parallel[k].start << " s in the schedule";
  return s.str();
}

// Handshake I/O (schedule_handshake.hpp). KRL: the count on a 16-bit output group, each
// partner's on a 16-bit input group. UR: the count on configurable outputs 0-7, the one
// partner's on configurable inputs 0-7.
constexpr int kKrlCountFirstOutput = 17;
constexpr int kKrlCountBits = 16;
constexpr int kKrlPartnerFirstInput = 17;
constexpr int kUrCountBits = 8;

// The handshake counts a robot's steps on `bits` outputs: all of them must fit.
void require_countable(const cell::RobotSpec& spec, std::size_t steps, int bits) {
  if (steps >= (std::size_t{1} << bits)) {
    throw std::invalid_argument("robot " + shown_name(spec.name) + " has more steps than its " + std::to_string(bits) +
                                "-bit step count can show");
  }
}

// A partner's program name (in its own language: that is the name its programmer sees).
std::string partner_name(const cell::CellDescription& cell, std::size_t o) {
  const cell::RobotSpec& partner = cell.robots[o];
  return program_name(partner.name, partner.model.opw ? ProgramLanguage::kKrl : ProgramLanguage::kUrScript);
}

// The partners of robot r in index order: slot s of r's partner inputs holds robot partners[s].
std::vector<std::size_t> partners_of(const cell::CellDescription& cell, std::size_t r) {
  std::vector<std::size_t> out;
  for (std::size_t o = 0; o < cell.robots.size(); ++o) {
    if (o != r) out.push_back(o);
  }
  return out;
}

std::size_t slot_of(const std::vector<std::size_t>& partners, std::size_t o) {
  return static_cast<std::size_t>(std::find(partners.begin(), partners.end(), o) - partners.begin());
}

// What the program is: the plan, the robot, its model and gripper.
std::string program_about(const cell::CellDescription& cell, std::size_t robot, const std::string& plan_file) {
  const cell::RobotSpec& spec = cell.robots[robot];
  return plan_file + " on " + spec.name + " (" + spec.model.type + " with " + cell.grippers[robot].type +
         "), generated by fabplan export";
}

std::string step_comment(const Job& job) {
  std::string parts;
  for (const std::string& p : job.parts) parts += (parts.empty() ? "" : " ") + p;
  return "step " + std::to_string(job.index) + ": " + std::string(action_name(job.action)) + " part(s) " + parts;
}

}  // namespace

std::string program_name(std::string_view robot_name, ProgramLanguage language) {
  std::string out;
  for (const char c : robot_name.substr(0, kMaxProgramNameLength)) out += ascii_word_character(c) ? c : '_';
  if (out.empty() || !ascii_letter(out[0]) || reserved(out, language)) out = "r_" + out;
  return out.substr(0, kMaxProgramNameLength);
}

std::string comment_text(std::string_view text) {
  std::string out;
  for (const char c : text) out += c >= ' ' && c <= '~' ? c : '?';
  if (out.size() > kMaxCommentLength) out = out.substr(0, kMaxCommentLength - 3) + "...";
  return out;
}

std::string shown_name(std::string_view robot_name) { return "\"" + comment_text(robot_name) + "\""; }

std::optional<std::string> program_name_clash(const cell::CellDescription& cell, ProgramLanguage language) {
  const bool krl = language == ProgramLanguage::kKrl;
  std::map<std::string, std::size_t> first_with;  // upper-case program name -> robot
  for (std::size_t r = 0; r < cell.robots.size(); ++r) {
    const cell::RobotSpec& robot = cell.robots[r];
    if (robot.model.opw.has_value() != krl) continue;
    const std::string name = program_name(robot.name, language);
    const auto [at, fresh] = first_with.emplace(upper(name), r);
    if (fresh) continue;
    return "robots " + shown_name(cell.robots[at->second].name) + " and " + shown_name(robot.name) + " both get the " +
           (krl ? "KRL" : "URScript") + " program name " + name +
           " (letters, digits and '_' are kept, case is ignored, other characters become '_', at most " +
           std::to_string(kMaxProgramNameLength) + " are kept): give them names that differ there";
  }
  return std::nullopt;
}

Eigen::Vector3d kuka_abc_deg(const Eigen::Matrix3d& r) {
  const double b = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  const double a = std::atan2(r(1, 0), r(0, 0));
  const double c = std::atan2(r(2, 1), r(2, 2));
  Eigen::Vector3d abc = Eigen::Vector3d(a, b, c) * kDeg;
  for (double& v : abc) v = std::abs(v) < 5e-10 ? 0.0 : v;  // no "-0.000" in the programs
  return abc;
}

namespace {

// With several robots the KRL programs count their steps on $OUT[17..32] and read their partners'
// counts from $IN[17] on: the gripper's wires must lie elsewhere.
void require_gripper_io_apart(const cell::RobotSpec& spec, std::size_t partners) {
  const cell::ControllerSpec& io = spec.controller;
  const auto in_range = [](int n, int first, int count) { return n >= first && n < first + count; };
  const int inputs = static_cast<int>(partners) * kKrlCountBits;
  const char* clash = nullptr;
  if (in_range(io.close_output, kKrlCountFirstOutput, kKrlCountBits)) clash = "close_output";
  if (in_range(io.open_output, kKrlCountFirstOutput, kKrlCountBits)) clash = "open_output";
  if (in_range(io.closed_input, kKrlPartnerFirstInput, inputs)) clash = "closed_input";
  if (in_range(io.opened_input, kKrlPartnerFirstInput, inputs)) clash = "opened_input";
  if (!clash) return;
  throw std::invalid_argument(
      "robot " + shown_name(spec.name) + ": controller." + clash +
      " lies among the wires that keep the robots in step ($OUT[" + std::to_string(kKrlCountFirstOutput) + ".." +
      std::to_string(kKrlCountFirstOutput + kKrlCountBits - 1) + "], $IN[" + std::to_string(kKrlPartnerFirstInput) +
      ".." + std::to_string(kKrlPartnerFirstInput + inputs - 1) + "]): give it another number");
}

// One robot's KRL program as it is written: the source (.src) and its taught poses (.dat).
class KrlWriter {
 public:
  KrlWriter(const cell::CellDescription& cell, std::size_t robot, const Execution& execution)
      : cell_(cell),
        robot_(robot),
        spec_(cell.robots[robot]),
        execution_(execution),
        handshake_(cell.robots.size() > 1),
        partners_(partners_of(cell, robot)),
        io_(cell.robots[robot].controller) {}

  void header(const std::string& name, const Eigen::Isometry3d& base_from_plate, const std::string& plan_file) {
    data_header(name, plan_file);
    src_ << "&ACCESS RVP\n&REL 1\nDEF " << name << "()\n"
         << "  ; " << comment_text(program_about(cell_, robot_, plan_file)) << "\n"
         << "  BAS(#INITMOV, 0)\n"
         << "  $TOOL = TOOL_DATA[" << io_.tool_data << "]  ; calibrated to fabplan's TCP between the jaws, in the "
         << "flange frame: " << frame(cell_.grippers[robot_].tcp()) << "\n"
         << "  $BASE = BASE_DATA[" << io_.base_data
         << "]  ; calibrated to the plate frame in $ROBROOT: " << frame(base_from_plate) << "\n"
         << "  $LOAD = " << load(payload_of(cell_.grippers[robot_], {})) << "  ; the gripper\n";
    for (int k = 1; k <= 6; ++k) {
      src_ << "  $VEL_AXIS[" << k << "] = " << std::lround(spec_.speed * 100) << "\n  $ACC_AXIS[" << k
           << "] = " << std::lround(spec_.acceleration * 100) << "\n";
    }
    src_ << std::fixed << std::setprecision(3) << "  $VEL.CP = " << cell_.motion.lin_speed << "  ; m/s\n"
         << "  $ACC.CP = " << cell_.motion.lin_acceleration << "  ; m/s^2\n"
         << "  PTP XHOME\n";
    if (handshake_) src_ << "  FP_DONE = 0\n";
  }

  // Step s of the robot's steps, job k: its waits for the partners, its moves, its count.
  void step(std::size_t s, const Job& job, std::size_t k, const std::vector<PartnerWait>& waits) {
    const Waypoints& w = execution_.waypoints[k];
    src_ << "  ; " << comment_text(step_comment(job) + schedule_note(execution_, k)) << "\n";
    for (const PartnerWait& wait : waits) {
      // Reading the inputs stops the advance run: the robot waits where the last step left it.
      src_ << "  WHILE FP_COUNT(FP_PARTNER" << slot_of(partners_, wait.partner) + 1 << ") < " << wait.finished
           << "  ; until " << partner_name(cell_, wait.partner) << " has finished " << wait.finished << " step(s)\n"
           << "    WAIT SEC 0.012\n"
           << "  ENDWHILE\n";
    }
    if (!w.reached) {
      src_ << "  ; not reachable in the simulation: skipped\n";
    } else {
      moves(job, w);
    }
    if (!handshake_) return;
    src_ << "  WAIT SEC 0  ; advance run stop: the moves above are done\n"
         << "  FP_DONE = " << gray_code(static_cast<unsigned>(s + 1)) << "  ; " << s + 1 << " step(s) finished\n";
  }

  RobotProgram finish(const std::string& name) {
    src_ << "  PTP XHOME\nEND\n";
    if (handshake_) gray_count_function();
    dat_ << "ENDDAT\n";
    return RobotProgram{name, src_.str(), dat_.str()};
  }

 private:
  void data_header(const std::string& name, const std::string& plan_file) {
    dat_ << "&ACCESS RVP\n&REL 1\nDEFDAT " << name << "\n"
         << "  ; "
         << comment_text("taught poses of " + plan_file +
                         " (fabplan simulate), joint values in degrees, poses in BASE (mm, deg)")
         << "\n"
         << "  SIGNAL WSG_GRASP $OUT[" << io_.close_output << "]  ; WSG 50: close on the part\n"
         << "  SIGNAL WSG_RELEASE $OUT[" << io_.open_output << "]  ; WSG 50: open\n"
         << "  SIGNAL WSG_HOLDS $IN[" << io_.closed_input << "]  ; WSG 50: it holds a part\n"
         << "  SIGNAL WSG_OPENED $IN[" << io_.opened_input << "]  ; WSG 50: it is open\n";
    if (handshake_) {
      dat_ << "  ; in step with the other robots: wire this FP_DONE to their inputs, their FP_DONE to these\n"
           << "  SIGNAL FP_DONE $OUT[" << kKrlCountFirstOutput << "] TO $OUT["
           << kKrlCountFirstOutput + kKrlCountBits - 1 << "]  ; steps finished, Gray code\n";
      for (std::size_t slot = 0; slot < partners_.size(); ++slot) {
        const int first = kKrlPartnerFirstInput + static_cast<int>(slot) * kKrlCountBits;
        dat_ << "  SIGNAL FP_PARTNER" << slot + 1 << " $IN[" << first << "] TO $IN[" << first + kKrlCountBits - 1
             << "]  ; FP_DONE of " << partner_name(cell_, partners_[slot]) << "\n";
      }
    }
    dat_ << "  DECL E6AXIS XHOME=" << e6axis(spec_.home) << "\n";
  }

  // Above the contact, down, the jaws, up, and out of the others' way where the schedule says.
  void moves(const Job& job, const Waypoints& w) {
    ++taught_;
    const int n = taught_;
    dat_ << "  DECL E6AXIS XA" << n << "=" << e6axis(w.above_q) << "  ; " << comment_text(step_comment(job) + ", above")
         << "\n"
         << "  DECL POS XC" << n << "=" << frame(w.contact) << "  ; contact\n"
         << "  DECL POS XU" << n << "=" << frame(w.above) << "  ; above, straight up\n";
    const bool pick = job.action == StepAction::kPick;
    src_ << "  PTP XA" << n << "\n"
         << "  LIN XC" << n << "\n"
         << "  WAIT SEC 0  ; advance run stop: the jaws move only at the contact pose\n"
         << "  " << (pick ? "WSG_RELEASE = FALSE\n  WSG_GRASP = TRUE" : "WSG_GRASP = FALSE\n  WSG_RELEASE = TRUE")
         << "\n";
    confirm(pick ? "WSG_HOLDS" : "WSG_OPENED", w.jaw_seconds,
            pick ? "the WSG 50 did not confirm it holds the part" : "the WSG 50 did not confirm it let go");
    src_ << "  $LOAD = " << load(payload_of(cell_.grippers[robot_], pick ? w.held : std::vector<Box>{})) << "  ; "
         << (pick ? "the gripper and the part(s) it holds" : "the gripper") << "\n"
         << "  LIN XU" << n << "\n";
    if (w.parks && w.parked_at == Waypoints::ParkedAt::kHome) {
      src_ << "  PTP XHOME  ; " << home_note(pick) << "\n";
    } else if (w.parks) {
      dat_ << "  DECL E6AXIS XP" << n << "=" << e6axis(w.park_q) << "  ; " << park_note(w, pick) << "\n";
      src_ << "  PTP XP" << n << "  ; wait " << park_note(w, pick) << "\n";
    }
  }

  // Waits for the gripper's confirmation on `input`, at most the controller's timeout (and no
  // less than the simulated jaw time); halts the program without it.
  void confirm(const char* input, double jaw_seconds, const char* why) {
    const long timeout_ms = std::lround(1000 * std::max(io_.confirm_timeout, jaw_seconds));
    src_ << "  $TIMER[" << io_.timer << "] = -" << timeout_ms << "  ; the confirmation's timeout, ms\n"
         << "  $TIMER_STOP[" << io_.timer << "] = FALSE\n"
         << "  WAIT FOR " << input << " OR $TIMER_FLAG[" << io_.timer << "]\n"
         << "  $TIMER_STOP[" << io_.timer << "] = TRUE\n"
         << "  IF NOT " << input << " THEN\n"
         << "    HALT  ; " << why << "\n"
         << "  ENDIF\n";
  }

  static std::string load(const Payload& p) {
    std::ostringstream s;
    const Eigen::Vector3d c = p.centre * 1000.0;
    s << std::fixed << std::setprecision(3) << "{M " << p.mass << ", CM {X " << c.x() << ", Y " << c.y() << ", Z "
      << c.z() << ", A 0.0, B 0.0, C 0.0}, J {X 0.0, Y 0.0, Z 0.0}}";
    return s.str();
  }

  void gray_count_function() {
    src_ << "\nDEFFCT INT FP_COUNT(GRAY_IN:IN)  ; a partner's step count from its Gray code\n"
         << "  INT GRAY_IN, G, N\n"
         << "  G = GRAY_IN\n"
         << "  N = G\n"
         << "  WHILE G > 0\n"
         << "    G = G / 2\n"
         << "    N = B_EXOR(N, G)\n"
         << "  ENDWHILE\n"
         << "  RETURN N\n"
         << "ENDFCT\n";
  }

  const cell::CellDescription& cell_;
  std::size_t robot_;
  const cell::RobotSpec& spec_;
  const Execution& execution_;
  bool handshake_;
  std::vector<std::size_t> partners_;
  cell::ControllerSpec io_;
  std::ostringstream src_, dat_;
  int taught_ = 0;  // steps with taught poses so far (XA1, XC1, XU1, ...)
};

// One UR robot's URScript program as it is written.
class UrWriter {
 public:
  UrWriter(const cell::CellDescription& cell, std::size_t robot, const Execution& execution)
      : cell_(cell),
        robot_(robot),
        spec_(cell.robots[robot]),
        execution_(execution),
        handshake_(cell.robots.size() > 1),
        io_(cell.robots[robot].controller) {
    for (std::size_t k = 0; k < robot::kJoints; ++k) {
      vmax_ = std::max(vmax_, spec_.model.joints[k].max_velocity * spec_.speed);
      amax_ = std::max(amax_, spec_.model.max_acceleration[k] * spec_.acceleration);
    }
  }

  void header(const std::string& name, const std::string& plan_file, std::size_t steps) {
    s_ << std::fixed << std::setprecision(4) << "def " << name << "():\n"
       << "  # " << comment_text(program_about(cell_, robot_, plan_file)) << "\n"
       << "  # digital out " << io_.close_output << ": WSG 50 close on the part; digital out " << io_.open_output
       << ": open; digital in " << io_.closed_input << ": it holds a part; digital in " << io_.opened_input
       << ": it is open\n"
       << "  set_tcp(" << ur_pose(cell_.grippers[robot_].tcp()) << ")\n"
       << "  " << payload(payload_of(cell_.grippers[robot_], {})) << "  # the gripper\n";
    confirm_function();
    if (handshake_) handshake_header(steps);
    s_ << "  movej(" << ur_joints(spec_.home) << ", a=" << amax_ << ", v=" << vmax_ << ")\n";
  }

  void step(std::size_t step, const Job& job, std::size_t k, const std::vector<PartnerWait>& waits,
            const Eigen::Isometry3d& base_from_plate) {
    const Waypoints& w = execution_.waypoints[k];
    s_ << "  # " << comment_text(step_comment(job) + schedule_note(execution_, k)) << "\n";
    for (const PartnerWait& wait : waits) {
      s_ << "  while fp_partner_count() < " << wait.finished << ":  # until " << partner_name(cell_, wait.partner)
         << " has finished " << wait.finished << " step(s)\n"
         << "    sync()\n"
         << "  end\n";
    }
    if (!w.reached) {
      s_ << "  # not reachable in the simulation: skipped\n";
    } else {
      moves(job, w, base_from_plate);
    }
    if (!handshake_) return;
    // One output changes per count: the bit in which the Gray codes of the old and new count differ.
    const unsigned changed = gray_code(static_cast<unsigned>(step)) ^ gray_code(static_cast<unsigned>(step + 1));
    const int bit = std::countr_zero(changed);
    s_ << "  set_configurable_digital_out(" << bit << ", "
       << ((gray_code(static_cast<unsigned>(step + 1)) >> bit & 1) ? "True" : "False") << ")  # " << step + 1
       << " step(s) finished\n";
  }

  RobotProgram finish(const std::string& name) {
    s_ << "  movej(" << ur_joints(spec_.home) << ", a=" << amax_ << ", v=" << vmax_ << ")\nend\n" << name << "()\n";
    return RobotProgram{name, s_.str(), ""};
  }

 private:
  // Waits up to `timeout` seconds for the gripper's confirmation on a digital input; halts without it.
  void confirm_function() {
    s_ << "  def fp_confirm(input, timeout):\n"
       << "    waited = 0\n"
       << "    while not get_digital_in(input) and waited < timeout:\n"
       << "      sleep(0.01)\n"
       << "      waited = waited + 0.01\n"
       << "    end\n"
       << "    if not get_digital_in(input):\n"
       << "      popup(\"the gripper did not confirm its move\", title=\"fabplan\", error=True, blocking=True)\n"
       << "      halt\n"
       << "    end\n"
       << "  end\n";
  }

  static std::string payload(const Payload& p) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(4) << "set_payload(" << p.mass << ", [" << p.centre.x() << ", " << p.centre.y()
      << ", " << p.centre.z() << "])";
    return s.str();
  }

  void handshake_header(std::size_t steps) {
    if (cell_.robots.size() > 2) {
      throw std::invalid_argument(
          "robot " + shown_name(spec_.name) +
          ": a URScript program keeps in step with one other robot (its configurable inputs 0-7 read that "
          "robot's step count), and the cell has " +
          std::to_string(cell_.robots.size() - 1) +
          " others: a UR arm's program can be exported from a plan for a cell of at most two robots");
    }
    require_countable(spec_, steps, kUrCountBits);
    const std::string partner = partner_name(cell_, partners_of(cell_, robot_).front());
    s_ << "  # in step with " << partner << ": configurable digital outputs 0-" << kUrCountBits - 1
       << " count the steps finished (Gray code), wired to its configurable inputs 0-" << kUrCountBits - 1
       << ", and the other way round\n"
       << "  def fp_partner_count():\n"
       << "    n = 0\n"
       << "    bit = False\n"
       << "    i = " << kUrCountBits - 1 << "\n"
       << "    while i >= 0:\n"
       << "      bit = bit xor get_configurable_digital_in(i)\n"
       << "      n = n * 2\n"
       << "      if bit:\n"
       << "        n = n + 1\n"
       << "      end\n"
       << "      i = i - 1\n"
       << "    end\n"
       << "    return n\n"
       << "  end\n";
    for (int b = 0; b < kUrCountBits; ++b) s_ << "  set_configurable_digital_out(" << b << ", False)\n";
  }

  void moves(const Job& job, const Waypoints& w, const Eigen::Isometry3d& base_from_plate) {
    const bool pick = job.action == StepAction::kPick;
    s_ << "  movej(" << ur_joints(w.above_q) << ", a=" << amax_ << ", v=" << vmax_ << ")\n"
       << "  movel(" << ur_pose(base_from_plate * w.contact) << ", a=" << cell_.motion.lin_acceleration
       << ", v=" << cell_.motion.lin_speed << ")\n"
       << "  set_digital_out(" << (pick ? io_.open_output : io_.close_output) << ", False)\n"
       << "  set_digital_out(" << (pick ? io_.close_output : io_.open_output) << ", True)\n"
       << "  fp_confirm(" << (pick ? io_.closed_input : io_.opened_input) << ", "
       << std::max(io_.confirm_timeout, w.jaw_seconds) << ")  # "
       << (pick ? "the WSG 50 holds the part" : "the WSG 50 let go") << "\n"
       << "  " << payload(payload_of(cell_.grippers[robot_], pick ? w.held : std::vector<Box>{})) << "  # "
       << (pick ? "the gripper and the part(s) it holds" : "the gripper") << "\n"
       << "  movel(" << ur_pose(base_from_plate * w.above) << ", a=" << cell_.motion.lin_acceleration
       << ", v=" << cell_.motion.lin_speed << ")\n";
    if (w.parks) {
      s_ << "  movej(" << ur_joints(w.park_q) << ", a=" << amax_ << ", v=" << vmax_ << ")  # "
         << (w.parked_at == Waypoints::ParkedAt::kHome ? home_note(pick) : "wait " + park_note(w, pick)) << "\n";
    }
  }

  const cell::CellDescription& cell_;
  std::size_t robot_;
  const cell::RobotSpec& spec_;
  const Execution& execution_;
  bool handshake_;
  cell::ControllerSpec io_;
  double vmax_ = 0, amax_ = 0;
  std::ostringstream s_;
};

}  // namespace

RobotProgram krl_program(const cell::CellDescription& cell, std::size_t robot, const Eigen::Isometry3d& cell_from_plate,
                         const std::vector<Job>& jobs, const Execution& execution, const std::string& plan_file) {
  const cell::RobotSpec& spec = cell.robots[robot];
  if (!spec.model.opw)
    throw std::invalid_argument("robot " + shown_name(spec.name) + " is a " + spec.model.type + ", not a KUKA arm");
  if (cell.robots.size() > 1) require_gripper_io_apart(spec, cell.robots.size() - 1);
  const std::string name = program_name(spec.name, ProgramLanguage::kKrl);
  KrlWriter krl(cell, robot, execution);
  krl.header(name, spec.base.inverse() * cell_from_plate, plan_file);
  const std::vector<std::size_t> steps = robot_steps(robot, jobs, execution);
  const auto waits = partner_waits(robot, cell.robots.size(), jobs, execution);
  if (cell.robots.size() > 1) require_countable(spec, steps.size(), kKrlCountBits);
  for (std::size_t s = 0; s < steps.size(); ++s) krl.step(s, jobs[steps[s]], steps[s], waits[s]);
  return krl.finish(name);
}

RobotProgram urscript_program(const cell::CellDescription& cell, std::size_t robot,
                              const Eigen::Isometry3d& cell_from_plate, const std::vector<Job>& jobs,
                              const Execution& execution, const std::string& plan_file) {
  const cell::RobotSpec& spec = cell.robots[robot];
  if (spec.model.opw)
    throw std::invalid_argument("robot " + shown_name(spec.name) + " is a " + spec.model.type + ", not a UR arm");
  const std::string name = program_name(spec.name, ProgramLanguage::kUrScript);
  const std::vector<std::size_t> steps = robot_steps(robot, jobs, execution);
  UrWriter ur(cell, robot, execution);
  ur.header(name, plan_file, steps.size());
  const auto waits = partner_waits(robot, cell.robots.size(), jobs, execution);
  const Eigen::Isometry3d base_from_plate = spec.base.inverse() * cell_from_plate;
  for (std::size_t s = 0; s < steps.size(); ++s) ur.step(s, jobs[steps[s]], steps[s], waits[s], base_from_plate);
  return ur.finish(name);
}

}  // namespace fabplan::exec
