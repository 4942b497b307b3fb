// The core and the search on a toy domain (blocks on a table), without DUPLO.

#include "toy_domain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <queue>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "fabplan/search/best_first_search.hpp"
#include "fabplan/search/successor_generator.hpp"
#include "test_paths.hpp"

namespace fabplan::toy {
namespace {

using search::SearchConfig;
using search::SearchLimits;
using search::SearchResult;
using search::SearchStatus;
using search::StopReason;

SearchConfig paper_config() {
  SearchConfig c;
  c.name = "paper";
  c.bottom_up = true;
  c.deadlock_prediction = true;
  c.heuristic_weight = 1.0;
  c.paper_edge_weights = true;
  c.domain_hints = false;
  return c;
}

SearchConfig fast_config() {
  SearchConfig c = paper_config();
  c.name = "fast";
  c.heuristic_weight = 5.0;
  c.domain_hints = true;  // the toy's skills ignore it
  return c;
}

SearchConfig unit_config() {
  SearchConfig c = paper_config();
  c.name = "astar-unit";
  c.bottom_up = false;
  c.paper_edge_weights = false;
  return c;
}

// The successors of a situation computed from the modules directly (not through
// SuccessorGenerator), with the skill index set as the search sets it.
struct Edge {
  ProcessAction action;
  ManipulatorSet manipulators;
  Situation next;
};

std::vector<Edge> edges(PlanningProblem& p, const Situation& s) {
  std::vector<Edge> out;
  p.model->load(s);
  for (std::size_t k = 0; k < p.skills.size(); ++k) {
    std::vector<ProcessAction> actions;
    p.skills[k]->propose(s, actions);
    for (ProcessAction& a : actions) {
      a.skill = static_cast<std::uint16_t>(k);
      std::vector<ManipulatorSet> sets;
      p.manipulator_module->assign(a, s, occupied_manipulators(s, *p.attributes), sets);
      for (const ManipulatorSet& m : sets) {
        Transition t;
        if (!p.skills[k]->apply(a, m, t)) continue;
        out.push_back(Edge{a, m, s.changed(t.removes, t.establishes, *p.attributes)});
      }
    }
  }
  return out;
}

// Plays the plan from the initial situation; every step must be one the modules
// offer, from the situation the search gives before it.
::testing::AssertionResult replays(PlanningProblem& p, const std::vector<search::PlanStep>& steps,
                                   Situation* final_situation = nullptr) {
  std::vector<Situation> before;  // what the search's walk gives before each step
  search::for_each_step(p, steps, [&](const search::PlanStep&, const Situation& s) { before.push_back(s); });
  Situation s = p.initial;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const search::PlanStep& step = steps[i];
    if (step.action.skill >= p.skills.size()) return ::testing::AssertionFailure() << "step " << i << ": bad skill";
    bool offered = false;
    for (const Edge& e : edges(p, s)) {
      if (e.action == step.action && e.manipulators == step.manipulators) offered = true;
    }
    if (!offered) return ::testing::AssertionFailure() << "step " << i << " is not offered by the modules";
    if (!(before[i] == s)) return ::testing::AssertionFailure() << "step " << i << ": another situation before it";
    Transition t;
    if (!p.skills[step.action.skill]->apply(step.action, step.manipulators, t)) {
      return ::testing::AssertionFailure() << "step " << i << " cannot be applied";
    }
    s = s.changed(t.removes, t.establishes, *p.attributes);
  }
  if (final_situation) *final_situation = s;
  if (!is_goal(s, p.goal, *p.attributes)) return ::testing::AssertionFailure() << "final situation is not the goal";
  return ::testing::AssertionSuccess();
}

struct BfsResult {
  int length = -1;            // shortest plan, -1 when none
  std::size_t reachable = 0;  // situations reachable from the initial one
};

BfsResult brute_force(PlanningProblem& p, bool stop_at_goal) {
  BfsResult r;
  std::unordered_map<Situation, int, SituationHash> depth;
  std::queue<Situation> queue;
  depth.emplace(p.initial, 0);
  queue.push(p.initial);
  while (!queue.empty()) {
    Situation s = queue.front();
    queue.pop();
    const int d = depth.at(s);
    if (is_goal(s, p.goal, *p.attributes)) {
      if (r.length < 0) r.length = d;
      if (stop_at_goal) break;
    }
    for (Edge& e : edges(p, s)) {
      if (depth.emplace(e.next, d + 1).second) queue.push(std::move(e.next));
    }
  }
  r.reachable = depth.size();
  return r;
}

// Random arrangement of all blocks into towers (fixed generator).
Towers random_towers(int blocks, std::mt19937& rng) {
  std::vector<PartIndex> order;
  for (PartIndex b = 0; b < blocks; ++b) order.push_back(b);
  std::shuffle(order.begin(), order.end(), rng);
  Towers towers;
  std::bernoulli_distribution new_tower(0.4);
  for (PartIndex b : order) {
    if (towers.empty() || new_tower(rng)) towers.emplace_back();
    towers.back().push_back(b);
  }
  return towers;
}

constexpr PartIndex kA = 0;
constexpr PartIndex kB = 1;
constexpr PartIndex kC = 2;

TEST(ToyDomain, ModelAndSkills) {
  BlocksDomain d(3);
  const ManipulatorId g = d.first_gripper();
  ASSERT_NE(g, kNoManipulator);
  const Situation s = d.situation({{kA, kB}, {}}, {{kC, g}});
  d.model().load(s);
  EXPECT_EQ(d.model().below(kA), d.table_part());
  EXPECT_EQ(d.model().below(kB), kA);
  EXPECT_EQ(d.model().below(kC), kNoPart);
  EXPECT_EQ(d.model().holder(kC), g);
  EXPECT_FALSE(d.model().clear(kA));
  EXPECT_TRUE(d.model().clear(kB));
  EXPECT_FALSE(d.model().clear(kC));
  std::vector<ProcessAction> picks;
  d.pick().propose(s, picks);
  ASSERT_EQ(picks.size(), 1u);
  EXPECT_EQ(picks[0].parameters<Move>().block, kB);
  std::vector<ProcessAction> places;
  d.place().propose(s, places);
  EXPECT_EQ(places.size(), 2u);  // onto the table, onto b
  // The only gripper is busy: the pick gets no manipulators, the place gets the
  // holder.
  std::vector<ManipulatorSet> sets;
  d.gripper_module().assign(picks[0], s, occupied_manipulators(s, d.attributes()), sets);
  EXPECT_TRUE(sets.empty());
  d.gripper_module().assign(places[0], s, occupied_manipulators(s, d.attributes()), sets);
  ASSERT_EQ(sets.size(), 1u);
  EXPECT_TRUE(sets[0].contains(g));
}

TEST(ToyDomain, IncludesNoDuploHeader) {
  for (const char* file : {"/tests/search/toy_domain.hpp", "/tests/search/toy_domain_test.cpp"}) {
    std::ifstream in(std::string(fabplan::test_paths::kSourceDir) + file);
    ASSERT_TRUE(in) << file;
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("#include", 0) == 0) {
        EXPECT_EQ(line.find("duplo"), std::string::npos) << file << ": " << line;
      }
    }
  }
}

