// Conversions between the compiled ST library's types (deltaplc_st: arrays indexed 1..3, ST_Vec3,
// ST_Mat3) and Eigen, for the C++ that calls st_lib (experiments, tests, benchmarks). Data
// conversion only: nothing of st_lib is computed here.
#pragma once

#include <Eigen/Core>

#include "deltaplc_st.hpp"

namespace deltaplc::st_eigen {

using Joint3 = iec::Array<iec::LREAL, 1, 3>;

inline Joint3 to_joint(const Eigen::Vector3d& v) {
  Joint3 a{};
  a[1] = v(0);
  a[2] = v(1);
  a[3] = v(2);
  return a;
}
inline Eigen::Vector3d from_joint(const Joint3& a) { return {a[1], a[2], a[3]}; }
inline deltaplc_st::ST_Vec3 to_vec(const Eigen::Vector3d& v) { return deltaplc_st::F_Vec3(v(0), v(1), v(2)); }
inline Eigen::Vector3d from_vec(const deltaplc_st::ST_Vec3& v) { return {v.X, v.Y, v.Z}; }
inline Eigen::Matrix3d from_mat(const deltaplc_st::ST_Mat3& m) {
  Eigen::Matrix3d r;
  for (int i = 1; i <= 3; ++i)
    for (int j = 1; j <= 3; ++j) r(i - 1, j - 1) = m.M[i][j];
  return r;
}

}  // namespace deltaplc::st_eigen
