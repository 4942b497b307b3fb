#include "fabplan/view/view_model.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "fabplan/core/input_error.hpp"
#include "fabplan/plan/plan_writer.hpp"
#include "fabplan/studgrid/colours.hpp"
#include "fabplan/studgrid/stud_grid_family.hpp"

namespace fabplan::view {
namespace {

bool is_number_array(const nlohmann::json& v, std::size_t n) {
  if (!v.is_array() || v.size() != n) return false;
  for (const auto& x : v) {
    if (!x.is_number()) return false;
  }
  return true;
}

std::string step_name(std::size_t k) { return "steps[" + std::to_string(k) + "]"; }

nlohmann::json pose_json(const studgrid::LdrawPose& pose) {
  return {{"position", pose.position}, {"matrix", pose.matrix}};
}

// A stud's radius as drawn: the family describes how high a stud stands but not how wide it is,
// so the pictures take the real parts' (a DUPLO stud is 9.4 mm across, a System stud 4.8 mm, the
// LDraw primitives' 6 LDU); another family gets the System proportion of its pitch.
double stud_radius_ldu(const studgrid::StudGridFamily& family) {
  if (&family == &studgrid::duplo_family()) return 11.7;
  if (&family == &studgrid::system_family()) return 6.0;
  return 0.3 * family.pitch_ldu;
}

}  // namespace

nlohmann::json grid_json(const studgrid::StudGridFamily& family) {
  return {{"family", family.name},
          {"pitch_ldu", family.pitch_ldu},
          {"level_ldu", family.level_ldu},
          {"brick_ldu", family.brick_ldu},
          {"stud_radius_ldu", stud_radius_ldu(family)},
          {"stud_height_ldu", family.stud_height_ldu}};
}

void check_plan_for_view(const plan::PlanDocument& plan, const studgrid::Layout& scene,
                         const studgrid::PartCatalogue& catalogue, const std::string& source) {
  auto fail = [&](const std::string& reason) { throw InputError(source, 0, reason); };
  std::set<std::string> known;
  for (const studgrid::Brick& b : scene.bricks) known.insert(b.id);
  for (std::size_t k = 0; k < plan.parts.size(); ++k) {
    const plan::PlanPart& p = plan.parts[k];
    if (!catalogue.find(p.part)) fail("parts[" + std::to_string(k) + "].part: needs a known part file");
    known.insert(p.id);
  }
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const plan::PlanStep& s = plan.steps[k];
    const std::string where = step_name(k);
    for (const std::string& id : s.parts) {
      if (!known.count(id)) fail(where + ".parts: part " + id + " is neither in the scene nor in the plan's parts");
    }
    if (s.action != plan::PlanAction::kPlace) continue;
    for (const std::string& id : s.parts) {
      if (!s.poses.count(id)) fail(where + ".poses: no pose for part " + id);
    }
  }
}

