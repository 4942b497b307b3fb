#include "view/instructions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "view/view_model.hpp"

namespace fabplan::view {
namespace {

constexpr double kCell = 40.0;   // LDU per stud cell
constexpr double kLevel = 24.0;  // LDU per level
const double kCos30 = std::sqrt(3.0) / 2.0;

struct Point {
  double x = 0;
  double y = 0;
};

// Isometric projection of a plate-frame point in LDU (y down): the viewer looks
// from +X, +Z and above, so the visible faces are the top, +X and +Z.
Point project(double x, double y, double z) { return {(x - z) * kCos30, (x + z) * 0.5 + y}; }

std::string shade(const std::string& rgb, double factor) {
  unsigned r = 128;
  unsigned g = 128;
  unsigned b = 128;
  if (rgb.size() == 7) std::sscanf(rgb.c_str() + 1, "%02x%02x%02x", &r, &g, &b);
  auto f = [&](unsigned v) { return static_cast<unsigned>(std::lround(std::min(255.0, v * factor))); };
  char out[8];
  std::snprintf(out, sizeof out, "#%02X%02X%02X", f(r), f(g), f(b));
  return out;
}

std::string fmt(double v) {
  char out[32];
  std::snprintf(out, sizeof out, "%.1f", v);
  return out;
}

std::string polygon(const std::vector<Point>& pts) {
  std::string s;
  for (const Point& p : pts) s += fmt(p.x) + "," + fmt(p.y) + " ";
  if (!s.empty()) s.pop_back();
  return s;
}

bool same_pose(const nlohmann::json& a, const nlohmann::json& b) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(a["position"][k].get<double>() - b["position"][k].get<double>()) > 0.5) return false;
  }
  for (int k = 0; k < 9; ++k) {
    if (std::abs(a["matrix"][k].get<double>() - b["matrix"][k].get<double>()) > 1e-6) return false;
  }
  return true;
}

nlohmann::json pose_json(const plan::LdrawPartPose& pose) {
  return {{"position", pose.position}, {"matrix", pose.matrix}};
}

struct Part {
  std::string part;
  int color = 0;
};

std::string rgb_of(const nlohmann::json& model, int color) {
  const std::string key = std::to_string(color);
  return model["colours"].contains(key) ? model["colours"][key]["rgb"].get<std::string>() : "#808080";
}

std::string label_of(const nlohmann::json& model, const Part& p) {
  const std::string key = std::to_string(p.color);
  const std::string colour =
      model["colours"].contains(key) ? model["colours"][key]["name"].get<std::string>() : "colour " + key;
  const std::string shape =
      model["shapes"].contains(p.part) ? model["shapes"][p.part]["label"].get<std::string>() : p.part;
  return colour + " " + shape;
}

}  // namespace

GridBox grid_box(const nlohmann::json& model, const std::string& part, const nlohmann::json& pose) {
  const nlohmann::json& plate = model["plate"];
  const nlohmann::json& shape = model["shapes"][part];
  double p[3];
  double m[9];
  double pm[9];
  for (int k = 0; k < 3; ++k) p[k] = pose["position"][k].get<double>() - plate["position"][k].get<double>();
  for (int k = 0; k < 9; ++k) {
    m[k] = pose["matrix"][k].get<double>();
    pm[k] = plate["matrix"][k].get<double>();
  }
  // Into the plate's frame: R_plate^T (p - P), R_plate^T M.
  double local[3];
  for (int r = 0; r < 3; ++r) local[r] = pm[0 + r] * p[0] + pm[3 + r] * p[1] + pm[6 + r] * p[2];
  const double m00 = pm[0] * m[0] + pm[3] * m[3] + pm[6] * m[6];  // first entry of R^T M
  const bool turned = std::abs(m00) < 0.5;
  const int sx = shape["studs_x"].get<int>();
  const int sz = shape["studs_z"].get<int>();
  GridBox box;
  box.size_i = turned ? sz : sx;
  box.size_j = turned ? sx : sz;
  box.height = shape["height_levels"].get<int>();
  const int nx = plate["nx"].get<int>();
  const int nz = plate["nz"].get<int>();
  box.i = static_cast<int>(std::lround((local[0] - 20.0 * box.size_i + 20.0 * nx) / kCell));
  box.j = static_cast<int>(std::lround((local[2] - 20.0 * box.size_j + 20.0 * nz) / kCell));
  box.level = static_cast<int>(std::lround(-local[1] / kLevel)) - box.height;
  return box;
}

