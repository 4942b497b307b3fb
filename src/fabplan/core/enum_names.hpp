#pragma once
// The names of an enum's values, from a table in the order they are declared: one line per enum
// instead of a switch per enum. For enums whose values are 0, 1, 2, ... (no initialisers); the
// table's size is checked against the enum's last value where the table is written:
//   constexpr std::array kRoleNames{"analyzer", "skill"};
//   static_assert(names_cover(kRoleNames, ModuleRole::kSkill));

#include <array>
#include <cstddef>

namespace fabplan {

// Whether `names` has exactly one name per value up to `last`, the enum's last value.
template <typename Enum, std::size_t N>
constexpr bool names_cover(const std::array<const char*, N>& /*names*/, Enum last) {
  return static_cast<std::size_t>(last) + 1 == N;
}

template <typename Enum, std::size_t N>
constexpr const char* enum_name(Enum value, const std::array<const char*, N>& names) {
  const auto k = static_cast<std::size_t>(value);
  return k < N ? names[k] : "?";
}

}  // namespace fabplan