TEST(ToySearch, PaperReversesThreeTowerOptimally) {
  BlocksDomain d(3);
  PlanningProblem p = d.problem(d.situation({{kA, kB, kC}}), d.situation({{kC, kB, kA}}));
  const SearchResult r = search::best_first_search(p, paper_config(), SearchLimits{});
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  EXPECT_EQ(r.stop, StopReason::kNone);
  EXPECT_EQ(r.steps.size(), 6u);
  EXPECT_DOUBLE_EQ(r.plan_cost, 6.0);
  EXPECT_TRUE(replays(p, r.steps));
  EXPECT_EQ(brute_force(p, true).length, 6);
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    EXPECT_EQ(r.steps[i].action.kind, i % 2 == 0 ? kPick : kPlace) << i;
  }
  // Statistics are filled.
  EXPECT_GT(r.stats.expanded, 0u);
  EXPECT_GE(r.stats.generated, r.stats.expanded);
  EXPECT_GE(r.stats.search_ms, 0.0);
  EXPECT_EQ(r.stats.initial_estimate, 6);
  EXPECT_EQ(r.stats.best_estimate, 0);
  EXPECT_EQ(r.stats.pruned, 0u);
  EXPECT_GT(r.stats.peak_memory_bytes, 0u);
  const std::string text = search::to_text(r.stats);
  EXPECT_EQ(text.rfind("Expanded " + std::to_string(r.stats.expanded) + " situation(s)", 0), 0u) << text;
}

