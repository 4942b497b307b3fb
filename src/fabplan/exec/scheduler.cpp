#include "fabplan/exec/scheduler.hpp"

#include <algorithm>
#include <limits>
#include <sstream>
#include <utility>

#include "fabplan/exec/schedule_results.hpp"

namespace fabplan::exec {

using detail::kStartOpening;
using detail::StepMotion;
using robot::Joints;

SchedulePolicy policy_for(const ExecutionOptions& options, Waiting waiting, bool defer_picks) {
  SchedulePolicy policy;
  policy.waiting = waiting;
  policy.defer_picks = defer_picks;
  policy.robot_choice = options.reassign ? RobotChoice::kFirstFree : RobotChoice::kFixed;
  return policy;
}

Scheduler::Scheduler(const cell::CellDescription& cell, const Eigen::Isometry3d& cell_from_plate,
                     const std::vector<Job>& jobs, const ExecutionOptions& options, SchedulePolicy policy)
    : cell_(cell),
      jobs_(jobs),
      options_(options),
      policy_(policy),
      robots_(cell.robots.size()),
      lookahead_(robots_ > 1 ? policy.lookahead : 1),
      runner_(cell, cell_from_plate, options, out_.issues),
      motions_(jobs.size()),
      clearance_(runner_, cell, motions_),
      conflicts_(cell, jobs, options),
      opening_(robots_, kStartOpening),
      free_(robots_, 0.0),
      holding_(robots_, 0),
      due_(robots_, 0),
      aim_(robots_, -1),
      done_(jobs.size(), 0),
      above_place_(jobs.size(), std::vector<std::optional<RobotShape>>(robots_)) {
  for (const cell::RobotSpec& spec : cell.robots) {
    q_.push_back(spec.home);
    base_at_.push_back((cell_from_plate.inverse() * spec.base).translation().head<2>());
  }
  out_.robot_of.resize(jobs.size());
  out_.parallel.resize(jobs.size());
  out_.waypoints.resize(jobs.size());
  make_units();
  pending_.resize(units_.size());
  for (std::size_t u = 0; u < units_.size(); ++u) pending_[u] = u;
}

// ---- The units: a pick with the place of what it lifts, or a step alone.

// A pick whose place comes later goes in just before it (with defer_picks) where it commutes with the
// steps between, all of other robots (a plan for several robots may have one robot hold a part for
// long, idle, while the others work).
void Scheduler::make_units() {
  std::vector<int> place_of(jobs_.size(), -1);
  for (std::size_t k = 0; k < jobs_.size(); ++k) {
    if (jobs_[k].pick_job >= 0) place_of[static_cast<std::size_t>(jobs_[k].pick_job)] = static_cast<int>(k);
  }
  std::vector<char> in_unit(jobs_.size(), 0);
  for (std::size_t k = 0; k < jobs_.size(); ++k) {
    if (in_unit[k]) continue;
    const int p = jobs_[k].action == StepAction::kPick ? place_of[k] : -1;
    if (p > static_cast<int>(k) &&
        (p == static_cast<int>(k) + 1 || (policy_.defer_picks && deferrable(k, static_cast<std::size_t>(p))))) {
      units_.push_back({k, static_cast<std::size_t>(p)});
      in_unit[static_cast<std::size_t>(p)] = 1;
      deferred_ = deferred_ || p > static_cast<int>(k) + 1;
    } else {
      units_.push_back({k, std::nullopt});
    }
  }
  // In the plan's order of each unit's last step.
  std::stable_sort(units_.begin(), units_.end(), [](const Unit& a, const Unit& b) { return a.last() < b.last(); });
  place_follows_.assign(jobs_.size(), 0);
  for (const Unit& u : units_) place_follows_[u.first] = u.second ? 1 : 0;
}

bool Scheduler::deferrable(std::size_t pick, std::size_t place) const {
  for (std::size_t j = pick + 1; j < place; ++j) {
    if (jobs_[j].robot == jobs_[pick].robot || conflicts_.conflict(pick, j)) return false;
  }
  return true;
}

bool Scheduler::depends(const Unit& later, const Unit& earlier) const {
  for (std::size_t b : {later.first, later.last()}) {
    for (std::size_t a : {earlier.first, earlier.last()}) {
      if (jobs_[b].pick_job == static_cast<int>(a) || conflicts_.conflict(a, b)) return true;
    }
  }
  return false;
}

// Unit pending_[slot] commutes with the earlier units still waiting.
bool Scheduler::ready(std::size_t slot) const {
  for (std::size_t j = 0; j < slot; ++j) {
    if (depends(units_[pending_[slot]], units_[pending_[j]])) return false;
  }
  return true;
}

// The units weighed for the robots' work and waiting: one beyond those that may go in next.
std::size_t Scheduler::weighed() const { return std::min(lookahead_ + 1, pending_.size()); }

// ---- Which robot takes a unit.

// How far a job's first contact lies from robot r's base, across the plate.
double Scheduler::reach(std::size_t r, const Job& job) const {
  return (job.tcp_candidates.front().translation().head<2>() - base_at_[r]).norm();
}

void Scheduler::mark_due() {
  std::fill(due_.begin(), due_.end(), 0);
  for (std::size_t i = 0; i < weighed(); ++i) {
    const Job& job = jobs_[units_[pending_[i]].first];
    if (reassigning() && job.action == StepAction::kPick && job.pick_job < 0) {
      for (std::size_t r = 0; r < robots_; ++r) due_[r] = due_[r] || !holding_[r];  // any free robot may take it
    } else {
      due_[job.pick_job >= 0 ? out_.robot_of[static_cast<std::size_t>(job.pick_job)] : job.robot] = 1;
    }
  }
}

// The robots unit pending_[slot] may run on now (none: not now).
std::vector<std::size_t> Scheduler::robots_for(std::size_t slot) const {
  const std::size_t k = units_[pending_[slot]].first;
  const Job& job = jobs_[k];
  std::vector<std::size_t> choices;
  if (job.pick_job >= 0) {
    choices.push_back(out_.robot_of[static_cast<std::size_t>(job.pick_job)]);
  } else if (reassigning() && job.action == StepAction::kPick) {
    choices = free_robots_for(k, job);
  } else if (job.action == StepAction::kPlace || !holding_[job.robot]) {
    choices.push_back(job.robot);
  }
  if (choices.empty() && slot == 0) choices.push_back(job.robot);
  return choices;
}

// The free robots that may take pick k when picks are reassigned.
std::vector<std::size_t> Scheduler::free_robots_for(std::size_t k, const Job& job) const {
  std::vector<std::size_t> choices;
  // A pick that a robot waits above is that robot's.
  const auto aimer = std::find(aim_.begin(), aim_.end(), static_cast<int>(k));
  for (std::size_t r = 0; r < robots_; ++r) {
    if (!holding_[r] && (aimer == aim_.end() || aimer - aim_.begin() == static_cast<std::ptrdiff_t>(r)))
      choices.push_back(r);
  }
  // A magazine serves the free robot nearest it (and any about as near): a robot that
  // reaches across for another's magazine crosses the other's way to its own.
  if (job.from_feeder && choices.size() > 1 && !job.tcp_candidates.empty()) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t r : choices) nearest = std::min(nearest, reach(r, job));
    std::erase_if(choices, [&](std::size_t r) { return reach(r, job) > policy_.about_as_near * nearest; });
  }
  return choices;
}

