#pragma once
// What the viewer page shows, as one JSON document (fabplan.view/1): the grid of
// the model's part family (stud pitch, level, brick height and stud size in LDU),
// the plate, the scene's bricks with their poses, the goal (drawn as a ghost), the
// part shapes and LDraw colours the page needs, the plan (as plan::write_plan
// writes it) and the timeline as given.
// The page (viewer/src) computes every motion from this.

#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "fabplan/plan/plan_document.hpp"
#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/stud_grid_family.hpp"

namespace fabplan::view {

// Checks that a plan (as plan::read_plan read it: the format is already checked)
// has what the viewer needs: every part it moves is in the scene or the plan's
// parts, every part file is known, every placed part has a pose. Throws
// InputError(source, 0, reason) naming the first problem.
void check_plan_for_view(const plan::PlanDocument& plan, const studgrid::Layout& scene,
                         const studgrid::PartCatalogue& catalogue, const std::string& source);

// Checks a fabplan.timeline/1 document against docs/timeline-format.md and the
// plan (every plan step has its timed step). Throws InputError(source, 0, reason).
void check_timeline(const nlohmann::json& timeline, const plan::PlanDocument& plan, const std::string& source);

// The model's "grid": what the page and the pictures draw a family's parts with, in LDU
// (family, pitch_ldu, level_ldu, brick_ldu, stud_radius_ldu, stud_height_ldu). A model is of one
// family, its plate's.
[[nodiscard]] nlohmann::json grid_json(const studgrid::StudGridFamily& family);

struct ViewInput {
  const studgrid::Layout* goal = nullptr;
  const studgrid::Layout* scene = nullptr;
  const studgrid::PartCatalogue* catalogue = nullptr;
  const nlohmann::json* timeline = nullptr;  // optional
  int plate_colour = 71;                     // LDraw colour of the base plate
};

// The page embeds the plan as plan::write_plan writes it: the viewer reads the plan file's format.
[[nodiscard]] nlohmann::json make_view_model(const plan::PlanDocument& plan, const ViewInput& in);

// The self-contained page: the data as JSON in a script element and the viewer's
// bundle inlined after it.
[[nodiscard]] std::string make_view_page(const nlohmann::json& model, std::string_view bundle,
                                         const std::string& title);

// JSON text to put in a script element: no "<", ">", "&", U+2028 or U+2029 left raw (as \u escapes).
[[nodiscard]] std::string json_for_script(const nlohmann::json& value);

// Escapes text for HTML element content and attribute values.
[[nodiscard]] std::string html_escape(std::string_view text);

}  // namespace fabplan::view
