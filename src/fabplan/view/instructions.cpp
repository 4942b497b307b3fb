#include "fabplan/view/instructions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <ostream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "fabplan/view/iso_picture.hpp"
#include "fabplan/view/picture_chain.hpp"
#include "fabplan/view/view_model.hpp"

namespace fabplan::view {
namespace {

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
  if (!model["shapes"].contains(p.part)) return colour + " " + p.part;
  const nlohmann::json& shape = model["shapes"][p.part];
  // A print or pattern is named, so that the builder takes the right brick.
  const bool variant = shape.value("print", false);
  const std::string name = p.part.substr(0, p.part.rfind('.'));
  return colour + " " + shape["label"].get<std::string>() + (variant ? " " + name : "");
}

}  // namespace

PictureGrid picture_grid(const nlohmann::json& model) {
  const nlohmann::json& grid = model["grid"];
  PictureGrid g;
  g.pitch = grid["pitch_ldu"].get<double>();
  g.level = grid["level_ldu"].get<double>();
  g.stud_radius = grid["stud_radius_ldu"].get<double>();
  g.stud_height = grid["stud_height_ldu"].get<double>();
  return g;
}

GridBox grid_box(const nlohmann::json& model, const std::string& part, const nlohmann::json& pose) {
  const PictureGrid grid = picture_grid(model);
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
  // The plate's centre is its origin; a part's is the centre of its footprint.
  const double half = grid.pitch / 2.0;
  box.i = static_cast<int>(std::lround((local[0] - half * box.size_i + half * nx) / grid.pitch));
  box.j = static_cast<int>(std::lround((local[2] - half * box.size_j + half * nz) / grid.pitch));
  box.level = static_cast<int>(std::lround(-local[1] / grid.level)) - box.height;
  return box;
}

namespace {

using GoalKey = std::tuple<std::string, int, int, int, int>;  // part, colour, i, j, level

GoalKey goal_key(const Part& p, const GridBox& box) { return {p.part, p.color, box.i, box.j, box.level}; }

// The box of a part at a pose in its colour; none when the model lacks its shape.
std::optional<GridBox> coloured_box(const nlohmann::json& model, const Part& p, const nlohmann::json& pose) {
  if (!model["shapes"].contains(p.part)) return std::nullopt;
  GridBox box = grid_box(model, p.part, pose);
  box.rgb = rgb_of(model, p.color);
  return box;
}

// The goal's bricks, found by shape, colour and place on the grid, and which of them are filled.
class GoalSlots {
 public:
  explicit GoalSlots(const nlohmann::json& model) : goal_(model["goal"]) {
    for (std::size_t g = 0; g < goal_.size(); ++g) {
      const Part p{goal_[g]["part"].get<std::string>(), goal_[g]["color"].get<int>()};
      GridBox box = grid_box(model, p.part, goal_[g]);
      box.rgb = rgb_of(model, p.color);
      box.style = GridBox::Style::kGhost;
      index_[goal_key(p, box)].push_back(g);
      boxes_.push_back(box);
    }
    filled_.assign(goal_.size(), false);
  }

  // Fills the free slot a part resting at `pose` (in grid box `box`) takes; -1 when none.
  int fill(const Part& p, const GridBox& box, const nlohmann::json& pose) {
    const auto at = index_.find(goal_key(p, box));
    if (at == index_.end()) return -1;
    for (const std::size_t g : at->second) {
      if (!filled_[g] && same_pose(goal_[g], pose)) {
        filled_[g] = true;
        ++filled_count_;
        return static_cast<int>(g);
      }
    }
    return -1;
  }

  void empty(int slot) {
    filled_[static_cast<std::size_t>(slot)] = false;
    --filled_count_;
  }

  [[nodiscard]] const std::vector<GridBox>& boxes() const { return boxes_; }
  [[nodiscard]] int filled_count() const { return filled_count_; }
  [[nodiscard]] int size() const { return static_cast<int>(boxes_.size()); }

