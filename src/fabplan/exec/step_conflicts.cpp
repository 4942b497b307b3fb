#include "fabplan/exec/step_conflicts.hpp"

#include <limits>

namespace fabplan::exec::detail {
namespace {

// Any box of a meets any of b (in plan view only: `column`).
bool meet(const std::vector<Eigen::AlignedBox3d>& a, const std::vector<Eigen::AlignedBox3d>& b, bool column) {
  for (const auto& x : a) {
    for (const auto& y : b) {
      if (column ? Eigen::AlignedBox2d(x.min().head<2>(), x.max().head<2>())
                       .intersects(Eigen::AlignedBox2d(y.min().head<2>(), y.max().head<2>()))
                 : x.intersects(y))
        return true;
    }
  }
  return false;
}

}  // namespace

StepConflicts::StepConflicts(const cell::CellDescription& cell, const std::vector<Job>& jobs,
                             const ExecutionOptions& options)
    : jobs_(&jobs), sweep_(jobs.size()), parts_(jobs.size()), parts_at_contact_(jobs.size()) {
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& job = jobs[k];
    for (std::size_t c = 0; c < job.tcp_candidates.size(); ++c) {
      std::vector<Box> tool;
      tool_boxes(cell.grippers[job.robot], job.tcp_candidates[c], job.grip_width + options.pre_open, job.held[c], tool);
      for (const Box& b : tool) {
        Eigen::AlignedBox3d e = bounds(b);
        e.max().z() = std::numeric_limits<double>::infinity();
        sweep_[k].push_back(e);
      }
    }
    if (job.tcp_candidates.empty()) continue;
    parts_at(k, 0, parts_at_contact_[k]);
    for (const Box& b : parts_at_contact_[k]) parts_[k].push_back(bounds(b));
  }
}

bool StepConflicts::conflict(std::size_t a, std::size_t b) const {
  return meet(sweep_[a], parts_[b], false) || meet(sweep_[b], parts_[a], false) || meet(parts_[a], parts_[b], true);
}

bool StepConflicts::in_tool_column(const std::vector<Eigen::AlignedBox3d>& boxes, std::size_t b) const {
  return meet(boxes, sweep_[b], false);
}

void StepConflicts::parts_at(std::size_t k, std::size_t c, std::vector<Box>& out) const {
  const Job& job = (*jobs_)[k];
  for (const Box& b : job.held[c]) out.push_back(Box{job.tcp_candidates[c] * b.pose, b.half});
}

}  // namespace fabplan::exec::detail
