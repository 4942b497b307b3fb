#pragma once
// Which parts are tied to a fixpoint through a changing set of attributes
// (undirected edges between two parts, and fixpoint marks on one part), kept
// up to date edge by edge: a spanning forest rooted at the fixed parts, where
// removing an edge invalidates only the subtree below it. The paper's
// bottom-up cost asks this for every situation the search generates;
// neighbouring situations differ in a few attributes, so a change costs about
// as much as the parts it moves.

#include <cstdint>
#include <vector>

#include "fabplan/core/attribute.hpp"

namespace fabplan::search {

class AnchorForest {
 public:
  void reset(std::size_t parts);

  // Edges and marks are counted: the same pair may be joined by several attributes.
  void add_edge(PartIndex a, PartIndex b);
  void remove_edge(PartIndex a, PartIndex b);
  void add_fixpoint(PartIndex p);
  void remove_fixpoint(PartIndex p);

  // Re-attaches what the changes since the last settle cut off and reports
  // every part whose anchoring changed, with its new value.
  template <typename OnChange>
  void settle(OnChange on_change) {
    reattach();
    for (PartIndex p : touched_) {
      const bool now = anchored(p);
      if (now != static_cast<bool>(was_anchored_[p])) on_change(p, now);
      touched_flag_[p] = 0;
    }
    touched_.clear();
  }

  [[nodiscard]] bool anchored(PartIndex p) const { return parent_[p] != kUnanchored; }

 private:
  static constexpr PartIndex kUnanchored = -1;
  static constexpr PartIndex kRoot = -2;

  struct Neighbour {
    PartIndex part;
    int count;
  };
  void touch(PartIndex p);
  void invalidate_subtree(PartIndex root);
  void attach(PartIndex p, PartIndex from);
  void spread(std::size_t first);
  void reattach();

  std::vector<std::vector<Neighbour>> neighbours_;
  std::vector<int> fixpoints_;  // marks per part
  std::vector<PartIndex> parent_;
  std::vector<std::vector<PartIndex>> children_;
  std::vector<std::uint32_t> child_index_;  // p's place in its parent's children_
  std::vector<char> invalid_;
  std::vector<PartIndex> invalid_list_;
  std::vector<PartIndex> touched_;
  std::vector<char> touched_flag_;
  std::vector<char> was_anchored_;
  std::vector<PartIndex> queue_;
};

}  // namespace fabplan::search
