#include "view/view_model.hpp"

#include <map>
#include <set>

#include "core/input_error.hpp"
#include "duplo/colours.hpp"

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

nlohmann::json pose_json(const duplo::LdrawPose& pose) {
  return {{"position", pose.position}, {"matrix", pose.matrix}};
}

}  // namespace

void check_plan_for_view(const nlohmann::json& plan, const duplo::Layout& scene, const duplo::PartCatalogue& catalogue,
                         const std::string& source) {
  auto fail = [&](const std::string& reason) { throw InputError(source, 0, reason); };
  if (!plan.is_object()) fail("not a plan: the file holds no JSON object");
  if (plan.value("schema", nlohmann::json()) != "fabplan.plan/1") fail("not a plan: schema is not \"fabplan.plan/1\"");
  if (!plan.contains("steps") || !plan["steps"].is_array()) fail("steps: needs a list");
  std::set<std::string> known;
  for (const duplo::Brick& b : scene.bricks) known.insert(b.id);
  if (plan.contains("parts")) {
    if (!plan["parts"].is_array()) fail("parts: needs a list");
    for (std::size_t k = 0; k < plan["parts"].size(); ++k) {
      const nlohmann::json& p = plan["parts"][k];
      const std::string where = "parts[" + std::to_string(k) + "]";
      if (!p.is_object() || !p.contains("id") || !p["id"].is_string()) fail(where + ".id: needs a string");
      if (!p.contains("part") || !p["part"].is_string() || !catalogue.find(p["part"].get<std::string>())) {
        fail(where + ".part: needs a known DUPLO part file");
      }
      if (!p.contains("color") || !p["color"].is_number_integer()) fail(where + ".color: needs an LDraw colour code");
      known.insert(p["id"].get<std::string>());
    }
  }
  const nlohmann::json& steps = plan["steps"];
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const nlohmann::json& s = steps[k];
    const std::string where = step_name(k);
    if (!s.is_object()) fail(where + ": needs an object");
    if (!s.contains("index") || !s["index"].is_number_integer()) fail(where + ".index: needs an integer");
    if (!s.contains("action") || !s["action"].is_string()) fail(where + ".action: needs a string");
    if (!s.contains("parts") || !s["parts"].is_array() || s["parts"].empty()) fail(where + ".parts: needs a list");
    for (const auto& id : s["parts"]) {
      if (!id.is_string()) fail(where + ".parts: ids are strings");
      if (!known.count(id.get<std::string>())) {
        fail(where + ".parts: part " + id.get<std::string>() + " is neither in the scene nor in the plan's parts");
      }
    }
    if (s.contains("grip") &&
        (!s["grip"].is_object() || !s["grip"].contains("part") || !s["grip"]["part"].is_string())) {
      fail(where + ".grip.part: needs a part id");
    }
    if (s["action"] == "place") {
      if (!s.contains("poses") || !s["poses"].is_object()) fail(where + ".poses: a place needs the parts' poses");
      for (const auto& id : s["parts"]) {
        const std::string name = id.get<std::string>();
        if (!s["poses"].contains(name)) fail(where + ".poses: no pose for part " + name);
        const nlohmann::json& pose = s["poses"][name];
        if (!pose.is_object() || !is_number_array(pose.value("position", nlohmann::json()), 3) ||
            !is_number_array(pose.value("matrix", nlohmann::json()), 9)) {
          fail(where + ".poses." + name + ": needs position (3 numbers) and matrix (9 numbers)");
        }
      }
    }
  }
}