// ---- Where a robot waits.

// Of the picks among the units weighed, other than `except` and those the others wait above, the
// one robot r may run that lies nearest its base (the one it is likeliest to get).
int Scheduler::next_pick(std::size_t r, int except) const {
  int nearest = -1;
  double distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < weighed(); ++i) {
    const int k = static_cast<int>(units_[pending_[i]].first);
    const Job& next = jobs_[units_[pending_[i]].first];
    bool aimed = false;
    for (std::size_t o = 0; o < robots_; ++o) aimed = aimed || (o != r && aim_[o] == k);
    if (next.action != StepAction::kPick || next.pick_job >= 0 || k == except || aimed || next.tcp_candidates.empty() ||
        (!reassigning() && next.robot != r))
      continue;
    const double d = reach(r, next);
    if (d < distance) {
      nearest = k;
      distance = d;
    }
  }
  return nearest;
}

// Whether robot r resting at `at` keeps clear of the places still waiting (but its own and that
// of the pick it would wait for): of the tool columns, and of the other robots above them.
bool Scheduler::out_of_the_way(std::size_t r, const Joints& at, std::size_t own, std::size_t next) {
  RobotShape rest;
  runner_.shape_resting(r, at, 0, rest);
  for (std::size_t u : pending_) {
    for (std::size_t b : {units_[u].first, units_[u].last()}) {
      if (jobs_[b].action != StepAction::kPlace || b == own || jobs_[b].pick_job == static_cast<int>(next)) continue;
      if (conflicts_.in_tool_column(rest.box_bounds, b)) return false;
      for (std::size_t o = 0; o < robots_; ++o) {
        if (o == r) continue;
        std::optional<RobotShape>& there = above_place_[b][o];
        if (!there) {
          there.emplace();
          if (auto qo = runner_.above_contact(jobs_[b], o, cell_.robots[o].home))
            runner_.shape_resting(o, *qo, 0, *there);
        }
        if (!there->boxes.empty() && touch(rest, *there, policy_.keep_out_m)) return false;
      }
    }
  }
  return true;
}

