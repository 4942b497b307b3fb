// End-to-end tests of LDraw files as editors write them (issue 19): a packed MPD plans as the
// same model unpacked; a goal with nothing to place, and a file of many bad lines, are bad input
// with every problem named; a scene on two base plates plans.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_helpers.hpp"

namespace fabplan::e2e {
namespace {

class EditorFiles : public CliTest {
 protected:
  void expect_bad_input(const std::vector<std::string>& args, const std::string& message) const {
    const Result r = fabplan(args);
    EXPECT_EQ(r.status, kExitBadInput) << show(r);
    EXPECT_NE(r.err.find(message), std::string::npos) << "wanted: " << message << "\n" << show(r);
  }
};

// A part packed as Stud.io writes it: a FILE block with the part's header and its geometry.
std::string packed_part(const std::string& name, const std::string& title) {
  return "0 FILE " + name + "\n0 " + title + "\n0 Name: " + name + "\n0 !LDRAW_ORG Part UPDATE 2004-01\n" +
         "1 16 0 0 0 1 0 0 0 1 0 0 0 1 stud.dat\n4 16 -40 0 -40 40 0 -40 40 0 40 -40 0 40\n0 NOFILE\n";
}

TEST_F(EditorFiles, APackedMpdPlansLikeTheSameModelUnpacked) {
  // The FILE line takes the place of the house's first line (a comment), so that every part keeps
  // its line number, and so its id in the plan.
  const std::string house = read_file(kExamples + "/house.ldr");
  const std::string packed = "0 FILE house-packed.ldr" + house.substr(house.find('\n')) + "0 NOFILE\n" +
                             packed_part("3437.dat", "Duplo Brick  2 x  2") +
                             packed_part("3011.dat", "Duplo Brick  2 x  4") +
                             packed_part("4268.dat", "Duplo Baseplate 24 x 24");
  write_file(path("house-packed.mpd"), packed);
  const std::string scene = kExamples + "/house-scene.ldr";
  Result r = fabplan({"plan", "-q", kExamples + "/house.ldr", "--scene", scene, "--json", path("plain.json")});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  r = fabplan({"plan", "-q", "house-packed.mpd", "--scene", scene, "--json", path("packed.json")});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const json plain = read_json("plain.json");
  const json from_packed = read_json("packed.json");
  ASSERT_FALSE(plain["steps"].empty());
  EXPECT_EQ(from_packed["steps"], plain["steps"]);
  r = fabplan({"validate", "house-packed.mpd", scene, "packed.json"});
  EXPECT_EQ(r.status, kExitSolved) << show(r);
}

TEST_F(EditorFiles, AGoalWithNothingToPlaceIsBadInput) {
  write_file(path("empty.ldr"), "0 nothing here\n0 Name: empty.ldr\n");
  expect_bad_input({"plan", "empty.ldr", "--scene", kExamples + "/house-scene.ldr"},
                   "fabplan: error: empty.ldr: the goal file holds no parts\n");
  write_file(path("plate.ldr"), "0 just the plate\n1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n");
  expect_bad_input({"plan", "plate.ldr", "--scene", kExamples + "/house-scene.ldr"},
                   "fabplan: error: plate.ldr: the goal has nothing to place: it holds only its base plate 4268.dat\n");
}

TEST_F(EditorFiles, EveryBadLineIsNamedOneALine) {
  std::string text = "0 bad lines\n1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n";
  text += "1 4 0 -48 0 1 0 0 0 1 0 0 0 3437.dat\n";               // 3: 14 fields
  text += "1 4 0 -48 0 1 0 0 0 1 0 0 0 1 nosuch.dat\n";           // 4: unknown
  text += "1 4 -20 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n";           // 5: off the grid
  text += "1 4 200 -48 0 0.7 0 0.7 0 1 0 -0.7 0 0.7 3437.dat\n";  // 6: tilted
  write_file(path("bad.ldr"), text);
  const Result r = fabplan({"plan", "bad.ldr", "--scene", kExamples + "/house-scene.ldr"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("fabplan: error: bad.ldr:3: malformed part line: expected 15 fields"), std::string::npos)
      << show(r);
  for (const char* line :
       {"\n  bad.ldr:4: unknown part nosuch.dat", "\n  bad.ldr:5: part 3437.dat is off the stud grid",
        "\n  bad.ldr:6: part 3437.dat is tilted", "\n  (4 problems)\n"}) {
    EXPECT_NE(r.err.find(line), std::string::npos) << line << "\n" << show(r);
  }
}

TEST_F(EditorFiles, ASceneOnTwoPlatesPlans) {
  // Two 24x24 plates side by side; a brick on each, and the goal moves one onto the other.
  write_file(path("two-scene.ldr"),
             "0 two plates\n1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n1 71 960 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n"
             "1 4 400 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n1 14 560 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n");
  write_file(path("two.ldr"),
             "0 the goal\n1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n1 71 960 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n"
             "1 4 400 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n1 14 400 -96 0 1 0 0 0 1 0 0 0 1 3437.dat\n");
  Result r = fabplan({"plan", "-q", "two.ldr", "--scene", "two-scene.ldr", "--json", path("two.json")});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_FALSE(read_json("two.json")["steps"].empty());
  r = fabplan({"validate", "two.ldr", "two-scene.ldr", "two.json"});
  EXPECT_EQ(r.status, kExitSolved) << show(r);
  // A generated scene (scattered, or empty with feeders) is laid on the goal's two plates.
  for (const std::vector<std::string>& scene :
       {std::vector<std::string>{"--scatter", "1"}, std::vector<std::string>{"--feeders", "auto"}}) {
    std::vector<std::string> args{"plan", "-q", "two.ldr", "--json", path("generated.json")};
    args.insert(args.end(), scene.begin(), scene.end());
    r = fabplan(args);
    ASSERT_EQ(r.status, kExitSolved) << show(r);
    const std::string scene_ldraw = read_json("generated.json")["scene_ldraw"].get<std::string>();
    std::size_t plates = 0;
    for (std::size_t at = scene_ldraw.find("4268.dat"); at != std::string::npos;
         at = scene_ldraw.find("4268.dat", at + 1))
      ++plates;
    EXPECT_EQ(plates, 2u) << scene_ldraw;
    r = fabplan({"validate", "two.ldr", "-", "generated.json"});
    EXPECT_EQ(r.status, kExitSolved) << show(r);
  }
}

}  // namespace
}  // namespace fabplan::e2e