TEST(ToySearch, FastFindsAPlanThatReplays) {
  BlocksDomain d(4);
  PlanningProblem p = d.problem(d.situation({{0, 1, 2, 3}}), d.situation({{3, 2}, {1, 0}}));
  const SearchResult r = search::best_first_search(p, fast_config(), SearchLimits{});
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  EXPECT_TRUE(replays(p, r.steps));
  EXPECT_GE(static_cast<int>(r.steps.size()), brute_force(p, true).length);
  EXPECT_GT(r.stats.expanded, 0u);
  EXPECT_GE(r.stats.generated, r.stats.expanded);
  EXPECT_GE(r.stats.search_ms, 0.0);
}

TEST(ToySearch, InitialGoalNeedsNoStep) {
  BlocksDomain d(2);
  PlanningProblem p = d.problem(d.situation({{kA}, {kB}}), d.situation({{kB}, {kA}}));
  const SearchResult r = search::best_first_search(p, paper_config(), SearchLimits{});
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  EXPECT_TRUE(r.steps.empty());
  EXPECT_EQ(r.stats.expanded, 0u);
  EXPECT_EQ(r.stats.initial_estimate, 0);
}

// Paper A* against breadth-first search on random small instances, one and two
// robots.
TEST(ToySearch, PaperLengthIsOptimalOnRandomInstances) {
  std::mt19937 rng(7u);
  for (int instance = 0; instance < 24; ++instance) {
    const int blocks = 2 + instance % 3;  // 2..4
    const int robots = 1 + (instance / 3) % 2;
    BlocksDomain d(blocks, robots);
    const Towers from = random_towers(blocks, rng);
    const Towers to = random_towers(blocks, rng);
    PlanningProblem p = d.problem(d.situation(from), d.situation(to));
    const int optimal = brute_force(p, true).length;
    ASSERT_GE(optimal, 0);
    for (const SearchConfig& config : {paper_config(), fast_config(), unit_config()}) {
      const SearchResult r = search::best_first_search(p, config, SearchLimits{});
      ASSERT_EQ(r.status, SearchStatus::kSolved) << config.name << " instance " << instance;
      EXPECT_TRUE(replays(p, r.steps)) << config.name << " instance " << instance;
      // The paper's estimate changes by at most 1 per pick or place here, so
      // its edge weights are 1 and its A* is optimal in steps. The unit-cost
      // estimate without bottom-up may overestimate (a place removes a grasp
      // and adds a goal).
      if (config.name == "paper") {
        EXPECT_DOUBLE_EQ(r.plan_cost, static_cast<double>(optimal)) << instance;
        EXPECT_EQ(static_cast<int>(r.steps.size()), optimal) << config.name << " instance " << instance;
      } else {
        EXPECT_GE(static_cast<int>(r.steps.size()), optimal) << config.name << " instance " << instance;
      }
    }
  }
}

TEST(ToySearch, MaxStatesOneStopsTheSearch) {
  BlocksDomain d(3);
  PlanningProblem p = d.problem(d.situation({{kA, kB, kC}}), d.situation({{kC, kB, kA}}));
  SearchLimits limits;
  limits.max_states = 1;
  const SearchResult r = search::best_first_search(p, paper_config(), limits);
  EXPECT_EQ(r.status, SearchStatus::kLimitReached);
  EXPECT_EQ(r.stop, StopReason::kMaxStates);
  EXPECT_EQ(r.stats.expanded, 1u);
  EXPECT_TRUE(r.steps.empty());
  EXPECT_STREQ(search::to_string(r.stop), "max-states");
  EXPECT_STREQ(search::to_string(r.status), "limit_reached");
}

TEST(ToySearch, MemoryAndTimeLimitsStopTheSearch) {
  BlocksDomain d(3);
  PlanningProblem p = d.problem(d.situation({{kA, kB, kC}}), d.situation({{kC, kB, kA}}));
  SearchLimits memory;
  memory.max_memory_bytes = 1;
  SearchResult r = search::best_first_search(p, paper_config(), memory);
  EXPECT_EQ(r.status, SearchStatus::kLimitReached);
  EXPECT_EQ(r.stop, StopReason::kMemoryLimit);
  EXPECT_EQ(r.stats.expanded, 1u);
  SearchLimits time;
  time.time_limit_s = 0.0;  // already over when the first situation is popped
  r = search::best_first_search(p, paper_config(), time);
  EXPECT_EQ(r.status, SearchStatus::kLimitReached);
  EXPECT_EQ(r.stop, StopReason::kTimeLimit);
  EXPECT_EQ(r.stats.expanded, 0u);
}

