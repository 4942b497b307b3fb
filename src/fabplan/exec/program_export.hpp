#pragma once
// Robot programs from a simulated plan: one program per robot with its steps
// in schedule order, the taught poses of the simulation (joint values for the
// point-to-point moves, tool poses for the straight ones), the tool and base
// frames, the payload, and the gripper as named digital outputs whose moves
// are confirmed on inputs.
//
//  - KUKA KRL (KSS 8.x): NAME.src (DEF NAME() ... END) and NAME.dat
//    (DEFDAT NAME ... ENDDAT with E6AXIS / POS declarations); $TOOL and $BASE
//    are the controller's TOOL_DATA[n] and BASE_DATA[n] (the cell file's
//    numbers), with the values fabplan assumes in a comment: the TCP in the
//    flange frame, the plate frame P in $ROBROOT; $LOAD is the gripper, and
//    the parts it holds from a grasp until it lets go; PTP to joint poses, LIN
//    to poses in BASE; mm and degrees, A/B/C = Z/Y/X Euler angles.
//  - URScript: def NAME(): ... end with set_tcp, set_payload, movej to joint
//    vectors (rad), movel to poses in the base frame (m, rotation vector),
//    set_digital_out.
//
// Gripper outputs (cell file robots[].controller; KRL $OUT[1] / UR digital out
// 0 closes the WSG 50 on the part, $OUT[2] / out 1 opens it) are confirmed on
// inputs ($IN[1] / in 0: it holds a part, $IN[2] / in 1: it is open) within a
// timeout (2 s, and no less than the simulated jaw time), else the program
// halts. KRL stops the advance run first (WAIT SEC 0), so the jaws move at the
// contact pose, not while moving there.
//
// With several robots the programs keep in step with the schedule over wired
// I/O (schedule_handshake.hpp): KRL counts its finished steps on FP_DONE
// ($OUT[17] to $OUT[32]) and reads partner s's count on FP_PARTNERs ($IN[17 + 16 (s-1)]
// on, partners in cell order); UR counts on configurable outputs 0-7 and reads
// its one partner on configurable inputs 0-7. Counts are Gray-coded.

#include <optional>
#include <string>
#include <string_view>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/exec/schedule_types.hpp"

namespace fabplan::exec {

// What the programs are made of, so that no input can add a line of robot code:
//  - names (programs, partners): program_name, letters, digits and '_' only;
//  - comments: comment_text, printable ASCII on one line;
//  - everything else: numbers and the writer's own fixed words.
enum class ProgramLanguage { kKrl, kUrScript };

// KRL: a name has at most 24 characters; URScript has no such limit, the same one keeps its names short.
inline constexpr std::size_t kMaxProgramNameLength = 24;
inline constexpr std::size_t kMaxCommentLength = 200;

// The program name of a robot: each character that is not an ASCII letter, digit or '_' becomes
// '_' (a UTF-8 letter takes one per byte), at most 24 characters; "r_" in front when it would
// not start with a letter or would be a keyword or a name the programs use themselves
// (KRL: DEF, END, XHOME, XA1, FP_DONE, WSG_GRASP, ...; URScript: def, True, movej, ...).
// Keywords are compared ignoring case (KRL ignores it). The programs' file names derive from it.
[[nodiscard]] std::string program_name(std::string_view robot_name, ProgramLanguage language);

// Text for a one-line comment: printable ASCII kept, every other byte (line breaks, tabs,
// control characters, UTF-8) becomes '?'; longer than kMaxCommentLength, it is cut with "...".
[[nodiscard]] std::string comment_text(std::string_view text);

// Which robots of the language's kind (KUKA arms for KRL, UR arms for URScript) would get the
// same program name, ignoring case (KRL and many file systems ignore it): a reason naming both
// robots, or nothing when every name is its own.
[[nodiscard]] std::optional<std::string> program_name_clash(const cell::CellDescription& cell,
                                                            ProgramLanguage language);

// A robot's name as a message shows it: quoted, in comment_text's characters.
[[nodiscard]] std::string shown_name(std::string_view robot_name);

struct RobotProgram {
  std::string name;    // program name (program_name of the robot's name)
  std::string source;  // .src or .script
  std::string data;    // .dat (KRL only)
};

// Throws std::invalid_argument when the robot is not a KUKA arm (or has more steps than 16 bits count).
[[nodiscard]] RobotProgram krl_program(const cell::CellDescription& cell, std::size_t robot,
                                       const Eigen::Isometry3d& cell_from_plate, const std::vector<Job>& jobs,
                                       const Execution& execution, const std::string& plan_file);
// Throws std::invalid_argument when the robot is not a UR arm, or, with several robots, when
// there are more than two or it has more steps than 8 bits count.
[[nodiscard]] RobotProgram urscript_program(const cell::CellDescription& cell, std::size_t robot,
                                            const Eigen::Isometry3d& cell_from_plate, const std::vector<Job>& jobs,
                                            const Execution& execution, const std::string& plan_file);

// Z-Y-X Euler angles in degrees (KUKA A, B, C) of a rotation.
[[nodiscard]] Eigen::Vector3d kuka_abc_deg(const Eigen::Matrix3d& r);

}  // namespace fabplan::exec
