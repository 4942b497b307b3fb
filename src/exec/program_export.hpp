#pragma once
// Robot programs from a simulated plan: one program per robot with its steps
// in schedule order, the taught poses of the simulation (joint values for the
// point-to-point moves, tool poses for the straight ones), the tool and base
// frames, and the gripper as named digital outputs.
//
//  - KUKA KRL (KSS 8.x): NAME.src (DEF NAME() ... END) and NAME.dat
//    (DEFDAT NAME ... ENDDAT with E6AXIS / POS declarations); $TOOL is the
//    TCP in the flange frame, $BASE the plate frame P in $ROBROOT; PTP to joint
//    poses, LIN to poses in BASE; mm and degrees, A/B/C = Z/Y/X Euler angles.
//  - URScript: def NAME(): ... end with set_tcp, movej to joint vectors (rad),
//    movel to poses in the base frame (m, rotation vector), set_digital_out.
//
// Gripper outputs: 1 (KRL $OUT[1], UR digital out 0) closes the WSG 50 on the
// part, 2 ($OUT[2], UR out 1) opens it; KRL stops the advance run first
// (WAIT SEC 0), so the jaws move at the contact pose, not while moving there.
//
// With several robots the programs keep in step with the schedule over wired
// I/O (schedule_handshake.hpp): KRL counts its finished steps on FP_DONE
// ($OUT[17] to $OUT[32]) and reads partner s's count on FP_PARTNERs ($IN[17 + 16 (s-1)]
// on, partners in cell order); UR counts on configurable outputs 0-7 and reads
// its one partner on configurable inputs 0-7. Counts are Gray-coded.

#include <string>

#include "cell/cell_file.hpp"
#include "exec/schedule_types.hpp"

namespace fabplan::exec {

struct RobotProgram {
  std::string name;    // program name (the robot's name, made a valid identifier)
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
