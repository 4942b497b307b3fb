// fabplan modules: what is registered, with options, and the search configurations.

#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "fabplan/api/inputs.hpp"
#include "fabplan/core/registry.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/studgrid/register_domain.hpp"
#include "fabplan/studgrid/stud_grid_family.hpp"

namespace fabplan::app {

Command add_modules_command(CLI::App& app) {
  app.add_subcommand("modules", "list the registered domains, their modules and the search configurations");
  return [] {
    Registry registry;
    studgrid::register_stud_grid(registry);
    for (const DomainInfo& d : registry.domains()) {
      std::cout << "domain " << d.name << ": " << d.description << "\n";
      for (const ModuleInfo& m : d.modules) {
        std::cout << "  " << to_string(m.role) << " " << m.name << ": " << m.description << "\n";
        for (const ModuleOption& o : m.options) {
          std::cout << "      " << o.name << (o.values.empty() ? "" : " " + o.values) << ": " << o.meaning << "\n";
        }
      }
    }
    std::cout << "part families:\n";
    for (const studgrid::StudGridFamily* f : studgrid::stud_grid_families()) {
      std::cout << "  " << f->name << ": " << f->display_name << ", stud pitch " << f->pitch_ldu << " LDU, levels of "
                << f->level_ldu << " LDU (a brick is " << f->brick_levels() << ")\n";
    }
    std::cout << "search configurations:\n";
    for (const search::SearchConfig& c : search::standard_configs()) {
      std::cout << "  " << c.name << ": " << c.description << "\n";
    }
    return kExitSolved;
  };
}

}  // namespace fabplan::app
