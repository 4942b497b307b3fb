#include "fabplan/exec/clearance.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace fabplan::exec::detail {
namespace {

constexpr double kClearance = 0.01;  // m that two robots keep between their shapes

}  // namespace

Clearance::Clearance(const Runner& runner, const cell::CellDescription& cell, const std::vector<StepMotion>& motions)
    : motions_(motions), steps_(cell.robots.size()), start_shape_(cell.robots.size()) {
  for (std::size_t r = 0; r < cell.robots.size(); ++r)
    runner.shape_resting(r, cell.robots[r].home, kStartOpening, start_shape_[r]);
}

void Clearance::add(std::size_t job, std::size_t r, double start) {
  steps_[r].push_back({start, job, motions_[job].after.bound});
}

std::optional<double> Clearance::clash(std::size_t r, const StepMotion& m, double start) const {
  const std::vector<RobotShape>& shapes = m.shapes;
  const RobotShape& after = m.after;
  for (std::size_t k = 0; k < m.samples.size(); ++k) {
    const double t = start + m.samples[k].t;
    for (std::size_t o = 0; o < steps_.size(); ++o) {
      if (o != r && near(shapes[k].bound, bound_at(o, t)) && touch(shapes[k], shape_at(o, t), kClearance))
        return m.samples[k].t;
    }
  }
  // Resting after the motion, against what the others were scheduled to do meanwhile.
  const double end = start + m.duration;
  for (std::size_t o = 0; o < steps_.size(); ++o) {
    if (o == r) continue;
    // A robot's steps follow one another: skip those over by then.
    const auto running = std::partition_point(steps_[o].begin(), steps_[o].end(),
                                              [&](const Step& s) { return s.start + motions_[s.job].duration <= end; });
    for (auto it = running; it != steps_[o].end(); ++it) {
      const Step& s = *it;
      const StepMotion& om = motions_[s.job];
      for (std::size_t k = 0; k < om.samples.size(); ++k) {
        if (s.start + om.samples[k].t < end) continue;
        const RobotShape& other = sample_shape(om, k);
        if (near(after.bound, other.bound) && touch(after, other, kClearance)) return s.start + om.samples[k].t - start;
      }
    }
  }
  return std::nullopt;
}

bool Clearance::near(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  const Eigen::Vector3d m = Eigen::Vector3d::Constant(kClearance);
  return Eigen::AlignedBox3d(a.min() - m, a.max() + m).intersects(b);
}

std::optional<std::pair<const Clearance::Step*, std::size_t>> Clearance::at(std::size_t o, double t) const {
  const auto& mine = steps_[o];
  const auto it =
      std::upper_bound(mine.begin(), mine.end(), t, [](double time, const Step& s) { return time < s.start; });
  if (it == mine.begin()) return std::nullopt;
  const Step& s = *std::prev(it);
  const auto& samples = motions_[s.job].samples;
  const double tau = t - s.start;
  if (tau >= motions_[s.job].duration) return std::pair(&s, samples.size());
  const auto k =
      std::upper_bound(samples.begin(), samples.end(), tau, [](double time, const Sample& x) { return time < x.t; });
  return std::pair(&s, static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, k - samples.begin() - 1)));
}

Eigen::AlignedBox3d Clearance::bound_at(std::size_t o, double t) const {
  const auto a = at(o, t);
  if (!a) return start_shape_[o].bound;
  const StepMotion& m = motions_[a->first->job];
  return a->second < m.samples.size() ? sample_shape(m, a->second).bound : a->first->rest_bound;
}

const RobotShape& Clearance::shape_at(std::size_t o, double t) const {
  const auto a = at(o, t);
  if (!a) return start_shape_[o];
  const StepMotion& m = motions_[a->first->job];
  return a->second < m.samples.size() ? sample_shape(m, a->second) : m.after;
}

const RobotShape& Clearance::sample_shape(const StepMotion& m, std::size_t k) {
  if (k >= m.shapes.size()) throw std::logic_error("clearance: a motion was asked about after its shapes were let go");
  return m.shapes[k];
}

}  // namespace fabplan::exec::detail
