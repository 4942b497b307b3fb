#pragma once
// What one fuzz input does, for each fuzz target (fuzz/*.cpp) and for the regression test
// (tests/fuzz/), which runs every saved input through exactly these functions.
//
// Each function feeds the input to a reader as the program would and, when it is accepted, the
// code that consumes what was read. Bad input (fabplan::InputError) is an expected, clean outcome
// and is returned as kRejected; anything else that escapes (another exception, or a
// std::logic_error thrown here when an invariant breaks, e.g. a plan the planner made fails its
// own checker) is a finding, as is a crash or a sanitizer report.

#include <span>
#include <string_view>

namespace fabplan::fuzz {

enum class Outcome { kAccepted, kRejected };

// LDraw text (.ldr or .mpd) through parse_ldraw, then as a scene and as a goal on the house
// scene's plate (make_scene_layout / make_goal_layout), and written back and read again.
Outcome run_ldraw_reader(std::string_view input);
// Plan file text through read_plan_text; an accepted plan is written and read back (the same
// document), checked (check_plan) and made into the viewer's model on the scene it names.
Outcome run_plan_reader(std::string_view input);
// Cell file text through parse_cell.
Outcome run_cell_reader(std::string_view input);
// Timeline JSON as `fabplan view --timeline` reads it: parsed, checked against a plan
// (check_timeline) and put in the viewer's model.
Outcome run_timeline_reader(std::string_view input);
// The `plan` job: the input as an LDraw goal (at most kMaxPipelineBytes, kMaxPipelineParts),
// planned with small limits, written, read back and checked.
Outcome run_plan_pipeline(std::string_view input);

// A model in an outside format (APEX-MR task or set-up, BrickGPT text; detect_model_format), parsed
// and converted to LDraw, which must read back.
Outcome run_model_formats(std::string_view input);

inline constexpr std::size_t kMaxPipelineBytes = 4096;
inline constexpr std::size_t kMaxPipelineParts = 30;

struct FuzzTarget {
  std::string_view name;  // the target's name: fuzz/<name>.cpp, fuzz/corpus/<name>/
  Outcome (*run)(std::string_view input);
};
// Every target, for the regression test.
[[nodiscard]] std::span<const FuzzTarget> fuzz_targets();

}  // namespace fabplan::fuzz
