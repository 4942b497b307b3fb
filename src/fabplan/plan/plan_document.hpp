#pragma once
// The plan file (fabplan.plan/1, shared/design/plan-format.md, with fabplan's
// additions in docs/plan-format.md) as one typed value: what the planner writes,
// and what every reader of a plan file takes instead of the JSON. Read it with
// plan/plan_reader.hpp (which checks every field once), write it with
// plan/plan_writer.hpp.

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fabplan/core/manipulator.hpp"

namespace fabplan::plan {

enum class PlanStatus { kSolved, kNoPlan, kLimitReached, kInvalidInput };
enum class PlanAction { kPick, kPlace };
enum class JawAxis { kX, kZ };                    // the scene axis along which the jaws close
enum class PlaceTarget { kGoal, kIntermediate };  // every placed part in its goal pose, or not
// A gripper's tool: parallel jaws that close on two side faces (the paper's WSG 50), or an
// insert-and-twist tool that engages a strip of studs along an edge of the part's top.
enum class GripperTool { kSideJaws, kInsertTwist };
enum class PressEdge { kLow, kHigh };  // which of a part's two edges along grip.axis the top tool's strip lies on

[[nodiscard]] const char* to_string(PlanStatus status);
[[nodiscard]] const char* to_string(PlanAction action);
[[nodiscard]] const char* to_string(JawAxis axis);
[[nodiscard]] const char* to_string(PlaceTarget target);
[[nodiscard]] const char* to_string(GripperTool tool);
[[nodiscard]] const char* to_string(PressEdge edge);

// A number of the file within 1e-9 of a whole number is that number: rotation maths leaves such
// noise on poses, and the writer prints it as the whole number. The reader takes it the same
// way, so that a plan read, written and read again is the same plan.
[[nodiscard]] inline double snapped_number(double v) {
  const double whole = std::round(v);
  return std::abs(v - whole) < 1e-9 && std::abs(whole) < 1e15 ? whole : v;
}

// An LDraw pose in the scene file's frame: position in LDU, rotation row-major
// as on a type-1 line.
struct LdrawPartPose {
  std::array<double, 3> position{};
  std::array<double, 9> matrix{1, 0, 0, 0, 1, 0, 0, 0, 1};
  friend bool operator==(const LdrawPartPose&, const LdrawPartPose&) = default;
};

struct PlanManipulator {
  std::string name;
  ManipulatorKind kind = ManipulatorKind::kRobot;
  std::optional<std::string> mounted_on;      // a gripper's robot
  GripperTool tool = GripperTool::kSideJaws;  // a gripper's ("tool", written when not the side jaws)
  int band_studs = 0;                         // the top tool: rows of studs it engages (and presses)
  friend bool operator==(const PlanManipulator&, const PlanManipulator&) = default;
};

struct PlanFeeder {
  std::string name;
  std::string part;          // LDraw part file, "3011.dat"
  int colour = 16;           // "color" in the file
  std::optional<int> count;  // nullopt = unlimited
  friend bool operator==(const PlanFeeder&, const PlanFeeder&) = default;
};

// A scene part (or feeder part) that the plan moves.
struct PlanPart {
  std::string id;    // scene line chain "12", "40/3", or feeder part "NAME/K"
  std::string part;  // LDraw part file
  int colour = 16;
  std::optional<int> goal_line;        // line in the goal file of the goal brick it fills
  std::optional<std::string> goal_id;  // that goal brick's id (tells apart two uses of one submodel)
  friend bool operator==(const PlanPart&, const PlanPart&) = default;
};

// The top tool's hold: a strip of band_studs studs along grip.axis on one edge of the part's top,
// from `offset` studs past the part's low end (in the scene, as the part stands at that step).
struct Press {
  PressEdge edge = PressEdge::kLow;
  int offset = 0;
  friend bool operator==(const Press&, const Press&) = default;
};

struct Grip {
  std::string part;            // the part held between the jaws, or by the top tool
  JawAxis axis = JawAxis::kX;  // the jaws' axis; for the top tool, the axis its strip runs along
  std::optional<Press> press;  // the top tool: the strip it engages; a pick engages the one its place presses
  friend bool operator==(const Grip&, const Grip&) = default;
};

struct PlanStep {
  int index = 0;  // 1-based
  PlanAction action = PlanAction::kPick;
  std::vector<std::string> manipulators;
  Grip grip;
  std::optional<std::string> feeder;           // a pick from this feeder
  std::vector<std::string> parts;              // pick: everything lifted; place: everything set down
  std::optional<PlaceTarget> target;           // places only
  std::map<std::string, LdrawPartPose> poses;  // places: part id -> its new pose
  std::optional<double> start_s;               // when scheduled
  std::optional<double> end_s;
  friend bool operator==(const PlanStep&, const PlanStep&) = default;
};

// The search's figures, as the plan file's "stats" object.
struct PlanStats {
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
  std::uint64_t pruned = 0;
  std::uint64_t duplicates = 0;
  std::uint64_t reopened = 0;
  std::int64_t initial_estimate = 0;
  std::int64_t best_estimate = 0;
  std::uint64_t peak_memory_bytes = 0;
  double search_ms = 0;
  double total_ms = 0;
  double parse_ms = 0;
  friend bool operator==(const PlanStats&, const PlanStats&) = default;
};

// The options of `fabplan plan` that change the problem, as the plan records them (the
// top-level "options" object, docs/plan-format.md), so that the commands that read the plan
// need not be told again. Files are named as they were given to `plan`.
struct PlanOptions {
  std::optional<std::array<int, 2>> at;   // --at I,J: stud cell of a plate-less goal's minimum corner
  std::optional<std::string> parts_file;  // --parts FILE: extra catalogue rows
  std::optional<std::string> grasp;       // --grasp single|multi
  std::optional<std::string> feeders;     // --feeders auto
  std::optional<std::string> cell_file;   // --cell FILE
  std::optional<int> robots;              // --robots N (the built-in cell)
  std::vector<std::string> skip_parts;    // --skip-parts: "unknown" and/or part names, as given
  friend bool operator==(const PlanOptions&, const PlanOptions&) = default;
};

struct PlanDocument {
  std::string schema = "fabplan.plan/1";
  std::optional<std::string> generator;  // the program and version that wrote it ("fabplan 0.1.0")
  std::string goal_file;
  std::optional<std::string> scene_file;   // null when the scene was generated
  std::optional<std::string> scene_ldraw;  // the generated scene's LDraw text
  PlanStatus status = PlanStatus::kSolved;
  std::optional<std::string> reason;          // when not solved
  std::string config;                         // the search configuration's name
  std::vector<PlanManipulator> manipulators;  // "cell.manipulators"
  std::vector<PlanFeeder> feeders;            // "cell.feeders"
  std::vector<PlanPart> parts;
  std::vector<PlanStep> steps;
  PlanStats stats;
  std::optional<PlanOptions> options;  // absent in plans written before fabplan recorded them
  friend bool operator==(const PlanDocument&, const PlanDocument&) = default;
};

}  // namespace fabplan::plan
