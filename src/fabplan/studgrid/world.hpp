#pragma once
// The stud-grid world model of one situation: where every part is (standing on the
// grid, held by a gripper, or not there), the occupancy of the stud columns,
// and which attributes involve each part. Derived from the situation's
// attributes once per expanded situation; skills and filters read it.

#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "fabplan/core/modules.hpp"
#include "fabplan/studgrid/attributes.hpp"
#include "fabplan/studgrid/occupancy.hpp"
#include "fabplan/studgrid/parts.hpp"

namespace fabplan::studgrid {

enum class PartState : std::uint8_t { kAbsent, kStanding, kHeld };

class StudGridWorld final : public SituationModel {
 public:
  StudGridWorld(const StudGridParts& parts, const AttributeTable& table, const StudGridAttributeTypes& types,
                const Situation& goal);

  // Loads a situation by applying its difference to the loaded one when that
  // is small (the usual case: the search expands a child or a sibling next),
  // else from scratch. Both give the same world.
  void load(const Situation& situation) override;
  // Tests: after every load, compare with a load from scratch (throws on a difference).
  static inline bool check_incremental = false;

  [[nodiscard]] const StudGridParts& parts() const { return *parts_; }
  [[nodiscard]] std::size_t part_count() const { return parts_->parts.size(); }
  [[nodiscard]] PartState state(PartIndex p) const { return state_[p]; }
  [[nodiscard]] const GridPose& pose(PartIndex p) const { return pose_[p]; }
  [[nodiscard]] const Box& box(PartIndex p) const { return box_[p]; }
  [[nodiscard]] ManipulatorId holder(PartIndex p) const { return holder_[p]; }
  [[nodiscard]] int grip_axis(PartIndex p) const { return grip_axis_[p]; }
  [[nodiscard]] AttributeId grasp_attribute(PartIndex p) const { return grasp_attr_[p]; }
  // Goal part standing at its goal pose and tied to the plate through goal attributes.
  [[nodiscard]] bool built(PartIndex p) const { return built_[p] != 0; }
  [[nodiscard]] const std::vector<char>& built_flags() const { return built_; }
  [[nodiscard]] const OccupancyGrid& grid() const { return grid_; }
  [[nodiscard]] OccupancyGrid& grid() { return grid_; }
  // The gripped parts, one per gripper that holds something.
  [[nodiscard]] const std::vector<PartIndex>& held_parts() const { return held_; }
  // Gripped part h and every part that came up with it (multi grasp), h first.
  // Carried parts have state kHeld, the holder of h, and poses relative to h,
  // which sits at cell (0, 0), level 0 in its own canonical turn.
  [[nodiscard]] std::span<const PartIndex> carried(PartIndex h) const {
    return {carried_.data() + carried_first_[h], carried_.data() + carried_last_[h]};
  }
  // How many stud columns in [i0, i0+ex) x [j0, j0+ez) hold anything, for
  // rectangles within one cell of the plate; a summed-area table built on
  // first use after each load, so each question costs four look-ups.
  [[nodiscard]] int used_columns(int i0, int j0, int ex, int ez) const;

  // Changes with every load: lets readers cache per-situation results.
  [[nodiscard]] std::uint64_t generation() const { return generation_; }
  // The hash of the loaded situation.
  [[nodiscard]] std::uint64_t situation_hash() const { return situation_hash_; }

  // Attributes in which p is the upper part of a placement (its supports).
  void placements_of(PartIndex p, std::vector<AttributeId>& out) const;

  // Standing parts whose top is at `box.level` and that share a cell with its footprint.
  void parts_below(const Box& box, std::vector<PartIndex>& out) const;
  [[nodiscard]] bool any_part_below(const Box& box) const;
  // Whether a part with this footprint at level 0 plugs into a plate stud.
  [[nodiscard]] bool on_plate_studs(const Box& box) const;
  // Whether every standing part other than `removed` stays connected to the
  // plate when `removed`, which has nothing on top, is lifted.
  [[nodiscard]] bool rest_stays_grounded(PartIndex removed) const;
  // The same for a set of parts lifted together (flags by part index).
  [[nodiscard]] bool rest_stays_grounded(const std::vector<char>& removed) const;

