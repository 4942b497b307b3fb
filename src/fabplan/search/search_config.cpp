#include "fabplan/search/search_config.hpp"

#include "fabplan/core/enum_names.hpp"
#include "fabplan/search/limits.hpp"
#include "fabplan/search/statistics.hpp"

#include <cstdio>

namespace fabplan::search {

const std::vector<SearchConfig>& standard_configs() {
  static const std::vector<SearchConfig> configs = {
      {"fast", "weighted A* (w = 5) on the paper's bottom-up cost, with deadlock prediction and skill hints", true,
       true, 5.0, true, true},
      {"paper",
       "the paper's A*: bottom-up cost estimate, edge weight = drop in cost (at least 1), "
       "early deadlock prediction",
       true, true, 1.0, true, false},
  };
  return configs;
}

const SearchConfig* find_config(const std::string& name) {
  for (const SearchConfig& c : standard_configs()) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

constexpr std::array kStopReasonNames{"none", "max-states", "time-limit", "max-memory"};
static_assert(names_cover(kStopReasonNames, StopReason::kMemoryLimit));

const char* to_string(StopReason reason) { return enum_name(reason, kStopReasonNames); }

std::string to_text(const SearchStatistics& stats) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer,
                "Expanded %llu situation(s), generated %llu, pruned %llu, duplicates %llu. Search time %.3f ms.",
                static_cast<unsigned long long>(stats.expanded), static_cast<unsigned long long>(stats.generated),
                static_cast<unsigned long long>(stats.pruned), static_cast<unsigned long long>(stats.duplicates),
                stats.search_ms);
  return buffer;
}

}  // namespace fabplan::search
