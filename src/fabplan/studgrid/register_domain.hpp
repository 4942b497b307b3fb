#pragma once
#include "fabplan/core/registry.hpp"

namespace fabplan::studgrid {
// Describes the stud-grid domain's modules in the registry.
void register_stud_grid(Registry& registry);
}  // namespace fabplan::studgrid