  // What comes up when standing part p is lifted: p and everything still
  // connected to it once p's own supports let go (plan-format.md), p first.
  // False when that set reaches the plate (the pick would tear the structure).
  bool lifted_with(PartIndex p, std::vector<PartIndex>& out) const;

 private:
  const StudGridParts* parts_;
  const AttributeTable* table_;
  StudGridAttributeTypes types_;
  std::vector<char> goal_flags_;  // by attribute id

  OccupancyGrid grid_;
  std::vector<Box> box_;       // of every part with a pose
  std::vector<Box> grid_box_;  // p's box as it is in grid_ ...
  std::vector<char> in_grid_;  // ... when this is set
  std::vector<PartState> state_;
  std::vector<GridPose> pose_;
  std::vector<ManipulatorId> holder_;
  std::vector<int> grip_axis_;
  std::vector<AttributeId> grasp_attr_;
  std::vector<char> built_;
  std::vector<char> down_grounded_;  // held up by a chain of supports down to the plate
  std::vector<PartIndex> held_;
  std::vector<std::vector<PartIndex>> by_top_;  // standing parts by top level
  // Placement attributes by upper part (its supports) and by lower part (what stands on it).
  struct Adjacency {
    std::vector<std::vector<AttributeId>> lists;
    [[nodiscard]] std::span<const AttributeId> of(PartIndex p) const { return lists[static_cast<std::size_t>(p)]; }
  };
  Adjacency by_upper_;
  Adjacency by_lower_;
  // Each part with a pose got it from one neighbour (its parent; the plate
  // and gripped parts are roots): a removed placement invalidates the subtree
  // below it and nothing else.
  std::vector<PartIndex> parent_;
  std::vector<std::vector<PartIndex>> children_;
  std::vector<AttributeId> loaded_ids_;
  std::vector<AttributeId> removed_;
  std::vector<AttributeId> added_;
  std::vector<PartIndex> invalid_;
  std::vector<char> invalid_flag_;
  std::vector<PartState> old_state_;
  std::vector<GridPose> old_pose_;
  std::vector<PartIndex> worklist_;
  std::vector<PartIndex> next_;

  void load_full(const Situation& situation);
  // False when the difference is too large to be worth applying.
  bool load_difference(const Situation& situation);
  void reset_part(PartIndex p);
  void attach(PartIndex p, PartIndex from, const GridPose& pose);
  void invalidate_subtree(PartIndex root);
  void make_root(PartIndex h);
  [[nodiscard]] int held_turn(PartIndex h) const;
  // Moves p's box in the grid and the by-top buckets to its current state and pose.
  void place_in_grid(PartIndex p);
  // Built and held-from-below flags of the worklist and whatever stands on a change.
  void settle_flags();
  void sort_by_top(std::vector<PartIndex>& parts) const;
  void rebuild_carried();
  void verify_against_full(const Situation& situation) const;
  std::vector<PartIndex> queue_;
  std::vector<PartIndex> carried_;  // carried sets, one run per gripped part
  std::vector<std::uint32_t> carried_first_;
  std::vector<std::uint32_t> carried_last_;
  // Breadth first over placements in both directions from queue_[first] on:
  // parts not yet placed (state kAbsent, or flagged invalid) get `from`'s
  // state and a pose relative to it.
  void spread(std::size_t first);
  std::uint64_t generation_ = 0;
  std::uint64_t situation_hash_ = 0;
  mutable std::vector<int> used_sat_;
  mutable std::uint64_t used_sat_generation_ = 0;
};

}  // namespace fabplan::studgrid
