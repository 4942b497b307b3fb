#include "fabplan/search/block_vector.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace fabplan::search {
namespace {

TEST(BlockVectorTest, ElementsKeepTheirPlaceAndValueAsItGrows) {
  BlockVector<int> v;
  std::vector<const int*> where;
  for (int k = 0; k < 10000; ++k) {
    v.push_back(int{k});
    where.push_back(&v[static_cast<std::size_t>(k)]);
    ASSERT_EQ(v.back(), k);
  }
  ASSERT_EQ(v.size(), 10000u);
  for (std::size_t k = 0; k < where.size(); ++k) {
    ASSERT_EQ(v[k], static_cast<int>(k)) << "at " << k;  // every block boundary: 64, 128, 256, ...
    ASSERT_EQ(&v[k], where[k]);
  }
}

TEST(BlockVectorTest, PopAndDestructionReleaseWhatElementsHold) {
  auto held = std::make_shared<int>(7);
  {
    BlockVector<std::shared_ptr<int>> v;
    for (int k = 0; k < 200; ++k) v.push_back(std::shared_ptr<int>(held));
    EXPECT_EQ(held.use_count(), 201);
    v.pop_back();
    EXPECT_EQ(held.use_count(), 200);
    v.push_back(std::shared_ptr<int>(held));  // into the freed place
    EXPECT_EQ(v.size(), 200u);
  }
  EXPECT_EQ(held.use_count(), 1);
}

}  // namespace
}  // namespace fabplan::search