// With several robots, a robot that has let go of its parts, or that holds them for a later step,
// leaves the plate to the others; with `stage` (aside or its home), a pick whose place must wait
// for the others ends there, holding its parts (see stage_if_sooner).
Scheduler::Park Scheduler::park_for(std::size_t k, const Job& on, const Joints& q0,
                                    const std::optional<Joints>& stage) {
  Park park;
  if (robots_ < 2) return park;
  // Making room is needless while no other robot has work coming (a plan that leaves one idle).
  bool others_due = false;
  for (std::size_t o = 0; o < robots_; ++o) others_due = others_due || (o != on.robot && due_[o]);
  if (on.action == StepAction::kPlace && others_due) park = park_after_place(k, on, q0);
  if (on.action == StepAction::kPick && !place_follows_[k]) park.at = runner_.aside_of(on.robot);
  if (stage) park.at = stage;
  return park;
}

// Where a robot that has let go of its parts waits, by the policy's way of waiting.
Scheduler::Park Scheduler::park_after_place(std::size_t k, const Job& on, const Joints& q0) {
  const std::size_t r = on.robot;
  if (policy_.waiting == Waiting::kHome) return {runner_.home_of(r), -1};
  const int next = next_pick(r, on.pick_job);
  const std::size_t spared = next >= 0 ? static_cast<std::size_t>(next) : k;
  std::optional<Joints> ready;
  if (next >= 0) ready = runner_.above_contact(jobs_[spared], r, q0);
  if (ready && out_of_the_way(r, *ready, k, spared)) return {ready, next};  // no way home and back
  if (policy_.waiting == Waiting::kAboveNextPickElseHome && out_of_the_way(r, runner_.home_of(r), k, spared))
    return {runner_.home_of(r), -1};
  return {runner_.aside_of(r), -1};
}

// ---- Timing a step.

// Job k on robot r from q0, with `extra` standing beyond the plan's parts; its issues kept apart.
Scheduler::Attempt Scheduler::attempt(std::size_t k, std::size_t r, const Joints& q0, double opening0,
                                      const std::vector<Box>& extra, const std::optional<Joints>& stage) {
  Job on = jobs_[k];
  on.robot = r;
  on.standing.insert(on.standing.end(), extra.begin(), extra.end());
  const std::size_t mark = out_.issues.size();
  const Park park = park_for(k, on, q0, stage);
  Attempt a{runner_.plan_step(on, q0, opening0, park.at), {}, 0, park.aim};
  using ParkedAt = Waypoints::ParkedAt;
  if (park.at) {
    a.motion.waypoints.parked_at = park.aim >= 0                    ? ParkedAt::kAboveNextPick
                                   : *park.at == runner_.home_of(r) ? ParkedAt::kHome
                                                                    : ParkedAt::kAside;
  }
  a.issues.assign(out_.issues.begin() + static_cast<std::ptrdiff_t>(mark), out_.issues.end());
  out_.issues.resize(mark);
  return a;
}

