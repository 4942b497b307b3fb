#pragma once
// Assembly by disassembly: can the goal parts that are still missing all go in,
// one at a time, with the parts already built staying where they are? Start
// from the finished goal and keep taking out a missing part that could have
// gone in last (nothing on top of it, a free strip for each finger, everything
// else still connected to the plate). If every missing part comes out, the
// reverse order assembles them; the parts that never come out are the ones
// that can no longer be inserted.
//
// Parts that are not built (lying in the scene, held, or not there yet) are
// left out: they can be moved, so they never make the check fail.

#include <cstdint>
#include <vector>

#include "fabplan/studgrid/finger_geometry.hpp"
#include "fabplan/studgrid/occupancy.hpp"
#include "fabplan/studgrid/parts.hpp"

namespace fabplan::studgrid {

// An insertion order found by the check: the missing parts, first to insert
// first, each with the jaw axes (bit 0 = X, bit 1 = Z) that were free for it.
struct InsertionOrder {
  std::vector<PartIndex> parts;
  std::vector<std::uint8_t> free_axes;
};

class AssemblyOrderCheck {
 public:
  AssemblyOrderCheck(const StudGridParts& parts, const FingerGeometry& fingers);

  // The goal parts that can no longer be inserted with `built` (per part index)
  // standing; empty when all can. `order`, when given, receives an insertion
  // order of the others.
  [[nodiscard]] std::vector<PartIndex> stuck_parts(const std::vector<char>& built,
                                                   InsertionOrder* order = nullptr) const;
  [[nodiscard]] bool can_complete(const std::vector<char>& built) const { return stuck_parts(built).empty(); }

  // A quick sufficient test after building one more part: `order` completes
  // the goal from some situation; does it still, with `p` inserted first? True
  // when no part before p in the order is covered or loses the room for both
  // jaw axes (finger strips, housing) because of p, and p stands clear of the top tool's body
  // around them. False means "ask can_complete", not "stuck".
  // When it holds and `after` is given, `after` receives the order for the
  // situation with p built: p taken out, and the parts before it keeping only
  // the jaw axes p leaves free.
  bool after_inserting_first(const InsertionOrder& order, PartIndex p, InsertionOrder* after) const;
  // A quick sufficient test the other way: building p over a goal part that
  // is still missing leaves that part no way in.
  [[nodiscard]] bool covers_a_missing_part(const std::vector<char>& built, PartIndex p) const;

 private:
  [[nodiscard]] std::uint8_t removable_axes(PartIndex r, const OccupancyGrid& grid,
                                            const std::vector<char>& present) const;
  // Whether `blocker` stands in the way of the gripper's housing over `box` gripped along `axis`.
  [[nodiscard]] bool in_housing(const Box& blocker, const Box& box, int axis) const;
  // Whether `blocker` may take the room of the top tool's body over one of the strips along `axis`.
  [[nodiscard]] bool near_tool_body(const Box& blocker, const Box& box, int axis) const;
  [[nodiscard]] bool connected_without(PartIndex r, const std::vector<char>& present) const;

  [[nodiscard]] const Box& goal_box(PartIndex p) const { return goal_boxes_[static_cast<std::size_t>(p)]; }

  const StudGridParts* parts_;
  FingerGeometry fingers_;
  std::vector<Box> goal_boxes_;        // by part index
  std::vector<PartIndex> goal_parts_;  // in order of goal level, lowest first
  OccupancyGrid full_goal_;
  std::vector<std::vector<PartIndex>> below_;  // goal supports (kPlatePart for the plate)
  std::vector<std::vector<PartIndex>> above_;
  std::vector<std::vector<PartIndex>> covered_by_;  // goal parts lying under each goal part's cells
  std::vector<char> held_from_below_;               // a chain of supports down to the plate in the goal
};

}  // namespace fabplan::studgrid
