#include "fabplan/cell/cell_file.hpp"

#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

#include "fabplan/core/input_error.hpp"
#include "fabplan/io/file_read.hpp"
#include "fabplan/io/json_input.hpp"

namespace fabplan::cell {
namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& why) const {
    throw InputError(name_, 0, where + ": " + why);
  }

  const json& member(const json& object, const std::string& where, const char* key) const {
    if (!object.is_object()) fail(where, "must be an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(where, std::string("missing key \"") + key + "\"");
    return *it;
  }

  std::string text(const json& value, const std::string& where) const {
    if (!value.is_string() || value.get<std::string>().empty())
      fail(where, "must be a non-empty string, not " + value.dump());
    return value.get<std::string>();
  }

  double positive(const json& value, const std::string& where) const {
    if (!value.is_number() || value.get<double>() <= 0) fail(where, "must be a positive number, not " + value.dump());
    return value.get<double>();
  }

  int whole(const json& value, const std::string& where, int lowest) const {
    if (!value.is_number_integer() || value.get<long long>() < lowest || value.get<long long>() > 1000000000) {
      fail(where, "must be a whole number of at least " + std::to_string(lowest) + ", not " + value.dump());
    }
    return value.get<int>();
  }

  // A number from `lowest` to `highest`: the motions' sampling follows their durations, so a
  // speed near zero would take the simulation's time and memory without bound.
  double between(const json& value, const std::string& where, double lowest, double highest) const {
    if (!value.is_number() || !(value.get<double>() >= lowest) || !(value.get<double>() <= highest)) {
      std::ostringstream range;
      range << "must be a number from " << lowest << " to " << highest << ", not " << value.dump();
      fail(where, range.str());
    }
    return value.get<double>();
  }

  Eigen::Vector3d vector3(const json& value, const std::string& where) const {
    if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
        !value[2].is_number()) {
      fail(where, "must be a list of 3 numbers, not " + value.dump());
    }
    return {value[0].get<double>(), value[1].get<double>(), value[2].get<double>()};
  }

  // { "xyz": [m, m, m], "rpy_deg": [roll, pitch, yaw] } (fixed axes, as in URDF).
  Eigen::Isometry3d pose(const json& value, const std::string& where) const {
    if (!value.is_object()) fail(where, "must be an object with \"xyz\" and \"rpy_deg\", not " + value.dump());
    known_keys(value, where, {"xyz", "rpy_deg"});
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    if (value.contains("xyz")) t.translation() = vector3(value["xyz"], where + ".xyz");
    if (value.contains("rpy_deg")) {
      const Eigen::Vector3d r = vector3(value["rpy_deg"], where + ".rpy_deg") * (std::numbers::pi / 180.0);
      t.linear() =
          (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
              .toRotationMatrix();
    }
    return t;
  }

  // Six joint angles in degrees, within the robot's limits.
  robot::Joints joints_deg(const json& value, const std::string& where, const robot::RobotModel& model) const {
    if (!value.is_array() || value.size() != robot::kJoints)
      fail(where, "must be a list of 6 angles in degrees, not " + value.dump());
    robot::Joints q;
    for (std::size_t k = 0; k < robot::kJoints; ++k) {
      if (!value[k].is_number()) fail(where, "must be a list of 6 angles in degrees, not " + value.dump());
      q[k] = value[k].get<double>() * std::numbers::pi / 180.0;
      const robot::UrdfJoint& j = model.joints[k];
      if (q[k] < j.lower || q[k] > j.upper) {
        fail(where, "joint " + std::to_string(k + 1) + " = " + value[k].dump() + " deg is outside the " + model.type +
                        "'s limits " + degrees(j.lower) + ".." + degrees(j.upper));
      }
    }
    return q;
  }

  static std::string degrees(double rad) {
    std::ostringstream s;
    s << rad * 180.0 / std::numbers::pi;
    return s.str();
  }

  void known_keys(const json& object, const std::string& where, std::initializer_list<const char*> keys) const {
    for (const auto& [key, value] : object.items()) {
      bool known = false;
      for (const char* k : keys) known = known || key == k;
      if (!known) fail(where, "unknown key \"" + key + "\"");
    }
  }

 private:
  std::string name_;
};

