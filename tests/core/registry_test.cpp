// Registry: domains described as data.

#include "fabplan/core/registry.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace fabplan {
namespace {

DomainInfo make_domain(std::string name) {
  DomainInfo d;
  d.name = std::move(name);
  d.description = "a test domain";
  d.modules.push_back(ModuleInfo{ModuleRole::kSkill, "pick", "picks a block", {{"--grasp", "single", "one"}}});
  d.modules.push_back(ModuleInfo{ModuleRole::kAnalyzer, "tower", "reads a tower", {}});
  return d;
}

TEST(Registry, EmptyFindsNothing) {
  Registry registry;
  EXPECT_TRUE(registry.domains().empty());
  EXPECT_EQ(registry.find("blocks"), nullptr);
}

TEST(Registry, AddAndFind) {
  Registry registry;
  registry.add(make_domain("blocks"));
  registry.add(make_domain("duplo"));
  ASSERT_EQ(registry.domains().size(), 2u);
  const DomainInfo* blocks = registry.find("blocks");
  ASSERT_NE(blocks, nullptr);
  EXPECT_EQ(blocks->name, "blocks");
  ASSERT_EQ(blocks->modules.size(), 2u);
  EXPECT_EQ(blocks->modules[0].role, ModuleRole::kSkill);
  EXPECT_EQ(blocks->modules[0].options.at(0).name, "--grasp");
  const DomainInfo* duplo = registry.find("duplo");
  ASSERT_NE(duplo, nullptr);
  EXPECT_EQ(duplo->name, "duplo");
  EXPECT_EQ(registry.find("lego"), nullptr);
  EXPECT_EQ(registry.find("Blocks"), nullptr);
}

TEST(Registry, DuplicateDomainNameThrows) {
  Registry registry;
  registry.add(make_domain("blocks"));
  EXPECT_THROW(registry.add(make_domain("blocks")), std::invalid_argument);
  EXPECT_EQ(registry.domains().size(), 1u);
  try {
    registry.add(make_domain("blocks"));
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("blocks"), std::string::npos);
  }
}

TEST(Registry, RoleNames) {
  EXPECT_STREQ(to_string(ModuleRole::kAnalyzer), "analyzer");
  EXPECT_STREQ(to_string(ModuleRole::kSkill), "skill");
  EXPECT_STREQ(to_string(ModuleRole::kManipulator), "manipulator");
  EXPECT_STREQ(to_string(ModuleRole::kFilter), "filter");
  EXPECT_STREQ(to_string(ModuleRole::kWorldModel), "world model");
}

}  // namespace
}  // namespace fabplan
