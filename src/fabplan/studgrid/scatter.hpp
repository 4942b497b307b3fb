#pragma once
// The paper's random set-up (EXPERIMENTS.md, "Protocol"): every goal brick
// lies flat on the plate at a random cell and quarter turn, with at least one
// free stud cell between any two bricks and between any brick and the goal's
// footprint, none on the plate's stud-less corner cells. `anywhere` drops the
// footprint rule. Seed i always gives the same scene.

#include <cstdint>
#include <string>
#include <vector>

#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/ldraw.hpp"

namespace fabplan::studgrid {

// The scene as LDraw parts: the plate (at the origin) first, then one part
// per goal brick in goal order. Throws InputError when the bricks do not fit.
[[nodiscard]] std::vector<LdrawPart> scatter_scene(const Layout& goal, std::uint64_t seed, bool anywhere);

// Deterministic pseudo-random numbers, the same on every platform (the
// standard library's distributions are not).
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  // Uniform in [0, n), n > 0, without modulo bias.
  std::uint64_t below(std::uint64_t n);

 private:
  std::uint64_t state_;
};

}  // namespace fabplan::studgrid
