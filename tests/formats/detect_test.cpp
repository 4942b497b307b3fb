// Models recognised by content: APEX-MR task and set-up JSON, BrickGPT text, else LDraw.

#include "fabplan/formats/detect.hpp"

#include <gtest/gtest.h>

#include "fabplan/core/input_error.hpp"
#include "fabplan/io/file_read.hpp"
#include "test_paths.hpp"

namespace fabplan::formats {
namespace {

const std::string kData = test_paths::kTestData;

ModelFormat of_file(const std::string& relative) {
  const std::string path = kData + "/" + relative;
  return detect_model_format(io::read_input_file(path), path);
}

TEST(DetectFormat, TheFixturesAreRecognised) {
  EXPECT_EQ(of_file("apex-mr/assembly_tasks/big_chair.json"), ModelFormat::kApexMrTask);
  EXPECT_EQ(of_file("apex-mr/env_setup/env_setup_rss.json"), ModelFormat::kApexMrEnvSetup);
  EXPECT_EQ(of_file("brickgpt/car_test.txt"), ModelFormat::kBrickGpt);
}

TEST(DetectFormat, LdrawIsTheRest) {
  EXPECT_EQ(detect_model_format("0 house\n1 4 0 0 0 1 0 0 0 1 0 0 0 1 3437.dat\n", "h.ldr"), ModelFormat::kLdraw);
  EXPECT_EQ(detect_model_format("", "e.ldr"), ModelFormat::kLdraw);
  EXPECT_EQ(detect_model_format("\n  \n2x4 (0,0,0)\n", "b.txt"), ModelFormat::kBrickGpt);
  EXPECT_FALSE(convert_to_ldraw("0 x\n", "x.ldr").has_value());
}

TEST(DetectFormat, OtherJsonIsRefusedWithWhatIsRead) {
  try {
    (void)detect_model_format("{\"schema\": \"fabplan.plan/1\"}", "p.json");
    FAIL() << "recognised";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(e.reason().find("APEX-MR assembly task has entries with brick_id"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)detect_model_format("{\n\"1\": [\n", "bad.json"), InputError);
}

}  // namespace
}  // namespace fabplan::formats