namespace {

// One unit cell (a stud cell at one level) of a box.
struct Cell {
  int i, j, level;
  std::size_t box;
};

// Unit cells of every box, far to near: a cell can only hide cells with
// smaller i, j or level, so increasing i + j + level is a valid painter's order.
std::vector<Cell> painter_cells(const std::vector<GridBox>& boxes) {
  std::vector<Cell> cells;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const GridBox& g = boxes[b];
    for (int di = 0; di < g.size_i; ++di) {
      for (int dj = 0; dj < g.size_j; ++dj) {
        for (int dl = 0; dl < g.height; ++dl) cells.push_back({g.i + di, g.j + dj, g.level + dl, b});
      }
    }
  }
  std::stable_sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) {
    const int ka = a.i + a.j + a.level;
    const int kb = b.i + b.j + b.level;
    if (ka != kb) return ka < kb;
    return a.level < b.level;
  });
  return cells;
}

// The plate under the boxes' footprint, with a margin of a stud.
std::vector<Point> plate_outline(const std::vector<GridBox>& boxes) {
  int i0 = 0;
  int j0 = 0;
  int i1 = 1;
  int j1 = 1;
  if (!boxes.empty()) {
    i0 = j0 = 1 << 30;
    i1 = j1 = -(1 << 30);
    for (const GridBox& g : boxes) {
      i0 = std::min(i0, g.i);
      j0 = std::min(j0, g.j);
      i1 = std::max(i1, g.i + g.size_i);
      j1 = std::max(j1, g.j + g.size_j);
    }
  }
  --i0;
  --j0;
  ++i1;
  ++j1;
  return {project(i0 * kCell, 0, j0 * kCell), project(i1 * kCell, 0, j0 * kCell), project(i1 * kCell, 0, j1 * kCell),
          project(i0 * kCell, 0, j1 * kCell)};
}

// How a box's faces are drawn: its class, outline colour and width, ghosts translucent.
struct FaceStyle {
  bool ghost = false;
  std::string cls;
  std::string line;
  std::string width;
  std::string opacity;
};

FaceStyle face_style(GridBox::Style style) {
  FaceStyle f;
  f.ghost = style == GridBox::Style::kGhost;
  f.cls = f.ghost ? "ghost" : style == GridBox::Style::kNew ? "new" : "built";
  f.line = style == GridBox::Style::kNew ? "#E0007A" : f.ghost ? "#9AA1AB" : "#1D2430";
  f.width = style == GridBox::Style::kNew ? "3" : "1";
  f.opacity = f.ghost ? " fill-opacity=\"0.12\"" : "";
  return f;
}

// What a picture covers, in projected LDU.
struct Extent {
  double min_x = 1e18;
  double min_y = 1e18;
  double max_x = -1e18;
  double max_y = -1e18;
  void see(Point q) {
    min_x = std::min(min_x, q.x);
    max_x = std::max(max_x, q.x);
    min_y = std::min(min_y, q.y);
    max_y = std::max(max_y, q.y);
  }
};

// The picture's elements, in drawing order, and the extent of what they cover.
class PictureBody {
 public:
  void plate(const std::vector<Point>& outline) {
    for (const Point& q : outline) see(q);
    body_ << "<polygon class=\"plate\" points=\"" << polygon(outline)
          << "\" fill=\"#D9DDE3\" stroke=\"#AEB4BD\" stroke-width=\"1\"/>\n";
  }

