#pragma once
// A vector whose elements never move: blocks of 64, 64, 128, 256, ... elements,
// each allocated when the one before is full. Growing copies nothing and
// touches each new page once (a doubling std::vector writes everything again
// into fresh memory at every growth), and indexing stays two look-ups.

#include <bit>
#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "fabplan/core/heap_tuning.hpp"

namespace fabplan::search {

template <class T>
class BlockVector {
 public:
  BlockVector() = default;
  BlockVector(const BlockVector&) = delete;
  BlockVector& operator=(const BlockVector&) = delete;
  ~BlockVector() {
    while (size_ > 0) pop_back();
    for (std::size_t b = 0; b < blocks_.size(); ++b) std::allocator<T>().deallocate(blocks_[b], block_size(b));
  }

  [[nodiscard]] std::size_t size() const { return size_; }
  T& operator[](std::size_t i) { return *at(i); }
  const T& operator[](std::size_t i) const { return *at(i); }
  T& back() { return *at(size_ - 1); }

  void push_back(T&& value) {
    if (size_ == capacity_) {
      const std::size_t n = block_size(blocks_.size());
      blocks_.push_back(std::allocator<T>().allocate(n));
      populate(blocks_.back(), n * sizeof(T));
      capacity_ += n;
    }
    ::new (static_cast<void*>(at(size_))) T(std::move(value));
    ++size_;
  }
  void pop_back() {
    --size_;
    at(size_)->~T();
  }

 private:
  static constexpr std::size_t kFirstBits = 6;  // 64 elements in each of the first two blocks
  // Block b > 0 holds 2^(b-1) * 64 elements; blocks 0..b-1 hold as many as block b.
  static std::size_t block_size(std::size_t b) { return std::size_t{1} << (kFirstBits + (b == 0 ? 0 : b - 1)); }
  T* at(std::size_t i) const {
    const std::size_t scaled = i >> kFirstBits;  // block b covers scaled in [2^(b-1), 2^b), block 0 covers 0
    const auto b = static_cast<std::size_t>(std::bit_width(scaled));
    const std::size_t first = b == 0 ? 0 : block_size(b);  // blocks before b hold block_size(b) elements (b > 0)
    return blocks_[b] + (i - first);
  }

  std::vector<T*> blocks_;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

}  // namespace fabplan::search