// The earliest start from `from` that keeps the contact order and the clearance.
double Scheduler::earliest(std::size_t k, std::size_t r, Attempt& a, double from) const {
  const StepMotion& m = a.motion;
  if (m.candidate < 0 || robots_ < 2) return from;
  double others_end = 0;  // once the others have done all they are scheduled to do, only their rest poses remain
  for (std::size_t u = 0; u < jobs_.size(); ++u) {
    if (!done_[u] || out_.robot_of[u] == r) continue;
    others_end = std::max(others_end, out_.parallel[u].end);
    if (motions_[u].candidate >= 0 && conflicts_.conflict(u, k))
      from = std::max(from, out_.parallel[u].grip - m.descend);
  }
  const StartSearch& search = policy_.start;
  for (double start = from; start <= std::max(from + search.give_up_s, others_end + search.retry_s);
       start += search.retry_s) {
    if (!clearance_.clash(r, m, start)) return start;
  }
  std::ostringstream why;
  why << cell_.robots[r].name << " would wait more than " << search.give_up_s
      << " s for the other robots to clear its way, and they stay in it";
  a.issues.push_back({jobs_[k].index, why.str()});
  return from;
}

// What stands when step `at` of unit u runs out of plan order, beyond what the plan had standing
// then: parts set down by later steps already scheduled, parts not yet lifted by earlier steps
// still waiting (but u's own).
std::vector<Box> Scheduler::out_of_order(std::size_t at, const Unit& u) const {
  std::vector<Box> extra;
  for (std::size_t k = 0; k < jobs_.size(); ++k) {
    const bool later_done = k > at && done_[k] && jobs_[k].action == StepAction::kPlace;
    const bool earlier_waiting = k < at && k != u.first && !done_[k] && jobs_[k].action == StepAction::kPick;
    if (!later_done && !earlier_waiting) continue;
    if (later_done && motions_[k].candidate >= 0) {
      conflicts_.parts_at(k, static_cast<std::size_t>(motions_[k].candidate), extra);
    } else if (earlier_waiting) {
      const std::vector<Box>& lying = conflicts_.parts_at_first_contact(k);
      extra.insert(extra.end(), lying.begin(), lying.end());
    }
  }
  return extra;
}

Scheduler::Extra Scheduler::extra_of(std::size_t slot) const {
  const Unit& unit = units_[pending_[slot]];
  return Extra{out_of_order(unit.first, unit), unit.second ? out_of_order(*unit.second, unit) : std::vector<Box>()};
}

// Unit pending_[slot] on robot r (with `stage`, see park_for), timed; none where it would run out
// of the plan's order and not be clean.
std::optional<Scheduler::Option> Scheduler::option(std::size_t slot, std::size_t r, const Extra& extra,
                                                   const std::optional<Joints>& stage) {
  const Unit& unit = units_[pending_[slot]];
  Option o{slot, r, attempt(unit.first, r, q_[r], opening_[r], extra.first, stage), std::nullopt};
  if (unit.second)
    o.second = attempt(*unit.second, r, o.first.motion.end, o.first.motion.end_opening, extra.second, std::nullopt);
  // Out of the plan's order only where the motions stay clean.
  if (slot > 0 && !clean(o)) return std::nullopt;
  o.first.start = earliest(unit.first, r, o.first, free_[r]);
  if (o.second) o.second->start = earliest(*unit.second, r, *o.second, end_of(o.first));
  // ... and only where the other robots let it through.
  if (slot > 0 && !clean(o)) return std::nullopt;
  return o;
}

// ---- Choosing the next unit.

