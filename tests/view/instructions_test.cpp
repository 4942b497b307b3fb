// The viewer's model and the building instructions drawn from it: grid boxes
// from LDraw poses, the painter's order of the pictures, and one picture per
// placement with the right bricks new, built and still to come. The page's
// pictures are layers of shared groups (picture_chain.hpp): the tests expand
// them as the page's script does and compare what ends on top at points all
// over the bricks with a full painter's drawing.

#include "fabplan/view/instructions.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "fabplan/plan/plan_writer.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/sim/plan_file.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "fabplan/view/iso_picture.hpp"
#include "fabplan/view/picture_chain.hpp"
#include "fabplan/view/view_model.hpp"
#include "test_paths.hpp"

namespace fabplan::view {
namespace {

const std::string kExamples = std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/";
const std::string kViewData = std::string(fabplan::test_paths::kSourceDir) + "/tests/data/view/";

const studgrid::PartCatalogue& catalogue() {
  static const studgrid::PartCatalogue c = studgrid::PartCatalogue::builtin();
  return c;
}

// DUPLO's and LEGO System's tables, as a model of either family is read.
const studgrid::PartCatalogue& both_families() {
  static const studgrid::PartCatalogue c = studgrid::PartCatalogue::builtin_families();
  return c;
}

PictureGrid grid_of(const studgrid::StudGridFamily& family) { return picture_grid({{"grid", grid_json(family)}}); }
const PictureGrid kDuplo = grid_of(studgrid::duplo_family());
const PictureGrid kSystem = grid_of(studgrid::system_family());

struct Planned {
  studgrid::Layout scene;
  studgrid::Layout goal;
  plan::PlanDocument plan;
  nlohmann::json model;
};

// Plans NAME.ldr on NAME-scene.ldr, both in `dir`, and makes the view model.
Planned plan_model(const std::string& name, const std::string& dir = kExamples,
                   const studgrid::PartCatalogue& parts = catalogue()) {
  Planned p;
  p.scene = studgrid::make_scene_layout(studgrid::read_ldraw_file(dir + name + "-scene.ldr"), parts);
  p.goal = studgrid::make_goal_layout(studgrid::read_ldraw_file(dir + name + ".ldr"), parts, p.scene.plate);
  const auto run = studgrid::plan_stud_grid(p.goal, p.scene, *search::find_config("fast"), search::SearchLimits{});
  EXPECT_EQ(run.plan.status, studgrid::PlanStatus::kSolved);
  p.plan =
      sim::make_plan_document(*run.problem, run.plan, sim::PlanFileInfo{name + ".ldr", name + "-scene.ldr", {}, 0, {}});
  ViewInput in;
  in.goal = &p.goal;
  in.scene = &p.scene;
  in.catalogue = &parts;
  p.model = make_view_model(p.plan, in);
  return p;
}

Planned plan_system_steps() { return plan_model("system_steps", kViewData, both_families()); }

std::vector<GridBox> goal_boxes(const nlohmann::json& model) {
  std::vector<GridBox> boxes;
  for (const nlohmann::json& g : model["goal"]) boxes.push_back(grid_box(model, g["part"].get<std::string>(), g));
  return boxes;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ViewModel, HoldsTheSceneTheGoalAndTheColoursOfTheHouse) {
  const Planned p = plan_model("house");
  EXPECT_EQ(p.model["schema"], "fabplan.view/1");
  EXPECT_EQ(p.model["scene"].size(), p.scene.bricks.size());
  EXPECT_EQ(p.model["goal"].size(), p.goal.bricks.size());
  EXPECT_EQ(p.model["plan"], plan::write_plan(p.plan));
  EXPECT_TRUE(p.model["timeline"].is_null());
  for (const nlohmann::json& b : p.model["scene"]) {
    EXPECT_TRUE(p.model["colours"].contains(std::to_string(b["color"].get<int>())));
    EXPECT_TRUE(p.model["shapes"].contains(b["part"].get<std::string>()));
  }
  EXPECT_EQ(p.model["colours"]["4"]["name"], "red");
  EXPECT_EQ(p.model["plate"]["nx"], 24);
  EXPECT_NO_THROW(check_plan_for_view(p.plan, p.scene, catalogue(), "plan.json"));
}

// The page draws on the model's grid: its family's pitch, level, brick and studs, in LDU.
TEST(ViewModel, CarriesTheGridOfTheModelsFamily) {
  const nlohmann::json duplo_grid = plan_model("house").model["grid"];
  EXPECT_EQ(duplo_grid["family"], "duplo");
  EXPECT_EQ(duplo_grid["pitch_ldu"], 40.0);
  EXPECT_EQ(duplo_grid["level_ldu"], 24.0);
  EXPECT_EQ(duplo_grid["brick_ldu"], 48.0);
  EXPECT_EQ(duplo_grid["stud_height_ldu"], 11.0);
  EXPECT_EQ(duplo_grid["stud_radius_ldu"], 11.7);
  const Planned system = plan_system_steps();
  const nlohmann::json& grid = system.model["grid"];
  EXPECT_EQ(grid["family"], "system");
  EXPECT_EQ(grid["pitch_ldu"], 20.0);
  EXPECT_EQ(grid["level_ldu"], 8.0);
  EXPECT_EQ(grid["brick_ldu"], 24.0);
  EXPECT_EQ(grid["stud_height_ldu"], 4.0);
  EXPECT_EQ(grid["stud_radius_ldu"], 6.0);
  EXPECT_EQ(system.model["shapes"]["3001.dat"]["height_levels"], 3) << "a System brick is three levels";
  EXPECT_EQ(system.model["shapes"]["3022.dat"]["height_levels"], 1) << "and a plate one";
  EXPECT_NO_THROW(check_plan_for_view(system.plan, system.scene, both_families(), "plan.json"));
}

TEST(ViewModel, PageEscapesTheDataAndInlinesTheBundle) {
  nlohmann::json model = {{"text", "</script><script>alert(1)</script>"}};
  const std::string page = make_view_page(model, "console.log('bundle')", "a <b> title");
  EXPECT_EQ(count(page, "</script>"), 2U) << "only the two script elements end";
  EXPECT_NE(page.find("\\u003c/script\\u003e"), std::string::npos);
  EXPECT_NE(page.find("<title>a &lt;b&gt; title</title>"), std::string::npos);
  EXPECT_NE(page.find("<script>console.log('bundle')</script>"), std::string::npos);
}

// The JSON in the page has no character that means something to HTML or old JavaScript, and
// parses back to the same value.
TEST(ViewModel, JsonForScriptEscapesWhatHtmlReads) {
  const nlohmann::json value = {{"s", "<!--<script>&</script> \xE2\x80\xA8\xE2\x80\xA9 \xC3\xA4"}};
  const std::string text = json_for_script(value);
  EXPECT_EQ(text, "{\"s\":\"\\u003c!--\\u003cscript\\u003e\\u0026\\u003c/script\\u003e \\u2028\\u2029 \xC3\xA4\"}");
  EXPECT_EQ(nlohmann::json::parse(text), value);
}

// A DUPLO 2x4 on a 24x24 plate and a System 2x4 on a 32x32 plate: the grid box is the cell, level
// and footprint the layout put the part at, on its own family's grid.
TEST(GridBox, InvertsTheLayoutsPoseOnAnyPlateOfEitherFamily) {
  struct Case {
    const char* plate_part;
    int plate_studs;
    const char* brick_part;
    const studgrid::StudGridFamily* family;
  };
  for (const Case& c : {Case{"4268.dat", 24, "3011.dat", &studgrid::duplo_family()},
                        Case{"3811.dat", 32, "3001.dat", &studgrid::system_family()}}) {
    const studgrid::PartShape* plate_shape = both_families().find(c.plate_part);
    const studgrid::PartShape* brick = both_families().find(c.brick_part);
    ASSERT_TRUE(plate_shape && brick);
    ASSERT_EQ(brick->family, c.family);
    for (const bool turned_plate : {false, true}) {
      studgrid::Plate plate;
      plate.shape = plate_shape;
      plate.nx = plate.nz = c.plate_studs;
      plate.position = {40, 0, -80};
      plate.matrix = turned_plate ? std::array<double, 9>{0, 0, 1, 0, 1, 0, -1, 0, 0}
                                  : std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1};
      const nlohmann::json model = {
          {"grid", grid_json(*c.family)},
          {"plate",
           {{"nx", c.plate_studs}, {"nz", c.plate_studs}, {"position", plate.position}, {"matrix", plate.matrix}}},
          {"shapes", {{c.brick_part, {{"studs_x", 4}, {"studs_z", 2}, {"height_levels", brick->height_levels}}}}}};
      for (const studgrid::GridPose g : {studgrid::GridPose{3, 5, 0, 0}, studgrid::GridPose{10, 2, 4, 1}}) {
        const studgrid::LdrawPose pose = studgrid::to_ldraw_pose(plate, *brick, g);
        const GridBox box = grid_box(model, c.brick_part, {{"position", pose.position}, {"matrix", pose.matrix}});
        EXPECT_EQ(box.i, g.i) << c.brick_part;
        EXPECT_EQ(box.j, g.j) << c.brick_part;
        EXPECT_EQ(box.level, g.level) << c.brick_part;
        EXPECT_EQ(box.size_i, g.rot == 0 ? 4 : 2) << c.brick_part;
        EXPECT_EQ(box.size_j, g.rot == 0 ? 2 : 4) << c.brick_part;
        EXPECT_EQ(box.height, c.family->brick_levels()) << c.brick_part;
      }
    }
  }
}

TEST(RenderSvg, DrawsFarBoxesFirstAndBoxesOnTopLast) {
  const GridBox far{0, 0, 0, 2, 2, 2, "#111111", GridBox::Style::kBuilt};
  const GridBox near{2, 0, 0, 2, 2, 2, "#222222", GridBox::Style::kBuilt};
  const GridBox above{0, 0, 2, 2, 2, 2, "#333333", GridBox::Style::kBuilt};
  for (const auto& boxes : {std::vector<GridBox>{near, far, above}, std::vector<GridBox>{above, far, near}}) {
    const std::string svg = render_svg(boxes, kDuplo, "x");
    const std::size_t a = svg.find("fill=\"#111111\"");
    const std::size_t b = svg.find("fill=\"#222222\"");
    const std::size_t c = svg.find("fill=\"#333333\"");
    ASSERT_NE(a, std::string::npos);
    ASSERT_NE(b, std::string::npos);
    ASSERT_NE(c, std::string::npos);
    EXPECT_LT(a, b) << "the box behind is drawn before the one in front";
    EXPECT_LT(a, c) << "the box below is drawn before the one on top";
  }
  const std::string one = render_svg({far}, kDuplo, "");
  EXPECT_EQ(count(one, "class=\"stud\""), 4U) << "a 2x2 brick shows four studs";
  EXPECT_EQ(one.rfind("<svg", 0), 0U);
  EXPECT_NE(one.find("</svg>"), std::string::npos);
}

// What a picture's faces and studs cover, in projected LDU.
struct Drawn {
  iso::Extent faces;                  // the brick's polygons
  std::vector<iso::Point> stud_tops;  // the studs' top ellipses' centres
  std::vector<double> stud_radii;     // and their horizontal radii
  std::string outline_width;          // of the brick's outlines
};

Drawn drawn_in(const std::string& svg) {
  Drawn d;
  const std::regex polygon("<polygon class=\"built\" points=\"([^\"]*)\"");
  for (std::sregex_iterator m(svg.begin(), svg.end(), polygon), end; m != end; ++m) {
    std::istringstream points((*m)[1]);
    double x = 0;
    double y = 0;
    char comma = 0;
    while (points >> x >> comma >> y) d.faces.see(iso::Point{x, y});
  }
  const std::regex lid("<ellipse cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\" rx=\"([0-9.]+)\"");
  for (std::sregex_iterator m(svg.begin(), svg.end(), lid), end; m != end; ++m) {
    d.stud_tops.push_back({std::stod((*m)[1]), std::stod((*m)[2])});
    d.stud_radii.push_back(std::stod((*m)[3]));
  }
  std::smatch line;
  if (std::regex_search(svg, line, std::regex("<line [^>]*stroke-width=\"([0-9.]+)\""))) d.outline_width = line[1];
  return d;
}

// A 2x4 brick is 160 x 48 x 80 LDU in DUPLO and 80 x 24 x 40 in System: its picture is the
// projection of that box, studs of the family's size stand on its cells, its outlines scale.
TEST(RenderSvg, DrawsABrickAtItsFamilysSize) {
  struct Case {
    PictureGrid grid;
    int levels;
    double long_side, short_side, height;
    const char* outline;
  };
  const double cos30 = std::sqrt(3.0) / 2.0;
  for (const Case& c : {Case{kDuplo, 2, 160, 80, 48, "1"}, Case{kSystem, 3, 80, 40, 24, "0.5"}}) {
    const Drawn d = drawn_in(render_svg({GridBox{0, 0, 0, 4, 2, c.levels, "#B40000"}}, c.grid, ""));
    // The box x in [0, long], z in [0, short], y in [-height, 0] projects to this hexagon's bounds.
    EXPECT_NEAR(d.faces.min_x, -c.short_side * cos30, 0.06);
    EXPECT_NEAR(d.faces.max_x, c.long_side * cos30, 0.06);
    EXPECT_NEAR(d.faces.min_y, -c.height, 0.06);
    EXPECT_NEAR(d.faces.max_y, (c.long_side + c.short_side) / 2, 0.06);
    EXPECT_EQ(d.outline_width, c.outline);
    ASSERT_EQ(d.stud_tops.size(), 8U);
    for (std::size_t k = 0; k < d.stud_tops.size(); ++k) {
      // Stud centres at the middle of each cell, a pitch apart, their tops a stud height up.
      bool on_a_cell = false;
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 2; ++j) {
          const iso::Point at =
              iso::project((i + 0.5) * c.grid.pitch, -c.height - c.grid.stud_height, (j + 0.5) * c.grid.pitch);
          on_a_cell =
              on_a_cell || (std::abs(at.x - d.stud_tops[k].x) < 0.06 && std::abs(at.y - d.stud_tops[k].y) < 0.06);
        }
      }
      EXPECT_TRUE(on_a_cell) << d.stud_tops[k].x << "," << d.stud_tops[k].y;
      EXPECT_NEAR(d.stud_radii[k], c.grid.stud_radius * std::sqrt(2.0) * cos30, 0.06);
    }
  }
}

