#include "fabplan/core/input_error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace fabplan {
namespace {

InputError thrown(const InputProblems& problems) {
  try {
    problems.throw_if_any();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("none", -1, "no error");
}

TEST(InputError, OneProblemReadsAsItAlwaysDid) {
  const InputError e("a.ldr", 3, "unknown part x.dat");
  EXPECT_STREQ(e.what(), "a.ldr:3: unknown part x.dat");
  EXPECT_EQ(e.file(), "a.ldr");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.reason(), "unknown part x.dat");
  EXPECT_EQ(e.total(), 1u);
  EXPECT_STREQ(InputError("a.ldr", 0, "no base plate").what(), "a.ldr: no base plate");
}

TEST(InputError, SeveralProblemsAreOneLineEachInLineOrderWithTheCount) {
  InputProblems problems;
  EXPECT_TRUE(problems.empty());
  EXPECT_NO_THROW(problems.throw_if_any());
  problems.add("a.ldr", 9, "nine");
  problems.add("a.ldr", 0, "the file as a whole");
  problems.add("a.ldr", 4, "four");
  problems.add("a.ldr", 9, "nine again, from a submodel used twice");
  const InputError e = thrown(problems);
  EXPECT_STREQ(e.what(), "a.ldr:4: four\n  a.ldr:9: nine\n  a.ldr: the file as a whole\n  (3 problems)");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.reason(), "four");
  EXPECT_EQ(e.total(), 3u);
}

TEST(InputError, TheEarliestProblemsAreKeptUpToTheCap) {
  InputProblems problems(3);
  for (int line = 10; line >= 1; --line) problems.add("b.ldr", line, "bad " + std::to_string(line));
  const InputError e = thrown(problems);
  ASSERT_EQ(e.problems().size(), 3u);
  EXPECT_EQ(e.problems()[2].line, 3);
  EXPECT_EQ(e.total(), 10u);
  EXPECT_STREQ(e.what(), "b.ldr:1: bad 1\n  b.ldr:2: bad 2\n  b.ldr:3: bad 3\n  ... and 7 more problems (10 in all)");
}

TEST(InputError, ProblemsOfAnotherErrorAreAddedWithTheirCount) {
  InputProblems first(2);
  for (int line = 1; line <= 5; ++line) first.add("c.ldr", line, "bad");
  InputProblems all;
  all.add(thrown(first));
  all.add("c.ldr", 7, "seven");
  EXPECT_EQ(all.count(), 6u);
  try {
    all.throw_with("c.ldr", 0, "and it stops here");
  } catch (const InputError& e) {
    EXPECT_EQ(e.total(), 7u);
    EXPECT_EQ(e.problems().back().reason, "and it stops here");
  }
}

TEST(InputError, EachProblemIsMadePrintable) {
  InputProblems problems;
  problems.add("a\x1b.ldr", 1, "bad\nline");
  problems.add("a\x1b.ldr", 2, "two");
  EXPECT_STREQ(thrown(problems).what(), "a\\x1B.ldr:1: bad\\nline\n  a\\x1B.ldr:2: two\n  (2 problems)");
}

}  // namespace
}  // namespace fabplan
