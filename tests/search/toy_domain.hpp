#pragma once
// A toy domain written only against the core interfaces (no DUPLO header):
// blocks on a table. Parts are blocks 0..n-1, then "ghost" blocks that exist
// in the problem but that no skill ever moves, then the table (a fixpoint).
//
//   Fix(table)            fixpoint, structural, counted
//   On(x, below)          structural, part_a = x, part_b = below (a block or
//   the table) Holding(x, gripper)   not structural, counted, occupies = the
//   gripper
//
// The model derives which blocks are clear; the pick skill lifts a clear block
// with a free gripper (RobotGripperModule assigns it), the place skill puts the
// held block onto the table or onto a clear block. All attributes are interned
// when the domain is built, so the modules are const and keep no state.

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "fabplan/cell/robot_gripper_module.hpp"
#include "fabplan/core/attribute.hpp"
#include "fabplan/core/modules.hpp"
#include "fabplan/core/planning_problem.hpp"
#include "fabplan/core/process_action.hpp"
#include "fabplan/core/situation.hpp"

namespace fabplan::toy {

class BlocksDomain;

// What a pick and a place carry: the block, and what it stands on before a
// pick or after a place (a block or the table).
struct Move {
  PartIndex block = 0;
  PartIndex support = 0;
};

class BlocksModel final : public SituationModel {
 public:
  explicit BlocksModel(const BlocksDomain& domain) : domain_(&domain) {}
  void load(const Situation& situation) override;

  [[nodiscard]] PartIndex below(PartIndex x) const { return below_[static_cast<std::size_t>(x)]; }
  [[nodiscard]] ManipulatorId holder(PartIndex x) const { return holder_[static_cast<std::size_t>(x)]; }
  // On something and nothing on top of it.
  [[nodiscard]] bool clear(PartIndex x) const { return below(x) != kNoPart && !covered_[static_cast<std::size_t>(x)]; }
  [[nodiscard]] int loads() const { return loads_; }

 private:
  const BlocksDomain* domain_;
  std::vector<PartIndex> below_;
  std::vector<ManipulatorId> holder_;
  std::vector<char> covered_;
  int loads_ = 0;
};

enum ToyKind : std::uint16_t { kPick = 0, kPlace = 1 };

class PickSkill final : public SkillModule {
 public:
  explicit PickSkill(const BlocksDomain& domain) : domain_(&domain) {}
  [[nodiscard]] std::string_view name() const override { return "toy.pick"; }
  void propose(const Situation& situation, std::vector<ProcessAction>& out) const override;
  bool apply(const ProcessAction& action, const ManipulatorSet& manipulators, Transition& out) const override;

 private:
  const BlocksDomain* domain_;
};

class PlaceSkill final : public SkillModule {
 public:
  explicit PlaceSkill(const BlocksDomain& domain) : domain_(&domain) {}
  [[nodiscard]] std::string_view name() const override { return "toy.place"; }
  void propose(const Situation& situation, std::vector<ProcessAction>& out) const override;
  bool apply(const ProcessAction& action, const ManipulatorSet& manipulators, Transition& out) const override;

