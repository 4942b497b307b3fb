// Every input the fuzzers found a crash with (fuzz/regressions/<target>/) and every seed of their
// corpora (fuzz/corpus/<target>/) through the same entry functions the fuzz targets call: none
// may end in anything but acceptance or an InputError. Files ending in ".open" are known findings
// whose fix is under way; they are skipped (and listed) until the fix lands and the suffix goes.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "fabplan/core/input_error.hpp"
#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/ldraw.hpp"
#include "fuzz_entries.hpp"
#include "test_paths.hpp"

namespace fabplan::fuzz {

// The target's name in test names and messages (found by GoogleTest through ADL).
void PrintTo(const FuzzTarget& target, std::ostream* out) { *out << target.name; }

namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The files of one target's folder under fuzz/<kind>/, sorted, or none when it does not exist.
std::vector<fs::path> inputs_of(const std::string& kind, std::string_view target) {
  const fs::path folder = fs::path(test_paths::kSourceDir) / "fuzz" / kind / std::string(target);
  std::vector<fs::path> files;
  if (!fs::is_directory(folder)) return files;
  for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool is_open_finding(const fs::path& file) { return file.extension() == ".open"; }

// Runs every file through the target; returns how many ran.
int run_all(const FuzzTarget& target, const std::vector<fs::path>& files) {
  int ran = 0;
  for (const fs::path& file : files) {
    if (is_open_finding(file)) {
      std::cout << "skipped (open finding): " << file.string() << "\n";
      continue;
    }
    SCOPED_TRACE(file.string());
    EXPECT_NO_THROW(static_cast<void>(target.run(read_bytes(file))));
    ++ran;
  }
  return ran;
}

class FuzzInputs : public ::testing::TestWithParam<FuzzTarget> {};

TEST_P(FuzzInputs, EveryRegressionEndsCleanly) {
  static_cast<void>(run_all(GetParam(), inputs_of("regressions", GetParam().name)));
}

TEST_P(FuzzInputs, EveryCorpusSeedEndsCleanly) {
  // Each target's corpus is seeded: an empty or missing folder would test nothing.
  EXPECT_GT(run_all(GetParam(), inputs_of("corpus", GetParam().name)), 0);
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzInputs, ::testing::ValuesIn(fuzz_targets().begin(), fuzz_targets().end()),
                         [](const ::testing::TestParamInfo<FuzzTarget>& target) {
                           return std::string(target.param.name);
                         });

// The seeds are meant to reach past the readers: most of them must be accepted, so a reader
// that starts refusing everything fails here rather than leaving the fuzzers in its first lines.
TEST(FuzzCorpus, MostSeedsAreAccepted) {
  for (const FuzzTarget& target : fuzz_targets()) {
    int accepted = 0;
    int total = 0;
    for (const fs::path& file : inputs_of("corpus", target.name)) {
      ++total;
      if (target.run(read_bytes(file)) == Outcome::kAccepted) ++accepted;
    }
    EXPECT_GE(2 * accepted, total) << target.name << ": " << accepted << " of " << total << " seeds accepted";
  }
}

TEST(FuzzEntries, ThePipelineRefusesLargeInputsEarly) {
  EXPECT_EQ(run_plan_pipeline(std::string(kMaxPipelineBytes + 1, ' ')), Outcome::kRejected);
}

// fuzz/regressions/ldraw_reader/brick-far-beyond-int-range.ldr: a brick 1e44 LDU from the plate
// is refused by name, where its grid level used to be converted to int with undefined behaviour.
TEST(FuzzFindings, ABrickFarBeyondTheIntRangeIsRefused) {
  const fs::path file =
      fs::path(test_paths::kSourceDir) / "fuzz/regressions/ldraw_reader/brick-far-beyond-int-range.ldr";
  const studgrid::LdrawModel model = studgrid::parse_ldraw(read_bytes(file), "far.ldr");
  try {
    static_cast<void>(studgrid::make_scene_layout(model, studgrid::PartCatalogue::builtin()));
    FAIL() << "the far brick was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.reason().find("too far from the base plate (along Y)"), std::string::npos) << e.reason();
  }
}

}  // namespace
}  // namespace fabplan::fuzz
