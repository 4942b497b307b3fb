#pragma once
// LDraw poses (a position and a row-major 3x3 matrix, as on a type-1 line)
// composed with Eigen. Internal to the LDraw reader and the layout code.

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>

namespace fabplan::ldraw::pose_math {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<double, 9>;
using RowMatrix3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

inline Eigen::Map<const RowMatrix3> view(const Mat3& m) { return Eigen::Map<const RowMatrix3>(m.data()); }
inline Eigen::Map<const Eigen::Vector3d> view(const Vec3& v) { return Eigen::Map<const Eigen::Vector3d>(v.data()); }

inline Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 out;
  Eigen::Map<RowMatrix3>(out.data()) = view(a) * view(b);
  return out;
}

inline Mat3 transpose(const Mat3& m) {
  Mat3 out;
  Eigen::Map<RowMatrix3>(out.data()) = view(m).transpose();
  return out;
}

// m p + offset
inline Vec3 transform(const Mat3& m, const Vec3& p, const Vec3& offset = {0, 0, 0}) {
  Vec3 out;
  Eigen::Map<Eigen::Vector3d>(out.data()) = view(m) * view(p) + view(offset);
  return out;
}

inline double determinant(const Mat3& m) { return view(m).determinant(); }

}  // namespace fabplan::ldraw::pose_math
