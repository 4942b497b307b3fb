#pragma once
// What is registered: domains and the modules they contribute, described as
// data so the CLI (`fabplan modules`), help texts and benchmarks read one
// source. A domain registers itself with an explicit call (register_stud_grid),
// since static self-registration is dropped by the linker from static libraries.

#include <string>
#include <vector>

namespace fabplan {

enum class ModuleRole { kAnalyzer, kSkill, kManipulator, kFilter, kWorldModel };
[[nodiscard]] const char* to_string(ModuleRole role);

struct ModuleOption {
  std::string name;    // "--grasp"
  std::string values;  // "single"
  std::string meaning;
};

struct ModuleInfo {
  ModuleRole role = ModuleRole::kSkill;
  std::string name;
  std::string description;
  std::vector<ModuleOption> options;
};

struct DomainInfo {
  std::string name;
  std::string description;
  std::vector<ModuleInfo> modules;
};

class Registry {
 public:
  // Throws std::invalid_argument when a domain of that name is already registered.
  void add(DomainInfo domain);
  [[nodiscard]] const DomainInfo* find(const std::string& name) const;
  [[nodiscard]] const std::vector<DomainInfo>& domains() const { return domains_; }

 private:
  std::vector<DomainInfo> domains_;
};

}  // namespace fabplan
