#include "fabplan/plan/plan_writer.hpp"

#include <cmath>

namespace fabplan::plan {
namespace {

using nlohmann::json;

// Integral values are written as integers: poses stay as readable as LDraw lines.
json number(double v) {
  const double r = snapped_number(v);
  if (r == std::round(r) && std::abs(r) < 1e15) return static_cast<long long>(r);
  return v;
}

template <std::size_t N>
json numbers(const std::array<double, N>& values) {
  json out = json::array();
  for (double v : values) out.push_back(number(v));
  return out;
}

template <typename T>
json optional_json(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}

json step_json(const PlanStep& s) {
  json j = json::object();
  j["index"] = s.index;
  j["action"] = to_string(s.action);
  j["manipulators"] = s.manipulators;
  json grip = json::object();
  grip["part"] = s.grip.part;
  grip["axis"] = to_string(s.grip.axis);
  if (s.grip.press) grip["press"] = {{"edge", to_string(s.grip.press->edge)}, {"offset", s.grip.press->offset}};
  j["grip"] = std::move(grip);
  if (s.feeder) j["feeder"] = *s.feeder;
  j["parts"] = s.parts;
  if (s.target) j["target"] = to_string(*s.target);
  if (s.action == PlanAction::kPlace || !s.poses.empty()) {
    json poses = json::object();
    for (const auto& [id, pose] : s.poses) {
      json p = json::object();
      p["position"] = numbers(pose.position);
      p["matrix"] = numbers(pose.matrix);
      poses[id] = std::move(p);
    }
    j["poses"] = std::move(poses);
  }
  if (s.start_s) j["start_s"] = *s.start_s;
  if (s.end_s) j["end_s"] = *s.end_s;
  return j;
}

}  // namespace

json write_plan(const PlanDocument& plan) {
  json out = json::object();
  out["schema"] = plan.schema;
  if (plan.generator) out["generator"] = *plan.generator;
  out["goal_file"] = plan.goal_file;
  out["scene_file"] = optional_json(plan.scene_file);
  if (plan.scene_ldraw) out["scene_ldraw"] = *plan.scene_ldraw;
  out["status"] = to_string(plan.status);
  out["reason"] = optional_json(plan.reason);
  out["config"] = plan.config;

  json manipulators = json::array();
  for (const PlanManipulator& m : plan.manipulators) {
    json j = json::object();
    j["name"] = m.name;
    j["kind"] = fabplan::to_string(m.kind);
    if (m.mounted_on) j["mounted_on"] = *m.mounted_on;
    if (m.tool != GripperTool::kSideJaws) {
      j["tool"] = to_string(m.tool);
      j["band_studs"] = m.band_studs;
    }
    manipulators.push_back(std::move(j));
  }
  json feeders = json::array();
  for (const PlanFeeder& f : plan.feeders) {
    json j = json::object();
    j["name"] = f.name;
    j["part"] = f.part;
    j["color"] = f.colour;
    j["count"] = optional_json(f.count);
    feeders.push_back(std::move(j));
  }
  json cell = json::object();
  cell["manipulators"] = std::move(manipulators);
  cell["feeders"] = std::move(feeders);
  out["cell"] = std::move(cell);

  json parts = json::array();
  for (const PlanPart& p : plan.parts) {
    json j = json::object();
    j["id"] = p.id;
    j["part"] = p.part;
    j["color"] = p.colour;
    j["goal_line"] = optional_json(p.goal_line);
    j["goal_id"] = optional_json(p.goal_id);
    parts.push_back(std::move(j));
  }
  out["parts"] = std::move(parts);

  json steps = json::array();
  for (const PlanStep& s : plan.steps) steps.push_back(step_json(s));
  out["steps"] = std::move(steps);

  const PlanStats& st = plan.stats;
  json stats = json::object();
  stats["expanded"] = st.expanded;
  stats["generated"] = st.generated;
  stats["pruned"] = st.pruned;
  stats["duplicates"] = st.duplicates;
  stats["reopened"] = st.reopened;
  stats["initial_estimate"] = st.initial_estimate;
  stats["best_estimate"] = st.best_estimate;
  stats["peak_memory_bytes"] = st.peak_memory_bytes;
  stats["search_ms"] = st.search_ms;
  stats["total_ms"] = st.total_ms;
  stats["parse_ms"] = st.parse_ms;
  out["stats"] = std::move(stats);
  if (plan.options) {
    const PlanOptions& o = *plan.options;
    json options = json::object();
    if (o.at) options["at"] = json::array({(*o.at)[0], (*o.at)[1]});
    if (o.parts_file) options["parts"] = *o.parts_file;
    if (o.grasp) options["grasp"] = *o.grasp;
    if (o.feeders) options["feeders"] = *o.feeders;
    if (o.cell_file) options["cell"] = *o.cell_file;
    if (o.robots) options["robots"] = *o.robots;
    if (!o.skip_parts.empty()) options["skip_parts"] = o.skip_parts;
    out["options"] = std::move(options);
  }
  return out;
}

std::string write_plan_text(const PlanDocument& plan) { return write_plan(plan).dump(1) + "\n"; }

}  // namespace fabplan::plan
