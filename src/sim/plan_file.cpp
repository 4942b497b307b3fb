#include "sim/plan_file.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "duplo/colours.hpp"

namespace fabplan::sim {
namespace {

using duplo::DuploParts;
using duplo::DuploStep;
using nlohmann::json;

// Integral values are written as integers: poses stay as readable as LDraw lines.
json number(double v) {
  const double r = std::round(v);
  if (std::abs(v - r) < 1e-9 && std::abs(r) < 1e15) return static_cast<long long>(r);
  return v;
}

json pose_json(const DuploParts& parts, PartIndex p, const duplo::GridPose& pose) {
  const duplo::LdrawPose lp = duplo::to_ldraw_pose(parts.plate, *parts.parts[p].shape, pose);
  json position = json::array();
  for (double v : lp.position) position.push_back(number(v));
  json matrix = json::array();
  for (double v : lp.matrix) matrix.push_back(number(v));
  json out = json::object();
  out["position"] = std::move(position);
  out["matrix"] = std::move(matrix);
  return out;
}

const char* axis_name(int axis) { return axis == 0 ? "x" : "z"; }

// Scene parts keep their scene ids; a part from a feeder is NAME/K, the K-th
// taken from that feeder in the plan's order (plan-format.md).
std::vector<std::string> part_ids(const DuploParts& parts, const duplo::DuploPlan& plan) {
  std::vector<std::string> ids(parts.parts.size());
  for (std::size_t p = 0; p < parts.parts.size(); ++p) ids[p] = parts.parts[p].id;
  std::vector<int> taken(parts.feeders.size(), 0);
  for (const DuploStep& s : plan.steps) {
    if (!s.from_feeder) continue;
    const auto f = static_cast<std::size_t>(parts.parts[static_cast<std::size_t>(s.grip_part)].feeder);
    ids[static_cast<std::size_t>(s.grip_part)] = parts.feeders[f].name + "/" + std::to_string(++taken[f]);
  }
  return ids;
}

std::string where(const duplo::GridPose& pose) {
  return "cell " + std::to_string(pose.i) + "," + std::to_string(pose.j) + " level " + std::to_string(pose.level);
}

}  // namespace

json plan_to_json(const duplo::DuploProblem& problem, const duplo::DuploPlan& plan, const PlanFileInfo& info) {
  const DuploParts& parts = problem.parts();
  const auto& cell = *problem.context().manipulators;
  json out;
  out["schema"] = "fabplan.plan/1";
  out["goal_file"] = info.goal_file;
  out["scene_file"] = info.scene_file ? json(*info.scene_file) : json(nullptr);
  if (info.scene_ldraw) out["scene_ldraw"] = *info.scene_ldraw;
  out["status"] = duplo::to_string(plan.status);
  out["reason"] = plan.reason.empty() ? json(nullptr) : json(plan.reason);
  out["config"] = plan.config;

  json manipulators = json::array();
  for (const Manipulator& m : cell) {
    json j{{"name", m.name}, {"kind", to_string(m.kind)}};
    if (m.mounted_on != kNoManipulator) j["mounted_on"] = cell[static_cast<std::size_t>(m.mounted_on)].name;
    manipulators.push_back(std::move(j));
  }
  json feeders = json::array();
  for (const duplo::Feeder& f : parts.feeders) {
    feeders.push_back(json{{"name", f.name},
                           {"part", f.shape->file},
                           {"color", f.colour},
                           {"count", f.count ? json(*f.count) : json(nullptr)}});
  }
  json cell_json = json::object();
  cell_json["manipulators"] = std::move(manipulators);
  cell_json["feeders"] = std::move(feeders);
  out["cell"] = std::move(cell_json);
  const std::vector<std::string> id = part_ids(parts, plan);

  std::vector<char> moved(parts.parts.size(), 0);
  for (const DuploStep& s : plan.steps) {
    for (PartIndex p : s.parts) moved[static_cast<std::size_t>(p)] = 1;
  }
  json part_list = json::array();
  for (PartIndex p = 1; p < static_cast<PartIndex>(parts.parts.size()); ++p) {
    if (!moved[p]) continue;
    const duplo::DuploPart& part = parts.parts[p];
    json j = json::object();  // (assignments: initializer lists copy every value)
    j["id"] = id[static_cast<std::size_t>(p)];
    j["part"] = part.shape->file;
    j["color"] = part.colour;
    if (part.goal_slot >= 0) {
      const duplo::Brick& g = parts.goal_bricks[static_cast<std::size_t>(part.goal_slot)];
      j["goal_line"] = g.line;
      j["goal_id"] = g.id;  // tells apart two uses of one MPD submodel, which share goal_line
    } else {
      j["goal_line"] = nullptr;
      j["goal_id"] = nullptr;
    }
    part_list.push_back(std::move(j));
  }
  out["parts"] = std::move(part_list);

  json steps = json::array();
  for (const DuploStep& s : plan.steps) {
    json j;
    j["index"] = s.index;
    j["action"] = s.kind == duplo::kActionPick ? "pick" : "place";
    json names = json::array();
    for (ManipulatorId m : s.manipulators) names.push_back(cell[static_cast<std::size_t>(m)].name);
    j["manipulators"] = std::move(names);
    json grip = json::object();
    grip["part"] = id[static_cast<std::size_t>(s.grip_part)];
    grip["axis"] = axis_name(s.axis);
    j["grip"] = std::move(grip);
    if (s.from_feeder) {
      j["feeder"] = parts.feeders[static_cast<std::size_t>(parts.parts[s.grip_part].feeder)].name;
    }
    json ids = json::array();
    for (PartIndex p : s.parts) ids.push_back(id[static_cast<std::size_t>(p)]);
    j["parts"] = std::move(ids);
    if (s.kind == duplo::kActionPlace) {
      j["target"] = s.to_goal ? "goal" : "intermediate";
      json poses = json::object();
      for (std::size_t k = 0; k < s.parts.size(); ++k) {
        poses[id[static_cast<std::size_t>(s.parts[k])]] = pose_json(parts, s.parts[k], s.poses[k]);
      }
      j["poses"] = std::move(poses);
    }
    steps.push_back(std::move(j));
  }
  out["steps"] = std::move(steps);

  const auto& st = plan.stats;
  out["stats"] = json{{"expanded", st.expanded},
                      {"generated", st.generated},
                      {"pruned", st.pruned},
                      {"duplicates", st.duplicates},
                      {"reopened", st.reopened},
                      {"initial_estimate", st.initial_estimate},
                      {"best_estimate", st.best_estimate},
                      {"peak_memory_bytes", st.peak_memory_bytes},
                      {"search_ms", plan.search_ms},
                      {"total_ms", plan.total_ms},
                      {"parse_ms", info.parse_ms}};
  return out;
}

std::string plan_to_text(const duplo::DuploProblem& problem, const duplo::DuploPlan& plan) {
  const DuploParts& parts = problem.parts();
  const auto& cell = *problem.context().manipulators;
  std::vector<duplo::GridPose> at(parts.parts.size());
  for (std::size_t p = 1; p < parts.parts.size(); ++p) at[p] = parts.parts[p].scene_pose;
  const std::vector<std::string> id = part_ids(parts, plan);
  std::ostringstream out;
  for (const DuploStep& s : plan.steps) {
    const duplo::DuploPart& part = parts.parts[s.grip_part];
    std::string what = duplo::colour_name(part.colour) + " " + duplo::describe_shape(*part.shape) + " [" +
                       id[static_cast<std::size_t>(s.grip_part)] + "]";
    if (s.parts.size() > 1) what += " +" + std::to_string(s.parts.size() - 1);
    std::string move;
    if (s.kind == duplo::kActionPick) {
      move = s.from_feeder ? "from feeder " + parts.feeders[static_cast<std::size_t>(part.feeder)].name
                           : "from " + where(at[s.grip_part]);
    } else {
      move = "to   " + where(s.target) + (s.to_goal ? " (goal)" : " (aside)");
      for (std::size_t k = 0; k < s.parts.size(); ++k) at[s.parts[k]] = s.poses[k];
    }
    std::string team;
    for (ManipulatorId m : s.manipulators) team += (team.empty() ? "" : " ") + cell[static_cast<std::size_t>(m)].name;
    char line[256];
    std::snprintf(line, sizeof line, "%4d  %-5s  %-28s %-30s jaws along %s   %s\n", s.index,
                  s.kind == duplo::kActionPick ? "pick" : "place", what.c_str(), move.c_str(), axis_name(s.axis),
                  team.c_str());
    out << line;
  }
  return out.str();
}

std::string stats_to_text(const duplo::DuploPlan& plan, double parse_ms) {
  int picks = 0;
  for (const DuploStep& s : plan.steps) picks += s.kind == duplo::kActionPick;
  std::ostringstream out;
  char line[320];
  std::snprintf(line, sizeof line, "Plan: %s, %zu step(s) (%d pick(s), %zu place(s)), config %s.\n",
                duplo::to_string(plan.status), plan.steps.size(), picks,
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
