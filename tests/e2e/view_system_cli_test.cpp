// End-to-end: the viewer's page and the building instructions draw a LEGO System plan at System
// size (stud pitch 20 LDU, levels of 8, a brick three levels), and a DUPLO plan at DUPLO size as
// before. A System tower's pictures are its DUPLO twin's (same studs and bricks) at half the size.

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_helpers.hpp"

namespace {

using namespace fabplan::e2e;  // NOLINT(google-build-using-namespace): the e2e helpers

class ViewSystemCli : public CliTest {
 protected:
  // The model the page embeds.
  [[nodiscard]] json page_data(const std::string& page_file) const {
    const std::string page = read_file(dir_ / page_file);
    const std::string start = "id=\"fabplan-data\">";
    const std::size_t a = page.find(start) + start.size();
    return json::parse(page.substr(a, page.find("</script>", a) - a));
  }
  // Plans a goal of tests/data/view on a scattered scene and writes its instructions to DIR.
  void instructions_of(const std::string& goal, const std::string& dir) const {
    const Result planned = fabplan({"plan", kData + "/view/" + goal, "-q", "--scatter", "1", "--json", dir + ".json"});
    ASSERT_EQ(planned.status, kExitSolved) << show(planned);
    const Result written = fabplan({"instructions", path(dir + ".json"), "-o", dir});
    ASSERT_EQ(written.status, kExitSolved) << show(written);
  }
  [[nodiscard]] std::string index_of(const std::string& dir) const { return read_file(dir_ / dir / "index.html"); }
};

// Every figure's view box: x, y, width, height.
std::vector<std::vector<double>> view_boxes(const std::string& index) {
  std::vector<std::vector<double>> boxes;
  const std::regex figure("<figure id=\"step-[0-9]+\"><svg viewBox=\"([^\"]*)\"");
  for (std::sregex_iterator m(index.begin(), index.end(), figure), end; m != end; ++m) {
    std::istringstream in((*m)[1]);
    std::vector<double> box(4);
    for (double& v : box) in >> v;
    boxes.push_back(box);
  }
  return boxes;
}

TEST_F(ViewSystemCli, TheSystemPageCarriesTheSystemGridAndShapes) {
  const Result planned = fabplan({"plan", kData + "/apex-mr/assembly_tasks/bridge.json", "-q", "--json", "plan.json"});
  ASSERT_EQ(planned.status, kExitSolved) << show(planned);
  const Result viewed = fabplan({"view", path("plan.json"), "-o", "page.html"});
  ASSERT_EQ(viewed.status, kExitSolved) << show(viewed);
  const json data = page_data("page.html");
  EXPECT_EQ(data["grid"]["family"], "system");
  EXPECT_EQ(data["grid"]["pitch_ldu"], 20.0);
  EXPECT_EQ(data["grid"]["level_ldu"], 8.0);
  EXPECT_EQ(data["grid"]["brick_ldu"], 24.0);
  EXPECT_EQ(data["grid"]["stud_radius_ldu"], 6.0);
  EXPECT_EQ(data["grid"]["stud_height_ldu"], 4.0);
  EXPECT_EQ(data["plate"]["nx"], 48);
  const json& brick = data["shapes"]["3001.dat"];
  EXPECT_EQ(brick["studs_x"], 4);
  EXPECT_EQ(brick["studs_z"], 2);
  EXPECT_EQ(brick["height_levels"], 3);
  // Bricks on the plate rest a brick's height (24 LDU) up, their centres on the 10 LDU half grid.
  for (const json& b : data["scene"]) {
    EXPECT_EQ(b["position"][1], -24.0) << b.dump();
    EXPECT_EQ(std::fmod(b["position"][0].get<double>(), 10.0), 0.0) << b.dump();
  }
  // DUPLO's page as before: its grid is DUPLO's.
  ASSERT_EQ(fabplan({"plan", "-q", "--view", "house.html"}).status, kExitSolved);
  EXPECT_EQ(page_data("house.html")["grid"], json::parse(R"({"family": "duplo", "pitch_ldu": 40.0, "level_ldu": 24.0,
      "brick_ldu": 48.0, "stud_radius_ldu": 11.7, "stud_height_ldu": 11.0})"));
}

// Three 2x4 bricks stacked on stud cell 4,4: DUPLO 160 x 80 x 144 LDU, System 80 x 40 x 72.
TEST_F(ViewSystemCli, SystemPicturesDrawCellsStudsAndOutlinesAtSystemSize) {
  instructions_of("duplo_tower.ldr", "duplo");
  instructions_of("system_tower.ldr", "system");
  const std::string duplo = index_of("duplo");
  const std::string system = index_of("system");
  // A unit cell's top face: 40 x 40 LDU, a level of 24 up in DUPLO; 20 x 20, 8 up in System.
  EXPECT_NE(duplo.find("points=\"0.0,-24.0 34.6,-4.0 0.0,16.0 -34.6,-4.0\""), std::string::npos);
  EXPECT_NE(system.find("points=\"0.0,-8.0 17.3,2.0 0.0,12.0 -17.3,2.0\""), std::string::npos);
  EXPECT_EQ(system.find("points=\"0.0,-24.0 "), std::string::npos);
  // Studs: 11.7 LDU across the middle of a DUPLO cell, 6 of a System one (projected: r sqrt(3/2)).
  EXPECT_NE(duplo.find("rx=\"14.3\""), std::string::npos);
  EXPECT_NE(system.find("rx=\"7.3\""), std::string::npos);
  EXPECT_EQ(system.find("rx=\"14.3\""), std::string::npos);
  // The new brick's outline scales with the picture.
  EXPECT_NE(duplo.find("stroke=\"#E0007A\" stroke-width=\"3\""), std::string::npos);
  EXPECT_NE(system.find("stroke=\"#E0007A\" stroke-width=\"1.5\""), std::string::npos);
}

// The twins' bricks are the same studs and bricks, so the System pictures frame the same
// drawing at half the size: the whole tower, its top back corner included, at any height.
TEST_F(ViewSystemCli, SystemPicturesAreTheirDuploTwinsAtHalfSize) {
  instructions_of("duplo_tower.ldr", "duplo");
  instructions_of("system_tower.ldr", "system");
  const auto duplo = view_boxes(index_of("duplo"));
  const auto system = view_boxes(index_of("system"));
  ASSERT_EQ(duplo.size(), 3U);
  ASSERT_EQ(system.size(), 3U);
  for (std::size_t k = 0; k < 3; ++k) {
    for (std::size_t v = 0; v < 4; ++v) {
      EXPECT_NEAR(system[k][v], duplo[k][v] / 2, 0.11) << "figure " << k + 1 << ", view box value " << v;
    }
  }
  // The top back corner of the top brick (stud cell 4,4, projected to x 0) and its stud are in
  // the frame: the top face's back corner at y = (4 + 4) pitch / 2 - 3 bricks, less the margin.
  EXPECT_LE(duplo[0][1], 8 * 20.0 - 144 - 16);
  EXPECT_LE(system[0][1], 8 * 10.0 - 72 - 8);
}

}  // namespace
