#include "fabplan/plan/plan_reader.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "fabplan/core/enum_names.hpp"
#include "fabplan/core/input_error.hpp"
#include "fabplan/io/file_read.hpp"
#include "fabplan/io/json_input.hpp"

namespace fabplan::plan {

constexpr std::array kPlanStatusNames{"solved", "no_plan", "limit_reached", "invalid_input"};
static_assert(names_cover(kPlanStatusNames, PlanStatus::kInvalidInput));

const char* to_string(PlanStatus status) { return enum_name(status, kPlanStatusNames); }

const char* to_string(PlanAction action) { return action == PlanAction::kPick ? "pick" : "place"; }
const char* to_string(JawAxis axis) { return axis == JawAxis::kX ? "x" : "z"; }
const char* to_string(PlaceTarget target) { return target == PlaceTarget::kGoal ? "goal" : "intermediate"; }
const char* to_string(GripperTool tool) { return tool == GripperTool::kSideJaws ? "side_jaws" : "insert_twist"; }
const char* to_string(PressEdge edge) { return edge == PressEdge::kLow ? "low" : "high"; }

namespace {

using nlohmann::json;

// Reads one file's fields; every failure names the field's path.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(file_, 0, where + ": " + what);
  }

  // Member `key` of the object at `where`; nullptr when absent.
  static const json* find(const json& obj, const char* key) {
    const auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }
  const json& required(const json& obj, const char* key, const std::string& where) const {
    const json* v = find(obj, key);
    if (!v) fail(where.empty() ? key : where + "." + key, "missing");
    return *v;
  }
  static std::string at(const std::string& where, const char* key) { return where.empty() ? key : where + "." + key; }

  void object(const json& v, const std::string& where) const {
    if (!v.is_object()) fail(where, "must be an object, not " + v.dump());
  }
  const json& list(const json& v, const std::string& where) const {
    if (!v.is_array()) fail(where, "must be a list, not " + v.dump());
    return v;
  }
  std::string text(const json& v, const std::string& where) const {
    if (!v.is_string()) fail(where, "must be a string, not " + v.dump());
    return v.get<std::string>();
  }
  std::optional<std::string> text_or_null(const json* v, const std::string& where) const {
    if (!v || v->is_null()) return std::nullopt;
    return text(*v, where);
  }
  std::vector<std::string> texts(const json& v, const std::string& where) const {
    if (!v.is_array()) fail(where, "must be a list of strings, not " + v.dump());
    std::vector<std::string> out;
    for (const json& x : v) out.push_back(text(x, where));
    return out;
  }
  int integer(const json& v, const std::string& where, const char* what = "an integer") const {
    const bool fits = v.is_number_unsigned()
                          ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                          : v.is_number_integer() && v.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                                v.get<std::int64_t>() <= std::numeric_limits<int>::max();
    if (!fits) fail(where, std::string("must be ") + what + ", not " + v.dump());
    return v.get<int>();
  }
  Press read_press(const json& v, const std::string& where) const {
    object(v, where);
    Press out;
    const std::string edge = text(required(v, "edge", where), at(where, "edge"));
    if (edge != "low" && edge != "high")
      fail(at(where, "edge"), "must be \"low\" or \"high\", not " + v["edge"].dump());
    out.edge = edge == "low" ? PressEdge::kLow : PressEdge::kHigh;
    const std::string ow = at(where, "offset");
    const std::uint64_t offset = count(required(v, "offset", where), ow);
    if (offset > 1000) fail(ow, "must be a stud count along the part, not " + v["offset"].dump());
    out.offset = static_cast<int>(offset);
    return out;
  }
  std::uint64_t count(const json& v, const std::string& where) const {
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
      fail(where, "must be a whole number, not " + v.dump());
    return v.get<std::uint64_t>();
  }
  double number(const json& v, const std::string& where) const {
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(where, "must be a number, not " + v.dump());
    return snapped_number(v.get<double>());
  }
  template <std::size_t N>
  std::array<double, N> numbers(const json& v, const std::string& where) const {
    if (!v.is_array() || v.size() != N)
      fail(where, "must be a list of " + std::to_string(N) + " numbers, not " + v.dump());
    std::array<double, N> out{};
    for (std::size_t k = 0; k < N; ++k) out[k] = number(v[k], where + "[" + std::to_string(k) + "]");
    return out;
  }

