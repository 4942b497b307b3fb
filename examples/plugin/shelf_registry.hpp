#pragma once
// The shelf domain described for a fabplan::Registry, beside the built-in ones, so a program
// lists every domain and its modules from one place (as `fabplan modules` does).

#include "fabplan/core/registry.hpp"

namespace shelf {

// Adds the domain "shelf"; throws std::invalid_argument when it is registered already.
void register_shelf(fabplan::Registry& registry);

}  // namespace shelf
