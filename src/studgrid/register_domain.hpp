#pragma once
#include "core/registry.hpp"

namespace fabplan::studgrid {
// Describes the DUPLO domain's modules in the registry.
void register_stud_grid(Registry& registry);
}  // namespace fabplan::studgrid
