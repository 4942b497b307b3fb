// Bad input never crashes: thousands of random mutations of real model files
// either read cleanly or fail with an InputError that names the file.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fabplan/core/input_error.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/ldraw.hpp"
#include "fabplan/studgrid/scatter.hpp"
#include "test_paths.hpp"

namespace fabplan::studgrid {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string mutate(std::string text, SplitMix64& rng) {
  static const std::vector<std::string> tokens = {
      "1", "0", "-", "16", " ", "\n", "\t", "1e308", "nan", "4268.dat", "0 FILE", "0 NOFILE", "x", "\r", "9999999999"};
  const int edits = 1 + static_cast<int>(rng.below(4));
  for (int e = 0; e < edits && !text.empty(); ++e) {
    const std::size_t at = rng.below(text.size());
    switch (rng.below(4)) {
      case 0:
        text.erase(at, 1 + rng.below(8));
        break;  // delete
      case 1:
        text.insert(at, tokens[rng.below(tokens.size())]);
        break;  // insert a token
      case 2:
        text[at] = static_cast<char>(32 + rng.below(95));
        break;  // replace a byte
      default:
        text.insert(at, text.substr(rng.below(text.size()), rng.below(40)));  // duplicate a piece
    }
  }
  return text;
}

TEST(ReaderRobustness, MutatedModelsFailCleanlyOrRead) {
  const PartCatalogue catalogue = PartCatalogue::builtin();
  const std::string dir = std::string(fabplan::test_paths::kSourceDir);
  const std::vector<std::string> files = {dir + "/examples/duplo/house.ldr", dir + "/examples/duplo/diamond-scene.ldr",
                                          dir + "/tests/data/ldraw/duplo_corner.mpd",
                                          dir + "/tests/data/ldraw/duplo_wall_editor_style.ldr"};
  SplitMix64 rng(4242);
  int read_ok = 0;
  int rejected = 0;
  for (int k = 0; k < 3000; ++k) {
    const std::string text = mutate(read(files[static_cast<std::size_t>(k) % files.size()]), rng);
    try {
      const LdrawModel model = parse_ldraw(text, "mutated.ldr");
      const Layout scene = make_scene_layout(model, catalogue);
      const Layout goal = make_goal_layout(model, catalogue, scene.plate);
      EXPECT_EQ(goal.bricks.size(), scene.bricks.size());
      ++read_ok;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "mutated.ldr") << e.what();
      EXPECT_FALSE(e.reason().empty());
      ++rejected;
    }
  }
  // Both outcomes happen, so the mutations exercise the checks and the success path.
  EXPECT_GT(read_ok, 100);
  EXPECT_GT(rejected, 100);
}

}  // namespace
}  // namespace fabplan::studgrid