 private:
  const BlocksDomain* domain_;
};

// Towers are listed bottom to top; `held` pairs a block with the gripper
// holding it.
using Towers = std::vector<std::vector<PartIndex>>;
struct Held {
  PartIndex block;
  ManipulatorId gripper;
};

class BlocksDomain {
 public:
  explicit BlocksDomain(int blocks, int robots = 1, int ghosts = 0)
      : blocks_(blocks), ghosts_(ghosts), manipulators_(cell::default_cell(robots)) {
    const AttributeType fix_type = table_.register_type("toy.fix");
    on_type_ = table_.register_type("toy.on");
    holding_type_ = table_.register_type("toy.holding");
    AttributeKey fix_key;
    fix_key.type = fix_type;
    fix_key.part_a = table_part();
    AttributeTraits fix_traits;
    fix_traits.fixpoint = true;
    fix_ = table_.intern(fix_key, fix_traits);
    const int movable = blocks_ + ghosts_;
    on_.assign(static_cast<std::size_t>(movable * (movable + 1)), AttributeTable::kMissing);
    for (PartIndex x = 0; x < movable; ++x) {
      for (PartIndex y = 0; y <= movable; ++y) {
        if (x == y) continue;
        AttributeKey key;
        key.type = on_type_;
        key.part_a = x;
        key.part_b = y;
        on_[on_slot(x, y)] = table_.intern(key);
      }
    }
    holding_.assign(static_cast<std::size_t>(movable) * manipulators_.size(), AttributeTable::kMissing);
    for (PartIndex x = 0; x < movable; ++x) {
      for (std::size_t m = 0; m < manipulators_.size(); ++m) {
        if (manipulators_[m].kind != ManipulatorKind::kGripper) continue;
        AttributeKey key;
        key.type = holding_type_;
        key.part_a = x;
        key.data[0] = static_cast<std::int32_t>(m);
        AttributeTraits traits;
        traits.structural = false;
        traits.occupies = static_cast<std::int16_t>(m);
        holding_[static_cast<std::size_t>(x) * manipulators_.size() + m] = table_.intern(key, traits);
      }
    }
    model_ = std::make_unique<BlocksModel>(*this);
    pick_ = std::make_unique<PickSkill>(*this);
    place_ = std::make_unique<PlaceSkill>(*this);
    grippers_ = std::make_unique<cell::RobotGripperModule>(manipulators_);
  }
  BlocksDomain(const BlocksDomain&) = delete;
  BlocksDomain& operator=(const BlocksDomain&) = delete;

  [[nodiscard]] int blocks() const { return blocks_; }
  [[nodiscard]] PartIndex ghost(int k) const { return static_cast<PartIndex>(blocks_ + k); }
  [[nodiscard]] PartIndex table_part() const { return static_cast<PartIndex>(blocks_ + ghosts_); }
  [[nodiscard]] std::size_t part_count() const { return static_cast<std::size_t>(blocks_ + ghosts_ + 1); }
  [[nodiscard]] AttributeType on_type() const { return on_type_; }
  [[nodiscard]] AttributeType holding_type() const { return holding_type_; }

  [[nodiscard]] AttributeId fix() const { return fix_; }
  [[nodiscard]] AttributeId on(PartIndex x, PartIndex below) const { return on_.at(on_slot(x, below)); }
  [[nodiscard]] AttributeId holding(PartIndex x, ManipulatorId gripper) const {
    return holding_.at(static_cast<std::size_t>(x) * manipulators_.size() + static_cast<std::size_t>(gripper));
  }
  // The gripper in a manipulator set, or kNoManipulator.
  [[nodiscard]] ManipulatorId gripper_in(const ManipulatorSet& set) const {
    for (std::uint8_t k = 0; k < set.count; ++k) {
      const ManipulatorId m = set.ids[k];
      if (m >= 0 && static_cast<std::size_t>(m) < manipulators_.size() &&
          manipulators_[static_cast<std::size_t>(m)].kind == ManipulatorKind::kGripper) {
        return m;
      }
    }
    return kNoManipulator;
  }
  // The first gripper of the cell.
  [[nodiscard]] ManipulatorId first_gripper() const {
    for (std::size_t m = 0; m < manipulators_.size(); ++m) {
      if (manipulators_[m].kind == ManipulatorKind::kGripper) return static_cast<ManipulatorId>(m);
    }
    return kNoManipulator;
  }

  [[nodiscard]] Situation situation(const Towers& towers, const std::vector<Held>& held = {}) const {
    std::vector<AttributeId> ids{fix_};
    for (const auto& tower : towers) {
      PartIndex below = table_part();
      for (PartIndex x : tower) {
        ids.push_back(on(x, below));
        below = x;
      }
    }
    for (const Held& h : held) ids.push_back(holding(h.block, h.gripper));
    return Situation(std::move(ids), table_);
  }

  // The problem points at this domain's table and modules.
  [[nodiscard]] PlanningProblem problem(Situation initial, Situation goal) {
    PlanningProblem p;
    p.attributes = &table_;
    p.part_count = part_count();
    p.manipulators = manipulators_;
    p.initial = std::move(initial);
    p.goal = std::move(goal);
    p.model = model_.get();
    p.skills = {pick_.get(), place_.get()};
    p.manipulator_module = grippers_.get();
    return p;
  }

