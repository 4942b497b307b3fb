#include "core/manipulator.hpp"

namespace fabplan {

const char* to_string(ManipulatorKind kind) {
  switch (kind) {
    case ManipulatorKind::kRobot:
      return "robot";
    case ManipulatorKind::kGripper:
      return "gripper";
  }
  return "?";
}

}  // namespace fabplan
