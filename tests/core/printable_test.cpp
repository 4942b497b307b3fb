// printable(): text from input files made safe for a terminal, valid UTF-8 kept readable.

#include "fabplan/core/printable.hpp"

#include <gtest/gtest.h>

#include <string>

#include "fabplan/core/input_error.hpp"

namespace fabplan {
namespace {

TEST(Printable, PlainTextAndValidUtf8StayAsTheyAre) {
  EXPECT_EQ(printable("house.ldr: line 3"), "house.ldr: line 3");
  EXPECT_EQ(printable("Haus-\xC3\xA4.ldr"), "Haus-\xC3\xA4.ldr");                          // ä
  EXPECT_EQ(printable("\xE2\x82\xAC \xF0\x9F\xA7\xB1"), "\xE2\x82\xAC \xF0\x9F\xA7\xB1");  // € and a brick emoji
  EXPECT_EQ(printable("C:\\parts\\3437.dat"), "C:\\parts\\3437.dat");
  EXPECT_EQ(printable(""), "");
}

TEST(Printable, ControlCharactersAreEscaped) {
  EXPECT_EQ(printable("a\nb"), "a\\nb");
  EXPECT_EQ(printable("\x1b[2Jgone"), "\\x1B[2Jgone");  // clear screen
  EXPECT_EQ(printable("tab\there\r"), "tab\\x09here\\x0D");
  EXPECT_EQ(printable(std::string("nul\0end", 7)), "nul\\x00end");
  EXPECT_EQ(printable("del\x7f"), "del\\x7F");
  EXPECT_EQ(printable("csi\xC2\x9B"
                      "2J"),
            "csi\\xC2\\x9B2J");  // U+009B, the C1 control sequence introducer
}

TEST(Printable, InvalidUtf8IsEscapedBytewise) {
  EXPECT_EQ(printable("a\xFF"
                      "b"),
            "a\\xFFb");
  EXPECT_EQ(printable("\xC3"), "\\xC3");                             // cut short
  EXPECT_EQ(printable("\xC3(x"), "\\xC3(x");                         // a lead byte without its continuation
  EXPECT_EQ(printable("\x80"), "\\x80");                             // a lone continuation byte
  EXPECT_EQ(printable("\xC0\xAF"), "\\xC0\\xAF");                    // overlong '/'
  EXPECT_EQ(printable("\xE0\x80\xAF"), "\\xE0\\x80\\xAF");           // overlong, three bytes
  EXPECT_EQ(printable("\xED\xA0\x80"), "\\xED\\xA0\\x80");           // a surrogate half
  EXPECT_EQ(printable("\xF4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // beyond U+10FFFF
}

TEST(Printable, PrintingTwiceChangesNothing) {
  const std::string once = printable("x\n\x1b\xFF\xC3\xA4\\y");
  EXPECT_EQ(printable(once), once);
}

TEST(Printable, InputErrorMessagesArePrintableButKeepTheirParts) {
  const InputError e("evil\x1b]0;title\x07.ldr", 3, "unknown part 'a\nb'");
  EXPECT_STREQ(e.what(), "evil\\x1B]0;title\\x07.ldr:3: unknown part 'a\\nb'");
  EXPECT_EQ(e.file(), "evil\x1b]0;title\x07.ldr");
  EXPECT_EQ(e.reason(), "unknown part 'a\nb'");
  EXPECT_STREQ(InputError("Haus-\xC3\xA4.ldr", 0, "no base plate").what(), "Haus-\xC3\xA4.ldr: no base plate");
}

}  // namespace
}  // namespace fabplan
