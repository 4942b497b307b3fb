#include "cell/cell_file.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/input_error.hpp"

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

}  // namespace

CellDescription parse_cell(const std::string& text, const std::string& name) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    int line = 1;
    for (std::size_t k = 0; k + 1 < e.byte && k < text.size(); ++k) line += text[k] == '\n';
    throw InputError(name, line, std::string("not valid JSON: ") + e.what());
  }
  const Reader r(name);
  if (!doc.is_object()) r.fail("the file", "must be a JSON object");
  r.known_keys(doc, "the file", {"schema", "robots", "feeders", "plate", "homes", "overrides"});
  if (r.text(r.member(doc, "the file", "schema"), "schema") != "fabplan.cell/1") {
    r.fail("schema", "must be \"fabplan.cell/1\", not " + doc["schema"].dump());
  }
  CellDescription cell;
  std::set<std::string> names;
  auto unique = [&](const std::string& n, const std::string& where) {
    if (!names.insert(n).second) r.fail(where, "the name \"" + n + "\" is used twice");
  };
  const json& robots = r.member(doc, "the file", "robots");
  if (!robots.is_array() || robots.empty()) r.fail("robots", "must be a non-empty list");
  if (robots.size() * 2 > kMaxManipulators) r.fail("robots", "at most 32 robots");
  for (std::size_t k = 0; k < robots.size(); ++k) {
    const std::string where = "robots[" + std::to_string(k) + "]";
    const json& robot = robots[k];
    if (!robot.is_object()) r.fail(where, "must be an object");
    r.known_keys(robot, where, {"name", "type", "gripper", "base", "home", "speed", "acceleration"});
    const std::string robot_name = r.text(r.member(robot, where, "name"), where + ".name");
    unique(robot_name, where + ".name");
    if (robot.contains("type")) (void)r.text(robot["type"], where + ".type");
    const json& g = r.member(robot, where, "gripper");
    const std::string gw = where + ".gripper";
    if (!g.is_object()) r.fail(gw, "must be an object");
    r.known_keys(g, gw, {"name", "type", "max_opening_mm", "finger_strip_cells", "mount", "fingers"});
    GripperSpec spec;
    spec.name = r.text(r.member(g, gw, "name"), gw + ".name");
    unique(spec.name, gw + ".name");
    if (g.contains("type")) spec.type = r.text(g["type"], gw + ".type");
    if (spec.type != "wsg50") r.fail(gw + ".type", "unknown gripper type \"" + spec.type + "\" (known: wsg50)");
    if (g.contains("max_opening_mm")) spec.max_opening_mm = r.positive(g["max_opening_mm"], gw + ".max_opening_mm");
    if (g.contains("finger_strip_cells")) {
      spec.finger_strip_cells = r.whole(g["finger_strip_cells"], gw + ".finger_strip_cells", 1);
    }
    const auto robot_id = static_cast<ManipulatorId>(cell.manipulators.size());
    cell.manipulators.push_back(Manipulator{robot_name, ManipulatorKind::kRobot, kNoManipulator});
    cell.manipulators.push_back(Manipulator{spec.name, ManipulatorKind::kGripper, robot_id});
    cell.grippers.push_back(spec);
  }
  if (doc.contains("feeders")) {
    const json& feeders = doc["feeders"];
    if (!feeders.is_array()) r.fail("feeders", "must be a list");
    for (std::size_t k = 0; k < feeders.size(); ++k) {
      const std::string where = "feeders[" + std::to_string(k) + "]";
      const json& f = feeders[k];
      if (!f.is_object()) r.fail(where, "must be an object");
      r.known_keys(f, where, {"name", "part", "color", "count", "pose"});
      FeederSpec spec;
      spec.name = r.text(r.member(f, where, "name"), where + ".name");
      unique(spec.name, where + ".name");
      spec.part = r.text(r.member(f, where, "part"), where + ".part");
      spec.colour = r.whole(r.member(f, where, "color"), where + ".color", 0);
      if (f.contains("count") && !f["count"].is_null()) spec.count = r.whole(f["count"], where + ".count", 0);
      cell.feeders.push_back(spec);
    }
  }
  return cell;
}

CellDescription read_cell_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot read the file");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_cell(s.str(), path);
}

}  // namespace fabplan::cell