bool Scheduler::clean(const Option& o) { return o.first.issues.empty() && (!o.second || o.second->issues.empty()); }

// Reached before not reached, then clean before colliding, then the earliest start (a robot
// that can get going takes the work rather than wait for one that would finish it sooner),
// then the earliest end.
std::tuple<bool, bool, double, double> Scheduler::rank(const Option& o) {
  const Attempt& end = o.second ? *o.second : o.first;
  return std::tuple(o.first.motion.candidate < 0 || (o.second && o.second->motion.candidate < 0),
                    !o.first.issues.empty() || (o.second && !o.second->issues.empty()), o.first.start,
                    end.start + end.motion.duration);
}

// Of the next `lookahead` units, on the robots each may run on, the best ranked (the first of equals).
std::optional<Scheduler::Option> Scheduler::best_option() {
  std::optional<Option> best;
  for (std::size_t i = 0; i < std::min(lookahead_, pending_.size()); ++i) {
    if (!ready(i)) continue;
    const std::vector<std::size_t> choices = robots_for(i);
    if (choices.empty()) continue;
    const Extra extra = extra_of(i);
    for (std::size_t r : choices) {
      std::optional<Option> o = option(i, r, extra, std::nullopt);
      if (o && (!best || rank(*o) < rank(*best))) best = std::move(o);
    }
  }
  return best;
}

// A robot whose place must wait for the others may wait aside or at its home with its parts
// instead of above where it took them (which can be in the others' way): where its place then
// ends sooner. Tried for the option chosen only (it starts as early either way).
void Scheduler::stage_if_sooner(Option& best) {
  if (robots_ < 2 || !best.second || best.second->start <= end_of(best.first) || !clean(best)) return;
  const std::size_t slot = best.slot;
  const std::size_t r = best.robot;
  const Extra extra = extra_of(slot);
  for (const Joints& at : {runner_.aside_of(r), runner_.home_of(r)}) {
    std::optional<Option> staged = option(slot, r, extra, at);
    if (staged && clean(*staged) && end_of(*staged->second) < end_of(*best.second)) best = std::move(*staged);
  }
}

void Scheduler::commit(std::size_t k, std::size_t r, Attempt& a) {
  const Job& job = jobs_[k];
  out_.issues.insert(out_.issues.end(), a.issues.begin(), a.issues.end());
  out_.robot_of[k] = r;
  q_[r] = a.motion.end;
  opening_[r] = a.motion.end_opening;
  holding_[r] = job.action == StepAction::kPick ? 1 : 0;
  aim_[r] = a.aim;
  out_.parallel[k] = {
      job.index, job.action, r, job.parts, a.start, a.start + a.motion.grip, a.start + a.motion.duration};
  free_[r] = a.start + a.motion.duration;
  out_.waypoints[k] = a.motion.waypoints;
  motions_[k] = std::move(a.motion);
  done_[k] = 1;
  out_.order.push_back(k);
  clearance_.add(k, r, a.start);
  release_shapes();
}

// Every later step starts once its robot is free, so the clearance check never again looks at a
// motion over before all robots are free: its shapes go (where it leaves its robot stays).
void Scheduler::release_shapes() {
  const double horizon = *std::min_element(free_.begin(), free_.end());
  for (std::size_t j : out_.order) {
    if (!motions_[j].shapes.empty() && out_.parallel[j].end < horizon)
      std::vector<RobotShape>().swap(motions_[j].shapes);
  }
}

Execution Scheduler::run() {
  while (!pending_.empty()) {
    mark_due();
    std::optional<Option> best = best_option();  // the first unit pending is always ready, on some robot
    stage_if_sooner(*best);
    const Unit& unit = units_[pending_[best->slot]];
    commit(unit.first, best->robot, best->first);
    if (best->second) commit(*unit.second, best->robot, *best->second);
    pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(best->slot));
  }
  detail::complete_execution(runner_, cell_, jobs_, motions_, detail::RobotsAtTheEnd{q_, opening_, free_}, options_,
                             out_);
  return std::move(out_);
}

}  // namespace fabplan::exec
