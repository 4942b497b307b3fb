#include "fabplan/search/best_first_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

#include "fabplan/core/enum_names.hpp"
#include "fabplan/core/process_memory.hpp"
#include "fabplan/search/block_vector.hpp"
#include "fabplan/search/cost_model.hpp"
#include "fabplan/search/situation_index.hpp"
#include "fabplan/search/successor_generator.hpp"

namespace fabplan::search {
namespace {

using Clock = std::chrono::steady_clock;
using NodeIndex = std::uint32_t;
constexpr NodeIndex kRoot = 0xffffffffu;

constexpr std::uint32_t kNoSituation = 0xffffffffu;

// When to ask the system for the process's resident memory: every 64 expansions, and whenever
// the search's own count has grown by a 64th of the limit since it last asked, so the limit is
// not overrun by more than that between two questions.
class ResidentCheck {
 public:
  explicit ResidentCheck(std::size_t limit)
      : active_(limit != std::numeric_limits<std::size_t>::max()), step_(limit / 64) {}
  bool due(std::size_t counted) {
    if (!active_) return false;
    if (++calls_ % 64 != 0 && counted < last_counted_ + step_) return false;
    last_counted_ = counted;
    return true;
  }

 private:
  bool active_;
  std::size_t step_;
  std::size_t calls_ = 0;
  std::size_t last_counted_ = 0;
};

// What the search keeps of every situation it has met. The situation itself is
// held only while the node is open, in the pool of open situations; a closed
// node is told apart by its two hashes (a 128-bit fingerprint) alone, so its
// memory goes to new situations.
struct Node {
  std::uint64_t hash = 0;
  std::uint64_t check_hash = 0;
  double g = 0;
  ProcessAction action;
  NodeIndex parent = kRoot;
  std::uint32_t situation = kNoSituation;  // in the pool while open; kNoSituation once closed
  int h = 0;
  ManipulatorSet manipulators;
  [[nodiscard]] bool closed() const { return situation == kNoSituation; }
};

// The bytes of a situation's ids, and of the storage it holds for them.
std::size_t ids_bytes(const Situation& s) { return s.size() * sizeof(AttributeId); }
std::size_t storage_bytes(const Situation& s) { return s.capacity() * sizeof(AttributeId); }

// Situations of open nodes, in slots that never move and are used again once
// their node is closed. A slot used again gives its storage back in `s`, for
// the next successor: situations go round without an allocation each.
class OpenSituations {
 public:
  std::uint32_t add(Situation& s) {
    if (free_.empty()) {
      slots_.push_back(std::move(s));
      return static_cast<std::uint32_t>(slots_.size() - 1);
    }
    const std::uint32_t slot = free_.back();
    free_.pop_back();
    kept_bytes_ -= storage_bytes(slots_[slot]);
    std::swap(slots_[slot], s);
    return slot;
  }
  // Empties the slot, keeping its storage, for a later add.
  void release(std::uint32_t slot) {
    slots_[slot].clear();
    kept_bytes_ += storage_bytes(slots_[slot]);
    free_.push_back(slot);
  }
  Situation& operator[](std::uint32_t slot) { return slots_[slot]; }
  // The slots, and the storage that free slots keep.
  [[nodiscard]] std::size_t memory_bytes() const {
    return slots_.size() * (sizeof(Situation) + sizeof(std::uint32_t)) + kept_bytes_;
  }

 private:
  BlockVector<Situation> slots_;
  std::vector<std::uint32_t> free_;
  std::size_t kept_bytes_ = 0;
};

struct OpenEntry {
  double f;
  int h;
  std::uint64_t seq;  // later entries first among equals: a depth-first tie-break
  NodeIndex node;
};

struct OpenOrder {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.h != b.h) return a.h > b.h;
    return a.seq < b.seq;
  }
};

// The open list, which says what its storage holds: it grows by doubling.
class OpenList : public std::priority_queue<OpenEntry, std::vector<OpenEntry>, OpenOrder> {
 public:
  [[nodiscard]] std::size_t capacity_bytes() const { return c.capacity() * sizeof(OpenEntry); }
};

