#include "fabplan/search/anchor_forest.hpp"

#include <algorithm>

namespace fabplan::search {

void AnchorForest::reset(std::size_t parts) {
  neighbours_.resize(parts);
  for (auto& n : neighbours_) n.clear();
  children_.resize(parts);
  for (auto& c : children_) c.clear();
  fixpoints_.assign(parts, 0);
  parent_.assign(parts, kUnanchored);
  child_index_.assign(parts, 0);
  invalid_.assign(parts, 0);
  touched_flag_.assign(parts, 0);
  was_anchored_.assign(parts, 0);
  invalid_list_.clear();
  touched_.clear();
}

void AnchorForest::touch(PartIndex p) {
  if (touched_flag_[p]) return;
  touched_flag_[p] = 1;
  was_anchored_[p] = anchored(p) ? 1 : 0;
  touched_.push_back(p);
}

void AnchorForest::add_edge(PartIndex a, PartIndex b) {
  auto join = [&](PartIndex x, PartIndex y) {
    auto& list = neighbours_[x];
    const auto it = std::find_if(list.begin(), list.end(), [&](const Neighbour& n) { return n.part == y; });
    if (it != list.end()) return ++it->count, false;
    list.push_back(Neighbour{y, 1});
    return true;
  };
  const bool fresh = join(a, b);
  join(b, a);
  if (!fresh || anchored(a) == anchored(b)) return;
  // One side is anchored: the other side's component may become so.
  const PartIndex loose = anchored(a) ? b : a;
  if (!invalid_[loose]) {
    touch(loose);
    invalid_[loose] = 1;
    invalid_list_.push_back(loose);
  }
}

void AnchorForest::remove_edge(PartIndex a, PartIndex b) {
  auto part = [&](PartIndex x, PartIndex y) {
    auto& list = neighbours_[x];
    const auto it = std::find_if(list.begin(), list.end(), [&](const Neighbour& n) { return n.part == y; });
    if (it == list.end()) return false;
    if (--it->count > 0) return false;
    *it = list.back();
    list.pop_back();
    return true;
  };
  const bool gone = part(a, b);
  part(b, a);
  if (!gone) return;
  if (parent_[a] == b) invalidate_subtree(a);
  if (parent_[b] == a) invalidate_subtree(b);
}

void AnchorForest::add_fixpoint(PartIndex p) {
  if (++fixpoints_[p] > 1 || anchored(p) || invalid_[p]) return;
  touch(p);
  invalid_[p] = 1;
  invalid_list_.push_back(p);
}

void AnchorForest::remove_fixpoint(PartIndex p) {
  if (--fixpoints_[p] == 0 && parent_[p] == kRoot) invalidate_subtree(p);
}

void AnchorForest::invalidate_subtree(PartIndex root) {
  const std::size_t first = invalid_list_.size();
  touch(root);
  invalid_[root] = 1;
  invalid_list_.push_back(root);
  for (std::size_t q = first; q < invalid_list_.size(); ++q) {
    for (PartIndex c : children_[invalid_list_[q]]) {
      touch(c);
      invalid_[c] = 1;
      invalid_list_.push_back(c);
    }
  }
  // Off the tree: the root leaves its parent's children, the others go with it.
  if (const PartIndex up = parent_[root]; up >= 0) {
    auto& siblings = children_[up];
    const std::uint32_t at = child_index_[root];
    siblings[at] = siblings.back();
    child_index_[siblings[at]] = at;
    siblings.pop_back();
  }
  for (std::size_t q = first; q < invalid_list_.size(); ++q) {
    const PartIndex p = invalid_list_[q];
    children_[p].clear();
    parent_[p] = kUnanchored;
  }
}

void AnchorForest::attach(PartIndex p, PartIndex from) {
  touch(p);
  parent_[p] = from;
  if (from >= 0) {
    child_index_[p] = static_cast<std::uint32_t>(children_[from].size());
    children_[from].push_back(p);
  }
  invalid_[p] = 0;
  queue_.push_back(p);
}

void AnchorForest::spread(std::size_t first) {
  for (std::size_t q = first; q < queue_.size(); ++q) {
    const PartIndex from = queue_[q];
    for (const Neighbour& n : neighbours_[from]) {
      if (!anchored(n.part)) attach(n.part, from);
    }
  }
}

void AnchorForest::reattach() {
  queue_.clear();
  for (PartIndex p : invalid_list_) {
    if (!invalid_[p]) continue;  // reached already
    if (fixpoints_[p] > 0) {
      attach(p, kRoot);
      spread(queue_.size() - 1);
      continue;
    }
    for (const Neighbour& n : neighbours_[p]) {
      if (anchored(n.part)) {
        attach(p, n.part);
        spread(queue_.size() - 1);
        break;
      }
    }
  }
  for (PartIndex p : invalid_list_) invalid_[p] = 0;
  invalid_list_.clear();
}

}  // namespace fabplan::search