// The goal needs a ghost block on the table, which no skill ever moves.
TEST(ToySearch, UnreachableGoalGivesNoPlanAfterExpandingEverything) {
  BlocksDomain d(3, 1, /*ghosts=*/1);
  Situation goal = d.situation({{kC, kB, kA}});
  const std::vector<AttributeId> ghost_on_table{d.on(d.ghost(0), d.table_part())};
  goal = goal.changed({}, ghost_on_table, d.attributes());
  PlanningProblem p = d.problem(d.situation({{kA, kB, kC}}), goal);
  const BfsResult bfs = brute_force(p, false);
  ASSERT_EQ(bfs.length, -1);
  for (const SearchConfig& config : {paper_config(), fast_config(), unit_config()}) {
    const SearchResult r = search::best_first_search(p, config, SearchLimits{});
    EXPECT_EQ(r.status, SearchStatus::kNoPlan) << config.name;
    EXPECT_EQ(r.stop, StopReason::kNone) << config.name;
    EXPECT_TRUE(r.steps.empty()) << config.name;
    // Every reachable situation is expanded once (consistent estimate, weight
    // 1).
    if (config.name == "paper") {
      EXPECT_EQ(r.stats.expanded, bfs.reachable) << config.name;
      EXPECT_EQ(r.stats.reopened, 0u) << config.name;
    }
    EXPECT_GE(r.stats.expanded, bfs.reachable) << config.name;
  }
}

class RejectAll final : public SituationFilter {
 public:
  [[nodiscard]] std::string_view name() const override { return "test.reject-all"; }
  [[nodiscard]] bool rejects(const Situation&, const ProcessAction&, const Situation&) const override {
    ++calls;
    return true;
  }
  mutable int calls = 0;
};

TEST(ToySearch, FilterThatRejectsEverythingGivesNoPlan) {
  BlocksDomain d(3);
  PlanningProblem p = d.problem(d.situation({{kA, kB, kC}}), d.situation({{kC, kB, kA}}));
  RejectAll filter;
  p.filters.push_back(&filter);
  const SearchResult r = search::best_first_search(p, paper_config(), SearchLimits{});
  EXPECT_EQ(r.status, SearchStatus::kNoPlan);
  EXPECT_EQ(r.stats.expanded, 1u);
  EXPECT_EQ(r.stats.generated, 0u);
  EXPECT_EQ(r.stats.pruned, 1u);  // only c can be picked, by the only gripper
  EXPECT_EQ(filter.calls, 1);

  // Without deadlock prediction the filters are not asked.
  SearchConfig no_filters = paper_config();
  no_filters.deadlock_prediction = false;
  filter.calls = 0;
  const SearchResult r2 = search::best_first_search(p, no_filters, SearchLimits{});
  EXPECT_EQ(r2.status, SearchStatus::kSolved);
  EXPECT_EQ(r2.stats.pruned, 0u);
  EXPECT_EQ(filter.calls, 0);
}

// Scripted mock skills that count their calls.
class CountingSkill final : public SkillModule {
 public:
  explicit CountingSkill(const SkillModule& inner) : inner_(&inner) {}
  [[nodiscard]] std::string_view name() const override { return "test.counting"; }
  void propose(const Situation& s, std::vector<ProcessAction>& out) const override {
    ++proposes;
    inner_->propose(s, out);
  }
  bool apply(const ProcessAction& a, const ManipulatorSet& m, Transition& out) const override {
    ++applies;
    return inner_->apply(a, m, out);
  }
  mutable int proposes = 0;
  mutable int applies = 0;

 private:
  const SkillModule* inner_;
};

// Proposes one scripted action per call that can never be applied.
class ScriptedSkill final : public SkillModule {
 public:
  [[nodiscard]] std::string_view name() const override { return "test.scripted"; }
  void propose(const Situation&, std::vector<ProcessAction>& out) const override {
    ++proposes;
    ProcessAction a;
    a.kind = 99;
    a.behaviours = kBehaviourGrasp;
    out.push_back(a);
  }
  bool apply(const ProcessAction& a, const ManipulatorSet&, Transition&) const override {
    ++applies;
    EXPECT_EQ(a.kind, 99);
    EXPECT_EQ(a.skill,
              2);  // the generator numbers skills by their place in the problem
    return false;
  }
  mutable int proposes = 0;
  mutable int applies = 0;
};