// The steps from the root to node `last`, each with the situation it starts
// from. A closed node keeps its fingerprint but not its situation (that memory
// goes to new ones), so the path's situations are derived once more from the
// initial one, each checked against the fingerprint its node kept, and the
// last against the goal situation itself.
std::vector<PlanStep> path_to(NodeIndex last, const Situation& goal, const BlockVector<Node>& nodes,
                              const Situation& initial, SuccessorGenerator& generator) {
  std::vector<NodeIndex> path;
  for (NodeIndex n = last; nodes[n].parent != kRoot; n = nodes[n].parent) path.push_back(n);
  std::reverse(path.begin(), path.end());
  // Each step is followed once here, to check it reaches the node the search reached; the
  // situations are not kept (for_each_step derives them again for whoever reads the plan).
  std::vector<PlanStep> steps;
  steps.reserve(path.size());
  Situation situation(initial);
  Situation next;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Node& node = nodes[path[k]];
    const bool followed = generator.follow(situation, node.action, node.manipulators, next);
    const bool arrived = k + 1 == path.size()
                             ? followed && next == goal
                             : followed && next.hash() == node.hash && next.check_hash() == node.check_hash;
    if (!arrived) {
      throw std::logic_error("search: step " + std::to_string(k + 1) +
                             " of the plan does not lead to the situation the search reached");
    }
    steps.push_back(PlanStep{node.action, node.manipulators});
    std::swap(situation, next);
  }
  return steps;
}

}  // namespace

constexpr std::array kSearchStatusNames{"solved", "no_plan", "limit_reached"};
static_assert(names_cover(kSearchStatusNames, SearchStatus::kLimitReached));

const char* to_string(SearchStatus status) { return enum_name(status, kSearchStatusNames); }

