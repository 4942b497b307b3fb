// AttributeTable: interning, traits, type registration, lookup and Zobrist
// values.

#include "fabplan/core/attribute.hpp"

#include <gtest/gtest.h>

#include <set>

namespace fabplan {
namespace {

AttributeKey make_key(AttributeType type, PartIndex a, PartIndex b = kNoPart, std::int32_t d0 = 0) {
  AttributeKey key;
  key.type = type;
  key.part_a = a;
  key.part_b = b;
  key.data[0] = d0;
  return key;
}

TEST(AttributeTable, InterningGivesDenseIds) {
  AttributeTable table;
  const AttributeType t = table.register_type("on");
  for (PartIndex p = 0; p < 10; ++p) {
    EXPECT_EQ(table.intern(make_key(t, p, p + 1)), static_cast<AttributeId>(p));
  }
  EXPECT_EQ(table.size(), 10u);
}

TEST(AttributeTable, SameKeySameId) {
  AttributeTable table;
  const AttributeType t = table.register_type("on");
  const AttributeId a = table.intern(make_key(t, 1, 2));
  const AttributeId b = table.intern(make_key(t, 3, 4));
  EXPECT_NE(a, b);
  EXPECT_EQ(table.intern(make_key(t, 1, 2)), a);
  EXPECT_EQ(table.intern(make_key(t, 3, 4)), b);
  EXPECT_EQ(table.size(), 2u);
  EXPECT_EQ(table.key(a), make_key(t, 1, 2));
  EXPECT_EQ(table.key(b), make_key(t, 3, 4));
}

TEST(AttributeTable, KeysDifferingOnlyInDataAreDistinct) {
  AttributeTable table;
  const AttributeType t = table.register_type("plug");
  AttributeKey k1 = make_key(t, 0, 1);
  AttributeKey k2 = k1;
  k2.data[3] = 7;
  EXPECT_NE(table.intern(k1), table.intern(k2));
  EXPECT_EQ(table.size(), 2u);
}

TEST(AttributeTable, TraitsKeptFromFirstInterning) {
  AttributeTable table;
  const AttributeType t = table.register_type("holding");
  AttributeTraits first;
  first.structural = false;
  first.counted = true;
  first.occupies = 3;
  const AttributeId id = table.intern(make_key(t, 0), first);

  AttributeTraits second;
  second.fixpoint = true;
  second.structural = true;
  second.counted = false;
  second.occupies = -1;
  EXPECT_EQ(table.intern(make_key(t, 0), second), id);
  EXPECT_FALSE(table.traits(id).fixpoint);
  EXPECT_FALSE(table.traits(id).structural);
  EXPECT_TRUE(table.traits(id).counted);
  EXPECT_EQ(table.traits(id).occupies, 3);
  // Default traits when none are given.
  const AttributeId other = table.intern(make_key(t, 1));
  EXPECT_FALSE(table.traits(other).fixpoint);
  EXPECT_TRUE(table.traits(other).structural);
  EXPECT_TRUE(table.traits(other).counted);
  EXPECT_EQ(table.traits(other).occupies, -1);
}

TEST(AttributeTable, RegisterTypeIsIdempotentPerName) {
  AttributeTable table;
  const AttributeType on = table.register_type("on");
  const AttributeType holding = table.register_type("holding");
  EXPECT_NE(on, holding);
  EXPECT_EQ(table.register_type("on"), on);
  EXPECT_EQ(table.register_type("holding"), holding);
  EXPECT_EQ(table.type_name(on), "on");
  EXPECT_EQ(table.type_name(holding), "holding");
  const AttributeType fix = table.register_type("fixpoint");
  EXPECT_NE(fix, on);
  EXPECT_NE(fix, holding);
  EXPECT_THROW((void)table.type_name(static_cast<AttributeType>(99)), std::out_of_range);
}

TEST(AttributeTable, FindReturnsMissingForUnknownKeys) {
  AttributeTable table;
  const AttributeType t = table.register_type("on");
  EXPECT_EQ(table.find(make_key(t, 0, 1)), AttributeTable::kMissing);
  const AttributeId id = table.intern(make_key(t, 0, 1));
  EXPECT_EQ(table.find(make_key(t, 0, 1)), id);
  EXPECT_EQ(table.find(make_key(t, 1, 0)), AttributeTable::kMissing);
  EXPECT_EQ(table.find(make_key(t, 0, 1, 5)), AttributeTable::kMissing);
  EXPECT_EQ(table.find(make_key(static_cast<AttributeType>(t + 1), 0, 1)), AttributeTable::kMissing);
  // find() does not intern.
  EXPECT_EQ(table.size(), 1u);
}

TEST(AttributeTable, ZobristHashesDifferForDifferentKeys) {
  AttributeTable table;
  const AttributeType on = table.register_type("on");
  const AttributeType holding = table.register_type("holding");
  std::set<std::uint64_t> seen;
  std::size_t count = 0;
  for (PartIndex a = -1; a < 12; ++a) {
    for (PartIndex b = -1; b < 12; ++b) {
      for (std::int32_t d = 0; d < 3; ++d) {
        for (AttributeType t : {on, holding}) {
          const AttributeId id = table.intern(make_key(t, a, b, d));
          seen.insert(table.hash(id));
          ++count;
          EXPECT_NE(table.hash(id), 0u);
        }
      }
    }
  }
  EXPECT_EQ(table.size(), count);
  EXPECT_EQ(seen.size(), count);
  // The value of a key does not depend on the table or the order of interning.
  AttributeTable other;
  (void)other.register_type("on");
  (void)other.intern(make_key(on, 5, 5));
  const AttributeId x = other.intern(make_key(on, 3, 4, 1));
  EXPECT_EQ(other.hash(x), table.hash(table.find(make_key(on, 3, 4, 1))));
}

}  // namespace
}  // namespace fabplan