std::string known_robot_types() {
  std::string out;
  for (const std::string& t : robot::robot_types()) out += (out.empty() ? "" : ", ") + t;
  return out;
}

// Robot k of n of the default layout: facing the plate centre from 0.55 m, the
// first from -x, the second from +x, more spread around it.
Eigen::Isometry3d default_base(std::size_t k, std::size_t n, const Eigen::Isometry3d& plate) {
  const double angle = n <= 2 ? std::numbers::pi * static_cast<double>(k)
                              : 2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = plate.translation() - 0.55 * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0);
  base.translation().z() = 0;
  base.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return base;
}

robot::Joints default_home(const robot::RobotModel& model) {
  // KUKA arms wait with the tool pointing down above the work; the UR5 at its own home.
  if (model.opw) return {0, -std::numbers::pi / 2, std::numbers::pi / 2, 0, std::numbers::pi / 2, 0};
  return model.home;
}

Eigen::Isometry3d default_plate() {
  Eigen::Isometry3d plate = Eigen::Isometry3d::Identity();
  plate.translation() = Eigen::Vector3d(0.55, 0, 0);
  return plate;
}

}  // namespace

std::optional<FingerSpec> finger_set(const std::string& name) {
  if (name == "duplo") return FingerSpec{};
  if (name == "system") return FingerSpec{0.10, 0.008, 0.004, 0.004};
  return std::nullopt;
}

Eigen::Isometry3d GripperSpec::tcp() const {
  if (top_tool()) return mount * Eigen::Translation3d(0, 0, top.length);
  return mount * Eigen::Translation3d(0, 0, jaw_height + fingers.length - fingers.grip_depth);
}

namespace {

// Names of robots, grippers and feeders: one set, no name twice.
class NameSet {
 public:
  explicit NameSet(const Reader& r) : r_(r) {}
  void add(const std::string& n, const std::string& where) {
    if (!names_.insert(n).second) r_.fail(where, "the name \"" + n + "\" is used twice");
  }

