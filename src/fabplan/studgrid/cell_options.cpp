#include "fabplan/studgrid/cell_options.hpp"

#include <algorithm>

#include "fabplan/core/input_error.hpp"

namespace fabplan::studgrid {
namespace {

// One tool for the whole cell, with fingers sized for the model's family.
void check_cell_tools(const cell::CellDescription& cell, const std::string& path, const StudGridFamily& family) {
  const cell::GripperSpec& first = cell.grippers.front();
  for (const cell::GripperSpec& g : cell.grippers) {
    if (g.type != first.type || g.max_opening_mm != first.max_opening_mm ||
        g.finger_strip_cells != first.finger_strip_cells || g.fingers.length != first.fingers.length ||
        g.fingers.grip_depth != first.fingers.grip_depth || g.top.band_studs != first.top.band_studs) {
      throw InputError(path, 0,
                       "gripper " + g.name + ": all grippers of a cell must be of one type with the same geometry as " +
                           first.name + " (for now)");
    }
    if (!g.top_tool() && g.finger_set != family.name) {
      throw InputError(path, 0,
                       "gripper " + g.name + " has the \"" + g.finger_set + "\" finger set, but the model is " +
                           family.display_name + ": give it \"fingers\": {\"set\": \"" + family.name + "\"}");
    }
  }
}

}  // namespace

void apply_cell(const cell::CellDescription& cell, const std::string& path, const PartCatalogue& catalogue,
                const StudGridFamily& family, StudGridOptions& options) {
  check_cell_tools(cell, path, family);
  options.cell = cell.manipulators;
  const cell::GripperSpec& first = cell.grippers.front();
  options.fingers.tool = first.top_tool() ? GripTool::kTopPress : GripTool::kSideJaws;
  options.fingers.band_cells = first.top.band_studs;
  options.fingers.max_opening_mm = first.max_opening_mm;
  options.fingers.strip_cells = first.top_tool() ? 0 : first.finger_strip_cells;
  // The top tool's body over its strip (along it, across, up), else the jaws' housing.
  const Eigen::Vector3d& body = first.top_tool() ? first.top.body : first.body;
  options.fingers.body_along_mm = body.x() * 1000;
  options.fingers.body_across_mm = body.y() * 1000;
  options.fingers.body_above_grip_mm = (first.fingers.length - first.fingers.grip_depth) * 1000;
  for (std::size_t k = 0; k < cell.feeders.size(); ++k) {
    const cell::FeederSpec& f = cell.feeders[k];
    const PartShape* shape = catalogue.find(f.part);
    if (!shape || shape->kind == PartKind::kBaseplate) {
      throw InputError(path, 0, "feeders[" + std::to_string(k) + "].part: unknown part " + f.part);
    }
    options.feeders.push_back(Feeder{f.name, shape, catalogue.part_name(f.part), f.colour, f.count});
  }
}

void add_auto_feeders(const Layout& goal, std::vector<Feeder>& feeders) {
  const auto taken = [&](const std::string& name) {
    return std::any_of(feeders.begin(), feeders.end(), [&](const Feeder& f) { return f.name == name; });
  };
  for (Feeder& f : feeders_for(goal)) {
    const bool supplied = std::any_of(feeders.begin(), feeders.end(), [&](const Feeder& c) {
      return !c.count && c.colour == f.colour && c.part == f.part;
    });
    if (supplied) continue;
    const std::string base = f.name;
    if (taken(f.name)) f.name = base + "-auto";
    for (int k = 2; taken(f.name); ++k) f.name = base + "-auto-" + std::to_string(k);
    feeders.push_back(std::move(f));
  }
}

}  // namespace fabplan::studgrid