  // The visible faces of one unit cell (+X, +Z, top) and the stud on a top face.
  void cell(const Cell& c, const GridBox& g) {
    const FaceStyle style = face_style(g.style);
    const double x0 = c.i * kCell;
    const double x1 = x0 + kCell;
    const double z0 = c.j * kCell;
    const double z1 = z0 + kCell;
    const double ytop = -(c.level + 1) * kLevel;
    const double ybot = -c.level * kLevel;
    const bool top = c.level == g.level + g.height - 1;
    const bool face_x = c.i == g.i + g.size_i - 1;
    const bool face_z = c.j == g.j + g.size_j - 1;
    const bool lo_i = c.i == g.i;
    const bool lo_j = c.j == g.j;
    const bool lo_l = c.level == g.level;
    if (face_x) {
      face(style, {project(x1, ybot, z0), project(x1, ytop, z0), project(x1, ytop, z1), project(x1, ybot, z1)},
           shade(g.rgb, 0.78), {lo_j, top, face_z, lo_l});
    }
    if (face_z) {
      face(style, {project(x0, ybot, z1), project(x1, ybot, z1), project(x1, ytop, z1), project(x0, ytop, z1)},
           shade(g.rgb, 0.62), {lo_l, face_x, top, lo_i});
    }
    if (!top) return;
    face(style, {project(x0, ytop, z0), project(x1, ytop, z0), project(x1, ytop, z1), project(x0, ytop, z1)}, g.rgb,
         {lo_j, face_x, face_z, lo_i});
    if (!style.ghost) stud(x0, ytop, z0, g.rgb);
  }

  [[nodiscard]] std::string text() const { return body_.str(); }
  [[nodiscard]] const Extent& extent() const { return extent_; }

 private:
  void see(Point q) { extent_.see(q); }

  // A face: filled without seams, its outline only along the box's boundary.
  void face(const FaceStyle& style, const std::vector<Point>& pts, const std::string& fill,
            const std::vector<bool>& edges) {
    for (const Point& q : pts) see(q);
    // Built faces get a hairline of their own colour against seams; translucent ghosts get none.
    body_ << "<polygon class=\"" << style.cls << "\" points=\"" << polygon(pts) << "\" fill=\"" << fill << "\""
          << (style.ghost ? std::string(" stroke=\"none\"") : " stroke=\"" + fill + "\" stroke-width=\"0.6\"")
          << style.opacity << "/>\n";
    for (std::size_t e = 0; e < pts.size(); ++e) {
      if (!edges[e]) continue;
      const Point& a = pts[e];
      const Point& b = pts[(e + 1) % pts.size()];
      body_ << "<line x1=\"" << fmt(a.x) << "\" y1=\"" << fmt(a.y) << "\" x2=\"" << fmt(b.x) << "\" y2=\"" << fmt(b.y)
            << "\" stroke=\"" << style.line << "\" stroke-width=\"" << style.width << "\" stroke-linecap=\"round\""
            << (style.ghost ? " stroke-opacity=\"0.6\" stroke-dasharray=\"3 3\"" : "") << "/>\n";
    }
  }

  // A stud on the top face of the cell at (x0, z0): its side (darker), then its top,
  // as ellipses of the projected circle.
  void stud(double x0, double ytop, double z0, const std::string& rgb) {
    const Point base = project(x0 + 20, ytop, z0 + 20);
    const Point lid = project(x0 + 20, ytop - 11, z0 + 20);
    const double rx = 11.7 * std::sqrt(2.0) * kCos30;
    const double ry = 11.7 * std::sqrt(2.0) * 0.5;
    body_ << "<path class=\"stud\" d=\"M" << fmt(base.x - rx) << "," << fmt(base.y) << " A" << fmt(rx) << "," << fmt(ry)
          << " 0 0 0 " << fmt(base.x + rx) << "," << fmt(base.y) << " L" << fmt(lid.x + rx) << "," << fmt(lid.y) << " L"
          << fmt(lid.x - rx) << "," << fmt(lid.y) << " Z\" fill=\"" << shade(rgb, 0.8) << "\"/>\n";
    body_ << "<ellipse cx=\"" << fmt(lid.x) << "\" cy=\"" << fmt(lid.y) << "\" rx=\"" << fmt(rx) << "\" ry=\""
          << fmt(ry) << "\" fill=\"" << shade(rgb, 1.08) << "\" stroke=\"" << shade(rgb, 0.7)
          << "\" stroke-width=\"0.6\"/>\n";
    see({lid.x, lid.y - ry});
  }