// The page's pictures taken apart: groups, merged groups, clips and each figure's layers.
struct ParsedPage {
  std::map<std::string, std::string> groups;           // drawn groups: id -> their elements
  std::map<std::string, std::string> group_clip;       // drawn group -> its clip's id
  std::map<std::string, std::vector<std::string>> of;  // merged group -> its parts
  std::map<std::string, std::array<double, 4>> clips;  // x, y, width, height
  std::vector<std::vector<std::string>> layers;        // per figure, in order
};

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

ParsedPage parse_page(const std::string& page) {
  ParsedPage p;
  // The groups with a body, found by hand: a regular expression's lazy match over a long body
  // recurses once per character in libstdc++ and overflows the stack under the sanitizers.
  const std::regex group_head("<g id=\"(\\w+)\"(?: clip-path=\"url\\(#(\\w+)\\)\")?>");
  for (std::size_t at = page.find("<g id=\""); at != std::string::npos; at = page.find("<g id=\"", at + 1)) {
    const std::size_t head_end = page.find('>', at);
    std::smatch head;
    const std::string tag = page.substr(at, head_end + 1 - at);
    if (!std::regex_match(tag, head, group_head) || page.compare(head_end + 1, 1, "\n") != 0) continue;
    const std::size_t body_end = page.find("</g>\n", head_end + 2);
    p.groups[head[1]] = page.substr(head_end + 2, body_end - head_end - 2);
    if (head[2].matched) p.group_clip[head[1]] = head[2];
  }
  const std::regex merged("<g id=\"(\\w+)\" data-of=\"([^\"]*)\"/>");
  for (std::sregex_iterator m(page.begin(), page.end(), merged), end; m != end; ++m) p.of[(*m)[1]] = words((*m)[2]);
  const std::regex clip(
      "<clipPath id=\"(\\w+)\"><rect x=\"([-0-9.]+)\" y=\"([-0-9.]+)\" width=\"([0-9.]+)\" height=\"([0-9.]+)\"/>");
  for (std::sregex_iterator m(page.begin(), page.end(), clip), end; m != end; ++m) {
    p.clips[(*m)[1]] = {std::stod((*m)[2]), std::stod((*m)[3]), std::stod((*m)[4]), std::stod((*m)[5])};
  }
  const std::regex figure("<figure id=\"step-[0-9]+\"><svg [^>]*data-layers=\"([^\"]*)\"></svg>");
  for (std::sregex_iterator m(page.begin(), page.end(), figure), end; m != end; ++m) p.layers.push_back(words((*m)[1]));
  return p;
}

