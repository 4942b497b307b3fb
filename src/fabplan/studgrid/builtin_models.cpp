#include "fabplan/studgrid/builtin_models.hpp"

#include <array>

#include "fabplan/studgrid/embedded_data.hpp"

namespace fabplan::studgrid {
namespace {

const std::array<BuiltinModel, 4>& models() {
  static const std::array<BuiltinModel, 4> all = {{
      {"@house.ldr", embedded::example_house_ldr(), "@house-scene.ldr"},
      {"@house-scene.ldr", embedded::example_house_scene_ldr(), ""},
      {"@diamond.ldr", embedded::example_diamond_ldr(), "@diamond-scene.ldr"},
      {"@diamond-scene.ldr", embedded::example_diamond_scene_ldr(), ""},
  }};
  return all;
}

}  // namespace

const BuiltinModel* find_builtin_model(std::string_view name) {
  for (const BuiltinModel& m : models()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::string builtin_model_names() {
  std::string out;
  for (const BuiltinModel& m : models()) out += (out.empty() ? "" : ", ") + std::string(m.name);
  return out;
}

}  // namespace fabplan::studgrid