  std::ostringstream body_;
  Extent extent_;
};

// The SVG element around a picture's body: white background, caption above.
std::string svg_document(const PictureBody& body, const std::string& caption) {
  const Extent& e = body.extent();
  const double margin = 16;
  const double caption_h = caption.empty() ? 0 : 28;
  const double w = e.max_x - e.min_x + 2 * margin;
  const double h = e.max_y - e.min_y + 2 * margin + caption_h;
  const double x = e.min_x - margin;
  const double y = e.min_y - margin - caption_h;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" << fmt(x) << " " << fmt(y) << " " << fmt(w) << " "
      << fmt(h) << "\" width=\"" << fmt(w) << "\" height=\"" << fmt(h) << "\">\n";
  svg << "<rect x=\"" << fmt(x) << "\" y=\"" << fmt(y) << "\" width=\"" << fmt(w) << "\" height=\"" << fmt(h)
      << "\" fill=\"#FFFFFF\"/>\n";
  if (!caption.empty()) {
    svg << "<text x=\"" << fmt(e.min_x) << "\" y=\"" << fmt(e.min_y - margin)
        << "\" font-family=\"sans-serif\" font-size=\"18\""
        << " fill=\"#1D2430\">" << html_escape(caption) << "</text>\n";
  }
  svg << body.text() << "</svg>\n";
  return svg.str();
}

}  // namespace

std::string render_svg(const std::vector<GridBox>& boxes, const std::string& caption) {
  PictureBody body;
  body.plate(plate_outline(boxes));
  for (const Cell& c : painter_cells(boxes)) body.cell(c, boxes[c.box]);
  return svg_document(body, caption);
}

std::vector<InstructionPage> make_instructions(const nlohmann::json& model, const plan::PlanDocument& plan) {
  // The parts and where each rests (nullopt: held or not yet taken from a feeder).
  std::map<std::string, Part> parts;
  std::map<std::string, std::optional<nlohmann::json>> rest;
  for (const nlohmann::json& s : model["scene"]) {
    parts[s["id"].get<std::string>()] = {s["part"].get<std::string>(), s["color"].get<int>()};
    rest[s["id"].get<std::string>()] = nlohmann::json{{"position", s["position"]}, {"matrix", s["matrix"]}};
  }
  for (const plan::PlanPart& p : plan.parts) {
    if (!parts.count(p.id)) parts[p.id] = {p.part, p.colour};
  }
  const nlohmann::json& goal = model["goal"];
  std::vector<InstructionPage> pages;
  std::set<std::string> placed;  // parts the plan has put down so far
  for (const plan::PlanStep& step : plan.steps) {
    if (step.action == plan::PlanAction::kPick) {
      for (const std::string& id : step.parts) rest[id] = std::nullopt;
      continue;
    }
    std::set<std::string> fresh;
    for (const std::string& name : step.parts) {
      rest[name] = pose_json(step.poses.at(name));  // check_plan_for_view: every placed part has a pose
      fresh.insert(name);
      placed.insert(name);
    }
    // Built: resting parts in a goal pose of their shape and colour, and what this step placed.
    std::vector<GridBox> boxes;
    std::vector<bool> filled(goal.size(), false);
    InstructionPage page;
    for (const auto& [id, pose] : rest) {
      if (!pose) continue;
      const Part& p = parts[id];
      bool in_goal = false;
      for (std::size_t g = 0; g < goal.size(); ++g) {
        if (!filled[g] && goal[g]["part"] == p.part && goal[g]["color"] == p.color && same_pose(goal[g], *pose)) {
          filled[g] = in_goal = true;
          break;
        }
      }
      if (!in_goal && !fresh.count(id)) continue;
      GridBox box = grid_box(model, p.part, *pose);
      box.rgb = rgb_of(model, p.color);
      box.style = fresh.count(id) ? GridBox::Style::kNew : GridBox::Style::kBuilt;
      page.new_bricks += fresh.count(id) ? 1 : 0;
      ++page.built_bricks;
      boxes.push_back(box);
    }
    for (std::size_t g = 0; g < goal.size(); ++g) {
      if (filled[g]) continue;
      GridBox box = grid_box(model, goal[g]["part"].get<std::string>(), goal[g]);
      box.rgb = rgb_of(model, goal[g]["color"].get<int>());
      box.style = GridBox::Style::kGhost;
      ++page.ghost_bricks;
      boxes.push_back(box);
    }
    page.place_number = static_cast<int>(pages.size()) + 1;
    page.step_index = step.index;
    char file[32];
    std::snprintf(file, sizeof file, "step-%02d.svg", page.place_number);
    page.file = file;
    const std::string& grip = step.grip.part;
    page.caption = std::to_string(page.place_number) + ". " + label_of(model, parts[grip]) + " [" + grip + "]";
    if (fresh.size() > 1) page.caption += " with " + std::to_string(fresh.size() - 1) + " more";
    if (step.target == plan::PlaceTarget::kIntermediate) page.caption += " (set aside)";
    page.svg = render_svg(boxes, page.caption);
    pages.push_back(std::move(page));
  }
  return pages;
}