TEST(ToySearch, ProposeIsCalledOncePerExpandedSituationPerSkill) {
  BlocksDomain d(3);
  CountingSkill pick(d.pick());
  CountingSkill place(d.place());
  ScriptedSkill scripted;
  for (const SearchConfig& config : {paper_config(), fast_config()}) {
    pick.proposes = place.proposes = scripted.proposes = scripted.applies = 0;
    PlanningProblem p = d.problem(d.situation({{kA, kB, kC}}), d.situation({{kB}, {kA, kC}}));
    p.skills = {&pick, &place, &scripted};
    const int loads_before = d.model().loads();
    const SearchResult r = search::best_first_search(p, config, SearchLimits{});
    ASSERT_EQ(r.status, SearchStatus::kSolved) << config.name;
    const auto expanded = static_cast<int>(r.stats.expanded);
    EXPECT_GT(expanded, 0);
    EXPECT_EQ(pick.proposes, expanded) << config.name;
    EXPECT_EQ(place.proposes, expanded) << config.name;
    EXPECT_EQ(scripted.proposes, expanded) << config.name;
    // One load per expansion, and one per step when the search derives the plan's situations.
    EXPECT_EQ(d.model().loads() - loads_before, expanded + static_cast<int>(r.steps.size())) << config.name;
    // The scripted action gets one manipulator set per free gripper and is
    // never a successor.
    EXPECT_LE(scripted.applies, expanded);
    EXPECT_GT(scripted.applies, 0);
    EXPECT_TRUE(replays(p, r.steps)) << config.name;  // after counting: replays() proposes too
  }
}

// Applies only what it proposed since the model last loaded a situation: it
// breaks the modules' contract (apply depends on earlier calls), so the search
// cannot follow its plan once more to give the steps' situations.
class ForgetfulSkill final : public SkillModule {
 public:
  ForgetfulSkill(const SkillModule& inner, const BlocksModel& model) : inner_(&inner), model_(&model) {}
  [[nodiscard]] std::string_view name() const override { return "test.forgetful"; }
  void propose(const Situation& s, std::vector<ProcessAction>& out) const override {
    proposed_at_ = model_->loads();
    inner_->propose(s, out);
  }
  bool apply(const ProcessAction& a, const ManipulatorSet& m, Transition& out) const override {
    return proposed_at_ == model_->loads() && inner_->apply(a, m, out);
  }

 private:
  const SkillModule* inner_;
  const BlocksModel* model_;
  mutable int proposed_at_ = -1;
};

TEST(ToySearch, APlanThatDoesNotFollowAgainIsALogicError) {
  BlocksDomain d(3);
  ForgetfulSkill place(d.place(), d.model());
  PlanningProblem p = d.problem(d.situation({{kA, kB, kC}}), d.situation({{kC, kB, kA}}));
  p.skills = {&d.pick(), &place};
  EXPECT_THROW((void)search::best_first_search(p, paper_config(), SearchLimits{}), std::logic_error);
}

TEST(ToySearch, SuccessorGeneratorCountsOnceAndRespectsBusyGripper) {
  BlocksDomain d(3);
  const ManipulatorId g = d.first_gripper();
  PlanningProblem p = d.problem(d.situation({{kA}, {kB}}, {{kC, g}}), d.situation({{kA, kB, kC}}));
  CountingSkill pick(d.pick());
  CountingSkill place(d.place());
  p.skills = {&pick, &place};
  search::SuccessorGenerator generator(p, true);
  std::vector<search::Successor> out;
  EXPECT_EQ(generator.expand(p.initial, out), 0u);
  EXPECT_EQ(pick.proposes, 1);
  EXPECT_EQ(place.proposes, 1);
  EXPECT_EQ(pick.applies,
            0);               // the only gripper holds c: picks get no manipulators
  ASSERT_EQ(out.size(), 3u);  // c onto the table, onto a, onto b
  for (const search::Successor& s : out) {
    EXPECT_EQ(s.action.kind, kPlace);
    EXPECT_EQ(s.action.skill, 1);
    EXPECT_FALSE(s.situation.contains(d.holding(kC, g)));
    EXPECT_TRUE(s.situation.contains(d.on(kC, s.action.parameters<Move>().support)));
  }
}

}  // namespace
}  // namespace fabplan::toy
