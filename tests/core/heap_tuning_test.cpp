#include "fabplan/core/heap_tuning.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <numeric>
#include <vector>

namespace fabplan {
namespace {

// Populating backs pages; it must not touch what they hold, neither in memory
// already written nor at the unaligned ends of the range.
TEST(HeapTuning, PopulateKeepsWhatTheMemoryHolds) {
  for (std::size_t bytes : {std::size_t{100}, std::size_t{64 * 1024}, std::size_t{1 << 20} + 12}) {
    std::vector<unsigned char> data(bytes);
    std::iota(data.begin(), data.end(), static_cast<unsigned char>(7));
    populate(data.data() + 3, bytes - 3);
    for (std::size_t k = 0; k < bytes; ++k) ASSERT_EQ(data[k], static_cast<unsigned char>(7 + k)) << bytes << " " << k;
  }
}

TEST(HeapTuning, PopulatedMemoryCanBeWritten) {
  std::vector<int> fresh;
  fresh.reserve(1 << 18);  // 1 MiB not yet written
  populate(fresh.data(), fresh.capacity() * sizeof(int));
  fresh.resize(fresh.capacity(), 5);
  EXPECT_EQ(std::accumulate(fresh.begin(), fresh.end(), 0L), 5L * (1 << 18));
}

}  // namespace
}  // namespace fabplan
