#include "fabplan/sim/simulation.hpp"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "fabplan/core/input_error.hpp"
#include "fabplan/plan/plan_checker.hpp"
#include "fabplan/studgrid/tool_poses.hpp"

namespace fabplan::sim {

using plan::check_plan;
using plan::CheckResult;

namespace {

using nlohmann::json;

constexpr double kPlay = 0.0001;        // m a brick is smaller than its cells on each side
constexpr double kContactGap = 0.0005;  // m standing boxes shrink by, so that touching is no collision

struct PartState {
  const studgrid::PartShape* shape = nullptr;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // P <- part origin (top centre of the body)
  bool standing = true;
};

exec::Box body_box(const PartState& p, double shrink) {
  const studgrid::StudGridFamily& grid = *p.shape->family;
  const double h = p.shape->height_levels * grid.level_m();
  const double half_cell = grid.half_pitch_m();
  exec::Box b;
  b.pose = p.pose * Eigen::Translation3d(0, 0, -h / 2);
  b.half = Eigen::Vector3d(p.shape->studs_x * half_cell - kPlay - shrink, p.shape->studs_z * half_cell - kPlay - shrink,
                           h / 2 - shrink);
  return b;
}

Eigen::Isometry3d plate_pose(const plan::LdrawPartPose& pose) {
  return studgrid::plate_frame_pose(pose.position, pose.matrix);
}

json matrix_json(const Eigen::Isometry3d& t) {
  json out = json::array();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) out.push_back(t.matrix()(i, j));
  }
  return out;
}

json vector_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// The top tool's size, for a viewer to draw it (docs/timeline-format.md, "tool").
json top_tool_json(const cell::TopToolSpec& tool) {
  json out = json::object();
  out["band_studs"] = tool.band_studs;
  out["length_m"] = tool.length;
  out["body_m"] = vector_json(tool.body);
  return out;
}

// The two contact poses of the jaws on `gripped` (the jaw axis either way round) and the held
// parts relative to each.
void add_contacts(exec::Job& job, const std::map<std::string, PartState>& parts, const plan::Grip& grip,
                  const cell::GripperSpec& gripper) {
  const PartState& g = parts.at(grip.part);
  const Eigen::Vector3d extent = g.pose.linear().cwiseAbs() * body_box(g, 0).half;
  const bool along_x = grip.axis == plan::JawAxis::kX;
  job.grip_width = 2 * (along_x ? extent.x() : extent.y());
  studgrid::PressStrip strip;
  if (grip.press) strip = {grip.press->edge == plan::PressEdge::kLow ? 0 : 1, grip.press->offset};
  const cell::ContactPoses contacts =
      studgrid::tool_contact_poses(*g.shape, g.pose, along_x, strip, studgrid::tool_contact(gripper));
  for (int c = 0; c < contacts.count; ++c) {
    const Eigen::Isometry3d& tcp = contacts.pose[static_cast<std::size_t>(c)];
    job.tcp_candidates.push_back(tcp);
    std::vector<exec::Box> held;
    for (const std::string& id : job.parts) {
      const exec::Box b = body_box(parts.at(id), 0);
      held.push_back(exec::Box{tcp.inverse() * b.pose, b.half});
    }
    job.held.push_back(std::move(held));
  }
}

// A feeder's part NAME/K is the K-th taken from that feeder in the plan's order
// (plan-format.md): after the steps were reordered, number the feeder picks again
// in their new order, and rename those parts wherever the plan names them.
void renumber_feeder_parts(plan::PlanDocument& plan) {
  std::map<std::string, std::string> renamed;  // old id -> new id
  std::map<std::string, int> taken;            // feeder -> parts taken so far
  for (const plan::PlanStep& step : plan.steps) {
    if (step.action != plan::PlanAction::kPick || !step.feeder) continue;
    renamed[step.grip.part] = *step.feeder + "/" + std::to_string(++taken[*step.feeder]);
  }
  const auto rename = [&](std::string& id) {
    const auto it = renamed.find(id);
    if (it != renamed.end()) id = it->second;
  };
  for (plan::PlanStep& step : plan.steps) {
    rename(step.grip.part);
    for (std::string& id : step.parts) rename(id);
    std::map<std::string, plan::LdrawPartPose> poses;
    for (auto& [id, pose] : step.poses) {
      std::string new_id = id;
      rename(new_id);
      poses.emplace(std::move(new_id), pose);
    }
    step.poses = std::move(poses);
  }
  for (plan::PlanPart& part : plan.parts) rename(part.id);
}

}  // namespace