  PlanDocument read(const json& doc) const;
  std::optional<PlanOptions> options(const json& doc) const;

 private:
  PlanStep step(const json& s, const std::string& where) const;
  std::string file_;
};

PlanStep Reader::step(const json& s, const std::string& where) const {
  object(s, where);
  PlanStep out;
  out.index = integer(required(s, "index", where), at(where, "index"), "a step number");
  if (out.index < 1) fail(at(where, "index"), "must be a step number, not " + s["index"].dump());
  const std::string action = text(required(s, "action", where), at(where, "action"));
  if (action == "pick") {
    out.action = PlanAction::kPick;
  } else if (action == "place") {
    out.action = PlanAction::kPlace;
  } else {
    fail(at(where, "action"), "must be \"pick\" or \"place\", not " + s["action"].dump());
  }
  out.manipulators = texts(required(s, "manipulators", where), at(where, "manipulators"));
  const json& grip = required(s, "grip", where);
  const std::string gw = at(where, "grip");
  object(grip, gw);
  out.grip.part = text(required(grip, "part", gw), at(gw, "part"));
  const std::string axis = text(required(grip, "axis", gw), at(gw, "axis"));
  if (axis == "x") {
    out.grip.axis = JawAxis::kX;
  } else if (axis == "z") {
    out.grip.axis = JawAxis::kZ;
  } else {
    fail(at(gw, "axis"), "must be \"x\" or \"z\", not " + grip["axis"].dump());
  }
  if (const json* press = find(grip, "press")) out.grip.press = read_press(*press, at(gw, "press"));
  if (const json* f = find(s, "feeder")) {
    if (out.action != PlanAction::kPick) fail(at(where, "feeder"), "only a pick takes from a feeder");
    out.feeder = text(*f, at(where, "feeder"));
  }
  out.parts = texts(required(s, "parts", where), at(where, "parts"));
  if (out.parts.empty()) fail(at(where, "parts"), "must name at least the gripped part");
  if (out.action == PlanAction::kPlace) {
    const std::string target = text(required(s, "target", where), at(where, "target"));
    if (target == "goal") {
      out.target = PlaceTarget::kGoal;
    } else if (target == "intermediate") {
      out.target = PlaceTarget::kIntermediate;
    } else {
      fail(at(where, "target"), "must be \"goal\" or \"intermediate\", not " + s["target"].dump());
    }
    const json& poses = required(s, "poses", where);
    const std::string pw = at(where, "poses");
    object(poses, pw);
    for (const auto& [id, pose] : poses.items()) {
      const std::string w = pw + "." + id;
      object(pose, w);
      LdrawPartPose p;
      p.position = numbers<3>(required(pose, "position", w), w + ".position");
      p.matrix = numbers<9>(required(pose, "matrix", w), w + ".matrix");
      out.poses.emplace(id, p);
    }
  } else if (find(s, "target") || find(s, "poses")) {
    fail(where, "a pick has no target and no poses");
  }
  if (const json* v = find(s, "start_s")) out.start_s = number(*v, at(where, "start_s"));
  if (const json* v = find(s, "end_s")) out.end_s = number(*v, at(where, "end_s"));
  if (out.start_s.has_value() != out.end_s.has_value()) fail(where, "start_s and end_s come together");
  if (out.start_s && *out.end_s < *out.start_s) fail(at(where, "end_s"), "must not be before start_s");
  return out;
}

