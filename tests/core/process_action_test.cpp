// A process action keeps a skill's parameters as a struct of the skill's own.

#include "fabplan/core/process_action.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

namespace fabplan {
namespace {

struct Lift {
  std::int32_t part = 0;
  std::int32_t height = 0;
  std::uint8_t axis = 0;
  bool slow = false;
  std::array<std::uint8_t, 2> unused{};
};

struct Widest {
  std::array<std::int32_t, 6> values{};
};

TEST(ProcessAction, ParametersComeBackAsTheyWent) {
  ProcessAction a;
  a.set_parameters(Lift{.part = 7, .height = -3, .axis = 1, .slow = true});
  const Lift back = a.parameters<Lift>();
  EXPECT_EQ(back.part, 7);
  EXPECT_EQ(back.height, -3);
  EXPECT_EQ(back.axis, 1);
  EXPECT_TRUE(back.slow);
  a.set_parameters(Widest{{1, 2, 3, 4, 5, 6}});
  EXPECT_EQ(a.parameters<Widest>().values[5], 6);
}

TEST(ProcessAction, ActionsCompareByTheirParameters) {
  ProcessAction a;
  ProcessAction b;
  a.set_parameters(Widest{{9, 9, 9, 9, 9, 9}});
  b.set_parameters(Widest{{9, 9, 9, 9, 9, 9}});
  EXPECT_EQ(a, b);
  // A smaller struct clears what a larger one left behind.
  a.set_parameters(Lift{.part = 1});
  b.set_parameters(Lift{.part = 1});
  EXPECT_EQ(a, b);
  b.set_parameters(Lift{.part = 1, .slow = true});
  EXPECT_FALSE(a == b);
  EXPECT_EQ(ProcessAction{}, ProcessAction{});
}

}  // namespace
}  // namespace fabplan
