#include "core/registry.hpp"

#include <stdexcept>

namespace fabplan {

const char* to_string(ModuleRole role) {
  switch (role) {
    case ModuleRole::kAnalyzer:
      return "analyzer";
    case ModuleRole::kSkill:
      return "skill";
    case ModuleRole::kManipulator:
      return "manipulator";
    case ModuleRole::kFilter:
      return "filter";
    case ModuleRole::kWorldModel:
      return "world model";
  }
  return "?";
}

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
