// FROZEN COPY for bench/sim/bench_plant_step.cpp only: sim/…/plant/kernel.cpp as of commit c165459 (before the
// speed work of issue 5), namespace renamed to plant_baseline, so that one benchmark run can compare
// the old and the current plant. Not used by anything else; do not edit.
#include "kernel.hpp"

#include <cmath>

namespace deltaplc::sim::plant_baseline {

namespace {

constexpr double kCosPhi[3] = {1.0, -0.5, -0.5};
constexpr double kSinPhi[3] = {0.0, 0.86602540378443864676, -0.86602540378443864676};

inline double dot(const double* x, const double* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; }
inline void cross(const double* x, const double* y, double* out) {
  out[0] = x[1] * y[2] - x[2] * y[1];
  out[1] = x[2] * y[0] - x[0] * y[2];
  out[2] = x[0] * y[1] - x[1] * y[0];
}

}  // namespace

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
}

bool forward_acceleration(const DynamicsCoefficients& k, const double s[3], const double c[3],
                          const double qd[3], const double tau[3], double qdd[3]) {
  // elbows B, tangents u = ∂B/∂θ, curvatures w = ∂²B/∂θ²
  double B[3][3], u[3][3], w[3][3];
  for (int i = 0; i < 3; ++i) {
    const double radial = k.a * c[i] + k.rr;
    B[i][0] = radial * kCosPhi[i];
    B[i][1] = radial * kSinPhi[i];
    B[i][2] = k.a * s[i];
    const double as = k.a * s[i], ac = k.a * c[i];
    u[i][0] = -as * kCosPhi[i];
    u[i][1] = -as * kSinPhi[i];
    u[i][2] = ac;
    w[i][0] = -ac * kCosPhi[i];
    w[i][1] = -ac * kSinPhi[i];
    w[i][2] = -as;
  }
  // forward kinematics: circumcentre of the elbow triangle + offset along its normal (+z side)
  const double e1[3] = {B[0][0] - B[2][0], B[0][1] - B[2][1], B[0][2] - B[2][2]};
  const double e2[3] = {B[1][0] - B[2][0], B[1][1] - B[2][1], B[1][2] - B[2][2]};
  double n[3];
  cross(e1, e2, n);
  const double n2 = dot(n, n);
  if (!(n2 > k.tiny_n2)) return false;
  const double e11 = dot(e1, e1), e22 = dot(e2, e2);
  const double t[3] = {e11 * e2[0] - e22 * e1[0], e11 * e2[1] - e22 * e1[1], e11 * e2[2] - e22 * e1[2]};
  double wc[3];
  cross(t, n, wc);
  const double inv_n2 = 1.0 / n2;
  for (double& x : wc) x *= 0.5 * inv_n2;
  const double h2 = k.b2 - dot(wc, wc);
  if (!(h2 > k.boundary_h2)) return false;
  double kk = std::sqrt(h2 * inv_n2);
  if (n[2] < 0.0) kk = -kk;
  const double X[3] = {B[2][0] + wc[0] + kk * n[0], B[2][1] + wc[1] + kk * n[1], B[2][2] + wc[2] + kk * n[2]};

  // Jx rows r_i = X − B_i, Jq = diag(r_i·u_i), Jx⁻¹ columns = (r1×r2, r2×r0, r0×r1)/det
  double r[3][3], jq[3];
  for (int i = 0; i < 3; ++i) {
    for (int d = 0; d < 3; ++d) r[i][d] = X[d] - B[i][d];
    jq[i] = dot(r[i], u[i]);
  }
  double C[3][3];  // columns of Jx⁻¹ (before 1/det): C[j] is column j
  cross(r[1], r[2], C[0]);
  cross(r[2], r[0], C[1]);
  cross(r[0], r[1], C[2]);
  const double det = dot(r[0], C[0]);
  if (!(std::abs(det) > k.det_tol)) return false;
  const double inv_det = 1.0 / det;
  double J[3][3];  // J = Jx⁻¹ diag(jq), J[d][j] = C[j][d]·jq[j]/det
  for (int j = 0; j < 3; ++j) {
    const double f = jq[j] * inv_det;
    for (int d = 0; d < 3; ++d) J[d][j] = C[j][d] * f;
  }

  // Ẋ = J q̇; Ẍ at q̈ = 0: Jx Ẍ = [r_i·w_i q̇_i² − |Ẋ − u_i q̇_i|²]
  double Xd[3];
  for (int d = 0; d < 3; ++d) Xd[d] = J[d][0] * qd[0] + J[d][1] * qd[1] + J[d][2] * qd[2];
  double qd2[3], rhs[3];
  for (int i = 0; i < 3; ++i) {
    qd2[i] = qd[i] * qd[i];
    const double rel[3] = {Xd[0] - u[i][0] * qd[i], Xd[1] - u[i][1] * qd[i], Xd[2] - u[i][2] * qd[i]};
    rhs[i] = dot(r[i], w[i]) * qd2[i] - dot(rel, rel);
  }
  double av[3];
  for (int d = 0; d < 3; ++d) av[d] = (C[0][d] * rhs[0] + C[1][d] * rhs[1] + C[2][d] * rhs[2]) * inv_det;
  double Wq[3];  // W q̇² = Σ w_i q̇_i²
  for (int d = 0; d < 3; ++d) Wq[d] = w[0][d] * qd2[0] + w[1][d] * qd2[1] + w[2][d] * qd2[2];

  // right-hand side τ − h − G
  double f[3];
  for (int i = 0; i < 3; ++i) {
    const double Jt_av = J[0][i] * av[0] + J[1][i] * av[1] + J[2][i] * av[2];
    const double Jt_Wq = J[0][i] * Wq[0] + J[1][i] * Wq[1] + J[2][i] * Wq[2];
    const double vp = k.mb6 * (dot(u[i], av) + Jt_Wq) + k.mpb * Jt_av;
    const double gr = -k.g_arm * c[i] - k.g_platform * J[2][i];
    f[i] = tau[i] - vp - gr;
  }

  // M = Ia + mb/6 (UᵀJ + JᵀU) + (mp + mb) JᵀJ, symmetric
  double M[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      const double uj = u[i][0] * J[0][j] + u[i][1] * J[1][j] + u[i][2] * J[2][j];  // (UᵀJ)_ij
      const double ju = u[j][0] * J[0][i] + u[j][1] * J[1][i] + u[j][2] * J[2][i];  // (UᵀJ)_ji
      const double jj = J[0][i] * J[0][j] + J[1][i] * J[1][j] + J[2][i] * J[2][j];
      M[i][j] = M[j][i] = k.mb6 * (uj + ju) + k.mpb * jj + (i == j ? k.ia : 0.0);
    }
  }
  // solve by the adjugate (M is symmetric positive definite; det > 0)
  const double A00 = M[1][1] * M[2][2] - M[1][2] * M[1][2];
  const double A01 = M[0][2] * M[1][2] - M[0][1] * M[2][2];
  const double A02 = M[0][1] * M[1][2] - M[0][2] * M[1][1];
  const double A11 = M[0][0] * M[2][2] - M[0][2] * M[0][2];
  const double A12 = M[0][1] * M[0][2] - M[0][0] * M[1][2];
  const double A22 = M[0][0] * M[1][1] - M[0][1] * M[0][1];
  const double detM = M[0][0] * A00 + M[0][1] * A01 + M[0][2] * A02;
  if (!(detM > 0.0) || !(M[0][0] > 0.0) || !(A22 > 0.0)) return false;  // not positive definite
  const double inv = 1.0 / detM;
  qdd[0] = (A00 * f[0] + A01 * f[1] + A02 * f[2]) * inv;
  qdd[1] = (A01 * f[0] + A11 * f[1] + A12 * f[2]) * inv;
  qdd[2] = (A02 * f[0] + A12 * f[1] + A22 * f[2]) * inv;
  return std::isfinite(qdd[0]) && std::isfinite(qdd[1]) && std::isfinite(qdd[2]);
}

}  // namespace deltaplc::sim::plant_baseline