 private:
  const nlohmann::json& goal_;
  std::map<GoalKey, std::vector<std::size_t>> index_;
  std::vector<GridBox> boxes_;
  std::vector<bool> filled_;
  int filled_count_ = 0;
};

// The parts and their shapes and colours: the scene's, then the plan's (from feeders).
std::map<std::string, Part> part_table(const nlohmann::json& model, const plan::PlanDocument& plan) {
  std::map<std::string, Part> parts;
  for (const nlohmann::json& s : model["scene"]) {
    parts[s["id"].get<std::string>()] = {s["part"].get<std::string>(), s["color"].get<int>()};
  }
  for (const plan::PlanPart& p : plan.parts) {
    if (!parts.count(p.id)) parts[p.id] = {p.part, p.colour};
  }
  return parts;
}

// Every box a picture shows: the goal's and each placement's. They size the plate and the frame.
std::vector<GridBox> every_box(const nlohmann::json& model, const plan::PlanDocument& plan,
                               const std::map<std::string, Part>& parts, const std::vector<GridBox>& goal) {
  std::vector<GridBox> all = goal;
  for (const plan::PlanStep& step : plan.steps) {
    if (step.action != plan::PlanAction::kPlace) continue;
    for (const std::string& name : step.parts) {
      if (auto box = coloured_box(model, parts.at(name), pose_json(step.poses.at(name)))) all.push_back(*box);
    }
  }
  return all;
}

struct Resting {
  int slot = -1;  // the goal slot it fills, -1 when none
  std::uint32_t handle = 0;
};

// Walks the plan, keeping what rests where, and defines one picture per place step.
class StepWalk {
 public:
  StepWalk(const nlohmann::json& model, const plan::PlanDocument& plan, std::ostream& defs)
      : model_(model),
        parts_(part_table(model, plan)),
        slots_(model),
        chain_(defs, picture_grid(model), slots_.boxes(), every_box(model, plan, parts_, slots_.boxes())) {
    for (const nlohmann::json& s : model["scene"]) {
      const std::string id = s["id"].get<std::string>();
      const nlohmann::json pose{{"position", s["position"]}, {"matrix", s["matrix"]}};
      Resting r;
      if (auto box = coloured_box(model, parts_[id], pose)) {
        r.slot = slots_.fill(parts_[id], *box, pose);
        if (r.slot >= 0) r.handle = chain_.add_built(*box);
      }
      rest_[id] = r;
    }
  }

  void lift(const std::string& id) {
    const auto at = rest_.find(id);
    if (at == rest_.end()) return;
    if (at->second.slot >= 0) {
      slots_.empty(at->second.slot);
      chain_.remove_built(at->second.handle);
    }
    rest_.erase(at);
  }

  // The page of a place step and the id of its picture.
  std::pair<InstructionStep, std::string> place(const plan::PlanStep& step, int place_number) {
    std::vector<FreshBrick> fresh;
    std::vector<std::string> staying;
    InstructionStep page;
    for (const std::string& name : step.parts) {
      lift(name);  // a part is put down from the gripper; should it still rest somewhere, it leaves
      const nlohmann::json pose = pose_json(step.poses.at(name));  // check_plan_for_view: every placed part has a pose
      Resting r;
      if (auto box = coloured_box(model_, parts_[name], pose)) {
        r.slot = slots_.fill(parts_[name], *box, pose);
        fresh.push_back({*box, r.slot >= 0});
        if (r.slot >= 0) staying.push_back(name);
      }
      rest_[name] = r;
      ++page.new_bricks;
    }
    const StepPicture picture = chain_.picture(fresh);
    for (std::size_t k = 0; k < staying.size(); ++k) rest_[staying[k]].handle = picture.handles[k];
    page.built_bricks = slots_.filled_count() + page.new_bricks - static_cast<int>(staying.size());
    page.ghost_bricks = slots_.size() - slots_.filled_count();
    page.place_number = place_number;
    page.step_index = step.index;
    page.id = "step-" + std::to_string(place_number);
    const std::string& grip = step.grip.part;
    page.caption = std::to_string(place_number) + ". " + label_of(model_, parts_[grip]) + " [" + grip + "]";
    if (step.parts.size() > 1) page.caption += " with " + std::to_string(step.parts.size() - 1) + " more";
    if (step.target == plan::PlaceTarget::kIntermediate) page.caption += " (set aside)";
    return {page, picture.layers};
  }

  [[nodiscard]] const iso::Extent& frame() const { return chain_.frame(); }

 private:
  const nlohmann::json& model_;
  std::map<std::string, Part> parts_;
  GoalSlots slots_;
  PictureChain chain_;
  std::map<std::string, Resting> rest_;
};

// Draws a picture while it is near the screen (and all of them for printing): its
// layers, merged groups expanded, as <use> elements (picture_chain.hpp says why).
constexpr const char* kAttachScript = R"(<script>
(() => {
  const ns = "http://www.w3.org/2000/svg";
  const leaves = (id, out) => {
    const g = document.getElementById(id);
    if (g && g.dataset.of) g.dataset.of.split(" ").forEach((x) => leaves(x, out));
    else out.push(id);
    return out;
  };
  const show = (svg) => {
    if (svg.childElementCount) return;
    for (const id of svg.dataset.layers.split(" ").flatMap((x) => leaves(x, []))) {
      const use = document.createElementNS(ns, "use");
      use.setAttribute("href", "#" + id);
      svg.appendChild(use);
    }
  };
  const hide = (svg) => svg.replaceChildren();
  const pictures = document.querySelectorAll("svg[data-layers]");
  const seen = new IntersectionObserver((es) => es.forEach((e) => (e.isIntersecting ? show : hide)(e.target)),
                                        { rootMargin: "300px" });
  pictures.forEach((svg) => seen.observe(svg));
  addEventListener("beforeprint", () => pictures.forEach(show));
})();
</script>
<noscript><p>The pictures need JavaScript: they are drawn while they are on screen.</p></noscript>
)";

