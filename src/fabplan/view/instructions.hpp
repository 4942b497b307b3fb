#pragma once
// Building instructions like a LEGO manual: one isometric picture per placement
// step (the bricks placed in that step highlighted, the part of the structure
// already built in full colour, the goal bricks still to come as faint outlines)
// on one index page. Drawn from the viewer's model (view_model.hpp), so pictures
// and page show the same thing.
//
// The page is linear in the plan's size: every picture shows everything that
// stands, but by reference. The cell drawings are shared <defs>, the goal's faint
// outlines are one shared backdrop, and a step adds only a small patch (its new
// bricks and the built cells in front of them, clipped to their region) to the
// picture of the step before; pictures refer to those patches through a binary
// counter of merged groups, so each refers to O(log n) groups and the nesting
// stays O(log n) deep (picture_chain.hpp).

#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "fabplan/plan/plan_document.hpp"

namespace fabplan::view {

// One box of stud cells and levels on the plate grid, in the plate's own frame.
struct GridBox {
  int i = 0;  // minimum stud cell along plate X
  int j = 0;  // ... along plate Z
  int level = 0;
  int size_i = 1;
  int size_j = 1;
  int height = 2;  // levels
  std::string rgb;
  enum class Style { kBuilt, kNew, kGhost } style = Style::kBuilt;
  friend bool operator==(const GridBox&, const GridBox&) = default;
};

// The grid the pictures are drawn on, in LDU, as the model's "grid" gives it (its family's stud
// pitch and level, the size of its studs). Outlines, margins and captions are drawn at `scale()`
// times their widths on DUPLO's grid, so that a System picture looks like a DUPLO one of the same
// studs at its true, smaller size.
struct PictureGrid {
  double pitch = 0;  // a stud cell's side
  double level = 0;  // a level's height
  double stud_radius = 0;
  double stud_height = 0;
  static constexpr double kReferencePitch = 40.0;  // DUPLO's, at which scale() is 1
  [[nodiscard]] double scale() const { return pitch / kReferencePitch; }
};

// The model's grid (view_model.hpp).
[[nodiscard]] PictureGrid picture_grid(const nlohmann::json& model);

// The box a part takes at an LDraw pose, from the model's grid, plate and shapes.
[[nodiscard]] GridBox grid_box(const nlohmann::json& model, const std::string& part, const nlohmann::json& pose);

// A stand-alone isometric picture of boxes (painter's algorithm over unit cells, studs on top faces).
[[nodiscard]] std::string render_svg(const std::vector<GridBox>& boxes, const PictureGrid& grid,
                                     const std::string& caption);

struct InstructionStep {
  int place_number = 0;  // 1 for the first placement
  int step_index = 0;    // the plan step's index
  std::string id;        // "step-1": the picture's figure in index.html
  std::string caption;   // "1. red 2x4 brick [12]"
  int new_bricks = 0;
  int built_bricks = 0;  // in full colour, new ones included
  int ghost_bricks = 0;
};

// Writes the instructions page (index.html): the parts list and one picture per
// place step of the plan (checked by check_plan_for_view), drawn with the plate,
// shapes, colours, scene and goal of its model. Written in pieces as it goes.
std::vector<InstructionStep> write_instructions(std::ostream& out, const nlohmann::json& model,
                                                const plan::PlanDocument& plan);

}  // namespace fabplan::view
