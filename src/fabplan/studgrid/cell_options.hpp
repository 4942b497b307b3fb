#pragma once
// A cell as the stud-grid domain plans with it: its robots and grippers as manipulators, its one
// tool (side jaws or the top tool) with fingers for the model's family, and its feeders.

#include <string>
#include <vector>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/problem.hpp"

namespace fabplan::studgrid {

// Throws InputError(cell_name, 0, ...) for grippers of different tools or geometry, fingers
// sized for another family, or a feeder of an unknown part.
void apply_cell(const cell::CellDescription& cell, const std::string& cell_name, const PartCatalogue& catalogue,
                const StudGridFamily& family, StudGridOptions& options);

// `--feeders auto`: an unlimited magazine per shape and colour of the goal, besides the cell's
// feeders. A kind an unlimited cell feeder supplies needs none; a name a cell feeder has gets
// "-auto", because the plan names a feeder (and its parts NAME/K) by name alone.
void add_auto_feeders(const Layout& goal, std::vector<Feeder>& feeders);

}  // namespace fabplan::studgrid