std::string make_instructions_index(const nlohmann::json& model, const plan::PlanDocument& plan,
                                    const std::vector<InstructionPage>& pages) {
  // The parts list: goal bricks by colour and shape.
  std::map<std::pair<std::string, int>, int> needed;
  for (const nlohmann::json& g : model["goal"]) ++needed[{g["part"].get<std::string>(), g["color"].get<int>()}];
  const std::string title = "Building instructions: " + plan.goal_file;
  std::ostringstream html;
  html << "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(title)
       << "</title>\n<style>\nbody { font: 14px/1.4 system-ui, sans-serif; margin: 24px; color: #1d2430; }\n"
       << ".parts span { display: inline-block; margin: 4px 12px 4px 0; }\n"
       << ".sw { display: inline-block; width: 12px; height: 12px; border: 1px solid #0005; margin-right: 4px; }\n"
       << ".steps { display: flex; flex-wrap: wrap; gap: 16px; }\n"
       << "figure { margin: 0; border: 1px solid #d5dae2; padding: 8px; }\n"
       << "figure img { display: block; max-width: 360px; max-height: 360px; }\n</style>\n</head>\n<body>\n";
  html << "<h1>" << html_escape(title) << "</h1>\n<p>" << pages.size()
       << " placement steps. In each picture the bricks placed in that step are outlined in magenta, the "
          "bricks already built are in full colour and the goal bricks still to come are faint.</p>\n";
  html << "<h2>Parts</h2>\n<p class=\"parts\">\n";
  for (const auto& [key, count] : needed) {
    const Part p{key.first, key.second};
    html << "<span><span class=\"sw\" style=\"background:" << rgb_of(model, p.color) << "\"></span>" << count << " x "
         << html_escape(label_of(model, p)) << "</span>\n";
  }
  html << "</p>\n<h2>Steps</h2>\n<div class=\"steps\">\n";
  for (const InstructionPage& page : pages) {
    html << "<figure id=\"step-" << page.place_number << "\"><img src=\"" << page.file << "\" alt=\""
         << html_escape(page.caption) << "\"><figcaption>" << html_escape(page.caption) << " (plan step "
         << page.step_index << ")</figcaption></figure>\n";
  }
  html << "</div>\n</body>\n</html>\n";
  return html.str();
}

}  // namespace fabplan::view
