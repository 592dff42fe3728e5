// The plant's forward-dynamics kernel as an inline function: kernel.cpp wraps it as
// forward_acceleration(), delta_robot.cpp inlines it into the RK4 stages (no call, the stage's
// sin/cos, velocities and torques stay in registers). Private to deltaplc_plant.
//
// The equations are those of sim/src/dynamics_fast.cpp (the hand-differentiated Lagrangian):
//   M q̈ = τ − h − G,  M = Ia I + mb/6 (UᵀJ + JᵀU) + (mp + mb) JᵀJ,
//   h = mb/6 (Uᵀ av + Jᵀ W q̇²) + (mp + mb) Jᵀ av,  G_i = −g a (ma/2 + me + mb/2) cos θi − g (mp + 3mb/2) J_zi,
//   J = Jx⁻¹ Jq,  Jx rows r_i = X − B_i,  Jq = diag(r_i·u_i),  av = Jx⁻¹ [r_i·w_i q̇i² − |Ẋ − u_i q̇i|²],
// rearranged so that fewer operations are needed (all rearrangements exact in real arithmetic):
//  * with σ = √(mp + mb), β = (mb/6)/σ and L = σ J + β U:
//      M = Ia I + LᵀL − β² UᵀU,  (UᵀU)_ii = a², (UᵀU)_ij = a² (cos θi cos θj − ½ sin θi sin θj)  (i ≠ j:
//      cos(φi − φj) = −½ for arms 120° apart), so M costs six 3-vector dots;
//      h + G = Lᵀ(σ av) + Jᵀ(mb/6 W q̇² − g (mp + 3mb/2) ẑ) − g a (…) cos θ;
//  * J and Jx⁻¹ are never formed: with C_j the cofactor columns (r_1×r_2, r_2×r_0, r_0×r_1),
//    Jx⁻¹ = [C_0 C_1 C_2]/det and J_j = g_j C_j with g_j = (r_j·u_j)/det;
//  * B_i, u_i = ∂B_i/∂θi, w_i = ∂²B_i/∂θi² are written per arm with the constants cos φ = 1, −½, −½
//    and sin φ = 0, ±√3/2 folded in; r_i·u_i and r_i·w_i through the radial part of r_i.
// The FK and the failure tests (collinear elbows, spheres touching or apart, |det Jx| small,
// M not positive definite, a non-finite result) are those of forward_dynamics_fast.
#pragma once

#include <cmath>

#include "deltaplc/sim/plant/kernel.hpp"

