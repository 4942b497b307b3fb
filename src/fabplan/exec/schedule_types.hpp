#pragma once
// The values the execution engine takes and gives: a plan's steps as jobs for
// robots, the options of a run, and what the run reports (the steps' timing,
// the robots' sampled tracks, the taught poses and the issues). The algorithm
// is elsewhere (execution.hpp, scheduler.hpp); the engine's files include this
// header, not each other, for these types.
//
// All poses here are in the plate frame P (the frame of the plan's poses,
// z up, metres).

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fabplan/exec/collision_boxes.hpp"
#include "fabplan/robot/kinematics.hpp"

namespace fabplan::exec {

enum class StepAction {
  kPick,   // the jaws close at the contact pose
  kPlace,  // they open
};

// The word for an action in plan files, timelines and messages: "pick" or "place".
[[nodiscard]] constexpr std::string_view action_name(StepAction a) { return a == StepAction::kPick ? "pick" : "place"; }

struct Job {
  int index = 0;  // the plan's step index
  StepAction action = StepAction::kPick;
  std::size_t robot = 0;  // index into cell::CellDescription::robots
  std::vector<std::string> parts;
  std::vector<Eigen::Isometry3d> tcp_candidates;  // contact poses, equivalent for the task, in preference order
  double grip_width = 0;                          // m, jaw opening on the part
  // The moving parts relative to the TCP (held after a pick, before a place), per contact candidate.
  std::vector<std::vector<Box>> held;
  int pick_job = -1;          // for a place: the position in the job list of the pick that lifted the parts
  bool from_feeder = false;   // a pick from a magazine beside the plate
  std::vector<Box> standing;  // everything else standing during the step, in P (the plate included)
};

struct StepTiming {
  int index = 0;
  StepAction action = StepAction::kPick;
  std::size_t robot = 0;
  std::vector<std::string> parts;
  double start = 0, grip = 0, end = 0;
};

struct Track {
  std::size_t robot = 0;
  std::vector<double> t;
  std::vector<robot::Joints> q;
  std::vector<double> opening;
};

struct Issue {
  int step = 0;  // plan index, 0 for the whole run
  std::string what;
};

// The taught poses of a step, for program export: the joint values above the
// contact pose and at it, and the TCP poses (plate frame) of the straight move.
struct Waypoints {
  bool reached = false;
  robot::Joints above_q{};
  robot::Joints contact_q{};
  Eigen::Isometry3d above = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d contact = Eigen::Isometry3d::Identity();
  double jaw_seconds = 0;  // the gripper's close or open time
  bool parks = false;      // the step ends with a move out of the others' way (several robots) ...
  robot::Joints park_q{};  // ... to here:
  enum class ParkedAt { kHome, kAside, kAboveNextPick } parked_at = ParkedAt::kHome;  // (see Waiting)
  std::vector<Box> held;  // the parts the gripper holds after a pick (before a place), relative to the TCP
};

struct Execution {
  std::vector<StepTiming> sequential;  // steps one after the other
  std::vector<StepTiming> parallel;    // several robots at once (== sequential with one robot)
  std::vector<Track> tracks;           // sampled along the parallel schedule
  double cycle_time = 0;               // s, the end of the last motion (the makespan with several robots)
  double sequential_time = 0;          // s, all steps one after the other, each robot then home
  std::vector<Issue> issues;           // unreachable poses, joint speeds, collisions
  std::vector<Waypoints> waypoints;    // per job
  std::vector<std::size_t> robot_of;   // per job: the robot that runs it (Job::robot unless reassigned)
  std::vector<std::size_t> order;      // the jobs in the order the parallel schedule starts them
};

// With several robots, where a robot that has let go of its parts waits while another robot has
// work coming. A robot that holds parts for a later step always waits aside; one whose place must
// wait for the others waits above where it took them, aside or at its home, where the place ends soonest.
enum class Waiting {
  kBest,                    // the cleanest schedule of the three below, then the shortest
  kHome,                    // at its home
  kAboveNextPickElseHome,   // above its next pick if out of the others' way, else at home if that is, else aside
  kAboveNextPickElseAside,  // above its next pick if out of the others' way, else aside
};

struct ExecutionOptions {
  double sample_period = 0.04;  // s between timeline samples
  double check_period = 0.01;   // s between collision and joint checks
  double pre_open = 0.012;      // m the jaws open beyond the part before closing on it
  bool reassign = false;        // give each pick (and its place) to the free robot that can start it first
  Waiting waiting = Waiting::kBest;
};

}  // namespace fabplan::exec
