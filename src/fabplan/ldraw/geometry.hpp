#pragma once
// Points, LDraw transforms and boxes in LDU (LDraw units; -Y is up).

#include <algorithm>
#include <array>
#include <limits>

namespace fabplan::ldraw {

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

// A type-1 line's placement: p' = m * p + t, m row-major as the line writes it (a b c / d e f / g h i).
struct Transform {
  std::array<double, 9> m{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3 t;

  [[nodiscard]] Vec3 apply(const Vec3& p) const {
    return {m[0] * p.x + m[1] * p.y + m[2] * p.z + t.x, m[3] * p.x + m[4] * p.y + m[5] * p.z + t.y,
            m[6] * p.x + m[7] * p.y + m[8] * p.z + t.z};
  }
  // The direction a local vector points to (no translation).
  [[nodiscard]] Vec3 direction(const Vec3& v) const {
    return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
            m[6] * v.x + m[7] * v.y + m[8] * v.z};
  }
  // This transform applied after `inner`: (this ∘ inner)(p) = this(inner(p)).
  [[nodiscard]] Transform then_inner(const Transform& inner) const {
    Transform out;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        out.m[r * 3 + c] = m[r * 3] * inner.m[c] + m[r * 3 + 1] * inner.m[3 + c] + m[r * 3 + 2] * inner.m[6 + c];
      }
    }
    out.t = apply(inner.t);
    return out;
  }
};

struct Segment {
  Vec3 a;
  Vec3 b;
};

struct Box {
  Vec3 min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity()};
  Vec3 max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity()};

  [[nodiscard]] bool empty() const { return min.x > max.x; }
  void extend(const Vec3& p) {
    min = {std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
  }
};

}  // namespace fabplan::ldraw
