#pragma once
// The search's index of known situations: open addressing with linear probing
// over 8-byte slots that keep 32 bits of each node's hash beside its number, so
// a probe compares hash bits without touching the node, growing moves no
// situation, and an insert allocates nothing. Nodes are never removed.

#include <cstdint>
#include <utility>
#include <vector>

namespace fabplan::search {

class SituationIndex {
 public:
  using Node = std::uint32_t;

  SituationIndex() : slots_(kFirstSize) {}

  // The node already known whose high 32 hash bits match and for which
  // `same(known)` holds, or `node` itself, now known (second: true). `same`
  // decides: the index has compared only part of the hash.
  template <class Same>
  std::pair<Node, bool> insert(std::uint64_t hash, Node node, Same&& same) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    const auto tag = static_cast<std::uint32_t>(hash >> 32);
    for (std::size_t k = slot_of(tag);; k = (k + 1) & (slots_.size() - 1)) {
      Slot& slot = slots_[k];
      if (slot.node == kEmpty) {
        slot = Slot{tag, node};
        ++size_;
        return {node, true};
      }
      if (slot.tag == tag && same(slot.node)) return {slot.node, false};
    }
  }

  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] std::size_t memory_bytes() const { return slots_.size() * sizeof(Slot); }

 private:
  static constexpr Node kEmpty = 0xffffffffu;
  static constexpr std::size_t kFirstSize = 64;  // a power of two
  struct Slot {
    std::uint32_t tag = 0;  // the hash's high 32 bits
    Node node = kEmpty;
  };

  // Fibonacci hashing of the tag: the high bits of the product pick the slot.
  [[nodiscard]] std::size_t slot_of(std::uint32_t tag) const {
    return static_cast<std::size_t>((std::uint64_t{tag} * 0x9e3779b97f4a7c15ull) >> shift_);
  }
  void grow();

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  int shift_ = 64 - 6;  // log2(kFirstSize) bits
};

}  // namespace fabplan::search
