#include "fabplan/core/registry.hpp"

#include <stdexcept>

#include "fabplan/core/enum_names.hpp"

namespace fabplan {

constexpr std::array kModuleRoleNames{"analyzer", "skill", "manipulator", "filter", "world model"};
static_assert(names_cover(kModuleRoleNames, ModuleRole::kWorldModel));

const char* to_string(ModuleRole role) { return enum_name(role, kModuleRoleNames); }

void Registry::add(DomainInfo domain) {
  if (find(domain.name)) throw std::invalid_argument("domain " + domain.name + " is registered twice");
  domains_.push_back(std::move(domain));
}

const DomainInfo* Registry::find(const std::string& name) const {
  for (const DomainInfo& d : domains_) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

}  // namespace fabplan