Simulation simulate_plan(const plan::PlanDocument& plan, const std::string& name, const studgrid::Layout& scene,
                         const studgrid::PartCatalogue& catalogue, const cell::CellDescription& cell, bool reassign) {
  // A plan that breaks a rule of plan-format.md on its scene (a part lifted twice, a brick
  // set down in the air) is bad input: its motions would mean nothing. The goal plays no part
  // in these rules, so an empty one is checked against.
  const CheckResult check = check_plan(studgrid::Layout{}, scene, plan, catalogue);
  if (!check.valid) throw InputError(name, 0, "the plan breaks a rule of the plan format: " + check.message);
  Simulation sim;
  const Eigen::Isometry3d plate = studgrid::plate_frame_pose(scene.plate.position, scene.plate.matrix);
  sim.cell_from_plate = cell.plate * plate.inverse();
  const Eigen::Isometry3d plate_from_cell = sim.cell_from_plate.inverse();

  std::map<std::string, PartState> parts;
  for (const studgrid::Brick& b : scene.bricks) {
    const studgrid::LdrawPose pose = studgrid::to_ldraw_pose(scene.plate, *b.shape, b.pose);
    parts[b.id] = PartState{b.shape, studgrid::plate_frame_pose(pose.position, pose.matrix), true};
  }
  std::map<std::string, const studgrid::PartShape*> shapes;
  for (const plan::PlanPart& p : plan.parts) {
    if (const studgrid::PartShape* s = catalogue.find(p.part)) shapes[p.id] = s;
  }
  std::map<std::string, std::size_t> robot_of;
  for (std::size_t r = 0; r < cell.robots.size(); ++r) {
    robot_of[cell.robots[r].name] = r;
    robot_of[cell.grippers[r].name] = r;
  }
  exec::Box plate_box;
  plate_box.pose = plate * Eigen::Translation3d(0, 0, -0.005);
  const double half_cell = scene.plate.shape->family->half_pitch_m();
  plate_box.half = Eigen::Vector3d(scene.plate.nx * half_cell - kContactGap, scene.plate.nz * half_cell - kContactGap,
                                   0.005 - kContactGap);

  std::map<std::string, std::size_t> pick_of;  // gripped part -> job of its pick
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const plan::PlanStep& step = plan.steps[k];
    const std::string where = "steps[" + std::to_string(k) + "]";
    exec::Job job;
    job.index = step.index;
    job.action = step.action == plan::PlanAction::kPick ? exec::StepAction::kPick : exec::StepAction::kPlace;
    bool assigned = false;
    for (const std::string& m : step.manipulators) {
      const auto it = robot_of.find(m);
      if (it != robot_of.end()) {
        job.robot = it->second;
        assigned = true;
        break;
      }
    }
    if (!assigned) {
      std::string names;
      for (const std::string& m : step.manipulators) names += (names.empty() ? "\"" : ",\"") + m + "\"";
      throw InputError(
          name, 0,
          where + ".manipulators: none of [" + names + "] is a robot or gripper of the cell (use --cell or --robots)");
    }
    const std::string& gripped = step.grip.part;
    job.parts = step.parts;
    if (step.action == plan::PlanAction::kPick && step.feeder) {
      // The feeder presents the part unturned at its pose (bottom centre).
      job.from_feeder = true;
      Eigen::Isometry3d at = plate_from_cell;
      std::size_t index = 0;
      for (; index < cell.feeders.size() && cell.feeders[index].name != *step.feeder; ++index) {
      }
      if (index < cell.feeders.size()) {
        at = plate_from_cell * cell.feeders[index].pose;
      } else {
        at = plate * Eigen::Translation3d(-0.15 + 0.08 * static_cast<double>(pick_of.size() % 4), -0.26, 0);
      }
      const auto shape = shapes.find(gripped);
      if (shape == shapes.end()) throw InputError(name, 0, where + ": part " + gripped + " is not in the plan's parts");
      at.translate(Eigen::Vector3d(0, 0, shape->second->height_levels * shape->second->family->level_m()));
      parts[gripped] = PartState{shape->second, at, true};
    }
    for (const std::string& id : job.parts) {
      if (!parts.count(id)) throw InputError(name, 0, where + ".parts: no part " + id + " in the scene");
    }
    if (!parts.count(gripped)) throw InputError(name, 0, where + ".grip.part: no part " + gripped + " in the scene");
    if (std::find(job.parts.begin(), job.parts.end(), gripped) == job.parts.end())
      throw InputError(name, 0, where + ".grip.part: part " + gripped + " is not among the step's parts");
    std::map<std::string, PartState> landed;  // by a place
    if (step.action == plan::PlanAction::kPlace) {
      if (!pick_of.count(gripped))
        throw InputError(name, 0, where + ": places part " + gripped + " that no pick holds");
      // The contact poses where the parts land (the step's axis tells how the jaws stand; a
      // square part's matrix does not show a quarter turn).
      for (const std::string& id : job.parts) {
        const auto pose = step.poses.find(id);
        if (pose == step.poses.end()) throw InputError(name, 0, where + ".poses." + id + ": missing");
        landed[id] = parts[id];
        landed[id].pose = plate_pose(pose->second);
      }
      add_contacts(job, landed, step.grip, cell.grippers[job.robot]);
      job.pick_job = static_cast<int>(pick_of[gripped]);
    } else {
      add_contacts(job, parts, step.grip, cell.grippers[job.robot]);
      pick_of[gripped] = sim.jobs.size();
    }
    for (const std::string& id : job.parts) parts[id].standing = false;
    job.standing.push_back(plate_box);
    for (const auto& [id, p] : parts) {
      if (p.standing) job.standing.push_back(body_box(p, kContactGap));
    }
    for (const auto& [id, at] : landed) {
      parts[id].pose = at.pose;
      parts[id].standing = true;
    }
    sim.jobs.push_back(std::move(job));
  }
  exec::ExecutionOptions options;
  options.reassign = reassign;
  sim.execution = exec::execute(cell, sim.cell_from_plate, sim.jobs, options);
  return sim;
}

