#include "fabplan/io/json_input.hpp"

#include <gtest/gtest.h>

#include <string>

#include "fabplan/core/input_error.hpp"

namespace fabplan::io {
namespace {

InputError error_of(const std::string& text) {
  try {
    (void)parse_json_text(text, "f.json");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "f.json");
    return e;
  }
  ADD_FAILURE() << "parsed: " << text.substr(0, 80);
  return InputError("f.json", -1, "no error");
}

TEST(JsonInput, ParsesLikeNlohmann) {
  const std::string text = R"({"a": [1, -2, 3.5, "x", null, true, {"b": []}], "c": {"d": 18446744073709551615}})";
  EXPECT_EQ(parse_json_text(text, "f.json"), nlohmann::json::parse(text));
}

TEST(JsonInput, DeepNestingIsBadInputNotACrash) {
  const std::string deep = "{\"a\":\n" + std::string(100000, '[') + std::string(100000, ']') + "}";
  const InputError e = error_of(deep);
  EXPECT_EQ(e.reason(), "JSON nested deeper than 64 levels (no fabplan file needs that)");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NO_THROW((void)parse_json_text(std::string(64, '[') + std::string(64, ']'), "f.json"));
}

TEST(JsonInput, ANumberOutOfRangeNamesItsField) {
  const InputError e = error_of("{\"steps\": [{}, {\"grip\": {\n\"x\": 1e999}}]}");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.reason().find("steps[1].grip.x: the number is out of range"), std::string::npos) << e.reason();
  EXPECT_NE(error_of("[-1e999]").reason().find("[0]: the number is out of range"), std::string::npos);
}

TEST(JsonInput, SyntaxErrorsNameTheirLine) {
  const InputError e = error_of("{\n\"a\": 1,\n\"b\": }\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.reason().find("not valid JSON"), std::string::npos) << e.reason();
  EXPECT_EQ(error_of("").reason().substr(0, 14), "not valid JSON");
}

}  // namespace
}  // namespace fabplan::io
