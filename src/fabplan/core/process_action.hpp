#pragma once
// Process actions: one abstract step from the product's point of view (pick a
// brick, place it), with the behaviour interfaces it needs from manipulators.
// A skill module proposes them; manipulators are assigned afterwards.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "fabplan/core/attribute.hpp"
#include "fabplan/core/manipulator.hpp"

namespace fabplan {

// Behaviour interfaces (the paper's "generic behavior interfaces").
enum Behaviour : std::uint8_t {
  kBehaviourMove = 1,     // carry something through space: a robot
  kBehaviourGrasp = 2,    // close on a part: a gripper that holds nothing yet
  kBehaviourRelease = 4,  // open and let go: the gripper that holds the parts
};

struct ProcessAction {
  // Room for the skill's parameters. An action is copied into every search node
  // and compared, so they are held by value, in a few bytes.
  static constexpr std::size_t kPayloadBytes = 24;

  std::uint16_t skill = 0;                // index of the proposing skill in PlanningProblem::skills
  std::uint16_t kind = 0;                 // the skill's own action kind
  std::uint8_t behaviours = 0;            // Behaviour bits needed
  ManipulatorId holder = kNoManipulator;  // must be performed by this gripper (it holds the parts)

  // The skill's parameters, as a struct of the skill's own: the core only keeps
  // its bytes. Unpack with the type that was packed (the skill knows it from `kind`).
  template <class T>
  void set_parameters(const T& parameters) {
    check_payload<T>();
    payload_ = {};
    std::memcpy(payload_.data(), &parameters, sizeof(T));
  }
  template <class T>
  [[nodiscard]] T parameters() const {
    check_payload<T>();
    T out;
    std::memcpy(&out, payload_.data(), sizeof(T));
    return out;
  }

  friend bool operator==(const ProcessAction&, const ProcessAction&) = default;

 private:
  template <class T>
  static constexpr void check_payload() {
    static_assert(std::is_trivially_copyable_v<T>, "action parameters are copied as bytes");
    // No padding: equal parameters are equal bytes, so actions compare by their payload.
    static_assert(std::has_unique_object_representations_v<T>, "action parameters must have no padding");
    static_assert(sizeof(T) <= kPayloadBytes, "action parameters must fit ProcessAction::kPayloadBytes");
  }

  alignas(std::int32_t) std::array<std::byte, kPayloadBytes> payload_{};
};
static_assert(sizeof(ProcessAction) == 32, "an action is in every search node: keep it small");

// What executing an action with given manipulators changes.
struct Transition {
  std::vector<AttributeId> removes;
  std::vector<AttributeId> establishes;
  void clear() {
    removes.clear();
    establishes.clear();
  }
};

}  // namespace fabplan