json timeline_to_json(const Simulation& sim, const cell::CellDescription& cell, const std::string& plan_file,
                      const std::string& cell_file) {
  // The binding fields of shared/design/plan-format.md, then fabplan's
  // additions for viewers (docs/timeline-format.md).
  const exec::Execution& e = sim.execution;
  json out = json::object();
  out["schema"] = "fabplan.timeline/1";
  out["plan_file"] = plan_file;
  out["cell_file"] = cell_file.empty() ? json() : json(cell_file);
  out["cycle_time_s"] = e.cycle_time;
  out["sequential_time_s"] = e.sequential_time;

  std::vector<double> busy(cell.robots.size(), 0.0);
  for (const exec::StepTiming& s : e.parallel) busy[s.robot] += s.end - s.start;
  json robots = json::array();
  for (std::size_t r = 0; r < cell.robots.size(); ++r) {
    const cell::RobotSpec& spec = cell.robots[r];
    json names = json::array();
    json chain = json::array();
    for (const robot::UrdfJoint& j : spec.model.joints) {
      names.push_back(j.name);
      json joint = json::object();
      joint["name"] = j.name;
      joint["origin_xyz"] = vector_json(j.origin_xyz);
      joint["origin_rpy"] = vector_json(j.origin_rpy);
      joint["axis"] = vector_json(j.axis);
      joint["lower"] = j.lower;
      joint["upper"] = j.upper;
      chain.push_back(std::move(joint));
    }
    json gripper = json::object();
    gripper["name"] = cell.grippers[r].name;
    gripper["type"] = cell.grippers[r].type;
    gripper["max_width_mm"] = cell.grippers[r].max_opening_mm;
    if (cell.grippers[r].top_tool()) gripper["tool"] = top_tool_json(cell.grippers[r].top);
    json robot = json::object();
    robot["name"] = spec.name;
    robot["type"] = spec.model.type;
    robot["joints"] = std::move(names);
    robot["busy_s"] = busy[r];
    robot["base"] = matrix_json(spec.base);
    robot["chain"] = std::move(chain);
    robot["flange"] = matrix_json(spec.model.flange);
    robot["tcp"] = matrix_json(cell.grippers[r].tcp());
    robot["gripper"] = std::move(gripper);
    robots.push_back(std::move(robot));
  }
  out["robots"] = std::move(robots);
  out["plate"] = json{{"frame", matrix_json(sim.cell_from_plate)}};

  json steps = json::array();
  for (const exec::StepTiming& s : e.parallel) {
    json step = json::object();
    step["index"] = s.index;
    step["robot"] = cell.robots[s.robot].name;
    step["start_s"] = s.start;
    step["end_s"] = s.end;
    step["grip_s"] = s.grip;
    step["action"] = std::string(exec::action_name(s.action));
    step["parts"] = s.parts;
    steps.push_back(std::move(step));
  }
  out["steps"] = std::move(steps);

  // Samples, robot by robot; `held` follows the grips: a pick's parts from its
  // grip on, until the grip of the place that lets them go.
  json samples = json::array();
  for (const exec::Track& t : e.tracks) {
    struct Holding {
      double from;
      double to;
      const std::vector<std::string>* parts;
    };
    std::vector<Holding> holding;
    const exec::StepTiming* pick = nullptr;
    for (const exec::StepTiming& s : e.parallel) {
      if (s.robot != t.robot) continue;
      if (s.action == exec::StepAction::kPick) {
        pick = &s;
      } else if (pick) {
        holding.push_back(Holding{pick->grip, s.grip, &pick->parts});
        pick = nullptr;
      }
    }
    std::size_t h = 0;
    for (std::size_t k = 0; k < t.t.size(); ++k) {
      while (h < holding.size() && holding[h].to <= t.t[k]) ++h;
      json sample = json::object();
      sample["t"] = t.t[k];
      sample["robot"] = cell.robots[t.robot].name;
      sample["q"] = t.q[k];
      sample["gripper_width_mm"] = t.opening[k] * 1000.0;
      const bool held = h < holding.size() && holding[h].from <= t.t[k];
      sample["held"] = held ? json(*holding[h].parts) : json::array();
      samples.push_back(std::move(sample));
    }
  }
  out["samples"] = std::move(samples);

  json issues = json::array();
  for (const exec::Issue& i : e.issues) issues.push_back(json{{"step", i.step}, {"what", i.what}});
  out["issues"] = std::move(issues);
  return out;
}

