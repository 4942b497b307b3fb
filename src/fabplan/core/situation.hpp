#pragma once
// A situation: the set of established attributes. Stored as a sorted vector of
// attribute ids with two 64-bit Zobrist hashes kept up to date on every change.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "fabplan/core/attribute.hpp"

namespace fabplan {

class Situation {
 public:
  Situation() = default;
  // From any list of ids (duplicates are merged).
  Situation(std::vector<AttributeId> ids, const AttributeTable& table);

  [[nodiscard]] bool contains(AttributeId id) const;
  [[nodiscard]] std::span<const AttributeId> ids() const { return ids_; }
  [[nodiscard]] std::size_t size() const { return ids_.size(); }
  [[nodiscard]] std::uint64_t hash() const { return hash_; }
  // The XOR of the attributes' second Zobrist values: with hash(), a 128-bit fingerprint that
  // tells situations apart without their ids (a false match is a 2^-128 chance per pair).
  [[nodiscard]] std::uint64_t check_hash() const { return check_; }
  // Bit m set: an attribute occupies manipulator m (traits.occupies), kept up to date like the hash.
  [[nodiscard]] std::uint64_t occupied() const { return occupied_; }

  // The situation after removing and then adding attributes. Removing an absent
  // attribute or adding a present one is a no-op for that attribute.
  [[nodiscard]] Situation changed(std::span<const AttributeId> removed, std::span<const AttributeId> added,
                                  const AttributeTable& table) const;
  // The same into `out` (not this one), reusing its storage: the search makes a child per
  // successor, and buffers that go round spare it an allocation each.
  void change_into(std::span<const AttributeId> removed, std::span<const AttributeId> added,
                   const AttributeTable& table, Situation& out) const;
  // No attributes, the storage kept for a later change_into.
  void clear();
  [[nodiscard]] std::size_t capacity() const { return ids_.capacity(); }

  friend bool operator==(const Situation& a, const Situation& b) { return a.hash_ == b.hash_ && a.ids_ == b.ids_; }

 private:
  void add_occupied(AttributeId id, const AttributeTable& table);
  // False when the count of manipulator `m`'s occupants is not kept (m >= kCounted): recount.
  bool remove_occupied(AttributeId id, const AttributeTable& table);

  std::vector<AttributeId> ids_;
  std::uint64_t hash_ = 0;
  std::uint64_t check_ = 0;
  std::uint64_t occupied_ = 0;
  // How many attributes occupy each of the first manipulators, so that one going need not
  // recount the whole situation (the others are recounted when one goes).
  static constexpr int kCounted = 8;
  std::array<std::uint16_t, kCounted> occupants_{};
};

struct SituationHash {
  std::size_t operator()(const Situation& s) const noexcept { return static_cast<std::size_t>(s.hash()); }
};

// `to` = `from`, growing `to` geometrically: a copy kept of the situation last
// seen (a world or an estimate following the search) grows with the situations.
void copy_ids(std::span<const AttributeId> from, std::vector<AttributeId>& to);

// The ids in `from` and not in `to` (removed) and the other way (added), for
// sorted id lists; stops early and returns false when there are more than
// `limit` in all (the lists are then unspecified).
bool id_difference(std::span<const AttributeId> from, std::span<const AttributeId> to, std::size_t limit,
                   std::vector<AttributeId>& removed, std::vector<AttributeId>& added);

}  // namespace fabplan
