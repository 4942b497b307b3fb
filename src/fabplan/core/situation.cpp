#include "fabplan/core/situation.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fabplan {

Situation::Situation(std::vector<AttributeId> ids, const AttributeTable& table) : ids_(std::move(ids)) {
  std::sort(ids_.begin(), ids_.end());
  ids_.erase(std::unique(ids_.begin(), ids_.end()), ids_.end());
  for (AttributeId id : ids_) {
    hash_ ^= table.hash(id);
    check_ ^= table.check_hash(id);
    add_occupied(id, table);
  }
}

void Situation::add_occupied(AttributeId id, const AttributeTable& table) {
  const std::int16_t m = table.traits(id).occupies;
  if (m < 0 || m >= 64) return;
  occupied_ |= std::uint64_t{1} << m;
  if (m < kCounted) ++occupants_[static_cast<std::size_t>(m)];
}

bool Situation::remove_occupied(AttributeId id, const AttributeTable& table) {
  const std::int16_t m = table.traits(id).occupies;
  if (m < 0 || m >= 64) return true;
  if (m >= kCounted) return false;
  if (--occupants_[static_cast<std::size_t>(m)] == 0) occupied_ &= ~(std::uint64_t{1} << m);
  return true;
}

bool Situation::contains(AttributeId id) const { return std::binary_search(ids_.begin(), ids_.end(), id); }

Situation Situation::changed(std::span<const AttributeId> removed, std::span<const AttributeId> added,
                             const AttributeTable& table) const {
  Situation out;
  change_into(removed, added, table, out);
  return out;
}

void Situation::clear() {
  ids_.clear();
  hash_ = 0;
  check_ = 0;
  occupied_ = 0;
  occupants_ = {};
}

void Situation::change_into(std::span<const AttributeId> removed, std::span<const AttributeId> added,
                            const AttributeTable& table, Situation& out) const {
  // Deltas are a handful of ids: sort copies of them and merge in one pass.
  thread_local std::vector<AttributeId> rem;
  thread_local std::vector<AttributeId> add;
  rem.assign(removed.begin(), removed.end());
  add.assign(added.begin(), added.end());
  std::sort(rem.begin(), rem.end());
  std::sort(add.begin(), add.end());
  add.erase(std::unique(add.begin(), add.end()), add.end());

  // Copy the runs between the changed ids in blocks: a child differs from
  // its parent in a handful of ids out of hundreds.
  out.ids_.clear();
  out.ids_.reserve(ids_.size() + add.size());
  out.hash_ = hash_;
  out.check_ = check_;
  out.occupied_ = occupied_;
  out.occupants_ = occupants_;
  bool recount = false;  // an attribute that occupied an uncounted manipulator went
  auto from = ids_.begin();
  auto r = rem.begin();
  auto a = add.begin();
  while (r != rem.end() || a != add.end()) {
    const AttributeId next = a == add.end() ? *r : r == rem.end() ? *a : std::min(*r, *a);
    const auto at = std::lower_bound(from, ids_.end(), next);
    out.ids_.insert(out.ids_.end(), from, at);
    from = at;
    const bool present = at != ids_.end() && *at == next;
    const bool removing = r != rem.end() && *r == next;
    const bool adding = a != add.end() && *a == next;
    if (removing) ++r;
    if (adding) ++a;
    if (present && removing && !adding) {
      out.hash_ ^= table.hash(next);  // dropped
      out.check_ ^= table.check_hash(next);
      if (!out.remove_occupied(next, table)) recount = true;
      ++from;
    } else if (!present && adding) {
      out.ids_.push_back(next);
      out.hash_ ^= table.hash(next);
      out.check_ ^= table.check_hash(next);
      out.add_occupied(next, table);
    }
  }
  out.ids_.insert(out.ids_.end(), from, ids_.end());
  if (recount) {  // another attribute may still occupy the same manipulator: count again
    out.occupied_ = 0;
    out.occupants_ = {};
    for (AttributeId id : out.ids_) out.add_occupied(id, table);
  }
}

bool id_difference(std::span<const AttributeId> from, std::span<const AttributeId> to, std::size_t limit,
                   std::vector<AttributeId>& removed, std::vector<AttributeId>& added) {
  removed.clear();
  added.clear();
  const AttributeId* f = from.data();
  const AttributeId* const f_end = f + from.size();
  const AttributeId* t = to.data();
  const AttributeId* const t_end = t + to.size();
  // One merge pass. Neighbours differ in a handful of ids, so the equal runs
  // are skipped four ids per compare (the house's situations hold about 28).
  const auto step = [&] {
    if (*f < *t) {
      removed.push_back(*f++);
    } else {
      added.push_back(*t++);
    }
    return removed.size() + added.size() <= limit;
  };
#if defined(__SSE2__)
  while (f_end - f >= 4 && t_end - t >= 4) {
    // Large situations (hundreds of bricks) share long runs: skip them in blocks of 64 ids.
    constexpr std::ptrdiff_t kBlock = 64;
    while (f_end - f >= kBlock && t_end - t >= kBlock && std::memcmp(f, t, kBlock * sizeof(AttributeId)) == 0) {
      f += kBlock;
      t += kBlock;
    }
    // Then four ids per compare up to the next difference.
    bool differs = false;
    while (!differs && f_end - f >= 4 && t_end - t >= 4) {
      const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(f));
      const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t));
      const auto equal = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi32(a, b)));
      const int same = equal == 0xffffu ? 4 : std::countr_one(equal) / 4;  // ids equal before the first that differs
      f += same;
      t += same;
      differs = same < 4;
    }
    if (!differs) break;
    if (!step()) return false;
  }
#endif
  while (f != f_end && t != t_end) {
    if (*f == *t) {
      ++f;
      ++t;
    } else if (!step()) {
      return false;
    }
  }
  if (f != f_end) removed.insert(removed.end(), f, f_end);
  if (t != t_end) added.insert(added.end(), t, t_end);
  return removed.size() + added.size() <= limit;
}

void copy_ids(std::span<const AttributeId> from, std::vector<AttributeId>& to) {
  if (from.size() > to.capacity()) to.reserve(2 * from.size());
  to.assign(from.begin(), from.end());
}

}  // namespace fabplan
