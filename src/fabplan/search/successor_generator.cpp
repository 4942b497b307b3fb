#include "fabplan/search/successor_generator.hpp"

namespace fabplan::search {

std::uint64_t SuccessorGenerator::expand(const Situation& situation, std::vector<Successor>& out) {
  for (Successor& s : out) spare_.push_back(std::move(s.situation));
  out.clear();
  PlanningProblem& p = *problem_;
  p.model->load(situation);
  const ManipulatorMask busy = occupied_manipulators(situation, *p.attributes);
  std::uint64_t pruned = 0;
  for (std::size_t s = 0; s < p.skills.size(); ++s) {
    actions_.clear();
    p.skills[s]->propose(situation, actions_);
    for (ProcessAction& action : actions_) {
      action.skill = static_cast<std::uint16_t>(s);
      sets_.clear();
      p.manipulator_module->assign(action, situation, busy, sets_);
      for (const ManipulatorSet& set : sets_) {
        transition_.clear();
        if (!p.skills[s]->apply(action, set, transition_)) continue;
        Situation child;
        if (!spare_.empty()) {
          child = std::move(spare_.back());
          spare_.pop_back();
        }
        situation.change_into(transition_.removes, transition_.establishes, *p.attributes, child);
        bool rejected = false;
        if (use_filters_) {
          for (const SituationFilter* filter : p.filters) {
            if (filter->rejects(situation, action, child)) {
              rejected = true;
              break;
            }
          }
        }
        if (rejected) {
          ++pruned;
          spare_.push_back(std::move(child));
          continue;
        }
        out.push_back(Successor{action, set, std::move(child)});
      }
    }
  }
  return pruned;
}

bool SuccessorGenerator::follow(const Situation& situation, const ProcessAction& action,
                                const ManipulatorSet& manipulators, Situation& out) {
  PlanningProblem& p = *problem_;
  p.model->load(situation);
  transition_.clear();
  if (action.skill >= p.skills.size() || !p.skills[action.skill]->apply(action, manipulators, transition_)) {
    return false;
  }
  situation.change_into(transition_.removes, transition_.establishes, *p.attributes, out);
  return true;
}

}  // namespace fabplan::search
