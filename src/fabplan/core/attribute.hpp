#pragma once
// Attributes: typed facts about one or two parts ("A is plugged on B with this
// transform", "the plate is a fixpoint", "gripper G holds A"). Each distinct
// attribute is interned once and referred to by a dense id, so situations are
// small sorted vectors of integers with an incrementally kept hash.

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace fabplan {

using AttributeId = std::uint32_t;
using PartIndex = std::int32_t;  // dense index of a part in a problem
inline constexpr PartIndex kNoPart = -1;

// A domain registers its attribute types and gets small integer codes for them.
using AttributeType = std::uint16_t;

// What an attribute says, in a fixed-size record the core can hash and compare
// without knowing the domain. The meaning of `data` belongs to the type.
struct AttributeKey {
  AttributeType type = 0;
  PartIndex part_a = kNoPart;  // the part the fact is about
  PartIndex part_b = kNoPart;  // the second part of a relation, or kNoPart
  std::array<std::int32_t, 4> data{};
  friend bool operator==(const AttributeKey&, const AttributeKey&) = default;
};

// Properties the search needs to know about an attribute, fixed at interning.
struct AttributeTraits {
  bool fixpoint = false;       // anchors part_a in the world (bottom-up preference counts from these)
  bool structural = true;      // relates parts of the product (a grasp relates a part and a gripper: false)
  bool counted = true;         // must be gone before the goal is reached when the goal does not want it
                               // (false for facts about parts the goal does not use)
  std::int16_t occupies = -1;  // manipulator this attribute keeps busy (a gripper that holds), or -1
};

class AttributeTable {
 public:
  AttributeType register_type(std::string name);
  [[nodiscard]] const std::string& type_name(AttributeType type) const { return type_names_.at(type); }

  // The id of an attribute, creating it on first use. Traits of an existing
  // attribute are not changed.
  AttributeId intern(const AttributeKey& key, AttributeTraits traits = {});
  // The id if the attribute exists, else kMissing.
  [[nodiscard]] AttributeId find(const AttributeKey& key) const;
  static constexpr AttributeId kMissing = 0xffffffffu;

  [[nodiscard]] const AttributeKey& key(AttributeId id) const { return entries_[id].key; }
  [[nodiscard]] const AttributeTraits& traits(AttributeId id) const { return entries_[id].traits; }
  [[nodiscard]] std::uint64_t hash(AttributeId id) const { return entries_[id].hash; }
  // A second Zobrist value, independent of the first: the two make a 128-bit fingerprint.
  [[nodiscard]] std::uint64_t check_hash(AttributeId id) const { return entries_[id].check; }
  [[nodiscard]] std::size_t size() const { return entries_.size(); }

 private:
  struct KeyHash {
    std::size_t operator()(const AttributeKey& key) const noexcept;
  };
  struct Entry {
    AttributeKey key;
    AttributeTraits traits;
    std::uint64_t hash;  // Zobrist value: a situation's hash is the XOR of its attributes'
    std::uint64_t check;
  };
  std::vector<std::string> type_names_;
  std::vector<Entry> entries_;
  std::unordered_map<AttributeKey, AttributeId, KeyHash> index_;
};

}  // namespace fabplan