namespace deltaplc::sim::plant::detail {

inline constexpr double kSqrt3Half = 0.86602540378443864676;  // sin 120°

/// q̈ = M⁻¹(τ − h − G) at the angles whose sines/cosines are s, c; false where
/// forward_dynamics_fast fails.
inline bool forward_acceleration_impl(const DynamicsCoefficients& k, const double* s, const double* c,
                                      const double* qd, const double* tau, double* qdd) {
  constexpr double S = kSqrt3Half;
  const double a = k.a;
  // a sin θ, a cos θ and the radial distance ρ = a cos θ + R − r of each elbow
  const double as0 = a * s[0], as1 = a * s[1], as2 = a * s[2];
  const double ac0 = a * c[0], ac1 = a * c[1], ac2 = a * c[2];
  const double p0 = ac0 + k.rr, p1 = ac1 + k.rr, p2 = ac2 + k.rr;
  // elbows B0 = (ρ0, 0, as0), B1 = (−ρ1/2, Sρ1, as1), B2 = (−ρ2/2, −Sρ2, as2); e1 = B0 − B2, e2 = B1 − B2
  const double e1x = p0 + 0.5 * p2, e1y = S * p2, e1z = as0 - as2;
  const double e2x = 0.5 * (p2 - p1), e2y = S * (p1 + p2), e2z = as1 - as2;
  // forward kinematics: circumcentre of the elbow triangle + offset along its normal (+z side)
  const double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
  const double n2 = nx * nx + ny * ny + nz * nz;
  if (!(n2 > k.tiny_n2)) return false;
  const double e11 = e1x * e1x + e1y * e1y + e1z * e1z, e22 = e2x * e2x + e2y * e2y + e2z * e2z;
  const double tx = e11 * e2x - e22 * e1x, ty = e11 * e2y - e22 * e1y, tz = e11 * e2z - e22 * e1z;
  const double inv_n2 = 1.0 / n2;
  const double hs = 0.5 * inv_n2;
  const double wx = (ty * nz - tz * ny) * hs, wy = (tz * nx - tx * nz) * hs, wz = (tx * ny - ty * nx) * hs;
  const double h2 = k.b2 - (wx * wx + wy * wy + wz * wz);
  if (!(h2 > k.boundary_h2)) return false;
  double kk = std::sqrt(h2 * inv_n2);
  if (nz < 0.0) kk = -kk;
  // rods r_i = X − B_i with X − B2 = w + kk n
  const double r2x = wx + kk * nx, r2y = wy + kk * ny, r2z = wz + kk * nz;
  const double r0x = r2x - e1x, r0y = r2y - e1y, r0z = r2z - e1z;
  const double r1x = r2x - e2x, r1y = r2y - e2y, r1z = r2z - e2z;
  // radial parts of the rods (component along (cos φi, sin φi, 0)); r·u = a(cos θ r_z − sin θ r_rad),
  // r·w = −a(cos θ r_rad + sin θ r_z)
  const double q0 = r0x, q1 = -0.5 * r1x + S * r1y, q2 = -0.5 * r2x - S * r2y;
  const double jq0 = ac0 * r0z - as0 * q0, jq1 = ac1 * r1z - as1 * q1, jq2 = ac2 * r2z - as2 * q2;
  const double rw0 = -(ac0 * q0 + as0 * r0z), rw1 = -(ac1 * q1 + as1 * r1z), rw2 = -(ac2 * q2 + as2 * r2z);
  // cofactor columns of Jx: Jx⁻¹ = [C0 C1 C2] / det
  const double C0x = r1y * r2z - r1z * r2y, C0y = r1z * r2x - r1x * r2z, C0z = r1x * r2y - r1y * r2x;
  const double C1x = r2y * r0z - r2z * r0y, C1y = r2z * r0x - r2x * r0z, C1z = r2x * r0y - r2y * r0x;
  const double C2x = r0y * r1z - r0z * r1y, C2y = r0z * r1x - r0x * r1z, C2z = r0x * r1y - r0y * r1x;
  const double det = r0x * C0x + r0y * C0y + r0z * C0z;
  if (!(std::abs(det) > k.det_tol)) return false;
  const double inv_det = 1.0 / det;
  // J_j = g_j C_j
  const double g0 = jq0 * inv_det, g1 = jq1 * inv_det, g2 = jq2 * inv_det;
  // Ẋ = J q̇
  const double v0 = g0 * qd[0], v1 = g1 * qd[1], v2 = g2 * qd[2];
  const double Xdx = C0x * v0 + C1x * v1 + C2x * v2;
  const double Xdy = C0y * v0 + C1y * v1 + C2y * v2;
  const double Xdz = C0z * v0 + C1z * v1 + C2z * v2;
  // Jx Ẍ at q̈ = 0: rhs_i = r_i·w_i q̇i² − |Ẋ − u_i q̇i|², u0 = (−as0, 0, ac0),
  // u1 = (as1/2, −S as1, ac1), u2 = (as2/2, S as2, ac2)
  const double d0 = qd[0] * qd[0], d1 = qd[1] * qd[1], d2 = qd[2] * qd[2];
  double rhs0, rhs1, rhs2;
  {
    const double ux = -as0 * qd[0], uz = ac0 * qd[0];
    const double ex = Xdx - ux, ey = Xdy, ez = Xdz - uz;
    rhs0 = rw0 * d0 - (ex * ex + ey * ey + ez * ez);
  }
  {
    const double sv = as1 * qd[1];
    const double ex = Xdx - 0.5 * sv, ey = Xdy + S * sv, ez = Xdz - ac1 * qd[1];
    rhs1 = rw1 * d1 - (ex * ex + ey * ey + ez * ez);
  }
  {
    const double sv = as2 * qd[2];
    const double ex = Xdx - 0.5 * sv, ey = Xdy - S * sv, ez = Xdz - ac2 * qd[2];
    rhs2 = rw2 * d2 - (ex * ex + ey * ey + ez * ez);
  }
  // σ av = σ Jx⁻¹ rhs
  const double sd = k.sigma * inv_det;
  const double Ax = (C0x * rhs0 + C1x * rhs1 + C2x * rhs2) * sd;
  const double Ay = (C0y * rhs0 + C1y * rhs1 + C2y * rhs2) * sd;
  const double Az = (C0z * rhs0 + C1z * rhs1 + C2z * rhs2) * sd;
  // Z = mb/6 Σ w_i q̇i² − g (mp + 3mb/2) ẑ
  const double cq0 = c[0] * d0, cq1 = c[1] * d1, cq2 = c[2] * d2;
  const double Zx = k.mb6_a * (0.5 * (cq1 + cq2) - cq0);
  const double Zy = k.mb6_a * S * (cq2 - cq1);
  const double Zz = -k.mb6_a * (s[0] * d0 + s[1] * d1 + s[2] * d2) - k.g_platform;
  // Jᵀ Z, then the L_j (C is not needed after this)
  const double JZ0 = g0 * (C0x * Zx + C0y * Zy + C0z * Zz);
  const double JZ1 = g1 * (C1x * Zx + C1y * Zy + C1z * Zz);
  const double JZ2 = g2 * (C2x * Zx + C2y * Zy + C2z * Zz);
  // L_j = σ g_j C_j + β u_j
  const double G0 = k.sigma * g0, G1 = k.sigma * g1, G2 = k.sigma * g2;
  const double bs0 = k.beta_a * s[0], bs1 = k.beta_a * s[1], bs2 = k.beta_a * s[2];
  const double bc0 = k.beta_a * c[0], bc1 = k.beta_a * c[1], bc2 = k.beta_a * c[2];
  const double L0x = G0 * C0x - bs0, L0y = G0 * C0y, L0z = G0 * C0z + bc0;
  const double L1x = G1 * C1x + 0.5 * bs1, L1y = G1 * C1y - S * bs1, L1z = G1 * C1z + bc1;
  const double L2x = G2 * C2x + 0.5 * bs2, L2y = G2 * C2y + S * bs2, L2z = G2 * C2z + bc2;
  // f = τ − h − G = τ + g a (…) cos θ − Lᵀ(σ av) − Jᵀ Z
  const double f0 = (tau[0] + k.g_arm * c[0] - JZ0) - (L0x * Ax + L0y * Ay + L0z * Az);
  const double f1 = (tau[1] + k.g_arm * c[1] - JZ1) - (L1x * Ax + L1y * Ay + L1z * Az);
  const double f2 = (tau[2] + k.g_arm * c[2] - JZ2) - (L2x * Ax + L2y * Ay + L2z * Az);
  // M = Ia I + LᵀL − β² UᵀU
  const double M00 = k.ia_minus + (L0x * L0x + L0y * L0y + L0z * L0z);
  const double M11 = k.ia_minus + (L1x * L1x + L1y * L1y + L1z * L1z);
  const double M22 = k.ia_minus + (L2x * L2x + L2y * L2y + L2z * L2z);
  const double M01 = (L0x * L1x + L0y * L1y + L0z * L1z) - k.beta2_a2 * (c[0] * c[1] - 0.5 * (s[0] * s[1]));
  const double M02 = (L0x * L2x + L0y * L2y + L0z * L2z) - k.beta2_a2 * (c[0] * c[2] - 0.5 * (s[0] * s[2]));
  const double M12 = (L1x * L2x + L1y * L2y + L1z * L2z) - k.beta2_a2 * (c[1] * c[2] - 0.5 * (s[1] * s[2]));
  // solve by the adjugate (M is symmetric positive definite; det > 0)
  const double A00 = M11 * M22 - M12 * M12;
  const double A01 = M02 * M12 - M01 * M22;
  const double A02 = M01 * M12 - M02 * M11;
  const double A11 = M00 * M22 - M02 * M02;
  const double A12 = M01 * M02 - M00 * M12;
  const double A22 = M00 * M11 - M01 * M01;
  const double detM = M00 * A00 + M01 * A01 + M02 * A02;
  if (!(detM > 0.0) || !(M00 > 0.0) || !(A22 > 0.0)) return false;  // not positive definite
  const double inv = 1.0 / detM;
  qdd[0] = (A00 * f0 + A01 * f1 + A02 * f2) * inv;
  qdd[1] = (A01 * f0 + A11 * f1 + A12 * f2) * inv;
  qdd[2] = (A02 * f0 + A12 * f1 + A22 * f2) * inv;
  return std::isfinite(qdd[0]) && std::isfinite(qdd[1]) && std::isfinite(qdd[2]);
}

}  // namespace deltaplc::sim::plant::detail