 private:
  const Reader& r_;
  std::set<std::string> names_;
};

void read_overrides(const Reader& r, const json& o, MotionSettings& motion) {
  if (!o.is_object()) r.fail("overrides", "must be an object");
  r.known_keys(o, "overrides", {"lin_speed", "lin_acceleration", "approach", "clearance"});
  if (o.contains("lin_speed")) motion.lin_speed = r.between(o["lin_speed"], "overrides.lin_speed", 0.01, 2);
  if (o.contains("lin_acceleration")) {
    motion.lin_acceleration = r.between(o["lin_acceleration"], "overrides.lin_acceleration", 0.1, 50);
  }
  if (o.contains("approach")) motion.approach = r.between(o["approach"], "overrides.approach", 0.001, 0.5);
  if (o.contains("clearance")) motion.clearance = r.between(o["clearance"], "overrides.clearance", 0.001, 0.5);
}

void read_fingers(const Reader& r, const json& f, const std::string& fw, GripperSpec& spec) {
  if (!f.is_object()) r.fail(fw, "must be an object");
  r.known_keys(f, fw, {"set", "length", "width", "thickness", "grip_depth"});
  FingerSpec& fingers = spec.fingers;
  if (f.contains("set")) {
    spec.finger_set = r.text(f["set"], fw + ".set");
    const auto set = finger_set(spec.finger_set);
    if (!set) r.fail(fw + ".set", "unknown finger set " + f["set"].dump() + " (known: duplo, system)");
    fingers = *set;
  }
  if (f.contains("length")) fingers.length = r.positive(f["length"], fw + ".length");
  if (f.contains("width")) fingers.width = r.positive(f["width"], fw + ".width");
  if (f.contains("thickness")) fingers.thickness = r.positive(f["thickness"], fw + ".thickness");
  if (f.contains("grip_depth")) fingers.grip_depth = r.positive(f["grip_depth"], fw + ".grip_depth");
  if (fingers.grip_depth >= fingers.length) {
    r.fail(fw + ".grip_depth", "must be shorter than the fingers (" + f.value("length", json(0.06)).dump() + ")");
  }
}

void read_top_tool(const Reader& r, const json& t, const std::string& tw, TopToolSpec& tool) {
  if (!t.is_object()) r.fail(tw, "must be an object");
  r.known_keys(t, tw, {"band_studs", "length", "body"});
  if (t.contains("band_studs")) tool.band_studs = r.whole(t["band_studs"], tw + ".band_studs", 1);
  if (t.contains("length")) tool.length = r.between(t["length"], tw + ".length", 0.01, 0.5);
  if (t.contains("body")) {
    const json& b = t["body"];
    if (!b.is_array() || b.size() != 3) r.fail(tw + ".body", "must be three lengths in m, not " + b.dump());
    for (int k = 0; k < 3; ++k) tool.body[k] = r.between(b[k], tw + ".body[" + std::to_string(k) + "]", 0.001, 0.5);
  }
}

// The keys that only the WSG 50 (jaws) or only the top tool takes.
void check_tool_keys(const Reader& r, const json& g, const std::string& gw, const GripperSpec& spec) {
  const std::vector<std::string> jaws_only{"max_opening_mm", "finger_strip_cells", "fingers"};
  for (const std::string& key : jaws_only) {
    if (spec.top_tool() && g.contains(key)) r.fail(gw + "." + key, "an insert_twist tool has no jaws");
  }
  if (!spec.top_tool() && g.contains("tool")) r.fail(gw + ".tool", "only an insert_twist gripper takes \"tool\"");
}

GripperSpec read_gripper(const Reader& r, const json& g, const std::string& gw, NameSet& names) {
  if (!g.is_object()) r.fail(gw, "must be an object");
  r.known_keys(g, gw, {"name", "type", "max_opening_mm", "finger_strip_cells", "mount", "fingers", "tool", "mass_kg"});
  GripperSpec spec;
  spec.name = r.text(r.member(g, gw, "name"), gw + ".name");
  names.add(spec.name, gw + ".name");
  if (g.contains("type")) spec.type = r.text(g["type"], gw + ".type");
  if (spec.type != "wsg50" && spec.type != "insert_twist") {
    r.fail(gw + ".type", "unknown gripper type \"" + spec.type + "\" (known: wsg50, insert_twist)");
  }
  check_tool_keys(r, g, gw, spec);
  if (g.contains("max_opening_mm")) spec.max_opening_mm = r.positive(g["max_opening_mm"], gw + ".max_opening_mm");
  if (spec.max_opening_mm > 110) {
    r.fail(gw + ".max_opening_mm", "the WSG 50-110 opens at most 110 mm, not " + g["max_opening_mm"].dump());
  }
  if (g.contains("finger_strip_cells")) {
    spec.finger_strip_cells = r.whole(g["finger_strip_cells"], gw + ".finger_strip_cells", 1);
  }
  if (g.contains("mount")) spec.mount = r.pose(g["mount"], gw + ".mount");
  if (g.contains("fingers")) read_fingers(r, g["fingers"], gw + ".fingers", spec);
  if (g.contains("tool")) read_top_tool(r, g["tool"], gw + ".tool", spec.top);
  if (g.contains("mass_kg")) spec.mass = r.between(g["mass_kg"], gw + ".mass_kg", 0.01, 20);
  return spec;
}

// robots[k].controller: the controller's numbers the programs use. A KUKA controller counts its
// inputs and outputs from 1 and keeps 16 TOOL_DATA, 32 BASE_DATA and 32 $TIMER entries; a UR
// arm's standard digital inputs and outputs are 0 to 7.
ControllerSpec read_controller(const Reader& r, const json* c, const std::string& where, bool kuka) {
  ControllerSpec out;
  if (!kuka) {  // the UR's standard digital outputs and inputs 0 and 1
    out.close_output = 0;
    out.open_output = 1;
    out.closed_input = 0;
    out.opened_input = 1;
  }
  if (!c) return out;
  if (!c->is_object()) r.fail(where, "must be an object");
  r.known_keys(*c, where,
               {"close_output", "open_output", "closed_input", "opened_input", "confirm_timeout_s", "tool_data",
                "base_data", "timer"});
  const int lowest = kuka ? 1 : 0;
  const int highest = kuka ? 4096 : 7;
  const auto io = [&](const char* key, int& value) {
    if (!c->contains(key)) return;
    const std::string w = where + "." + key;
    value = r.whole((*c)[key], w, lowest);
    if (value > highest) r.fail(w, "must be at most " + std::to_string(highest) + ", not " + (*c)[key].dump());
  };
  io("close_output", out.close_output);
  io("open_output", out.open_output);
  io("closed_input", out.closed_input);
  io("opened_input", out.opened_input);
  if (out.close_output == out.open_output) r.fail(where + ".open_output", "must differ from close_output");
  if (out.closed_input == out.opened_input) r.fail(where + ".opened_input", "must differ from closed_input");
  if (c->contains("confirm_timeout_s")) {
    out.confirm_timeout = r.between((*c)["confirm_timeout_s"], where + ".confirm_timeout_s", 0.05, 60);
  }
  const auto entry = [&](const char* key, int highest_entry, int& value) {
    if (!c->contains(key)) return;
    const std::string w = where + "." + key;
    if (!kuka) r.fail(w, "is a KUKA controller's entry; this robot is a UR arm");
    value = r.whole((*c)[key], w, 1);
    if (value > highest_entry)
      r.fail(w, "must be at most " + std::to_string(highest_entry) + ", not " + (*c)[key].dump());
  };
  entry("tool_data", 16, out.tool_data);
  entry("base_data", 32, out.base_data);
  entry("timer", 32, out.timer);
  return out;
}

// A robot's home: six angles, or the name of one of the file's "homes".
robot::Joints read_home(const Reader& r, const json& h, const std::string& where, const json& homes,
                        const robot::RobotModel& model) {
  if (!h.is_string()) return r.joints_deg(h, where, model);
  const auto named = homes.find(h.get<std::string>());
  if (named == homes.end()) r.fail(where, "no home pose named " + h.dump() + " in \"homes\"");
  return r.joints_deg(*named, "homes." + h.get<std::string>(), model);
}

// Robot k of n (robots[k]); its base defaults to the layout around the plate.
RobotSpec read_robot(const Reader& r, const json& robot, std::size_t k, std::size_t n, const json& homes,
                     const Eigen::Isometry3d& plate, NameSet& names) {
  const std::string where = "robots[" + std::to_string(k) + "]";
  if (!robot.is_object()) r.fail(where, "must be an object");
  r.known_keys(robot, where, {"name", "type", "gripper", "base", "home", "speed", "acceleration", "controller"});
  RobotSpec rs;
  rs.name = r.text(r.member(robot, where, "name"), where + ".name");
  names.add(rs.name, where + ".name");
  const std::string type = robot.contains("type") ? r.text(robot["type"], where + ".type") : "kr6_r900_sixx";
  auto model = robot::make_robot_model(type);
  if (!model) r.fail(where + ".type", "unknown robot type \"" + type + "\" (known: " + known_robot_types() + ")");
  rs.model = *model;
  rs.base = robot.contains("base") ? r.pose(robot["base"], where + ".base") : default_base(k, n, plate);
  rs.home =
      robot.contains("home") ? read_home(r, robot["home"], where + ".home", homes, rs.model) : default_home(rs.model);
  if (robot.contains("speed")) rs.speed = r.between(robot["speed"], where + ".speed", 0.01, 1);
  if (robot.contains("acceleration"))
    rs.acceleration = r.between(robot["acceleration"], where + ".acceleration", 0.01, 1);
  const auto controller = robot.find("controller");
  rs.controller = read_controller(r, controller == robot.end() ? nullptr : &*controller, where + ".controller",
                                  rs.model.opw.has_value());
  return rs;
}

// Feeder k (feeders[k]); by default one of a row of magazines beside the plate on the -y side.
FeederSpec read_feeder(const Reader& r, const json& f, std::size_t k, const Eigen::Isometry3d& plate, NameSet& names) {
  const std::string where = "feeders[" + std::to_string(k) + "]";
  if (!f.is_object()) r.fail(where, "must be an object");
  r.known_keys(f, where, {"name", "part", "color", "count", "pose"});
  FeederSpec spec;
  spec.name = r.text(r.member(f, where, "name"), where + ".name");
  names.add(spec.name, where + ".name");
  spec.part = r.text(r.member(f, where, "part"), where + ".part");
  spec.colour = r.whole(r.member(f, where, "color"), where + ".color", 0);
  if (f.contains("count") && !f["count"].is_null()) spec.count = r.whole(f["count"], where + ".count", 0);
  spec.pose = Eigen::Isometry3d::Identity();
  spec.pose.translation() = plate * Eigen::Vector3d(-0.15 + 0.08 * static_cast<double>(k), -0.26, 0);
  if (f.contains("pose")) spec.pose = r.pose(f["pose"], where + ".pose");
  return spec;
}

}  // namespace

