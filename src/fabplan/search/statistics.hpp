#pragma once
// What a search did, in fixed fields (printed as text and written as JSON with
// the same names).

#include <cstddef>
#include <cstdint>
#include <string>

namespace fabplan::search {

struct SearchStatistics {
  std::uint64_t expanded = 0;    // situations whose successors were generated
  std::uint64_t generated = 0;   // successor situations produced (before duplicate detection)
  std::uint64_t pruned = 0;      // successors rejected by filters (deadlock prediction)
  std::uint64_t duplicates = 0;  // successors already known with an equal or better cost
  std::uint64_t reopened = 0;    // known situations reached again more cheaply
  std::size_t peak_memory_bytes = 0;
  int initial_estimate = 0;  // cost estimate of the initial situation
  int best_estimate = 0;     // lowest cost estimate reached
  double search_ms = 0;
};

// "Expanded 53 situation(s), generated 410, pruned 12, duplicates 0. Search time 0.410 ms."
[[nodiscard]] std::string to_text(const SearchStatistics& stats);

}  // namespace fabplan::search
