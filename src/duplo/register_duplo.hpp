#pragma once
#include "core/registry.hpp"

namespace fabplan::duplo {
// Describes the DUPLO domain's modules in the registry.
void register_duplo(Registry& registry);
}  // namespace fabplan::duplo
