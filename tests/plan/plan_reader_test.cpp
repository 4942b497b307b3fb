// The plan file's one reader and one writer: a plan the planner makes reads back
// to the same document and writes to the same JSON, and every malformed field is
// bad input that names the field.

#include <gtest/gtest.h>

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fabplan/core/input_error.hpp"
#include "fabplan/plan/plan_reader.hpp"
#include "fabplan/plan/plan_writer.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/sim/plan_file.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "test_paths.hpp"

namespace fabplan::plan {
namespace {

using nlohmann::json;

const std::string kExamples = std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/";

// "red-2x4/1" as one token of a JSON pointer.
std::string pointer_token(const std::string& id) {
  std::string out;
  for (char c : id) out += c == '/' ? std::string("~1") : std::string(1, c);
  return out;
}

// The house planned from its scene, and from feeders onto an empty plate, as plan files.
json house_plan(bool feeders) {
  static const studgrid::PartCatalogue catalogue = studgrid::PartCatalogue::builtin();
  studgrid::Layout scene =
      studgrid::make_scene_layout(studgrid::read_ldraw_file(kExamples + "house-scene.ldr"), catalogue);
  const studgrid::Layout goal =
      studgrid::make_goal_layout(studgrid::read_ldraw_file(kExamples + "house.ldr"), catalogue, scene.plate);
  studgrid::StudGridOptions options;
  if (feeders) {
    scene.bricks.clear();
    options.feeders = studgrid::feeders_for(goal);
  }
  const auto run = studgrid::plan_stud_grid(goal, scene, *search::find_config("fast"), search::SearchLimits{}, options);
  EXPECT_EQ(run.plan.status, studgrid::PlanStatus::kSolved) << run.plan.reason;
  return sim::plan_to_json(*run.problem, run.plan, sim::PlanFileInfo{"house.ldr", "house-scene.ldr", {}, 0.5, {}});
}

TEST(PlanReader, RoundTripWriteReadWriteIsEqual) {
  for (const bool feeders : {false, true}) {
    const json written = house_plan(feeders);
    const PlanDocument doc = read_plan(written, "plan.json");
    EXPECT_EQ(doc.status, PlanStatus::kSolved);
    ASSERT_EQ(doc.steps.size(), 52u);
    EXPECT_EQ(doc.steps[0].action, PlanAction::kPick);
    EXPECT_EQ(doc.steps[1].action, PlanAction::kPlace);
    EXPECT_EQ(doc.steps[1].target, PlaceTarget::kGoal);
    EXPECT_EQ(doc.steps[0].feeder.has_value(), feeders);
    EXPECT_EQ(write_plan(doc), written);
    EXPECT_EQ(read_plan_text(write_plan_text(doc), "plan.json"), doc);
  }
}

TEST(PlanReader, OptionsRoundTripAndAreChecked) {
  json written = house_plan(false);
  written["options"] = {{"at", {3, 4}},      {"parts", "extra.tsv"}, {"grasp", "multi"},
                        {"feeders", "auto"}, {"robots", 2},          {"skip_parts", {"unknown", "31021p01.dat"}}};
  const PlanDocument doc = read_plan(written, "plan.json");
  ASSERT_TRUE(doc.options.has_value());
  EXPECT_EQ(doc.options->at, (std::array<int, 2>{3, 4}));
  EXPECT_EQ(doc.options->parts_file, "extra.tsv");
  EXPECT_EQ(doc.options->robots, 2);
  EXPECT_EQ(doc.options->skip_parts, (std::vector<std::string>{"unknown", "31021p01.dat"}));
  EXPECT_EQ(write_plan(doc), written);
  EXPECT_EQ(read_plan_options(written, "plan.json"), doc.options);
  struct Case {
    std::string field, value, message;
  };
  for (const Case& c : std::vector<Case>{
           {"/options/at", "[1]", "options.at: must be a stud cell [I, J], not [1]"},
           {"/options/grasp", "\"both\"", "options.grasp: must be \"single\" or \"multi\", not \"both\""},
           {"/options/robots", "0", "options.robots: must be a robot count, not 0"},
           {"/options/skip_parts", "\"unknown\"",
            "options.skip_parts: must be a list of part names or \"unknown\", not \"unknown\""},
           {"/options/skip_parts/1", "7", "options.skip_parts[1]: must be a string, not 7"},
           {"/options/speed", "1",
            "options.speed: unknown option (known: at, parts, grasp, feeders, cell, robots, skip_parts)"},
       }) {
    json broken = written;
    broken[json::json_pointer(c.field)] = json::parse(c.value);
    try {
      static_cast<void>(read_plan(broken, "broken.json"));
      ADD_FAILURE() << c.field << ": read without an error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.reason(), c.message) << c.field;
    }
  }
}

TEST(PlanReader, IntegralNumbersAreWrittenAsIntegers) {
  const json written = house_plan(false);
  const json& pose = written["steps"][1]["poses"].begin().value();
  for (const json& v : pose["position"]) EXPECT_TRUE(v.is_number_integer()) << pose;
  for (const json& v : pose["matrix"]) EXPECT_TRUE(v.is_number_integer()) << pose;
  EXPECT_TRUE(written["stats"]["expanded"].is_number_integer());
}

TEST(PlanReader, ScheduledStepsKeepTheirTimes) {
  json written = house_plan(false);
  written["steps"][0]["start_s"] = 0.0;
  written["steps"][0]["end_s"] = 2.5;
  const PlanDocument doc = read_plan(written, "plan.json");
  EXPECT_EQ(doc.steps[0].start_s, 0.0);
  EXPECT_EQ(doc.steps[0].end_s, 2.5);
  EXPECT_EQ(write_plan(doc), written);
}

// Every malformed field is named, with what it must be.
TEST(PlanReader, EveryMalformedFieldIsNamed) {
  const json plan = house_plan(true);
  struct Case {
    std::string field, value, message;
  };
  const std::vector<Case> cases = {
      {"/schema", "1", "schema: must be \"fabplan.plan/1\""},
      {"/goal_file", "null", "goal_file: must be a string, not null"},
      {"/scene_file", "3", "scene_file: must be a string, not 3"},
      {"/status", "\"done\"", "status: must be solved, no_plan, limit_reached or invalid_input, not \"done\""},
      {"/reason", "[]", "reason: must be a string, not []"},
      {"/config", "false", "config: must be a string, not false"},
      {"/cell", "[]", "cell: must be an object, not []"},
      {"/cell", "null", "cell: must be an object, not null"},
      {"/cell/manipulators", "{}", "cell.manipulators: must be a list, not {}"},
      {"/cell/manipulators/0/name", "1", "cell.manipulators[0].name: must be a string, not 1"},
      {"/cell/manipulators/1/kind", "\"arm\"",
       "cell.manipulators[1].kind: must be \"robot\" or \"gripper\", not \"arm\""},
      {"/cell/manipulators/1/mounted_on", "2", "cell.manipulators[1].mounted_on: must be a string, not 2"},
      {"/cell/feeders/0/part", "null", "cell.feeders[0].part: must be a string, not null"},
      {"/cell/feeders/0/color", "\"red\"", "cell.feeders[0].color: must be an LDraw colour code, not \"red\""},
      {"/cell/feeders/0/count", "-1", "cell.feeders[0].count: must be a whole number or null, not -1"},
      {"/parts", "{}", "parts: must be a list, not {}"},
      {"/parts/0/id", "7", "parts[0].id: must be a string, not 7"},
      {"/parts/0/color", "1.5", "parts[0].color: must be an LDraw colour code, not 1.5"},
      {"/parts/0/goal_line", "\"12\"", "parts[0].goal_line: must be a line number or null, not \"12\""},
      {"/steps", "{}", "steps: must be a list, not {}"},
      {"/steps", "\"none\"", "steps: must be a list, not \"none\""},
      {"/steps/0", "5", "steps[0]: must be an object, not 5"},
      {"/steps/4/index", "\"5\"", "steps[4].index: must be a step number, not \"5\""},
      {"/steps/4/index", "0", "steps[4].index: must be a step number, not 0"},
      {"/steps/2/action", "\"drop\"", "steps[2].action: must be \"pick\" or \"place\", not \"drop\""},
      {"/steps/1/manipulators", "true", "steps[1].manipulators: must be a list of strings, not true"},
      {"/steps/1/manipulators/0", "true", "steps[1].manipulators: must be a string, not true"},
      {"/steps/1/grip", "\"7\"", "steps[1].grip: must be an object, not \"7\""},
      {"/steps/1/grip/part", "7", "steps[1].grip.part: must be a string, not 7"},
      {"/steps/1/grip/axis", "\"y\"", "steps[1].grip.axis: must be \"x\" or \"z\", not \"y\""},
      {"/steps/0/feeder", "1", "steps[0].feeder: must be a string, not 1"},
      {"/steps/0/parts", "[]", "steps[0].parts: must name at least the gripped part"},
      {"/steps/0/parts", "7", "steps[0].parts: must be a list of strings, not 7"},
      {"/steps/0/parts/0", "null", "steps[0].parts: must be a string, not null"},
      {"/steps/1/target", "\"aside\"", "steps[1].target: must be \"goal\" or \"intermediate\", not \"aside\""},
      {"/steps/1/poses", "[]", "steps[1].poses: must be an object, not []"},
      {"/steps/3/start_s", "\"0\"", "steps[3].start_s: must be a number, not \"0\""},
      {"/stats/expanded", "-3", "stats.expanded: must be a whole number, not -3"},
      {"/stats/search_ms", "\"fast\"", "stats.search_ms: must be a number, not \"fast\""},
  };
  for (const Case& c : cases) {
    json broken = plan;
    broken[json::json_pointer(c.field)] = json::parse(c.value);
    try {
      static_cast<void>(read_plan(broken, "broken.json"));
      ADD_FAILURE() << c.field << ": read without an error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "broken.json") << c.field;
      EXPECT_EQ(e.reason(), c.message) << c.field;
    }
  }
  // Missing fields, and a pose that is not one.
  const std::string place_part = plan["steps"][1]["parts"][0].get<std::string>();
  const std::vector<std::pair<std::string, std::string>> missing = {
      {"/goal_file", "goal_file: missing"},
      {"/steps/1/grip", "steps[1].grip: missing"},
      {"/steps/0/grip/axis", "steps[0].grip.axis: missing"},
      {"/steps/1/poses", "steps[1].poses: missing"},
      {"/steps/1/poses/" + pointer_token(place_part) + "/position",
       "steps[1].poses." + place_part + ".position: missing"},
      {"/steps/1/target", "steps[1].target: missing"},
      {"/steps/1/poses/" + pointer_token(place_part) + "/matrix", "steps[1].poses." + place_part + ".matrix: missing"},
  };
  for (const auto& [field, message] : missing) {
    json broken = plan;
    const json::json_pointer pointer(field);
    broken[pointer.parent_pointer()].erase(pointer.back());
    try {
      static_cast<void>(read_plan(broken, "broken.json"));
      ADD_FAILURE() << field << ": read without an error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.reason(), message) << field;
    }
  }
  json broken = plan;
  broken["steps"][1]["poses"][place_part]["position"] = json::array({1, 2});
  EXPECT_THROW(static_cast<void>(read_plan(broken, "broken.json")), InputError);
  try {
    static_cast<void>(read_plan(broken, "broken.json"));
  } catch (const InputError& e) {
    EXPECT_EQ(e.reason(), "steps[1].poses." + place_part + ".position: must be a list of 3 numbers, not [1,2]");
  }
  broken = plan;
  broken["steps"][1]["poses"][place_part]["matrix"] = "identity";
  try {
    static_cast<void>(read_plan(broken, "broken.json"));
    ADD_FAILURE() << "a matrix \"identity\" read without an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.reason(), "steps[1].poses." + place_part + ".matrix: must be a list of 9 numbers, not \"identity\"");
  }
  // Not a plan at all.
  for (const auto& [doc, message] :
       std::vector<std::pair<json, std::string>>{{json::array(), "the file: must hold a JSON object, not array"},
                                                 {json(), "the file: must hold a JSON object, not null"}}) {
    try {
      static_cast<void>(read_plan(doc, "broken.json"));
      ADD_FAILURE() << doc << " read without an error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.reason(), message);
    }
  }
}

TEST(PlanReader, NotJsonNamesTheLine) {
  try {
    static_cast<void>(read_plan_text("{\n\"schema\": \n}", "bad.json"));
    ADD_FAILURE() << "read without an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.line(), 3);
  }
}

}  // namespace
}  // namespace fabplan::plan