void write_head(std::ostream& html, const nlohmann::json& model, const plan::PlanDocument& plan, std::size_t places) {
  // The parts list: goal bricks by colour and shape.
  std::map<std::pair<std::string, int>, int> needed;
  for (const nlohmann::json& g : model["goal"]) ++needed[{g["part"].get<std::string>(), g["color"].get<int>()}];
  const std::string title = "Building instructions: " + plan.goal_file;
  html << "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(title)
       << "</title>\n<style>\nbody { font: 14px/1.4 system-ui, sans-serif; margin: 24px; color: #1d2430; }\n"
       << ".parts span { display: inline-block; margin: 4px 12px 4px 0; }\n"
       << ".sw { display: inline-block; width: 12px; height: 12px; border: 1px solid #0005; margin-right: 4px; }\n"
       << ".steps { display: flex; flex-wrap: wrap; gap: 16px; }\n"
       << "svg.defs { position: absolute; }\n"
       << "figure { margin: 0; border: 1px solid #d5dae2; padding: 8px; content-visibility: auto; "
          "contain-intrinsic-size: 360px 400px; }\n"
       << "figure svg { display: block; width: 360px; height: auto; max-height: 360px; background: #fff; }\n"
       << "</style>\n</head>\n<body>\n";
  html << "<h1>" << html_escape(title) << "</h1>\n<p>" << places
       << " placement steps. In each picture the bricks placed in that step are outlined in magenta, the "
          "bricks already built are in full colour and the goal bricks still to come are faint.</p>\n";
  html << "<h2>Parts</h2>\n<p class=\"parts\">\n";
  for (const auto& [key, count] : needed) {
    const Part p{key.first, key.second};
    html << "<span><span class=\"sw\" style=\"background:" << rgb_of(model, p.color) << "\"></span>" << count << " x "
         << html_escape(label_of(model, p)) << "</span>\n";
  }
  html << "</p>\n";
}

void write_figure(std::ostream& html, const InstructionStep& page, const std::string& layers, const iso::Extent& e,
                  const PictureGrid& grid) {
  const double margin = 16 * grid.scale();
  const double w = e.max_x - e.min_x + 2 * margin;
  const double h = e.max_y - e.min_y + 2 * margin;
  html << "<figure id=\"" << page.id << "\"><svg viewBox=\"" << iso::fmt(e.min_x - margin) << " "
       << iso::fmt(e.min_y - margin) << " " << iso::fmt(w) << " " << iso::fmt(h) << "\" width=\"" << iso::fmt(w)
       << "\" height=\"" << iso::fmt(h) << "\" role=\"img\" aria-label=\"" << html_escape(page.caption)
       << "\" data-layers=\"" << layers << "\"></svg><figcaption>" << html_escape(page.caption) << " (plan step "
       << page.step_index << ")</figcaption></figure>\n";
}

}  // namespace

std::vector<InstructionStep> write_instructions(std::ostream& out, const nlohmann::json& model,
                                                const plan::PlanDocument& plan) {
  std::size_t places = 0;
  for (const plan::PlanStep& s : plan.steps) places += s.action == plan::PlanAction::kPlace ? 1 : 0;
  write_head(out, model, plan, places);
  // The shared drawings, written as the walk makes them; the figures only refer to them.
  out << "<svg class=\"defs\" width=\"0\" height=\"0\" aria-hidden=\"true\"><defs>\n";
  StepWalk walk(model, plan, out);
  std::vector<InstructionStep> pages;
  std::vector<std::string> pictures;
  for (const plan::PlanStep& step : plan.steps) {
    if (step.action == plan::PlanAction::kPick) {
      for (const std::string& id : step.parts) walk.lift(id);
      continue;
    }
    auto [page, picture] = walk.place(step, static_cast<int>(pages.size()) + 1);
    pages.push_back(std::move(page));
    pictures.push_back(std::move(picture));
  }
  out << "</defs></svg>\n<h2>Steps</h2>\n<div class=\"steps\">\n";
  const PictureGrid grid = picture_grid(model);
  for (std::size_t k = 0; k < pages.size(); ++k) write_figure(out, pages[k], pictures[k], walk.frame(), grid);
  out << "</div>\n" << kAttachScript << "</body>\n</html>\n";
  return pages;
}

}  // namespace fabplan::view
