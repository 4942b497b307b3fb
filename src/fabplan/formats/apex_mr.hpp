#pragma once
// APEX-MR's LEGO task files (github.com/intelligent-control-lab/APEX-MR, MIT licence), read into
// typed bricks and written as LDraw: an assembly task (assembly_tasks/NAME.json: one entry per
// brick with x, y, z, brick_id, ori), an environment set-up (env_setup/env_setup_NAME.json:
// b<brick_id>_<name> with x, y, z, ori and an optional "fixed"), and the brick library
// (lego_library.json: brick_id -> height x width in studs).
//
// The footprint, as APEX-MR's Lego::calc_brick_loc places a brick (src/lego/Lego.cpp, read at
// commit cec9c85; re-implemented here, not copied): the plate's corner stud is (0, 0) and
// (x, y) is the brick's corner stud; ori 0 lays the library's `height` along the plate's x and
// `width` along y, ori 1 turns it a quarter (width along x, height along y); z is the level,
// 1 on the plate, in brick heights. Their code treats every ori but 1 as 0; a file with another
// value is refused here, since the docs speak of 0/90/180/270 and such a file means something
// the code does not do.
//
// The storage plate: their plate_calibration.json gives the storage plate the same pose and
// size (48x48) as the assembly plate, so a set-up's bricks lie on the build plate itself, around
// where the structure goes. Bricks marked "fixed" in a set-up are a pedestal that stays (five
// tasks stand on one): they belong to the goal as well.
//
// The files' own planning hints (press_*, support_*, manipulate_type, attack_dir, brick_seq...)
// are not read.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fabplan/formats/stud_structure.hpp"

namespace fabplan::formats {

inline constexpr int kApexPlateStuds = 48;  // plate_calibration.json: width 48, height 48

// A lego_library.json entry, in studs.
struct ApexBrickSize {
  int height = 0;  // along the plate's x at ori 0
  int width = 0;   // along y at ori 0
};
using ApexLibrary = std::map<int, ApexBrickSize>;

enum class ApexOrientation { kHeightAlongX = 0, kHeightAlongY = 1 };

struct ApexBrick {
  std::string key;  // the entry's name: "17" in a task, "b2_5" in a set-up
  int line = 0;     // where the entry starts
  int brick_id = 0;
  ApexBrickSize size;
  int x = 0;
  int y = 0;
  int level = 1;  // z: 1 on the plate
  ApexOrientation ori = ApexOrientation::kHeightAlongX;
  bool fixed = false;  // set-up: stays in place (part of the goal too)

  [[nodiscard]] int size_x() const { return ori == ApexOrientation::kHeightAlongX ? size.height : size.width; }
  [[nodiscard]] int size_y() const { return ori == ApexOrientation::kHeightAlongX ? size.width : size.height; }
  // The brick on the plate's stud grid, its note naming the file, line and entry.
  [[nodiscard]] StudBrick footprint(const std::string& file) const;
};

enum class ApexFileKind { kTask, kEnvSetup };

struct ApexModel {
  ApexFileKind kind = ApexFileKind::kTask;
  std::string file;
  std::vector<ApexBrick> bricks;  // in file order
};

[[nodiscard]] ApexLibrary parse_apex_library(std::string_view text, const std::string& file);
[[nodiscard]] ApexLibrary read_apex_library(const std::string& path);
// Where a task or set-up finds its library: ../lego_library.json (the project's layout), else
// lego_library.json beside the file; none when neither exists.
[[nodiscard]] std::optional<std::string> apex_library_beside(const std::string& model_path);
// A task's set-up: ../env_setup/env_setup_NAME.json for assembly_tasks/NAME.json, when it exists.
[[nodiscard]] std::optional<std::string> apex_env_setup_for_task(const std::string& task_path);

// Every bad entry is named (file, line, field path, reason), all at once, as one InputError.
[[nodiscard]] ApexModel parse_apex_task(std::string_view text, const std::string& file, const ApexLibrary& library);
[[nodiscard]] ApexModel parse_apex_env_setup(std::string_view text, const std::string& file,
                                             const ApexLibrary& library);

// The goal: the task's bricks, and the fixed bricks of its set-up (when given) they stand on.
[[nodiscard]] StudStructure apex_goal_structure(const ApexModel& task, const ApexModel* env_setup);
// The start: every brick of the set-up on the plate.
[[nodiscard]] StudStructure apex_setup_structure(const ApexModel& env_setup);

// A task or set-up file as LDraw, its library (and for a task, its set-up's fixed bricks) found
// beside it: what `read_model` and `fabplan convert` use.
[[nodiscard]] std::string apex_task_ldraw(std::string_view text, const std::string& path);
[[nodiscard]] std::string apex_env_setup_ldraw(std::string_view text, const std::string& path);

}  // namespace fabplan::formats