CellDescription parse_cell(const std::string& text, const std::string& name) {
  const json doc = io::parse_json_text(text, name);
  const Reader r(name);
  if (!doc.is_object()) r.fail("the file", "must be a JSON object");
  r.known_keys(doc, "the file", {"schema", "robots", "feeders", "plate", "homes", "overrides"});
  if (r.text(r.member(doc, "the file", "schema"), "schema") != "fabplan.cell/1") {
    r.fail("schema", "must be \"fabplan.cell/1\", not " + doc["schema"].dump());
  }
  CellDescription cell;
  cell.plate = doc.contains("plate") ? r.pose(doc["plate"], "plate") : default_plate();
  if (doc.contains("overrides")) read_overrides(r, doc["overrides"], cell.motion);
  const json homes = doc.contains("homes") ? doc["homes"] : json::object();
  if (!homes.is_object()) r.fail("homes", "must be an object of named joint poses");
  NameSet names(r);
  const json& robots = r.member(doc, "the file", "robots");
  if (!robots.is_array() || robots.empty()) r.fail("robots", "must be a non-empty list");
  if (robots.size() * 2 > kMaxManipulators) r.fail("robots", "at most 32 robots");
  for (std::size_t k = 0; k < robots.size(); ++k) {
    RobotSpec rs = read_robot(r, robots[k], k, robots.size(), homes, cell.plate, names);
    const std::string gw = "robots[" + std::to_string(k) + "].gripper";
    GripperSpec spec = read_gripper(r, r.member(robots[k], "robots[" + std::to_string(k) + "]", "gripper"), gw, names);
    const auto robot_id = static_cast<ManipulatorId>(cell.manipulators.size());
    cell.manipulators.push_back(Manipulator{rs.name, ManipulatorKind::kRobot, kNoManipulator});
    cell.manipulators.push_back(Manipulator{spec.name, ManipulatorKind::kGripper, robot_id});
    cell.robots.push_back(std::move(rs));
    cell.grippers.push_back(std::move(spec));
  }
  if (doc.contains("feeders")) {
    const json& feeders = doc["feeders"];
    if (!feeders.is_array()) r.fail("feeders", "must be a list");
    for (std::size_t k = 0; k < feeders.size(); ++k)
      cell.feeders.push_back(read_feeder(r, feeders[k], k, cell.plate, names));
  }
  return cell;
}

CellDescription default_cell_description(int robots, const std::string& finger_set) {
  if (!cell::finger_set(finger_set)) throw std::invalid_argument("no finger set named " + finger_set);
  std::string text = R"({"schema": "fabplan.cell/1", "robots": [)";
  // Several robots wait at the plate's edge, out of each other's way: the tool down 0.33 m in
  // front of the base (the plate begins at 0.36 m), 0.25 m up.
  const std::string home = robots > 1 ? R"(, "home": [0, -80, 142, 0, 28, 0])" : "";
  for (int k = 1; k <= robots; ++k) {
    text += (k > 1 ? "," : "") + std::string(R"({"name": "robot)") + std::to_string(k) +
            R"(", "gripper": {"name": "gripper)" + std::to_string(k) + R"(", "fingers": {"set": ")" + finger_set +
            R"("}})" + home + "}";
  }
  return parse_cell(text + "]}", "the built-in cell");
}

CellDescription read_cell_file(const std::string& path) { return parse_cell(io::read_input_file(path), path); }

}  // namespace fabplan::cell