// One placed cell drawing of a picture, flattened: where it is and the clip it is drawn in.
struct Placed {
  double x = 0;
  double y = 0;
  const std::array<double, 4>* clip = nullptr;
};

void flatten(const ParsedPage& p, const std::string& id, std::vector<Placed>& out) {
  if (const auto m = p.of.find(id); m != p.of.end()) {
    for (const std::string& part : m->second) flatten(p, part, out);
    return;
  }
  ASSERT_TRUE(p.groups.count(id)) << id;
  const auto c = p.group_clip.find(id);
  const std::array<double, 4>* clip = c == p.group_clip.end() ? nullptr : &p.clips.at(c->second);
  const std::string& body = p.groups.at(id);
  const std::regex use("<use href=\"#c[0-9]+\" x=\"([-0-9.]+)\" y=\"([-0-9.]+)\"/>");
  for (std::sregex_iterator m(body.begin(), body.end(), use), end; m != end; ++m) {
    out.push_back({std::stod((*m)[1]), std::stod((*m)[2]), clip});
  }
}

// Whether a point lies inside the projected box of the cell drawn at origin (x, y).
bool in_cell(const PictureGrid& grid, double x, double y, double px, double py) {
  const double c = grid.pitch;
  const double l = grid.level;
  const double w = c * std::sqrt(3.0) / 2.0;
  const double hex[6][2] = {{w, c / 2}, {0, c}, {-w, c / 2}, {-w, c / 2 - l}, {0, -l}, {w, c / 2 - l}};
  for (int k = 0; k < 6; ++k) {
    const double* a = hex[k];
    const double* b = hex[(k + 1) % 6];
    if ((b[0] - a[0]) * (py - y - a[1]) - (b[1] - a[1]) * (px - x - a[0]) < 0) return false;
  }
  return true;
}