namespace {

// A member of a JSON object, or nullptr (also when obj is no object).
const nlohmann::json* member(const nlohmann::json& obj, const char* key) {
  if (!obj.is_object()) return nullptr;
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

// Reads a fabplan.timeline/1 document part by part; every failure names the field.
class TimelineChecker {
 public:
  explicit TimelineChecker(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& reason) const { throw InputError(source_, 0, reason); }

  void check(const nlohmann::json& timeline, const plan::PlanDocument& plan) {
    check_header(timeline);
    check_robots(member(timeline, "robots"));
    check_samples(member(timeline, "samples"));
    check_plan_steps_timed(check_steps(member(timeline, "steps")), plan);
  }

 private:
  void check_header(const nlohmann::json& timeline) const {
    if (!timeline.is_object()) fail("not a timeline: the file holds no JSON object");
    if (timeline.value("schema", nlohmann::json()) != "fabplan.timeline/1") {
      fail("not a timeline: schema is not \"fabplan.timeline/1\"");
    }
    const nlohmann::json* plate = member(timeline, "plate");
    if (!plate || !plate->is_object() || !is_number_array(plate->value("frame", nlohmann::json()), 16)) {
      fail("plate.frame: needs 16 numbers");
    }
  }

  void check_robots(const nlohmann::json* robots) {
    if (!robots || !robots->is_array() || robots->empty()) fail("robots: needs at least one robot");
    for (std::size_t k = 0; k < robots->size(); ++k) check_robot((*robots)[k], "robots[" + std::to_string(k) + "]");
  }

  void check_robot(const nlohmann::json& r, const std::string& where) {
    if (!r.is_object() || !r.contains("name") || !r["name"].is_string()) fail(where + ".name: needs a string");
    for (const char* key : {"base", "flange", "tcp"}) {
      if (!is_number_array(r.value(key, nlohmann::json()), 16)) fail(where + "." + key + ": needs 16 numbers");
    }
    const nlohmann::json* chain = member(r, "chain");
    if (!chain || !chain->is_array() || chain->empty()) fail(where + ".chain: needs a list of joints");
    if (const nlohmann::json* names = member(r, "joints");
        names && (!names->is_array() || names->size() != chain->size())) {
      fail(where + ".joints: needs one name per joint of chain");
    }
    for (std::size_t j = 0; j < chain->size(); ++j)
      check_joint((*chain)[j], where + ".chain[" + std::to_string(j) + "]");
    if (const nlohmann::json* gripper = member(r, "gripper")) check_gripper(*gripper, where + ".gripper");
    joints_[r["name"].get<std::string>()] = chain->size();
  }

  // A top tool ("insert_twist") carries the size the page draws it at.
  void check_gripper(const nlohmann::json& g, const std::string& where) const {
    if (!g.is_object() || g.value("type", nlohmann::json()) != "insert_twist") return;  // drawn as jaws
    const nlohmann::json* tool = member(g, "tool");
    if (!tool || !tool->is_object())
      fail(where + ".tool: an insert_twist gripper needs band_studs, length_m and body_m");
    const nlohmann::json* band = member(*tool, "band_studs");
    if (!band || !band->is_number_integer() || band->get<long long>() < 1) {
      fail(where + ".tool.band_studs: needs a whole number of stud rows, at least 1");
    }
    const nlohmann::json* length = member(*tool, "length_m");
    if (!length || !length->is_number() || !(length->get<double>() > 0)) {
      fail(where + ".tool.length_m: needs a length in metres above 0");
    }
    const nlohmann::json* body = member(*tool, "body_m");
    if (!body || !is_number_array(*body, 3) ||
        std::any_of(body->begin(), body->end(), [](const nlohmann::json& v) { return !(v.get<double>() > 0); })) {
      fail(where + ".tool.body_m: needs 3 sizes in metres above 0 (across, along, up)");
    }
  }

  void check_joint(const nlohmann::json& joint, const std::string& where) const {
    if (!joint.is_object()) fail(where + ": needs an object");
    if (!is_number_array(joint.value("origin_xyz", nlohmann::json()), 3)) fail(where + ".origin_xyz: needs 3 numbers");
    if (joint.contains("origin_rpy") && !is_number_array(joint["origin_rpy"], 3)) {
      fail(where + ".origin_rpy: needs 3 numbers");
    }
    if (!is_number_array(joint.value("axis", nlohmann::json()), 3)) fail(where + ".axis: needs 3 numbers");
  }

  // The robot an entry names, which must be one of the timeline's robots.
  std::string robot_of(const nlohmann::json& e, const std::string& where) const {
    if (!e.is_object() || !e.contains("robot") || !e["robot"].is_string() ||
        !joints_.count(e["robot"].get<std::string>())) {
      fail(where + ".robot: needs the name of one of the robots");
    }
    return e["robot"].get<std::string>();
  }

  void check_samples(const nlohmann::json* samples) const {
    if (!samples || !samples->is_array()) fail("samples: needs a list");
    std::map<std::string, double> last_time;
    for (std::size_t k = 0; k < samples->size(); ++k) {
      const nlohmann::json& s = (*samples)[k];
      const std::string where = "samples[" + std::to_string(k) + "]";
      const std::string robot = robot_of(s, where);
      if (!s.contains("t") || !s["t"].is_number()) fail(where + ".t: needs a number");
      const double t = s["t"].get<double>();
      if (last_time.count(robot) && t < last_time[robot]) fail(where + ".t: times of " + robot + " must not decrease");
      last_time[robot] = t;
      const std::size_t n = joints_.at(robot);
      if (!is_number_array(s.value("q", nlohmann::json()), n)) {
        fail(where + ".q: needs " + std::to_string(n) + " joint values");
      }
      if (s.contains("gripper_width_mm") && !s["gripper_width_mm"].is_number()) {
        fail(where + ".gripper_width_mm: needs a number");
      }
    }
  }

  // The plan step indices the timeline times.
  std::set<long long> check_steps(const nlohmann::json* steps) const {
    if (!steps || !steps->is_array()) fail("steps: needs a list");
    std::set<long long> timed;
    for (std::size_t k = 0; k < steps->size(); ++k) timed.insert(check_step((*steps)[k], step_name(k)));
    return timed;
  }

  long long check_step(const nlohmann::json& s, const std::string& where) const {
    if (!s.is_object() || !s.contains("index") || !s["index"].is_number_integer()) {
      fail(where + ".index: needs an integer");
    }
    for (const char* key : {"start_s", "end_s"}) {
      if (!s.contains(key) || !s[key].is_number()) fail(where + "." + key + ": needs a number");
    }
    const double start = s["start_s"].get<double>();
    const double end = s["end_s"].get<double>();
    const double grip = s.contains("grip_s") && s["grip_s"].is_number() ? s["grip_s"].get<double>() : start;
    if (!(start <= grip && grip <= end)) fail(where + ": needs start_s <= grip_s <= end_s");
    static_cast<void>(robot_of(s, where));
    return s["index"].get<long long>();
  }

  void check_plan_steps_timed(const std::set<long long>& timed, const plan::PlanDocument& plan) const {
    for (const plan::PlanStep& s : plan.steps) {
      if (!timed.count(s.index)) {
        fail("steps: no timed step for plan step " + std::to_string(s.index) +
             " (is this the timeline of another plan?)");
      }
    }
  }

  std::string source_;
  std::map<std::string, std::size_t> joints_;  // robot name -> joints in its chain
};

}  // namespace

void check_timeline(const nlohmann::json& timeline, const plan::PlanDocument& plan, const std::string& source) {
  TimelineChecker(source).check(timeline, plan);
}

nlohmann::json make_view_model(const plan::PlanDocument& plan, const ViewInput& in) {
  const studgrid::Plate& plate = in.scene->plate;
  nlohmann::json model;
  model["schema"] = "fabplan.view/1";
  model["grid"] = grid_json(*plate.shape->family);
  model["plate"] = {{"part", plate.shape->file},
                    {"nx", plate.nx},
                    {"nz", plate.nz},
                    {"position", plate.position},
                    {"matrix", plate.matrix},
                    {"color", in.plate_colour},
                    {"studless_corners", plate.shape->studless_corners}};
  // Several base plates: the region above is their bounding rectangle; each plate is listed to be
  // drawn in its own pose, with its own size (and i0, j0: its first stud cell in the region).
  if (plate.pieces.size() > 1) {
    nlohmann::json pieces = nlohmann::json::array();
    for (const studgrid::PlatePiece& piece : plate.pieces) {
      pieces.push_back({{"part", piece.shape->file},
                        {"nx", piece.shape->studs_x},
                        {"nz", piece.shape->studs_z},
                        {"i0", piece.i0},
                        {"j0", piece.j0},
                        {"position", piece.position},
                        {"matrix", piece.matrix},
                        {"studless_corners", piece.shape->studless_corners}});
    }
    model["plate"]["pieces"] = std::move(pieces);
  }
  nlohmann::json shapes = nlohmann::json::object();
  std::set<int> colours{in.plate_colour};
  auto add_shape = [&](const std::string& name) {
    const studgrid::PartShape* s = in.catalogue->find(name);
    if (!s || shapes.contains(name)) return;
    shapes[name] = {{"studs_x", s->studs_x},
                    {"studs_z", s->studs_z},
                    {"height_levels", s->height_levels},
                    {"label", studgrid::describe_shape(*s)},
                    {"print", !studgrid::variant_base(studgrid::part_lookup_key(name)).empty()}};
  };
  nlohmann::json scene = nlohmann::json::array();
  for (const studgrid::Brick& b : in.scene->bricks) {
    nlohmann::json e = pose_json(studgrid::to_ldraw_pose(plate, *b.shape, b.pose));
    e["id"] = b.id;
    e["part"] = b.part;
    e["color"] = b.colour;
    add_shape(b.part);
    colours.insert(b.colour);
    scene.push_back(std::move(e));
  }
  nlohmann::json goal = nlohmann::json::array();
  for (const studgrid::Brick& b : in.goal->bricks) {
    nlohmann::json e = pose_json(studgrid::to_ldraw_pose(plate, *b.shape, b.pose));
    e["part"] = b.part;
    e["color"] = b.colour;
    add_shape(b.part);
    colours.insert(b.colour);
    goal.push_back(std::move(e));
  }
  for (const plan::PlanPart& p : plan.parts) {
    add_shape(p.part);
    colours.insert(p.colour);
  }
  for (const plan::PlanFeeder& f : plan.feeders) add_shape(f.part);
  nlohmann::json colour_table = nlohmann::json::object();
  for (int code : colours) {
    const studgrid::LdrawColour& c = studgrid::ldraw_colour(code);
    colour_table[std::to_string(code)] = {{"name", studgrid::colour_name(code)}, {"rgb", c.rgb}};
  }
  model["shapes"] = std::move(shapes);
  model["colours"] = std::move(colour_table);
  model["scene"] = std::move(scene);
  model["goal"] = std::move(goal);
  model["plan"] = plan::write_plan(plan);
  model["timeline"] = in.timeline ? *in.timeline : nlohmann::json();
  return model;
}

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string json_for_script(const nlohmann::json& value) {
  // In a script element "</script" ends it and "<!--" with "<script" makes a later "</script>" not
  // end it (the HTML script-data states): the JSON has no "<" at all. The others are as
  // careful: "&", ">", and U+2028/2029 (line ends to old JavaScript). In JSON they can only be in
  // strings, where the \u escapes mean the same characters.
  const std::string data = value.dump();
  std::string safe;
  safe.reserve(data.size() + data.size() / 8);
  for (std::size_t k = 0; k < data.size(); ++k) {
    const char c = data[k];
    if (c == '<') {
      safe += "\\u003c";
    } else if (c == '>') {
      safe += "\\u003e";
    } else if (c == '&') {
      safe += "\\u0026";
    } else if (c == '\xE2' && k + 2 < data.size() && data[k + 1] == '\x80' &&
               (data[k + 2] == '\xA8' || data[k + 2] == '\xA9')) {
      safe += data[k + 2] == '\xA8' ? "\\u2028" : "\\u2029";
      k += 2;
    } else {
      safe += c;
    }
  }
  return safe;
}

std::string make_view_page(const nlohmann::json& model, std::string_view bundle, const std::string& title) {
  const std::string safe = json_for_script(model);
  std::string page;
  page.reserve(safe.size() + bundle.size() + 512);
  page += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += "<title>" + html_escape(title) + "</title>\n</head>\n<body>\n";
  page += "<script type=\"application/json\" id=\"fabplan-data\">";
  page += safe;
  page += "</script>\n<script>";
  page += bundle;
  page += "</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace fabplan::view
