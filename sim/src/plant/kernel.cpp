#include "deltaplc/sim/plant/kernel.hpp"

#include <cmath>

#include "kernel_impl.hpp"

namespace deltaplc::sim::plant {

DynamicsCoefficients::DynamicsCoefficients(const RobotParams& p) {
  const Geometry& g = p.geometry;
  const MassParams& m = p.mass;
  a = g.a;
  rr = g.reduced_radius();
  b2 = g.b * g.b;
  ia = p.reflected_rotor_inertia() + g.a * g.a * (m.ma / 3.0 + m.me + m.mb / 3.0);
  mb6 = m.mb / 6.0;
  mpb = m.mp + m.mb;
  g_arm = p.gravity * g.a * (m.ma / 2.0 + m.me + m.mb / 2.0);
  g_platform = p.gravity * (m.mp + 1.5 * m.mb);
  const double L = g.a + g.b + std::abs(g.reduced_radius());  // as in chain.hpp
  tiny_n2 = 1e-24 * L * L * L * L;
  boundary_h2 = 1e-14 * b2;
  det_tol = 1e-12 * g.b * g.b * g.b;
  sigma = std::sqrt(mpb);
  const double beta = sigma > 0.0 ? mb6 / sigma : 0.0;
  beta_a = beta * g.a;
  beta2_a2 = beta_a * beta_a;
  ia_minus = ia - beta2_a2;
  mb6_a = mb6 * g.a;
}

bool forward_acceleration(const DynamicsCoefficients& k, const double s[3], const double c[3],
                          const double qd[3], const double tau[3], double qdd[3]) {
  return detail::forward_acceleration_impl(k, s, c, qd, tau, qdd);
}

}  // namespace deltaplc::sim::plant
