#include "cell/execution.hpp"

#include <algorithm>
#include <cstddef>
#include <future>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "cell/clearance.hpp"
#include "cell/schedule_results.hpp"
#include "cell/step_conflicts.hpp"
#include "cell/step_motion.hpp"

namespace fabplan::cell {
namespace {

using detail::Clearance;
using detail::complete_execution;
using detail::kStartOpening;
using detail::RobotsAtTheEnd;
using detail::Runner;
using detail::StepConflicts;
using detail::StepMotion;
using robot::Joints;

constexpr double kRetry = 0.025;       // s between the start times tried for a step that would clash
constexpr std::size_t kLookahead = 6;  // units of the plan weighed at once for the parallel schedule
constexpr double kKeepOut = 0.1;       // m a robot waiting for its next pick keeps from the others above their places
constexpr double kAboutAsNear = 1.2;   // a magazine this much farther from a robot than from the nearest is not its
constexpr double kGiveUp = 30;  // s of waiting (or till the others are done) after which a clash is reported instead

struct Scheduled {
  Execution execution;
  bool deferred = false;  // some pick went in just before its place, later than in the plan
};

Scheduled schedule(const CellDescription& cell, const Eigen::Isometry3d& cell_from_plate, const std::vector<Job>& jobs,
                   const ExecutionOptions& options, Waiting waiting, bool defer) {
  Scheduled scheduled;
  Execution& out = scheduled.execution;
  Runner runner(cell, cell_from_plate, options, out.issues);
  const std::size_t robots = cell.robots.size();
  std::vector<Joints> q(robots);
  std::vector<double> opening(robots, kStartOpening);
  for (std::size_t r = 0; r < robots; ++r) q[r] = cell.robots[r].home;
  std::vector<StepMotion> motions;
  out.robot_of.resize(jobs.size());

  // In parallel. Steps go into the schedule one unit at a time (a pick with the place of what it
  // lifts, or a step alone): of the next kLookahead units in plan order, the one that starts first (then ends first),
  // among those that commute with the earlier ones still waiting (see `conflict`) and whose
  // motions clear what then really stands. A step starts when its robot is free, once the
  // contacts of the scheduled steps it does not commute with are done (so a brick goes in after
  // what it stands on), at the first time, tried in kRetry steps, from which its robot keeps
  // kClearance from the others along its motion and after.
  motions.resize(jobs.size());
  out.parallel.resize(jobs.size());
  out.waypoints.resize(jobs.size());
  Clearance clearance(runner, cell, motions);
  // The units: a pick with the place of what it lifts, or a step alone. A pick whose place comes
  // later goes in just before it (with `defer`) where it commutes with the steps between, all of other robots
  // (a plan for several robots may have one robot hold a part for long, idle, while the others work).
  const StepConflicts conflicts(cell, jobs, options);
  struct Unit {
    std::size_t first = 0;
    std::optional<std::size_t> second;  // the place of what the pick lifts
    [[nodiscard]] std::size_t last() const { return second ? *second : first; }
  };
  std::vector<int> place_of(jobs.size(), -1);
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    if (jobs[k].pick_job >= 0) place_of[static_cast<std::size_t>(jobs[k].pick_job)] = static_cast<int>(k);
  }
  auto deferrable = [&](std::size_t k, std::size_t p) {
    for (std::size_t j = k + 1; j < p; ++j) {
      if (jobs[j].robot == jobs[k].robot || conflicts.conflict(k, j)) return false;
    }
    return true;
  };
  std::vector<Unit> units;
  std::vector<char> in_unit(jobs.size(), 0);
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    if (in_unit[k]) continue;
    const int p = jobs[k].action == StepAction::kPick ? place_of[k] : -1;
    if (p > static_cast<int>(k) &&
        (p == static_cast<int>(k) + 1 || (defer && deferrable(k, static_cast<std::size_t>(p))))) {
      units.push_back({k, static_cast<std::size_t>(p)});
      in_unit[static_cast<std::size_t>(p)] = 1;
      scheduled.deferred = scheduled.deferred || p > static_cast<int>(k) + 1;
    } else {
      units.push_back({k, std::nullopt});
    }
  }
  // In the plan's order of each unit's last step.
  std::stable_sort(units.begin(), units.end(), [](const Unit& a, const Unit& b) { return a.last() < b.last(); });
  std::vector<char> place_follows(jobs.size(), 0);  // per job: a pick whose unit goes on with its place
  for (const Unit& u : units) place_follows[u.first] = u.second ? 1 : 0;
  auto depends = [&](const Unit& later, const Unit& earlier) {
    for (std::size_t b : {later.first, later.last()}) {
      for (std::size_t a : {earlier.first, earlier.last()}) {
        if (jobs[b].pick_job == static_cast<int>(a) || conflicts.conflict(a, b)) return true;
      }
    }
    return false;
  };
  std::vector<double> free(robots, 0.0);
  std::vector<char> holding(robots, 0);
  std::vector<char> due(robots, 0);  // robots with work among the units weighed now (set in the loop)
  std::vector<char> done(jobs.size(), 0);
  const std::size_t lookahead = robots > 1 ? kLookahead : 1;
  std::vector<std::size_t> pending(units.size());  // units not yet scheduled, in plan order
  for (std::size_t u = 0; u < units.size(); ++u) pending[u] = u;
  std::vector<int> aim(robots, -1);      // per robot: the pick it waits above since its latest place
  std::vector<Eigen::Vector2d> base_at;  // per robot: where its base stands over the plate
  for (const RobotSpec& spec : cell.robots)
    base_at.push_back((cell_from_plate.inverse() * spec.base).translation().head<2>());
  // How far a job's first contact lies from robot r's base, across the plate.
  auto reach = [&](std::size_t r, const Job& job) {
    return (job.tcp_candidates.front().translation().head<2>() - base_at[r]).norm();
  };
  // Of the picks among the units weighed at once, other than `except` and those the others wait
  // above, the one robot r may run that lies nearest its base (the one it is likeliest to get).
  auto next_pick = [&](std::size_t r, int except) -> int {
    int nearest = -1;
    double distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < std::min(lookahead + 1, pending.size()); ++i) {
      const int k = static_cast<int>(units[pending[i]].first);
      const Job& next = jobs[units[pending[i]].first];
      bool aimed = false;
      for (std::size_t o = 0; o < robots; ++o) aimed = aimed || (o != r && aim[o] == k);
      if (next.action != StepAction::kPick || next.pick_job >= 0 || k == except || aimed ||
          next.tcp_candidates.empty() || (!options.reassign && next.robot != r))
        continue;
      const double d = reach(r, next);
      if (d < distance) {
        nearest = k;
        distance = d;
      }
    }
    return nearest;
  };
  // Whether robot r resting at `at` keeps clear of the places still waiting (but its own and that
  // of the pick it would wait for): of the tool columns, and of the other robots above them.
  std::vector<std::vector<std::optional<RobotShape>>> above_place(jobs.size(),
                                                                  std::vector<std::optional<RobotShape>>(robots));
  auto out_of_the_way = [&](std::size_t r, const Joints& at, std::size_t own, std::size_t next) {
    RobotShape rest;
    runner.shape_resting(r, at, 0, rest);
    for (std::size_t u : pending) {
      for (std::size_t b : {units[u].first, units[u].last()}) {
        if (jobs[b].action != StepAction::kPlace || b == own || jobs[b].pick_job == static_cast<int>(next)) continue;
        if (conflicts.in_tool_column(rest.box_bounds, b)) return false;
        for (std::size_t o = 0; o < robots; ++o) {
          if (o == r) continue;
          std::optional<RobotShape>& there = above_place[b][o];
          if (!there) {
            there.emplace();
            if (auto qo = runner.above_contact(jobs[b], o, cell.robots[o].home))
              runner.shape_resting(o, *qo, 0, *there);
          }
          if (!there->boxes.empty() && touch(rest, *there, kKeepOut)) return false;
        }
      }
    }
    return true;
  };
  struct Attempt {
    StepMotion motion;
    std::vector<Issue> issues;
    double start = 0;
    int aim = -1;  // the pick it then waits above
  };
  // With `stage` (aside or its home), a pick whose place must wait for the others ends there,
  // holding its parts, out of the way of the others' work (see the options below).
  auto attempt = [&](std::size_t k, std::size_t r, const Joints& q0, double opening0, const std::vector<Box>& extra,
                     std::optional<Joints> stage = std::nullopt) {
    Job on = jobs[k];
    on.robot = r;
    on.standing.insert(on.standing.end(), extra.begin(), extra.end());
    const std::size_t mark = out.issues.size();
    // With several robots, a robot that has let go of its parts, or that holds them for a later
    // step, leaves the plate to the others.
    const bool holds_on = on.action == StepAction::kPick && !place_follows[k];
    std::optional<Joints> park;
    int aimed_at = -1;
    // Making room is needless while no other robot has work coming (a plan that leaves one idle).
    bool others_due = false;
    for (std::size_t o = 0; o < robots; ++o) others_due = others_due || (o != r && due[o]);
    if (robots > 1 && on.action == StepAction::kPlace && others_due && waiting == Waiting::kHome) {
      park = runner.home_of(r);
    } else if (robots > 1 && on.action == StepAction::kPlace && others_due) {
      const int next = next_pick(r, on.pick_job);
      const std::size_t spared = next >= 0 ? static_cast<std::size_t>(next) : k;
      std::optional<Joints> ready;
      if (next >= 0) ready = runner.above_contact(jobs[spared], r, q0);
      if (ready && out_of_the_way(r, *ready, k, spared)) {
        park = ready;  // no way home and back
        aimed_at = next;
      } else if (waiting == Waiting::kAboveNextPickElseHome && out_of_the_way(r, runner.home_of(r), k, spared)) {
        park = runner.home_of(r);
      } else {
        park = runner.aside_of(r);
      }
    }
    if (robots > 1 && holds_on) park = runner.aside_of(r);
    if (robots > 1 && stage) park = stage;
    Attempt a{runner.plan_step(on, q0, opening0, park), {}, 0, aimed_at};
    using ParkedAt = Waypoints::ParkedAt;
    if (park) {
      a.motion.waypoints.parked_at = aimed_at >= 0                ? ParkedAt::kAboveNextPick
                                     : *park == runner.home_of(r) ? ParkedAt::kHome
                                                                  : ParkedAt::kAside;
    }
    a.issues.assign(out.issues.begin() + static_cast<std::ptrdiff_t>(mark), out.issues.end());
    out.issues.resize(mark);
    return a;
  };
  // The earliest start from `from` that keeps the contact order and the clearance.
  auto earliest = [&](std::size_t k, std::size_t r, Attempt& a, double from) {
    const StepMotion& m = a.motion;
    if (m.candidate < 0 || robots < 2) return from;
    double others_end = 0;  // once the others have done all they are scheduled to do, only their rest poses remain
    for (std::size_t u = 0; u < jobs.size(); ++u) {
      if (!done[u] || out.robot_of[u] == r) continue;
      others_end = std::max(others_end, out.parallel[u].end);
      if (motions[u].candidate >= 0 && conflicts.conflict(u, k))
        from = std::max(from, out.parallel[u].grip - m.descend);
    }
    for (double start = from; start <= std::max(from + kGiveUp, others_end + kRetry); start += kRetry) {
      if (!clearance.clash(r, m, start)) return start;
    }
    std::ostringstream why;
    why << cell.robots[r].name << " would wait more than " << kGiveUp
        << " s for the other robots to clear its way, and they stay in it";
    a.issues.push_back({jobs[k].index, why.str()});
    return from;
  };
  auto commit = [&](std::size_t k, std::size_t r, Attempt& a) {
    const Job& job = jobs[k];
    out.issues.insert(out.issues.end(), a.issues.begin(), a.issues.end());
    out.robot_of[k] = r;
    q[r] = a.motion.end;
    opening[r] = a.motion.end_opening;
    holding[r] = job.action == StepAction::kPick ? 1 : 0;
    aim[r] = a.aim;
    out.parallel[k] = {
        job.index, job.action, r, job.parts, a.start, a.start + a.motion.grip, a.start + a.motion.duration};
    free[r] = a.start + a.motion.duration;
    out.waypoints[k] = a.motion.waypoints;
    motions[k] = std::move(a.motion);
    done[k] = 1;
    out.order.push_back(k);
    clearance.add(k, r, a.start);
    // Every later step starts once its robot is free, so the clearance check never again looks
    // at a motion over before all robots are free: its shapes go (where it leaves its robot stays).
    const double horizon = *std::min_element(free.begin(), free.end());
    for (std::size_t j : out.order) {
      if (!motions[j].shapes.empty() && out.parallel[j].end < horizon)
        std::vector<RobotShape>().swap(motions[j].shapes);
    }
  };

  // What stands when step `at` of unit u runs out of plan order, beyond what the plan had standing
  // then: parts set down by later steps already scheduled, parts not yet lifted by earlier steps
  // still waiting (but u's own).
  auto out_of_order = [&](std::size_t at, const Unit& u) {
    std::vector<Box> extra;
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      const bool later_done = k > at && done[k] && jobs[k].action == StepAction::kPlace;
      const bool earlier_waiting = k < at && k != u.first && !done[k] && jobs[k].action == StepAction::kPick;
      if (!later_done && !earlier_waiting) continue;
      if (later_done && motions[k].candidate >= 0) {
        conflicts.parts_at(k, static_cast<std::size_t>(motions[k].candidate), extra);
      } else if (earlier_waiting) {
        const std::vector<Box>& lying = conflicts.parts_at_first_contact(k);
        extra.insert(extra.end(), lying.begin(), lying.end());
      }
    }
    return extra;
  };
  struct Option {
    std::size_t slot = 0, robot = 0;  // the unit's place in `pending`, the robot
    Attempt first;
    std::optional<Attempt> second;
  };
  auto clean = [](const Option& o) { return o.first.issues.empty() && (!o.second || o.second->issues.empty()); };
  auto end_of = [](const Attempt& a) { return a.start + a.motion.duration; };
  // What stands beyond the plan's standing parts at each step of unit `pending[slot]` (see `out_of_order`).
  struct Extra {
    std::vector<Box> first, second;
  };
  auto extra_of = [&](std::size_t slot) {
    const Unit& unit = units[pending[slot]];
    return Extra{out_of_order(unit.first, unit), unit.second ? out_of_order(*unit.second, unit) : std::vector<Box>()};
  };
  // Unit `pending[slot]` on robot r (with `stage`, see `attempt`), timed; none where it would run out
  // of the plan's order and not be clean.
  auto option = [&](std::size_t slot, std::size_t r, const Extra& extra,
                    const std::optional<Joints>& stage) -> std::optional<Option> {
    const Unit& unit = units[pending[slot]];
    Option o{slot, r, attempt(unit.first, r, q[r], opening[r], extra.first, stage), std::nullopt};
    if (unit.second) o.second = attempt(*unit.second, r, o.first.motion.end, o.first.motion.end_opening, extra.second);
    // Out of the plan's order only where the motions stay clean.
    if (slot > 0 && !clean(o)) return std::nullopt;
    o.first.start = earliest(unit.first, r, o.first, free[r]);
    if (o.second) o.second->start = earliest(*unit.second, r, *o.second, end_of(o.first));
    // ... and only where the other robots let it through.
    if (slot > 0 && !clean(o)) return std::nullopt;
    return o;
  };
  while (!pending.empty()) {
    std::fill(due.begin(), due.end(), 0);
    for (std::size_t i = 0; i < std::min(lookahead + 1, pending.size()); ++i) {
      const Job& job = jobs[units[pending[i]].first];
      if (options.reassign && job.action == StepAction::kPick && job.pick_job < 0) {
        for (std::size_t r = 0; r < robots; ++r) due[r] = due[r] || !holding[r];  // any free robot may take it
      } else {
        due[job.pick_job >= 0 ? out.robot_of[static_cast<std::size_t>(job.pick_job)] : job.robot] = 1;
      }
    }
    std::optional<Option> best;
    // Reached before not reached, then clean before colliding, then the earliest start (a robot
    // that can get going takes the work rather than wait for one that would finish it sooner),
    // then the earliest end.
    auto rank = [](const Option& o) {
      const Attempt& end = o.second ? *o.second : o.first;
      return std::tuple(o.first.motion.candidate < 0 || (o.second && o.second->motion.candidate < 0),
                        !o.first.issues.empty() || (o.second && !o.second->issues.empty()), o.first.start,
                        end.start + end.motion.duration);
    };
    for (std::size_t i = 0; i < std::min(lookahead, pending.size()); ++i) {
      const Unit& unit = units[pending[i]];
      bool ready = true;
      for (std::size_t j = 0; j < i && ready; ++j) ready = !depends(unit, units[pending[j]]);
      if (!ready) continue;
      const Job& job = jobs[unit.first];
      std::vector<std::size_t> choices;
      if (job.pick_job >= 0) {
        choices.push_back(out.robot_of[static_cast<std::size_t>(job.pick_job)]);
      } else if (options.reassign && job.action == StepAction::kPick) {
        // A pick that a robot waits above is that robot's.
        const auto aimer = std::find(aim.begin(), aim.end(), static_cast<int>(unit.first));
        for (std::size_t r = 0; r < robots; ++r) {
          if (!holding[r] && (aimer == aim.end() || aimer - aim.begin() == static_cast<std::ptrdiff_t>(r)))
            choices.push_back(r);
        }
        // A magazine serves the free robot nearest it (and any about as near): a robot that
        // reaches across for another's magazine crosses the other's way to its own.
        if (job.from_feeder && choices.size() > 1 && !job.tcp_candidates.empty()) {
          double nearest = std::numeric_limits<double>::infinity();
          for (std::size_t r : choices) nearest = std::min(nearest, reach(r, job));
          std::erase_if(choices, [&](std::size_t r) { return reach(r, job) > kAboutAsNear * nearest; });
        }
      } else if (job.action == StepAction::kPlace || !holding[job.robot]) {
        choices.push_back(job.robot);
      }
      if (choices.empty() && i > 0) continue;
      if (choices.empty()) choices.push_back(job.robot);
      const Extra extra = extra_of(i);
      for (std::size_t r : choices) {
        std::optional<Option> o = option(i, r, extra, std::nullopt);
        if (o && (!best || rank(*o) < rank(*best))) best = std::move(o);
      }
    }
    // A robot whose place must wait for the others may wait aside or at its home with its parts
    // instead of above where it took them (which can be in the others' way): where its place then
    // ends sooner. Tried for the option chosen only (it starts as early either way).
    if (robots > 1 && best->second && best->second->start > end_of(best->first) && clean(*best)) {
      const std::size_t slot = best->slot;
      const std::size_t r = best->robot;
      const Extra extra = extra_of(slot);
      for (const Joints& at : {runner.aside_of(r), runner.home_of(r)}) {
        std::optional<Option> staged = option(slot, r, extra, at);
        if (staged && clean(*staged) && end_of(*staged->second) < end_of(*best->second)) best = std::move(staged);
      }
    }
    const std::size_t chosen = pending[best->slot];
    const Unit& unit = units[chosen];
    commit(unit.first, best->robot, best->first);
    if (best->second) commit(*unit.second, best->robot, *best->second);
    pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(best->slot));
  }
  complete_execution(runner, cell, jobs, motions, RobotsAtTheEnd{q, opening, free}, options, out);
  return scheduled;
}

