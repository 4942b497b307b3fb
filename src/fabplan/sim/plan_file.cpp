#include "fabplan/sim/plan_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "fabplan/core/version.hpp"
#include "fabplan/plan/plan_writer.hpp"
#include "fabplan/studgrid/colours.hpp"

namespace fabplan::sim {
namespace {

using nlohmann::json;
using studgrid::StudGridParts;
using studgrid::StudGridStep;

plan::LdrawPartPose ldraw_pose(const StudGridParts& parts, PartIndex p, const studgrid::GridPose& pose) {
  const studgrid::LdrawPose lp = studgrid::to_ldraw_pose(parts.plate, *parts.parts[p].shape, pose);
  return plan::LdrawPartPose{lp.position, lp.matrix};
}

const char* axis_name(int axis) { return axis == 0 ? "x" : "z"; }

// Scene parts keep their scene ids; a part from a feeder is NAME/K, the K-th
// taken from that feeder in the plan's order (plan-format.md).
std::vector<std::string> part_ids(const StudGridParts& parts, const studgrid::StudGridPlan& plan) {
  std::vector<std::string> ids(parts.parts.size());
  for (std::size_t p = 0; p < parts.parts.size(); ++p) ids[p] = parts.parts[p].id;
  std::vector<int> taken(parts.feeders.size(), 0);
  for (const StudGridStep& s : plan.steps) {
    if (!s.from_feeder) continue;
    const auto f = static_cast<std::size_t>(parts.parts[static_cast<std::size_t>(s.grip_part)].feeder);
    ids[static_cast<std::size_t>(s.grip_part)] = parts.feeders[f].name + "/" + std::to_string(++taken[f]);
  }
  return ids;
}

std::string where(const studgrid::GridPose& pose) {
  return "cell " + std::to_string(pose.i) + "," + std::to_string(pose.j) + " level " + std::to_string(pose.level);
}

// The top tool's strip in words: "studs 1-2 along x at low z" (a part one stud across has one edge).
std::string strip_words(studgrid::PressStrip strip, int band_cells, const studgrid::Box& box, int axis) {
  const int length = axis == 0 ? box.ex : box.ez;
  const int studs = std::min(band_cells, length);
  std::string words = "studs " + std::to_string(strip.offset + 1) + "-" + std::to_string(strip.offset + studs) +
                      " along " + axis_name(axis);
  if ((axis == 0 ? box.ez : box.ex) > 1)
    words += std::string(" at ") + (strip.edge == 0 ? "low " : "high ") + axis_name(1 - axis);
  return words;
}

}  // namespace

plan::PlanDocument make_plan_document(const studgrid::StudGridProblem& problem, const studgrid::StudGridPlan& plan,
                                      const PlanFileInfo& info) {
  const StudGridParts& parts = problem.parts();
  const auto& cell = *problem.context().manipulators;
  plan::PlanDocument out;
  out.generator = kProgramAndVersion;
  out.goal_file = info.goal_file;
  out.scene_file = info.scene_file;
  out.scene_ldraw = info.scene_ldraw;
  switch (plan.status) {
    case studgrid::PlanStatus::kSolved:
      out.status = plan::PlanStatus::kSolved;
      break;
    case studgrid::PlanStatus::kNoPlan:
      out.status = plan::PlanStatus::kNoPlan;
      break;
    case studgrid::PlanStatus::kLimitReached:
      out.status = plan::PlanStatus::kLimitReached;
      break;
  }
  if (!plan.reason.empty()) out.reason = plan.reason;
  out.config = plan.config;
  const bool top_tool = problem.context().fingers.top_press();
  for (const Manipulator& m : cell) {
    plan::PlanManipulator pm;
    pm.name = m.name;
    pm.kind = m.kind;
    if (m.mounted_on != kNoManipulator) pm.mounted_on = cell[static_cast<std::size_t>(m.mounted_on)].name;
    if (top_tool && m.kind == ManipulatorKind::kGripper) {
      pm.tool = plan::GripperTool::kInsertTwist;
      pm.band_studs = problem.context().fingers.band_cells;
    }
    out.manipulators.push_back(std::move(pm));
  }
  for (const studgrid::Feeder& f : parts.feeders) {
    // The plan names a feeder, and its parts NAME/K, by name alone: two of one name cannot be told apart.
    for (const plan::PlanFeeder& known : out.feeders) {
      if (known.name == f.name) throw std::logic_error("two feeders are named " + f.name);
    }
    out.feeders.push_back(plan::PlanFeeder{f.name, f.part, f.colour, f.count});
  }
  const std::vector<std::string> id = part_ids(parts, plan);

  std::vector<char> moved(parts.parts.size(), 0);
  for (const StudGridStep& s : plan.steps) {
    for (PartIndex p : s.parts) moved[static_cast<std::size_t>(p)] = 1;
  }
  for (PartIndex p = 1; p < static_cast<PartIndex>(parts.parts.size()); ++p) {
    if (!moved[p]) continue;
    const studgrid::StudGridPart& part = parts.parts[p];
    plan::PlanPart pp;
    pp.id = id[static_cast<std::size_t>(p)];
    pp.part = part.part;
    pp.colour = part.colour;
    if (part.goal_slot >= 0) {
      const studgrid::Brick& g = parts.goal_bricks[static_cast<std::size_t>(part.goal_slot)];
      pp.goal_line = g.line;
      pp.goal_id = g.id;  // tells apart two uses of one MPD submodel, which share goal_line
    }
    out.parts.push_back(std::move(pp));
  }

  for (const StudGridStep& s : plan.steps) {
    plan::PlanStep step;
    step.index = s.index;
    step.action = s.kind == studgrid::kActionPick ? plan::PlanAction::kPick : plan::PlanAction::kPlace;
    for (ManipulatorId m : s.manipulators) step.manipulators.push_back(cell[static_cast<std::size_t>(m)].name);
    step.grip.part = id[static_cast<std::size_t>(s.grip_part)];
    step.grip.axis = s.axis == 0 ? plan::JawAxis::kX : plan::JawAxis::kZ;
    if (s.press) {
      step.grip.press =
          plan::Press{s.press->edge == 0 ? plan::PressEdge::kLow : plan::PressEdge::kHigh, s.press->offset};
    }
    if (s.from_feeder) {
      step.feeder = parts.feeders[static_cast<std::size_t>(parts.parts[s.grip_part].feeder)].name;
    }
    for (PartIndex p : s.parts) step.parts.push_back(id[static_cast<std::size_t>(p)]);
    if (s.kind == studgrid::kActionPlace) {
      step.target = s.to_goal ? plan::PlaceTarget::kGoal : plan::PlaceTarget::kIntermediate;
      for (std::size_t k = 0; k < s.parts.size(); ++k) {
        step.poses[id[static_cast<std::size_t>(s.parts[k])]] = ldraw_pose(parts, s.parts[k], s.poses[k]);
      }
    }
    out.steps.push_back(std::move(step));
  }

  const auto& st = plan.stats;
  out.stats.expanded = st.expanded;
  out.stats.generated = st.generated;
  out.stats.pruned = st.pruned;
  out.stats.duplicates = st.duplicates;
  out.stats.reopened = st.reopened;
  out.stats.initial_estimate = st.initial_estimate;
  out.stats.best_estimate = st.best_estimate;
  out.stats.peak_memory_bytes = st.peak_memory_bytes;
  out.stats.search_ms = plan.search_ms;
  out.stats.total_ms = plan.total_ms;
  out.stats.parse_ms = info.parse_ms;
  out.options = info.options;
  return out;
}

json plan_to_json(const studgrid::StudGridProblem& problem, const studgrid::StudGridPlan& plan,
                  const PlanFileInfo& info) {
  return plan::write_plan(make_plan_document(problem, plan, info));
}

std::string plan_to_text(const studgrid::StudGridProblem& problem, const studgrid::StudGridPlan& plan) {
  const StudGridParts& parts = problem.parts();
  const auto& cell = *problem.context().manipulators;
  std::vector<studgrid::GridPose> at(parts.parts.size());
  for (std::size_t p = 1; p < parts.parts.size(); ++p) at[p] = parts.parts[p].scene_pose;
  const std::vector<std::string> id = part_ids(parts, plan);
  std::ostringstream out;
  for (const StudGridStep& s : plan.steps) {
    const studgrid::StudGridPart& part = parts.parts[s.grip_part];
    std::string what = studgrid::colour_name(part.colour) + " " + studgrid::describe_shape(*part.shape) + " [" +
                       id[static_cast<std::size_t>(s.grip_part)] + "]";
    if (s.parts.size() > 1) what += " +" + std::to_string(s.parts.size() - 1);
    std::string move;
    if (s.kind == studgrid::kActionPick) {
      move = s.from_feeder ? "from feeder " + parts.feeders[static_cast<std::size_t>(part.feeder)].name
                           : "from " + where(at[s.grip_part]);
    } else {
      move = "to   " + where(s.target) + (s.to_goal ? " (goal)" : " (aside)");
      for (std::size_t k = 0; k < s.parts.size(); ++k) at[s.parts[k]] = s.poses[k];
    }
    std::string team;
    for (ManipulatorId m : s.manipulators) team += (team.empty() ? "" : " ") + cell[static_cast<std::size_t>(m)].name;
    const studgrid::Box box =
        studgrid::box_of(*part.shape, s.kind == studgrid::kActionPick ? at[s.grip_part] : s.target);
    const std::string grip = s.press ? strip_words(*s.press, problem.context().fingers.band_cells, box, s.axis)
                                     : std::string("jaws along ") + axis_name(s.axis);
    char line[256];
    std::snprintf(line, sizeof line, "%4d  %-5s  %-28s %-30s %s   %s\n", s.index,
                  s.kind == studgrid::kActionPick ? "pick" : "place", what.c_str(), move.c_str(), grip.c_str(),
                  team.c_str());
    out << line;
  }
  return out.str();
}

std::string stats_to_text(const studgrid::StudGridPlan& plan, double parse_ms) {
  int picks = 0;
  for (const StudGridStep& s : plan.steps) picks += s.kind == studgrid::kActionPick;
  std::ostringstream out;
  char line[320];
  std::snprintf(line, sizeof line, "Plan: %s, %zu step(s) (%d pick(s), %zu place(s)), config %s.\n",
                studgrid::to_string(plan.status), plan.steps.size(), picks,
                plan.steps.size() - static_cast<std::size_t>(picks), plan.config.c_str());
  out << line;
  std::snprintf(
      line, sizeof line,
      "Expanded %llu situation(s), generated %llu, pruned %llu by deadlock prediction, %llu duplicate(s).\n",
      static_cast<unsigned long long>(plan.stats.expanded), static_cast<unsigned long long>(plan.stats.generated),
      static_cast<unsigned long long>(plan.stats.pruned), static_cast<unsigned long long>(plan.stats.duplicates));
  out << line;
  std::snprintf(line, sizeof line, "Search time: %.3f ms. Total time: %.3f ms (reading the files: %.3f ms).\n",
                plan.search_ms, plan.total_ms, parse_ms);
  out << line;
  return out.str();
}

}  // namespace fabplan::sim