void check_timeline(const nlohmann::json& timeline, const nlohmann::json& plan, const std::string& source) {
  auto fail = [&](const std::string& reason) { throw InputError(source, 0, reason); };
  if (!timeline.is_object()) fail("not a timeline: the file holds no JSON object");
  if (timeline.value("schema", nlohmann::json()) != "fabplan.timeline/1") {
    fail("not a timeline: schema is not \"fabplan.timeline/1\"");
  }
  if (!timeline.contains("plate") || !timeline["plate"].is_object() ||
      !is_number_array(timeline["plate"].value("frame", nlohmann::json()), 16)) {
    fail("plate.frame: needs 16 numbers");
  }
  if (!timeline.contains("robots") || !timeline["robots"].is_array() || timeline["robots"].empty()) {
    fail("robots: needs at least one robot");
  }
  std::map<std::string, std::size_t> joints;
  for (std::size_t k = 0; k < timeline["robots"].size(); ++k) {
    const nlohmann::json& r = timeline["robots"][k];
    const std::string where = "robots[" + std::to_string(k) + "]";
    if (!r.is_object() || !r.contains("name") || !r["name"].is_string()) fail(where + ".name: needs a string");
    for (const char* key : {"base", "flange", "tcp"}) {
      if (!is_number_array(r.value(key, nlohmann::json()), 16)) fail(where + "." + key + ": needs 16 numbers");
    }
    if (!r.contains("chain") || !r["chain"].is_array() || r["chain"].empty()) {
      fail(where + ".chain: needs a list of joints");
    }
    if (r.contains("joints") && (!r["joints"].is_array() || r["joints"].size() != r["chain"].size())) {
      fail(where + ".joints: needs one name per joint of chain");
    }
    for (std::size_t j = 0; j < r["chain"].size(); ++j) {
      const nlohmann::json& joint = r["chain"][j];
      const std::string jw = where + ".chain[" + std::to_string(j) + "]";
      if (!joint.is_object()) fail(jw + ": needs an object");
      if (!is_number_array(joint.value("origin_xyz", nlohmann::json()), 3)) fail(jw + ".origin_xyz: needs 3 numbers");
      if (joint.contains("origin_rpy") && !is_number_array(joint["origin_rpy"], 3)) {
        fail(jw + ".origin_rpy: needs 3 numbers");
      }
      if (!is_number_array(joint.value("axis", nlohmann::json()), 3)) fail(jw + ".axis: needs 3 numbers");
    }
    joints[r["name"].get<std::string>()] = r["chain"].size();
  }
  auto robot_of = [&](const nlohmann::json& e, const std::string& where) {
    if (!e.is_object() || !e.contains("robot") || !e["robot"].is_string() ||
        !joints.count(e["robot"].get<std::string>())) {
      fail(where + ".robot: needs the name of one of the robots");
    }
    return e["robot"].get<std::string>();
  };
  if (!timeline.contains("samples") || !timeline["samples"].is_array()) fail("samples: needs a list");
  std::map<std::string, double> last_time;
  for (std::size_t k = 0; k < timeline["samples"].size(); ++k) {
    const nlohmann::json& s = timeline["samples"][k];
    const std::string where = "samples[" + std::to_string(k) + "]";
    const std::string robot = robot_of(s, where);
    if (!s.contains("t") || !s["t"].is_number()) fail(where + ".t: needs a number");
    const double t = s["t"].get<double>();
    if (last_time.count(robot) && t < last_time[robot]) fail(where + ".t: times of " + robot + " must not decrease");
    last_time[robot] = t;
    if (!is_number_array(s.value("q", nlohmann::json()), joints[robot])) {
      fail(where + ".q: needs " + std::to_string(joints[robot]) + " joint values");
    }
    if (s.contains("gripper_width_mm") && !s["gripper_width_mm"].is_number()) {
      fail(where + ".gripper_width_mm: needs a number");
    }
  }
  if (!timeline.contains("steps") || !timeline["steps"].is_array()) fail("steps: needs a list");
  std::set<long long> timed;
  for (std::size_t k = 0; k < timeline["steps"].size(); ++k) {
    const nlohmann::json& s = timeline["steps"][k];
    const std::string where = "steps[" + std::to_string(k) + "]";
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
    timed.insert(s["index"].get<long long>());
  }
  for (const nlohmann::json& s : plan["steps"]) {
    if (!timed.count(s["index"].get<long long>())) {
      fail("steps: no timed step for plan step " + std::to_string(s["index"].get<long long>()) +
           " (is this the timeline of another plan?)");
    }
  }
}

nlohmann::json make_view_model(const ViewInput& in) {
  const duplo::Plate& plate = in.scene->plate;
  nlohmann::json model;
  model["schema"] = "fabplan.view/1";
  model["plate"] = {{"part", plate.shape->file},
                    {"nx", plate.nx},
                    {"nz", plate.nz},
                    {"position", plate.position},
                    {"matrix", plate.matrix},
                    {"color", in.plate_colour},
                    {"studless_corners", plate.shape->studless_corners}};
  nlohmann::json shapes = nlohmann::json::object();
  std::set<int> colours{in.plate_colour};
  auto add_shape = [&](const std::string& name) {
    const duplo::PartShape* s = in.catalogue->find(name);
    if (!s || shapes.contains(name)) return;
    shapes[name] = {{"studs_x", s->studs_x},
                    {"studs_z", s->studs_z},
                    {"height_levels", s->height_levels},
                    {"label", duplo::describe_shape(*s)}};
  };
  nlohmann::json scene = nlohmann::json::array();
  for (const duplo::Brick& b : in.scene->bricks) {
    nlohmann::json e = pose_json(duplo::to_ldraw_pose(plate, *b.shape, b.pose));
    e["id"] = b.id;
    e["part"] = b.shape->file;
    e["color"] = b.colour;
    add_shape(b.shape->file);
    colours.insert(b.colour);
    scene.push_back(std::move(e));
  }
  nlohmann::json goal = nlohmann::json::array();
  for (const duplo::Brick& b : in.goal->bricks) {
    nlohmann::json e = pose_json(duplo::to_ldraw_pose(plate, *b.shape, b.pose));
    e["part"] = b.shape->file;
    e["color"] = b.colour;
    add_shape(b.shape->file);
    colours.insert(b.colour);
    goal.push_back(std::move(e));
  }
  const nlohmann::json& plan = *in.plan;
  if (plan.contains("parts")) {
    for (const nlohmann::json& p : plan["parts"]) {
      add_shape(p["part"].get<std::string>());
      colours.insert(p["color"].get<int>());
    }
  }
  if (plan.contains("cell") && plan["cell"].contains("feeders") && plan["cell"]["feeders"].is_array()) {
    for (const nlohmann::json& f : plan["cell"]["feeders"]) {
      if (f.contains("part") && f["part"].is_string()) add_shape(f["part"].get<std::string>());
    }
  }
  nlohmann::json colour_table = nlohmann::json::object();
  for (int code : colours) {
    const duplo::LdrawColour& c = duplo::ldraw_colour(code);
    colour_table[std::to_string(code)] = {{"name", duplo::colour_name(code)}, {"rgb", c.rgb}};
  }
  model["shapes"] = std::move(shapes);
  model["colours"] = std::move(colour_table);
  model["scene"] = std::move(scene);
  model["goal"] = std::move(goal);
  model["plan"] = plan;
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

std::string make_view_page(const nlohmann::json& model, std::string_view bundle, const std::string& title) {
  // In a script element only "</" can end the element early; "<\/" means the same in JSON.
  std::string data = model.dump();
  std::string safe;
  safe.reserve(data.size());
  for (std::size_t k = 0; k < data.size(); ++k) {
    safe += data[k];
    if (data[k] == '<' && k + 1 < data.size() && data[k + 1] == '/') safe += '\\';
  }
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
