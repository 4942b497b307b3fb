#pragma once
// The case-study models compiled into the program, named @house.ldr,
// @house-scene.ldr, @diamond.ldr and @diamond-scene.ldr (copies of examples/duplo).

#include <optional>
#include <string>
#include <string_view>

namespace fabplan::studgrid {

struct BuiltinModel {
  std::string_view name;   // "@house.ldr"
  std::string_view text;   // LDraw
  std::string_view scene;  // "@house-scene.ldr", or empty for a scene itself
};

// nullptr when there is no such built-in model.
[[nodiscard]] const BuiltinModel* find_builtin_model(std::string_view name);
// "@house.ldr, @house-scene.ldr, ..." for messages.
[[nodiscard]] std::string builtin_model_names();

}  // namespace fabplan::studgrid