PlanDocument Reader::read(const json& doc) const {
  if (!doc.is_object()) fail("the file", "must hold a JSON object, not " + std::string(doc.type_name()));
  PlanDocument out;
  const json* schema = find(doc, "schema");
  if (!schema || *schema != "fabplan.plan/1") fail("schema", "must be \"fabplan.plan/1\"");
  if (const json* generator = find(doc, "generator")) out.generator = text(*generator, "generator");
  out.goal_file = text(required(doc, "goal_file", ""), "goal_file");
  out.scene_file = text_or_null(find(doc, "scene_file"), "scene_file");
  out.scene_ldraw = text_or_null(find(doc, "scene_ldraw"), "scene_ldraw");
  const std::string status = text(required(doc, "status", ""), "status");
  bool known = false;
  for (PlanStatus s :
       {PlanStatus::kSolved, PlanStatus::kNoPlan, PlanStatus::kLimitReached, PlanStatus::kInvalidInput}) {
    if (status == to_string(s)) {
      out.status = s;
      known = true;
    }
  }
  if (!known) fail("status", "must be solved, no_plan, limit_reached or invalid_input, not " + doc["status"].dump());
  out.reason = text_or_null(find(doc, "reason"), "reason");
  if (const json* c = find(doc, "config")) out.config = text(*c, "config");

  const json& cell = required(doc, "cell", "");
  object(cell, "cell");
  const json& mans = list(required(cell, "manipulators", "cell"), "cell.manipulators");
  for (std::size_t k = 0; k < mans.size(); ++k) {
    const std::string w = "cell.manipulators[" + std::to_string(k) + "]";
    object(mans[k], w);
    PlanManipulator m;
    m.name = text(required(mans[k], "name", w), w + ".name");
    const std::string kind = text(required(mans[k], "kind", w), w + ".kind");
    if (kind == "robot") {
      m.kind = ManipulatorKind::kRobot;
    } else if (kind == "gripper") {
      m.kind = ManipulatorKind::kGripper;
    } else {
      fail(w + ".kind", "must be \"robot\" or \"gripper\", not " + mans[k]["kind"].dump());
    }
    m.mounted_on = text_or_null(find(mans[k], "mounted_on"), w + ".mounted_on");
    if (const json* tool = find(mans[k], "tool")) {
      const std::string name = text(*tool, w + ".tool");
      if (m.kind != ManipulatorKind::kGripper) fail(w + ".tool", "only a gripper has a tool");
      if (name != "side_jaws" && name != "insert_twist") {
        fail(w + ".tool", "must be \"side_jaws\" or \"insert_twist\", not " + tool->dump());
      }
      m.tool = name == "side_jaws" ? GripperTool::kSideJaws : GripperTool::kInsertTwist;
    }
    if (const json* band = find(mans[k], "band_studs")) {
      if (m.tool != GripperTool::kInsertTwist) fail(w + ".band_studs", "only an insert_twist tool engages studs");
      m.band_studs = integer(*band, w + ".band_studs", "a stud count");
      if (m.band_studs < 1) fail(w + ".band_studs", "must be a stud count, not " + band->dump());
    }
    if (m.tool == GripperTool::kInsertTwist && m.band_studs == 0) {
      fail(w + ".band_studs", "an insert_twist tool needs the rows of studs it engages");
    }
    out.manipulators.push_back(std::move(m));
  }
  if (const json* feeders = find(cell, "feeders")) {
    list(*feeders, "cell.feeders");
    for (std::size_t k = 0; k < feeders->size(); ++k) {
      const json& f = (*feeders)[k];
      const std::string w = "cell.feeders[" + std::to_string(k) + "]";
      object(f, w);
      PlanFeeder feeder;
      feeder.name = text(required(f, "name", w), w + ".name");
      feeder.part = text(required(f, "part", w), w + ".part");
      feeder.colour = integer(required(f, "color", w), w + ".color", "an LDraw colour code");
      if (const json* n = find(f, "count"); n && !n->is_null()) {
        feeder.count = integer(*n, w + ".count", "a whole number or null");
        if (*feeder.count < 0) fail(w + ".count", "must be a whole number or null, not " + n->dump());
      }
      out.feeders.push_back(std::move(feeder));
    }
  }

  if (const json* parts = find(doc, "parts")) {
    list(*parts, "parts");
    for (std::size_t k = 0; k < parts->size(); ++k) {
      const json& p = (*parts)[k];
      const std::string w = "parts[" + std::to_string(k) + "]";
      object(p, w);
      PlanPart part;
      part.id = text(required(p, "id", w), w + ".id");
      part.part = text(required(p, "part", w), w + ".part");
      part.colour = integer(required(p, "color", w), w + ".color", "an LDraw colour code");
      if (const json* g = find(p, "goal_line"); g && !g->is_null())
        part.goal_line = integer(*g, w + ".goal_line", "a line number or null");
      part.goal_id = text_or_null(find(p, "goal_id"), w + ".goal_id");
      out.parts.push_back(std::move(part));
    }
  }

  const json& steps = list(required(doc, "steps", ""), "steps");
  for (std::size_t k = 0; k < steps.size(); ++k)
    out.steps.push_back(step(steps[k], "steps[" + std::to_string(k) + "]"));

  if (const json* st = find(doc, "stats")) {
    object(*st, "stats");
    PlanStats& s = out.stats;
    const auto whole = [&](const char* key, std::uint64_t& into) {
      if (const json* v = find(*st, key)) into = count(*v, at("stats", key));
    };
    const auto signed_whole = [&](const char* key, std::int64_t& into) {
      if (const json* v = find(*st, key)) {
        if (!v->is_number_integer()) fail(at("stats", key), "must be an integer, not " + v->dump());
        into = v->get<std::int64_t>();
      }
    };
    const auto real = [&](const char* key, double& into) {
      if (const json* v = find(*st, key)) into = number(*v, at("stats", key));
    };
    whole("expanded", s.expanded);
    whole("generated", s.generated);
    whole("pruned", s.pruned);
    whole("duplicates", s.duplicates);
    whole("reopened", s.reopened);
    signed_whole("initial_estimate", s.initial_estimate);
    signed_whole("best_estimate", s.best_estimate);
    whole("peak_memory_bytes", s.peak_memory_bytes);
    real("search_ms", s.search_ms);
    real("total_ms", s.total_ms);
    real("parse_ms", s.parse_ms);
  }
  out.options = options(doc);
  return out;
}

