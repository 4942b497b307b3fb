#include "core/situation.hpp"

#include <algorithm>

namespace fabplan {

Situation::Situation(std::vector<AttributeId> ids, const AttributeTable& table) : ids_(std::move(ids)) {
  std::sort(ids_.begin(), ids_.end());
  ids_.erase(std::unique(ids_.begin(), ids_.end()), ids_.end());
  for (AttributeId id : ids_) hash_ ^= table.hash(id);
}

bool Situation::contains(AttributeId id) const { return std::binary_search(ids_.begin(), ids_.end(), id); }

Situation Situation::changed(std::span<const AttributeId> removed, std::span<const AttributeId> added,
                             const AttributeTable& table) const {
  // Deltas are a handful of ids: sort copies of them and merge in one pass.
  thread_local std::vector<AttributeId> rem;
  thread_local std::vector<AttributeId> add;
  rem.assign(removed.begin(), removed.end());
  add.assign(added.begin(), added.end());
  std::sort(rem.begin(), rem.end());
  std::sort(add.begin(), add.end());
  add.erase(std::unique(add.begin(), add.end()), add.end());

  Situation out;
  out.ids_.reserve(ids_.size() + add.size());
  out.hash_ = hash_;
  auto r = rem.begin();
  auto a = add.begin();
  for (AttributeId id : ids_) {
    while (a != add.end() && *a < id) {
      out.ids_.push_back(*a);
      out.hash_ ^= table.hash(*a);
      ++a;
    }
    while (r != rem.end() && *r < id) ++r;
    const bool drop = r != rem.end() && *r == id;
    const bool readd = a != add.end() && *a == id;
    if (readd) ++a;
    if (drop && !readd) {
      out.hash_ ^= table.hash(id);
      continue;
    }
    out.ids_.push_back(id);
  }
  for (; a != add.end(); ++a) {
    out.ids_.push_back(*a);
    out.hash_ ^= table.hash(*a);
  }
  return out;
}

}  // namespace fabplan
