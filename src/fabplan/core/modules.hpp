#pragma once
// The module roles of the method (paper, section 4), as separate interfaces:
// analyzers derive attributes from a construction plan, skills propose process
// actions for a situation, manipulator modules assign robots and grippers,
// filters reject situations early (deadlock prediction). Modules are const and
// keep no state between calls except what they were built with.

#include <string>
#include <string_view>
#include <vector>

#include "fabplan/core/attribute.hpp"
#include "fabplan/core/manipulator.hpp"
#include "fabplan/core/process_action.hpp"
#include "fabplan/core/situation.hpp"

namespace fabplan {

// A domain's construction plan (for DUPLO: a model mapped onto the plate).
class ConstructionPlan {
 public:
  virtual ~ConstructionPlan() = default;
};

class AnalyzerModule {
 public:
  virtual ~AnalyzerModule() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Appends the attributes the plan establishes.
  virtual void analyze(const ConstructionPlan& plan, AttributeTable& table, std::vector<AttributeId>& out) const = 0;
};

// The domain's derived view of one situation (geometry, occupancy), loaded
// once per expanded situation and read by the domain's skills and filters.
class SituationModel {
 public:
  virtual ~SituationModel() = default;
  virtual void load(const Situation& situation) = 0;
};

class SkillModule {
 public:
  virtual ~SkillModule() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Process actions possible in the situation the domain's model has loaded.
  virtual void propose(const Situation& situation, std::vector<ProcessAction>& out) const = 0;
  // The change when `action` runs with `manipulators`; false when it cannot.
  virtual bool apply(const ProcessAction& action, const ManipulatorSet& manipulators, Transition& out) const = 0;
};

class ManipulatorModule {
 public:
  virtual ~ManipulatorModule() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Every set of manipulators able to run the action in the situation, where
  // `busy` marks the manipulators its attributes keep occupied.
  virtual void assign(const ProcessAction& action, const Situation& situation, ManipulatorMask busy,
                      std::vector<ManipulatorSet>& out) const = 0;
};

class SituationFilter {
 public:
  virtual ~SituationFilter() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Called with the parent's model loaded: true when `child` is to be dropped.
  [[nodiscard]] virtual bool rejects(const Situation& parent, const ProcessAction& action,
                                     const Situation& child) const = 0;
};

}  // namespace fabplan
