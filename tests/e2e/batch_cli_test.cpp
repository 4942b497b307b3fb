// End-to-end: `fabplan batch` plans many structures, each in a process of its own, one record
// per structure; a second run skips what is recorded, and shards split the input between them.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_helpers.hpp"

namespace {

using namespace fabplan::e2e;  // NOLINT(google-build-using-namespace): the e2e helpers
using nlohmann::json;

class BatchCli : public CliTest {
 protected:
  std::vector<json> records(const std::string& file) const {
    std::vector<json> out;
    std::ifstream in(path(file));
    for (std::string line; std::getline(in, line);) out.push_back(json::parse(line));
    return out;
  }
  static std::set<std::string> keys(const std::vector<json>& recs) {
    std::set<std::string> out;
    for (const json& r : recs) out.insert(r["structure"].get<std::string>());
    return out;
  }
};

const std::string kList =
    "# seeds of the built-in house, a model of the editors' examples, and a file that is not there\n"
    "@house.ldr --scatter 1\n"
    "@house.ldr --scatter 2\n"
    "\n"
    "@diamond.ldr --scatter 3\n" +
    kSource + "/examples/editors/farm.ldr --scatter 6\n" + "nosuch.ldr\n";

TEST_F(BatchCli, OneRecordPerStructureWithItsOutcome) {
  write_file(path("list.txt"), kList);
  const Result r = fabplan({"batch", path("list.txt"), "--jsonl", path("out.jsonl"), "-j", "2"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.out.find("5 structure(s) run, 0 recorded before"), std::string::npos) << r.out;
  const std::vector<json> recs = records("out.jsonl");
  ASSERT_EQ(recs.size(), 5u);
  for (const json& rec : recs) {
    const std::string key = rec["structure"];
    if (key.starts_with("@")) {
      EXPECT_EQ(rec["status"], "solved") << rec;
      EXPECT_TRUE(rec["buildable"].get<bool>()) << rec;
      EXPECT_EQ(rec["steps"].get<int>(), 2 * rec["picks"].get<int>()) << rec;
      EXPECT_GT(rec["expanded"].get<int>(), 0) << rec;
    } else {
      EXPECT_EQ(rec["status"], "invalid_input") << rec;
      EXPECT_EQ(rec["exit"], kExitBadInput) << rec;
      EXPECT_FALSE(rec["buildable"].get<bool>()) << rec;
      const std::string reason = rec["reason"];
      EXPECT_NE(
          reason.find(key.starts_with("nosuch") ? "nosuch.ldr: cannot read the file" : "farm.ldr:10: 31021p01.dat"),
          std::string::npos)
          << rec;
    }
  }
}

TEST_F(BatchCli, ASecondRunSkipsWhatIsRecordedAndShardsSplitTheInput) {
  write_file(path("list.txt"), kList);
  Result r = fabplan({"batch", path("list.txt"), "--jsonl", path("a.jsonl"), "--shard", "1/2"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  r = fabplan({"batch", path("list.txt"), "--jsonl", path("b.jsonl"), "--shard", "2/2"});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  const std::set<std::string> a = keys(records("a.jsonl"));
  const std::set<std::string> b = keys(records("b.jsonl"));
  EXPECT_EQ(a.size(), 3u);  // positions 0, 2 and 4 of the five structures
  EXPECT_EQ(b.size(), 2u);
  for (const std::string& k : a) EXPECT_FALSE(b.contains(k)) << k;
  // Both shards into one file: the second run adds only what the first did not record.
  r = fabplan({"batch", path("list.txt"), "--jsonl", path("a.jsonl")});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.out.find("2 structure(s) run, 3 recorded before, of 5"), std::string::npos) << r.out;
  EXPECT_EQ(records("a.jsonl").size(), 5u);
  // A last record cut short (a batch stopped mid-write) is run again.
  std::ofstream(path("a.jsonl"), std::ios::app) << R"({"structure": "@house.ldr --sca)";
  r = fabplan({"batch", path("list.txt"), "--jsonl", path("a.jsonl")});
  ASSERT_EQ(r.status, kExitSolved) << show(r);
  EXPECT_NE(r.out.find("0 structure(s) run, 5 recorded before"), std::string::npos) << r.out;
  EXPECT_EQ(records("a.jsonl").size(), 5u);
}

TEST_F(BatchCli, AFolderOfModelsAndBadBatchInput) {
  const Result folder = fabplan({"batch", kSource + "/examples/system", "--jsonl", path("sys.jsonl"), "--", "--feeders",
                                 "auto", "--cell", kCells + "/system-one-robot.json"});
  ASSERT_EQ(folder.status, kExitSolved) << show(folder);
  const std::vector<json> recs = records("sys.jsonl");
  ASSERT_EQ(recs.size(), 3u);  // block, mixed, ring
  for (const json& rec : recs) EXPECT_EQ(rec["status"], "solved") << rec;
  write_file(path("bad.txt"), "@house.ldr\n--scatter 2\n");
  Result r = fabplan({"batch", path("bad.txt"), "--jsonl", path("x.jsonl")});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("bad.txt:2: a line starts with its model, not an option"), std::string::npos) << r.err;
  write_file(path("list.txt"), kList);
  write_file(path("x.jsonl"), "not a record\n");
  r = fabplan({"batch", path("list.txt"), "--jsonl", path("x.jsonl")});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("x.jsonl:1: not a record of fabplan batch"), std::string::npos) << r.err;
  r = fabplan({"batch", path("bad.txt"), "--jsonl", path("y.jsonl"), "--shard", "3/2"});
  EXPECT_EQ(r.status, kExitBadInput) << show(r);
  EXPECT_NE(r.err.find("K/N needs 1 <= K <= N"), std::string::npos) << r.err;
}

}  // namespace