void number_as_scheduled(json& timeline, const Simulation& sim, const std::string& plan_file) {
  timeline["plan_file"] = plan_file;
  const std::vector<std::size_t>& order = sim.execution.order;
  if (order.size() != sim.jobs.size()) return;  // add_schedule kept the plan's order and numbers
  std::map<long long, long long> scheduled;     // plan index -> index in the scheduled plan
  for (std::size_t n = 0; n < order.size(); ++n) {
    scheduled[sim.jobs[order[n]].index] = static_cast<long long>(n) + 1;
  }
  auto renumber = [&](json& value) {
    const auto it = scheduled.find(value.get<long long>());
    if (it != scheduled.end()) value = it->second;
  };
  for (json& step : timeline.at("steps")) renumber(step.at("index"));
  for (json& issue : timeline.at("issues")) {
    if (issue.at("step").get<long long>() != 0) renumber(issue.at("step"));
  }
}

void add_schedule(plan::PlanDocument& plan, const Simulation& sim, const cell::CellDescription& cell) {
  std::vector<plan::PlanStep>& steps = plan.steps;
  plan.manipulators.clear();
  for (std::size_t r = 0; r < cell.robots.size(); ++r) {
    plan::PlanManipulator robot;
    robot.name = cell.robots[r].name;
    plan.manipulators.push_back(std::move(robot));
    plan::PlanManipulator gripper;
    gripper.name = cell.grippers[r].name;
    gripper.kind = ManipulatorKind::kGripper;
    gripper.mounted_on = cell.robots[r].name;
    if (cell.grippers[r].top_tool()) {
      gripper.tool = plan::GripperTool::kInsertTwist;
      gripper.band_studs = cell.grippers[r].top.band_studs;
    }
    plan.manipulators.push_back(std::move(gripper));
  }
  for (std::size_t k = 0; k < steps.size() && k < sim.execution.parallel.size(); ++k) {
    const std::size_t r = sim.execution.robot_of[k];
    steps[k].manipulators = {cell.robots[r].name, cell.grippers[r].name};
    steps[k].start_s = sim.execution.parallel[k].start;
    steps[k].end_s = sim.execution.parallel[k].end;
  }
  // Steps are in execution order (plan-format.md): the schedule's, which may take up steps that
  // commute ahead of the plan's order; the indices count again from 1.
  if (sim.execution.order.size() == steps.size()) {
    std::vector<plan::PlanStep> ordered;
    ordered.reserve(steps.size());
    for (std::size_t k : sim.execution.order) {
      ordered.push_back(std::move(steps[k]));
      ordered.back().index = static_cast<int>(ordered.size());
    }
    steps = std::move(ordered);
    renumber_feeder_parts(plan);
  }
}

}  // namespace fabplan::sim