  [[nodiscard]] AttributeTable& attributes() { return table_; }
  [[nodiscard]] const AttributeTable& attributes() const { return table_; }
  [[nodiscard]] BlocksModel& model() { return *model_; }
  [[nodiscard]] const BlocksModel& model() const { return *model_; }
  [[nodiscard]] const PickSkill& pick() const { return *pick_; }
  [[nodiscard]] const PlaceSkill& place() const { return *place_; }
  [[nodiscard]] const cell::RobotGripperModule& gripper_module() const { return *grippers_; }
  [[nodiscard]] const std::vector<Manipulator>& manipulators() const { return manipulators_; }

 private:
  [[nodiscard]] std::size_t on_slot(PartIndex x, PartIndex below) const {
    return static_cast<std::size_t>(x) * static_cast<std::size_t>(blocks_ + ghosts_ + 1) +
           static_cast<std::size_t>(below);
  }

  int blocks_;
  int ghosts_;
  std::vector<Manipulator> manipulators_;
  AttributeTable table_;
  AttributeType on_type_ = 0;
  AttributeType holding_type_ = 0;
  AttributeId fix_ = 0;
  std::vector<AttributeId> on_;
  std::vector<AttributeId> holding_;
  std::unique_ptr<BlocksModel> model_;
  std::unique_ptr<PickSkill> pick_;
  std::unique_ptr<PlaceSkill> place_;
  std::unique_ptr<cell::RobotGripperModule> grippers_;
};

inline void BlocksModel::load(const Situation& situation) {
  ++loads_;
  const std::size_t n = domain_->part_count();
  below_.assign(n, kNoPart);
  holder_.assign(n, kNoManipulator);
  covered_.assign(n, 0);
  const AttributeTable& table = domain_->attributes();
  for (AttributeId id : situation.ids()) {
    const AttributeKey& key = table.key(id);
    if (key.type == domain_->on_type()) {
      below_[static_cast<std::size_t>(key.part_a)] = key.part_b;
      if (key.part_b != domain_->table_part()) covered_[static_cast<std::size_t>(key.part_b)] = 1;
    } else if (key.type == domain_->holding_type()) {
      holder_[static_cast<std::size_t>(key.part_a)] = static_cast<ManipulatorId>(key.data[0]);
    }
  }
}

inline void PickSkill::propose(const Situation&, std::vector<ProcessAction>& out) const {
  const BlocksModel& model = domain_->model();
  for (PartIndex b = 0; b < domain_->blocks(); ++b) {
    if (!model.clear(b)) continue;
    ProcessAction a;
    a.kind = kPick;
    a.behaviours = kBehaviourMove | kBehaviourGrasp;
    a.set_parameters(Move{b, model.below(b)});
    out.push_back(a);
  }
}

inline bool PickSkill::apply(const ProcessAction& action, const ManipulatorSet& manipulators, Transition& out) const {
  const ManipulatorId g = domain_->gripper_in(manipulators);
  if (g == kNoManipulator) return false;
  const Move move = action.parameters<Move>();
  out.removes.push_back(domain_->on(move.block, move.support));
  out.establishes.push_back(domain_->holding(move.block, g));
  return true;
}

inline void PlaceSkill::propose(const Situation&, std::vector<ProcessAction>& out) const {
  const BlocksModel& model = domain_->model();
  for (PartIndex b = 0; b < domain_->blocks(); ++b) {
    const ManipulatorId g = model.holder(b);
    if (g == kNoManipulator) continue;
    ProcessAction a;
    a.kind = kPlace;
    a.behaviours = kBehaviourMove | kBehaviourRelease;
    a.holder = g;
    a.set_parameters(Move{b, domain_->table_part()});
    out.push_back(a);
    for (PartIndex c = 0; c < domain_->blocks(); ++c) {
      if (c == b || !model.clear(c)) continue;
      a.set_parameters(Move{b, c});
      out.push_back(a);
    }
  }
}

inline bool PlaceSkill::apply(const ProcessAction& action, const ManipulatorSet& manipulators, Transition& out) const {
  if (!manipulators.contains(action.holder)) return false;
  const Move move = action.parameters<Move>();
  out.removes.push_back(domain_->holding(move.block, action.holder));
  out.establishes.push_back(domain_->on(move.block, move.support));
  return true;
}

}  // namespace fabplan::toy
