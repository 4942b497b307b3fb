#pragma once
// Generated DUPLO structures for the scale series (EXPERIMENTS.md): walls,
// towers, stepped pyramids and random stable structures of a given number of
// bricks on the 24x24 plate, all buildable with side fingers (every brick can
// be gripped across its row, and the rows stand two studs apart).

#include <cstdint>
#include <string>
#include <vector>

#include "fabplan/studgrid/ldraw.hpp"

namespace fabplan::studgrid {

enum class StructureKind { kWalls, kTowers, kPyramids, kRandom };

[[nodiscard]] const char* to_string(StructureKind kind);
[[nodiscard]] const std::vector<StructureKind>& all_structure_kinds();

// The plate (first) and `bricks` bricks; throws std::invalid_argument when
// that many do not fit the kind on the plate (about 700).
[[nodiscard]] std::vector<LdrawPart> generate_structure(StructureKind kind, int bricks, std::uint64_t seed = 1);

}  // namespace fabplan::studgrid
