#include "fabplan/core/manipulator.hpp"

#include "fabplan/core/enum_names.hpp"

namespace fabplan {

constexpr std::array kManipulatorKindNames{"robot", "gripper"};
static_assert(names_cover(kManipulatorKindNames, ManipulatorKind::kGripper));

const char* to_string(ManipulatorKind kind) { return enum_name(kind, kManipulatorKindNames); }

}  // namespace fabplan
