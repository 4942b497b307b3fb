#include "search/best_first_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <queue>

#include "search/block_vector.hpp"
#include "search/cost_model.hpp"
#include "search/situation_index.hpp"
#include "search/successor_generator.hpp"

namespace fabplan::search {
namespace {

using Clock = std::chrono::steady_clock;
using NodeIndex = std::uint32_t;
constexpr NodeIndex kRoot = 0xffffffffu;

struct Node {
  // Its ids are dropped once the node is expanded (closed): a closed node is told apart by
  // its two hashes alone, and the memory of expanded situations goes to new ones.
  Situation situation;
  std::uint64_t check_hash = 0;  // the situation's, kept when its ids go
  NodeIndex parent = kRoot;
  ProcessAction action;
  ManipulatorSet manipulators;
  double g = 0;
  int h = 0;
  bool closed = false;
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

std::size_t ids_bytes(const Node& n) { return n.situation.size() * sizeof(AttributeId); }
std::size_t node_bytes(const Node& n) {
  // Node itself, its situation's ids, and its entry in the open list.
  return sizeof(Node) + ids_bytes(n) + sizeof(OpenEntry);
}

}  // namespace

const char* to_string(SearchStatus status) {
  switch (status) {
    case SearchStatus::kSolved:
      return "solved";
    case SearchStatus::kNoPlan:
      return "no_plan";
    case SearchStatus::kLimitReached:
      return "limit_reached";
  }
  return "?";
}

SearchResult best_first_search(PlanningProblem& problem, const SearchConfig& config, const SearchLimits& limits) {
  const auto start = Clock::now();
  SearchResult result;
  SearchStatistics& stats = result.stats;
  const PaperCost cost(problem, config.bottom_up);
  SuccessorGenerator generator(problem, config.deadlock_prediction);
  const double w = config.heuristic_weight;

  BlockVector<Node> nodes;  // nodes never move: growing copies none of them
  // Situations are stored once, in the node vector; the index finds them by hash.
  SituationIndex index;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, OpenOrder> open;
  std::uint64_t seq = 0;
  std::size_t memory = 0;  // now held: expanded situations give their ids back
  std::size_t peak_memory = 0;

  Node root;
  root.situation = problem.initial;
  root.h = cost(root.situation);
  stats.initial_estimate = root.h;
  stats.best_estimate = root.h;
  memory += node_bytes(root);
  nodes.push_back(std::move(root));
  index.insert(nodes[0].situation.hash(), 0, [](NodeIndex) { return false; });
  open.push(OpenEntry{w * nodes[0].h, nodes[0].h, seq++, 0});

  std::vector<Successor> successors;
  auto finish = [&](SearchStatus status, StopReason stop) {
    result.status = status;
    result.stop = stop;
    stats.peak_memory_bytes = std::max(peak_memory, memory + index.memory_bytes());
    stats.search_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    return result;
  };

  while (!open.empty()) {
    const OpenEntry top = open.top();
    open.pop();
    Node& current = nodes[top.node];
    if (current.closed || top.f != current.g + w * current.h) continue;  // stale entry

    // The estimate is 0 at every goal situation (all goal attributes hold, anchored as in the
    // goal, nothing to remove): only then is the whole id list worth comparing.
    if (current.h == 0 && is_goal(current.situation, problem.goal, *problem.attributes)) {
      result.plan_cost = current.g;
      for (NodeIndex n = top.node; nodes[n].parent != kRoot; n = nodes[n].parent) {
        result.steps.push_back(PlanStep{nodes[n].action, nodes[n].manipulators});
      }
      std::reverse(result.steps.begin(), result.steps.end());
      return finish(SearchStatus::kSolved, StopReason::kNone);
    }
    if (stats.expanded >= limits.max_states) return finish(SearchStatus::kLimitReached, StopReason::kMaxStates);
    if ((stats.expanded & 31) == 0 && std::isfinite(limits.time_limit_s) &&
        std::chrono::duration<double>(Clock::now() - start).count() > limits.time_limit_s) {
      return finish(SearchStatus::kLimitReached, StopReason::kTimeLimit);
    }

    current.closed = true;
    ++stats.expanded;
    const NodeIndex parent_index = top.node;
    const double parent_g = current.g;
    const int parent_h = current.h;
    stats.pruned += generator.expand(current.situation, successors);
    memory -= ids_bytes(current);
    current.check_hash = current.situation.check_hash();
    current.situation = Situation{};

    for (Successor& s : successors) {
      ++stats.generated;
      const int h = cost(s.situation);
      const double weight = config.paper_edge_weights ? std::max(1, parent_h - h) : 1.0;
      const double g = parent_g + weight;
      // Look the situation up without copying it: a candidate node at the end.
      nodes.push_back(Node{std::move(s.situation), 0, parent_index, s.action, s.manipulators, g, h, false});
      const auto candidate = static_cast<NodeIndex>(nodes.size() - 1);
      Situation& situation = nodes.back().situation;
      const auto [found, inserted] = index.insert(situation.hash(), candidate, [&](NodeIndex n) {
        return nodes[n].closed ? nodes[n].check_hash == situation.check_hash() : nodes[n].situation == situation;
      });
      if (!inserted) {
        Node& known = nodes[found];
        if (g < known.g) {
          known.g = g;
          known.parent = parent_index;
          known.action = s.action;
          known.manipulators = s.manipulators;
          if (known.closed) {  // to be expanded again: it needs its ids back
            known.closed = false;
            known.situation = std::move(situation);
            memory += ids_bytes(known);
            ++stats.reopened;
          }
          open.push(OpenEntry{g + w * known.h, known.h, seq++, found});
        } else {
          ++stats.duplicates;
        }
        nodes.pop_back();
        continue;
      }
      memory += node_bytes(nodes.back());
      stats.best_estimate = std::min(stats.best_estimate, h);
      open.push(OpenEntry{g + w * h, h, seq++, candidate});
    }
    peak_memory = std::max(peak_memory, memory + index.memory_bytes());
    if (peak_memory > limits.max_memory_bytes) return finish(SearchStatus::kLimitReached, StopReason::kMemoryLimit);
  }
  return finish(SearchStatus::kNoPlan, StopReason::kNone);
}

}  // namespace fabplan::search
