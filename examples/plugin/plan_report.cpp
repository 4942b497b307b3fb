#include "plan_report.hpp"

#include <cstddef>
#include <iomanip>
#include <string>

#include "shelf_model.hpp"
#include "shelf_skills.hpp"

namespace shelf {

using fabplan::ManipulatorKind;
using fabplan::PartIndex;

namespace {

std::string box_name(PartIndex box) { return "box " + std::to_string(box + 1); }

// "robot1 with gripper1": the team a step was given, by the names the cell gave them.
std::string team_name(const fabplan::ManipulatorSet& set, const std::vector<fabplan::Manipulator>& manipulators) {
  std::string robot = "?";
  std::string gripper = "?";
  for (std::uint8_t k = 0; k < set.count; ++k) {
    const auto m = static_cast<std::size_t>(set.ids[k]);
    if (m >= manipulators.size()) continue;
    (manipulators[m].kind == ManipulatorKind::kRobot ? robot : gripper) = manipulators[m].name;
  }
  return robot + " with " + gripper;
}

}  // namespace

void print_registry(std::ostream& out, const fabplan::Registry& registry) {
  out << "Registered domains:\n";
  for (const fabplan::DomainInfo& d : registry.domains()) {
    out << "domain " << d.name << ": " << d.description << "\n";
    for (const fabplan::ModuleInfo& m : d.modules) {
      out << "  " << fabplan::to_string(m.role) << " " << m.name << ": " << m.description << "\n";
      for (const fabplan::ModuleOption& o : m.options) {
        out << "      " << o.name << (o.values.empty() ? "" : " " + o.values) << ": " << o.meaning << "\n";
      }
    }
  }
}

void print_plan(std::ostream& out, fabplan::PlanningProblem& problem, const ShelfAttributes& attributes,
                const std::vector<fabplan::search::PlanStep>& steps) {
  // A model of our own: the problem's model is the search's, loaded by for_each_step as it goes.
  ShelfModel model(attributes);
  std::vector<int> filled_at(static_cast<std::size_t>(attributes.boxes()), 0);
  int number = 0;
  out << "Plan, " << steps.size() << " steps:\n";
  fabplan::search::for_each_step(
      problem, steps, [&](const fabplan::search::PlanStep& step, const fabplan::Situation& before) {
        model.load(before);
        ++number;
        const PartIndex box = step.action.parameters<BoxParameters>().box;
        const int held = attributes.boxes() - model.boxes_on_table() - model.slots_filled();
        out << std::setw(4) << number << ". " << team_name(step.manipulators, problem.manipulators) << ": ";
        if (step.action.kind == kPick) {
          out << "pick " << box_name(box) << " from the table (" << model.boxes_on_table() << " there, " << held
              << " held)\n";
        } else {
          out << "put " << box_name(box) << " into " << attributes.slot_name(box) << " (" << model.slots_filled()
              << " of " << attributes.boxes() << " slots filled before)\n";
          filled_at[static_cast<std::size_t>(box)] = number;
        }
      });

  // Top to bottom is back to front, as seen from above: every step number grows towards the front.
  out << "The shelf seen from above, each slot with the step that filled it:\n";
  const ShelfSize& size = attributes.size();
  for (int depth = 0; depth < size.rows; ++depth) {
    std::string label;
    if (size.rows > 1 && depth == 0) label = "back";
    if (size.rows > 1 && depth == size.rows - 1) label = "front";
    out << "  " << std::left << std::setw(6) << label << std::right;
    for (int column = 0; column < size.columns; ++column) {
      out << "|" << std::setw(3) << filled_at[static_cast<std::size_t>(attributes.box_at(column, depth))] << " ";
    }
    out << "|\n";
  }
}

}  // namespace shelf