std::optional<PlanOptions> Reader::options(const json& doc) const {
  if (!doc.is_object()) return std::nullopt;
  const json* o = find(doc, "options");
  if (!o) return std::nullopt;
  object(*o, "options");
  PlanOptions out;
  for (const auto& [key, value] : o->items()) {
    const std::string w = "options." + key;
    if (key == "at") {
      if (!value.is_array() || value.size() != 2) fail(w, "must be a stud cell [I, J], not " + value.dump());
      out.at =
          std::array<int, 2>{integer(value[0], w + "[0]", "a stud cell"), integer(value[1], w + "[1]", "a stud cell")};
    } else if (key == "parts") {
      out.parts_file = text(value, w);
    } else if (key == "grasp") {
      out.grasp = text(value, w);
      if (*out.grasp != "single" && *out.grasp != "multi")
        fail(w, "must be \"single\" or \"multi\", not " + value.dump());
    } else if (key == "feeders") {
      out.feeders = text(value, w);
    } else if (key == "cell") {
      out.cell_file = text(value, w);
    } else if (key == "robots") {
      out.robots = integer(value, w, "a robot count");
      if (*out.robots < 1) fail(w, "must be a robot count, not " + value.dump());
    } else if (key == "skip_parts") {
      if (!value.is_array()) fail(w, "must be a list of part names or \"unknown\", not " + value.dump());
      for (std::size_t k = 0; k < value.size(); ++k)
        out.skip_parts.push_back(text(value[k], w + "[" + std::to_string(k) + "]"));
    } else {
      fail(w, "unknown option (known: at, parts, grasp, feeders, cell, robots, skip_parts)");
    }
  }
  return out;
}

}  // namespace

PlanDocument read_plan(const json& plan, const std::string& file_name) { return Reader(file_name).read(plan); }

std::optional<PlanOptions> read_plan_options(const json& plan, const std::string& file_name) {
  return Reader(file_name).options(plan);
}

PlanDocument read_plan_text(const std::string& text, const std::string& file_name) {
  return read_plan(io::parse_json_text(text, file_name), file_name);
}

PlanDocument read_plan_file(const std::string& path) { return read_plan_text(io::read_input_file(path), path); }

}  // namespace fabplan::plan