// Fewer issues, then the shorter makespan.
bool better(const Execution& a, const Execution& b) {
  return std::tuple(a.issues.size(), a.makespan) < std::tuple(b.issues.size(), b.makespan);
}

// With deferred picks, and where some were, also without: a robot that does not lift its part
// early rests at its home meanwhile, which may stand in the others' way.
Execution schedule_best_deferral(const CellDescription& cell, const Eigen::Isometry3d& cell_from_plate,
                                 const std::vector<Job>& jobs, const ExecutionOptions& options, Waiting waiting) {
  Scheduled deferred = schedule(cell, cell_from_plate, jobs, options, waiting, true);
  if (!deferred.deferred) return std::move(deferred.execution);
  Execution as_planned = schedule(cell, cell_from_plate, jobs, options, waiting, false).execution;
  if (better(as_planned, deferred.execution)) return as_planned;
  return std::move(deferred.execution);
}

}  // namespace

Execution execute(const CellDescription& cell, const Eigen::Isometry3d& cell_from_plate, const std::vector<Job>& jobs,
                  const ExecutionOptions& options) {
  if (cell.robots.size() < 2 || options.waiting != Waiting::kBest)
    return schedule_best_deferral(cell, cell_from_plate, jobs, options, options.waiting);
  // Waiting above the next pick saves the way home and back, but a robot waiting there, or at a
  // home at the plate's edge, can stand in the way of work that comes later, in ways the check of
  // the places waiting does not foresee: keep the cleanest schedule, then the shortest (the first
  // of equals). The three are independent, so they are built at once, each on its own thread.
  std::vector<std::future<Execution>> ways;
  for (Waiting w : {Waiting::kHome, Waiting::kAboveNextPickElseHome, Waiting::kAboveNextPickElseAside}) {
    ways.push_back(std::async(std::launch::async,
                              [&, w] { return schedule_best_deferral(cell, cell_from_plate, jobs, options, w); }));
  }
  Execution best = ways.front().get();
  for (std::size_t k = 1; k < ways.size(); ++k) {
    Execution other = ways[k].get();
    if (better(other, best)) best = std::move(other);
  }
  return best;
}

}  // namespace fabplan::cell
