// The integration tests' helpers: the Eigen conversions of deltaplc/st_eigen.hpp and a parameter set.
#pragma once

#include <Eigen/Core>

#include "deltaplc/st_eigen.hpp"

namespace deltaplc::integration {

using st_eigen::from_joint;
using st_eigen::from_mat;
using st_eigen::from_vec;
using st_eigen::Joint3;
using st_eigen::to_joint;
using st_eigen::to_vec;

/// The thesis robot parameters without friction (Kv = Fc = 0).
inline deltaplc_st::ST_DeltaMass robot_mass_frictionless() {
  deltaplc_st::ST_DeltaMass m = deltaplc_st::F_DeltaMassRobot(9.81);
  m.ViscousFriction = 0.0;
  m.CoulombFriction = 0.0;
  return m;
}

}  // namespace deltaplc::integration
