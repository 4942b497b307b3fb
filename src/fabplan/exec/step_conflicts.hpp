#pragma once
// Internal to the execution of a plan (exec/scheduler.cpp): which steps of a
// plan commute, so the parallel schedule may run them in either order or at
// once. Two steps commute unless one's tool, on its way down to the contact and
// at it, meets the other's parts, or their parts stand one above the other.

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/exec/collision_boxes.hpp"
#include "fabplan/exec/schedule_types.hpp"

namespace fabplan::exec::detail {

class StepConflicts {
 public:
  StepConflicts(const cell::CellDescription& cell, const std::vector<Job>& jobs, const ExecutionOptions& options);

  // Steps a and b do not commute.
  [[nodiscard]] bool conflict(std::size_t a, std::size_t b) const;
  // Some of `boxes` stand in step b's tool column (its tool at any contact, up to the sky).
  [[nodiscard]] bool in_tool_column(const std::vector<Eigen::AlignedBox3d>& boxes, std::size_t b) const;
  // Appends job k's parts where its contact candidate c has them (plate frame).
  void parts_at(std::size_t k, std::size_t c, std::vector<Box>& out) const;
  // Job k's parts at its first contact candidate.
  [[nodiscard]] const std::vector<Box>& parts_at_first_contact(std::size_t k) const { return parts_at_contact_[k]; }

 private:
  const std::vector<Job>* jobs_;
  std::vector<std::vector<Eigen::AlignedBox3d>> sweep_;  // per job: tool boxes at contact, up to the sky
  std::vector<std::vector<Eigen::AlignedBox3d>> parts_;  // per job: the parts it lifts or sets down
  std::vector<std::vector<Box>> parts_at_contact_;
};

}  // namespace fabplan::exec::detail