SearchResult best_first_search(PlanningProblem& problem, const SearchConfig& config, const SearchLimits& limits) {
  const auto start = Clock::now();
  SearchResult result;
  SearchStatistics& stats = result.stats;
  const PaperCost cost(problem, config.bottom_up);
  SuccessorGenerator generator(problem, config.deadlock_prediction);
  const double w = config.heuristic_weight;

  BlockVector<Node> nodes;  // nodes never move: growing copies none of them
  OpenSituations situations;
  // Situations are stored once, in the pool; the index finds their nodes by hash.
  SituationIndex index;
  OpenList open;
  std::uint64_t seq = 0;
  std::size_t ids_memory = 0;  // ids now held: expanded situations give theirs back
  std::size_t peak_memory = 0;
  // Nodes, the open list, the index, the pool of open situations and the ids they hold.
  auto memory = [&] {
    return nodes.size() * sizeof(Node) + open.size() * sizeof(OpenEntry) + index.memory_bytes() +
           situations.memory_bytes() + ids_memory;
  };

  // A situation into the pool, for an open node: its slot.
  auto hold = [&](Situation& situation) {
    ids_memory += ids_bytes(situation);
    return situations.add(situation);
  };
  // A node at the end for a situation met for the first time.
  auto add_node = [&](Situation& situation, NodeIndex parent, const ProcessAction& action,
                      const ManipulatorSet& manipulators, double g, int h) {
    Node node;
    node.hash = situation.hash();
    node.check_hash = situation.check_hash();
    node.g = g;
    node.action = action;
    node.parent = parent;
    node.h = h;
    node.manipulators = manipulators;
    node.situation = hold(situation);
    nodes.push_back(Node(node));
  };

  const int root_h = cost(problem.initial);
  stats.initial_estimate = root_h;
  stats.best_estimate = root_h;
  Situation root(problem.initial);
  add_node(root, kRoot, ProcessAction{}, ManipulatorSet{}, 0, root_h);
  index.insert(nodes[0].hash, 0, [](NodeIndex) { return false; });
  open.push(OpenEntry{w * root_h, root_h, seq++, 0});

  std::vector<Successor> successors;
  ResidentCheck resident_check(limits.max_process_bytes);
  auto finish = [&](SearchStatus status, StopReason stop) {
    result.status = status;
    result.stop = stop;
    stats.peak_memory_bytes = std::max(peak_memory, memory());
    stats.search_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    return result;
  };

  while (!open.empty()) {
    const OpenEntry top = open.top();
    open.pop();
    Node& current = nodes[top.node];
    if (current.closed() || top.f != current.g + w * current.h) continue;  // stale entry

    // The estimate is 0 at every goal situation (all goal attributes hold, anchored as in the
    // goal, nothing to remove): only then is the whole id list worth comparing.
    if (current.h == 0 && is_goal(situations[current.situation], problem.goal, *problem.attributes)) {
      result.plan_cost = current.g;
      result.steps = path_to(top.node, situations[current.situation], nodes, problem.initial, generator);
      return finish(SearchStatus::kSolved, StopReason::kNone);
    }
    if (stats.expanded >= limits.max_states) return finish(SearchStatus::kLimitReached, StopReason::kMaxStates);
    if ((stats.expanded & 31) == 0 && std::isfinite(limits.time_limit_s) &&
        std::chrono::duration<double>(Clock::now() - start).count() > limits.time_limit_s) {
      return finish(SearchStatus::kLimitReached, StopReason::kTimeLimit);
    }

    ++stats.expanded;
    const NodeIndex parent_index = top.node;
    const double parent_g = current.g;
    const int parent_h = current.h;
    stats.pruned += generator.expand(situations[current.situation], successors);
    ids_memory -= ids_bytes(situations[current.situation]);
    situations.release(current.situation);
    current.situation = kNoSituation;

    for (Successor& s : successors) {
      ++stats.generated;
      const Situation& situation = s.situation;
      const auto candidate = static_cast<NodeIndex>(nodes.size());
      const auto [found, inserted] = index.insert(situation.hash(), candidate, [&](NodeIndex n) {
        const Node& known = nodes[n];
        if (known.closed()) return known.hash == situation.hash() && known.check_hash == situation.check_hash();
        return situations[known.situation] == situation;
      });
      // A situation met before has its estimate already: it depends on the situation alone.
      const int h = inserted ? cost(situation) : nodes[found].h;
      const double weight = config.paper_edge_weights ? std::max(1, parent_h - h) : 1.0;
      const double g = parent_g + weight;
      if (!inserted) {
        Node& known = nodes[found];
        if (g < known.g) {
          known.g = g;
          known.parent = parent_index;
          known.action = s.action;
          known.manipulators = s.manipulators;
          if (known.closed()) {  // to be expanded again: it needs its ids back
            known.situation = hold(s.situation);
            ++stats.reopened;
          }
          open.push(OpenEntry{g + w * known.h, known.h, seq++, found});
        } else {
          ++stats.duplicates;
        }
        continue;
      }
      add_node(s.situation, parent_index, s.action, s.manipulators, g, h);
      stats.best_estimate = std::min(stats.best_estimate, h);
      open.push(OpenEntry{g + w * h, h, seq++, candidate});
    }
    peak_memory = std::max(peak_memory, memory());
    if (peak_memory > limits.max_memory_bytes) return finish(SearchStatus::kLimitReached, StopReason::kMemoryLimit);
    // The tables grow by doubling: the next growth of the index (old and new table at once) and
    // of the open list must fit too, or the system's limit would stop the program mid-growth.
    const std::size_t next_growth = 2 * index.memory_bytes() + 2 * open.capacity_bytes();
    if (resident_check.due(memory()) && memory_in_use_bytes() + next_growth > limits.max_process_bytes) {
      return finish(SearchStatus::kLimitReached, StopReason::kMemoryLimit);
    }
  }
  return finish(SearchStatus::kNoPlan, StopReason::kNone);
}

void for_each_step(PlanningProblem& problem, const std::vector<PlanStep>& steps,
                   const std::function<void(const PlanStep& step, const Situation& before)>& visit) {
  SuccessorGenerator generator(problem, false);
  Situation situation(problem.initial);
  Situation next;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    visit(steps[k], situation);
    if (!generator.follow(situation, steps[k].action, steps[k].manipulators, next)) {
      throw std::logic_error("search: step " + std::to_string(k + 1) + " of the plan does not apply");
    }
    std::swap(situation, next);
  }
}

}  // namespace fabplan::search
