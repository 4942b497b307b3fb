#pragma once
// The paper's steps 2-4 for one situation: skills propose process actions,
// manipulator modules assign manipulator sets, skills compute the resulting
// situations, filters drop the doomed ones.

#include <cstdint>
#include <vector>

#include "fabplan/core/planning_problem.hpp"

namespace fabplan::search {

struct Successor {
  ProcessAction action;
  ManipulatorSet manipulators;
  Situation situation;
};

class SuccessorGenerator {
 public:
  SuccessorGenerator(PlanningProblem& problem, bool use_filters) : problem_(&problem), use_filters_(use_filters) {}

  // Replaces `out` with the successors of `situation`; returns how many the filters dropped.
  std::uint64_t expand(const Situation& situation, std::vector<Successor>& out);

  // Into `out`, the situation that `action` with `manipulators` leads to from
  // `situation`, as expand computes it (it loads the model; no filter is
  // asked); false when the skill cannot apply it there.
  bool follow(const Situation& situation, const ProcessAction& action, const ManipulatorSet& manipulators,
              Situation& out);

 private:
  PlanningProblem* problem_;
  bool use_filters_;
  std::vector<ProcessAction> actions_;
  std::vector<ManipulatorSet> sets_;
  Transition transition_;
  std::vector<Situation> spare_;  // storage of earlier successors, for the next children
};

}  // namespace fabplan::search
