#pragma once
// Named search configurations: the paper's A* exactly, and our faster ones.

#include <string>
#include <vector>

namespace fabplan::search {

struct SearchConfig {
  std::string name;
  std::string description;
  bool bottom_up = true;            // the paper's bottom-up preference in the cost estimate
  bool deadlock_prediction = true;  // let the filters prune situations
  double heuristic_weight = 1.0;    // f = g + w h; 1 is the paper's A*
  bool paper_edge_weights = true;   // edge weight = drop in cost, at least 1 (else 1 per action)
  bool domain_hints = false;        // let skills skip actions that lead nowhere (e.g. a pick whose
                                    // part cannot be placed anywhere by the only gripper)
};

// "fast" (the default) and "paper".
[[nodiscard]] const std::vector<SearchConfig>& standard_configs();
// nullptr when unknown.
[[nodiscard]] const SearchConfig* find_config(const std::string& name);

}  // namespace fabplan::search
