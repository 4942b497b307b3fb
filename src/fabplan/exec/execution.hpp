#pragma once
// Simulated execution of a plan in a cell, domain-neutral: each step is a job
// for one robot (grasp or release at a tool pose, with the held parts as boxes),
// turned into motions — a synchronous point-to-point move to a pose above the
// contact pose, a straight move down, the jaws closing or opening, a straight
// move up — timed with trapezoids, checked for reach, joint limits and joint
// speeds along the straight moves, and for collisions of fingers, gripper body
// and held parts with what is standing. Jobs are then scheduled: one after the
// other (the sequential time), and with several robots in parallel (the cycle time is then the makespan):
// the robots' shapes (links, gripper, held parts) keep a clearance from each
// other along every motion, steps that do not commute keep the plan's order,
// and steps that do may run ahead of it (and a pick that the plan has long before
// its place, with only other robots' steps between, may go in just before it).
//
// All poses here are in the plate frame P (the frame of the plan's poses,
// z up, metres); `cell_from_plate` places it in the cell. The types are in
// schedule_types.hpp, the parallel schedule in scheduler.hpp.

#include <Eigen/Geometry>
#include <vector>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/exec/schedule_types.hpp"

namespace fabplan::exec {

[[nodiscard]] Execution execute(const cell::CellDescription& cell, const Eigen::Isometry3d& cell_from_plate,
                                const std::vector<Job>& jobs, const ExecutionOptions& options = {});

}  // namespace fabplan::exec