bool in_clip(const std::array<double, 4>* clip, double px, double py) {
  return !clip ||
         (px >= (*clip)[0] && px <= (*clip)[0] + (*clip)[2] && py >= (*clip)[1] && py <= (*clip)[1] + (*clip)[3]);
}

struct StandingCell {
  long long key = 0;  // painter's order: i + j + level, then level
  iso::Point origin;
};

std::vector<StandingCell> cells_of(const PictureGrid& grid, const std::vector<GridBox>& boxes) {
  std::vector<StandingCell> out;
  for (const GridBox& g : boxes) {
    for (int i = g.i; i < g.i + g.size_i; ++i) {
      for (int j = g.j; j < g.j + g.size_j; ++j) {
        for (int l = g.level; l < g.level + g.height; ++l) {
          out.push_back({(i + j + l) * 1000LL + l, iso::cell_origin(grid, i, j, l)});
        }
      }
    }
  }
  return out;
}

// At points all over the standing cells, the last drawing of the picture that covers the
// point must be the cell a full painter's drawing puts on top there.
// The points are given on DUPLO's grid and scaled to `grid`'s.
void expect_painted_in_order(const PictureGrid& grid, const std::vector<Placed>& drawn,
                             const std::vector<StandingCell>& standing, const std::string& what) {
  const double offsets[][2] = {{1.3, 8.7}, {17.9, 4.1}, {-19.3, 11.2}, {2.2, -13.1}, {-3.7, 29.3}, {24.1, 17.6}};
  int checked = 0;
  for (const StandingCell& c : standing) {
    for (const auto& o : offsets) {
      const double px = c.origin.x + o[0] * grid.scale();
      const double py = c.origin.y + o[1] * grid.scale();
      const StandingCell* top = nullptr;
      for (const StandingCell& s : standing) {
        if (in_cell(grid, s.origin.x, s.origin.y, px, py) && (!top || s.key > top->key)) top = &s;
      }
      const Placed* last = nullptr;
      for (const Placed& d : drawn) {
        if (in_cell(grid, d.x, d.y, px, py) && in_clip(d.clip, px, py)) last = &d;
      }
      ASSERT_TRUE(top && last) << what;
      EXPECT_NEAR(last->x, top->origin.x, 0.06) << what << " at " << px << "," << py;
      EXPECT_NEAR(last->y, top->origin.y, 0.06) << what << " at " << px << "," << py;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

TEST(Instructions, OnePicturePerPlacementWithNewBuiltAndComingBricks) {
  const Planned p = plan_model("house");
  std::ostringstream out;
  const std::vector<InstructionStep> pages = write_instructions(out, p.model, p.plan);
  std::size_t places = 0;
  for (const plan::PlanStep& s : p.plan.steps) places += s.action == plan::PlanAction::kPlace ? 1 : 0;
  ASSERT_EQ(pages.size(), places);
  const int goal = static_cast<int>(p.goal.bricks.size());
  for (std::size_t k = 0; k < pages.size(); ++k) {
    const InstructionStep& page = pages[k];
    EXPECT_EQ(page.place_number, static_cast<int>(k) + 1);
    EXPECT_EQ(page.new_bricks, 1) << page.caption;
    // The house's plan puts every brick straight into its goal pose, one per placement.
    EXPECT_EQ(page.built_bricks, static_cast<int>(k) + 1) << page.caption;
    EXPECT_EQ(page.ghost_bricks, goal - page.built_bricks) << page.caption;
  }
  EXPECT_EQ(pages.back().ghost_bricks, 0);
  EXPECT_EQ(pages.front().id, "step-1");
  EXPECT_TRUE(std::regex_search(pages.front().caption, std::regex("^1\\. (yellow|red) 2x[24] brick \\[[0-9]+\\]$")))
      << pages.front().caption;
  const std::string index = out.str();
  EXPECT_EQ(index.rfind("<!doctype html>", 0), 0U);
  for (const InstructionStep& page : pages) EXPECT_NE(index.find("<figure id=\"" + page.id + "\""), std::string::npos);
  EXPECT_NE(index.find("x yellow 2x2 brick"), std::string::npos) << "the parts list";
  EXPECT_NE(index.find("class=\"new\""), std::string::npos);
  EXPECT_NE(index.find("class=\"ghost\""), std::string::npos);
}

// Every picture of the plan shows what stands after its step, each point painted by the cell a
// full painter's drawing puts on top there.
void expect_pictures_in_painters_order(const Planned& p) {
  const PictureGrid grid = picture_grid(p.model);
  std::ostringstream out;
  const std::vector<InstructionStep> pages = write_instructions(out, p.model, p.plan);
  const ParsedPage parsed = parse_page(out.str());
  ASSERT_EQ(parsed.layers.size(), pages.size());
  std::vector<GridBox> standing;
  std::size_t picture = 0;
  for (const plan::PlanStep& step : p.plan.steps) {
    if (step.action != plan::PlanAction::kPlace) continue;
    for (const std::string& id : step.parts) {
      std::string part;
      for (const plan::PlanPart& pp : p.plan.parts) part = pp.id == id ? pp.part : part;
      const plan::LdrawPartPose& pose = step.poses.at(id);
      standing.push_back(grid_box(p.model, part, {{"position", pose.position}, {"matrix", pose.matrix}}));
    }
    const std::vector<std::string>& layers = parsed.layers[picture];
    ASSERT_FALSE(layers.empty());
    EXPECT_EQ(layers.front(), "backdrop") << "the goal's outlines lie under every picture";
    std::vector<Placed> drawn;
    for (std::size_t k = 1; k < layers.size(); ++k) flatten(parsed, layers[k], drawn);
    expect_painted_in_order(grid, drawn, cells_of(grid, standing), pages[picture].caption);
    ++picture;
  }
  EXPECT_EQ(picture, pages.size());
}

TEST(Instructions, EachPictureShowsWhatStandsInPaintersOrder) {
  expect_pictures_in_painters_order(plan_model("house"));
}

TEST(Instructions, EachSystemPictureShowsWhatStandsInPaintersOrderOnItsGrid) {
  expect_pictures_in_painters_order(plan_system_steps());
}

// The System model's pictures are drawn on its grid: a cell is 20 LDU, a level 8, and the 2x4
// bricks' top faces carry eight studs of System size.
TEST(Instructions, SystemPicturesUseTheSystemGrid) {
  const Planned p = plan_system_steps();
  std::ostringstream out;
  const std::vector<InstructionStep> pages = write_instructions(out, p.model, p.plan);
  ASSERT_EQ(pages.size(), 6U);
  const std::string page = out.str();
  const double w = 20 * std::sqrt(3.0) / 2.0;
  // The built top face of a unit cell, drawn at its origin: a 20 x 20 square, 8 up.
  EXPECT_NE(page.find("points=\"0.0,-8.0 " + iso::fmt(w) + ",2.0 0.0,12.0 " + iso::fmt(-w) + ",2.0\""),
            std::string::npos);
  EXPECT_EQ(page.find("points=\"0.0,-24.0 "), std::string::npos) << "no DUPLO-sized cell";
  EXPECT_NE(page.find("rx=\"" + iso::fmt(6 * std::sqrt(2.0) * std::sqrt(3.0) / 2.0) + "\""), std::string::npos)
      << "System studs";
  EXPECT_NE(page.find("stroke-width=\"1.5\""), std::string::npos) << "the new brick's outline at half width";
  EXPECT_NE(page.find("1 x yellow 2x2 plate"), std::string::npos) << "the parts list names the plate";
}

TEST(Instructions, ThePageGrowsWithTheBricksNotWithStepsTimesBricks) {
  const Planned p = plan_model("house");
  std::ostringstream out;
  (void)write_instructions(out, p.model, p.plan);
  const std::string page = out.str();
  std::size_t cells = 0;
  for (const GridBox& g : goal_boxes(p.model)) cells += static_cast<std::size_t>(g.size_i * g.size_j * g.height);
  // A copy of everything per step would place about steps / 2 = 13 drawings per cell.
  EXPECT_LT(count(page, "<use href=\"#c"), 8 * cells);
  const ParsedPage parsed = parse_page(page);
  for (const std::vector<std::string>& layers : parsed.layers) {
    EXPECT_LE(layers.size(), 2 + 1 + 5U + 1) << "backdrop, base, a merged group per bit of 26, the step";
  }
}

std::vector<Placed> drawn_by(const ParsedPage& page, const StepPicture& picture) {
  std::vector<Placed> drawn;
  const std::vector<std::string> layers = words(picture.layers);
  for (std::size_t k = 1; k < layers.size(); ++k) flatten(page, layers[k], drawn);  // [0]: the backdrop
  return drawn;
}

// The frame holds every box's whole drawing: a tall box's top back corner is its highest point.
TEST(PictureChain, TheFrameHoldsTheTopOfTallBoxes) {
  for (const PictureGrid& grid : {kDuplo, kSystem}) {
    const GridBox tall{3, 2, 1, 2, 3, 6, "#111111"};
    std::ostringstream defs;
    const PictureChain chain(defs, grid, {tall}, {tall});
    const iso::Point top_back = iso::project(3 * grid.pitch, -7 * grid.level, 2 * grid.pitch);
    EXPECT_LE(chain.frame().min_y, top_back.y - iso::cell_pad(grid) + 1e-9) << grid.pitch;
    const iso::Extent drawn = drawn_in(render_svg({tall}, grid, "")).faces;
    EXPECT_LE(chain.frame().min_x, drawn.min_x);
    EXPECT_GE(chain.frame().max_x, drawn.max_x);
    EXPECT_LE(chain.frame().min_y, drawn.min_y);
    EXPECT_GE(chain.frame().max_y, drawn.max_y);
  }
}

TEST(PictureChain, TakingABuiltBrickAwayStartsANewBaseAndSetAsideBricksDoNotStay) {
  const GridBox a{0, 0, 0, 2, 2, 2, "#111111"};
  const GridBox b{4, 0, 0, 2, 2, 2, "#222222"};
  const GridBox on_a{0, 0, 2, 2, 2, 2, "#333333"};
  const GridBox aside{10, 10, 0, 2, 2, 2, "#444444"};
  std::ostringstream defs;
  PictureChain chain(defs, kDuplo, {a, b, on_a}, {a, b, on_a, aside});
  (void)chain.add_built(a);
  const std::uint32_t b_handle = chain.add_built(b);
  const StepPicture first = chain.picture({{on_a, true}});
  ASSERT_EQ(first.handles.size(), 1U);
  chain.remove_built(b_handle);
  const StepPicture second = chain.picture({{aside, false}});
  EXPECT_TRUE(second.handles.empty());
  const StepPicture third = chain.picture({});
  const ParsedPage page = parse_page(defs.str());
  const std::vector<std::string> first_layers = words(first.layers);
  const std::vector<std::string> second_layers = words(second.layers);
  ASSERT_GE(first_layers.size(), 2U);
  ASSERT_GE(second_layers.size(), 2U);
  EXPECT_EQ(first_layers[1][0], 'b');
  EXPECT_EQ(second_layers[1][0], 'b');
  EXPECT_NE(first_layers[1], second_layers[1]) << "a new full drawing once b is gone";
  expect_painted_in_order(kDuplo, drawn_by(page, first), cells_of(kDuplo, {a, b, on_a}), "first");
  expect_painted_in_order(kDuplo, drawn_by(page, second), cells_of(kDuplo, {a, on_a, aside}), "second");
  expect_painted_in_order(kDuplo, drawn_by(page, third), cells_of(kDuplo, {a, on_a}), "third");
  for (const Placed& d : drawn_by(page, third)) {
    for (const StandingCell& gone : cells_of(kDuplo, {b, aside})) {
      EXPECT_FALSE(std::abs(d.x - gone.origin.x) < 0.06 && std::abs(d.y - gone.origin.y) < 0.06) << "drawn again";
    }
  }
}

}  // namespace
}  // namespace fabplan::view
