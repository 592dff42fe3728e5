// Integration test: simplified vs non-simplified dynamics model of the compiled ST library on the
// thesis's test motion (digest §7, §9: elliptical path [0.150, 0, 0.750] -> [-0.150, 0, 0.750] m,
// height 0.025 m, modified sine a = 0.125, Af = 0.5, one-way times T = 0.35 / 0.30 / 0.25 s).
// Both models are evaluated by st_lib (F_DeltaDynTask = eq. 3-37, F_DeltaDynSimpTask = 1/3 of each
// passive arm on the platform, 2/3 on the elbow), robot parameters (tables 3-2, 5-1), frictionless
// (friction is the same term in both models and cancels from the difference). The table is printed
// and written to <build>/reports/simplified_vs_full.md.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "deltaplc_st.hpp"
#include "st_eigen.hpp"

namespace deltaplc::integration {
namespace {

using deltaplc_st::E_KinError;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// =================================================================================================
// TEST-ONLY CODE: the path and the motion law of the test motion.
// st_lib has no path planning yet (a later issue adds the ellipse and the modified sine in ST);
// until then this test generates the motion from the digest's formulas. It is not a host-side
// implementation of anything st_lib does, and nothing outside this test may use it.
// =================================================================================================

/// Modified sine (eq. 3-44 ... 3-47 as corrected in DIGEST §7): s(u) on u = t/T ∈ [0, 1], with its
/// first and second derivatives with respect to u.
struct ModifiedSine {
  double a, Af, Ca;
  ModifiedSine(double a_, double Af_) : a(a_), Af(Af_), Ca(kPi * kPi / (a_ * kPi + 2.0 * (1.0 - 2.0 * a_))) {}

  void eval(double u, double& s, double& sd, double& sdd) const {
    const double pi2 = kPi * kPi, lin = Ca * a / kPi;
    const double ph = (1.0 - 2.0 * a) * kPi / (2.0 * (1.0 - a));
    if (u <= Af * a) {  // f1
      const double w = kPi / (2.0 * Af * a);
      s = lin * u - (2.0 * Ca * Af * a * a / pi2) * std::sin(w * u);
      sd = lin * (1.0 - std::cos(w * u));
      sdd = Ca / (2.0 * Af) * std::sin(w * u);
    } else if (u <= Af) {  // f2
      const double w = kPi / (2.0 * Af * (1.0 - a));
      s = 2.0 * Ca * Af * (1.0 - 2.0 * a) / pi2 + lin * u -
          (2.0 * Ca * Af * (1.0 - a) * (1.0 - a) / pi2) * std::sin(w * u + ph);
      sd = lin - (Ca * (1.0 - a) / kPi) * std::cos(w * u + ph);
      sdd = Ca / (2.0 * Af) * std::sin(w * u + ph);
    } else if (u <= 1.0 - (1.0 - Af) * a) {  // f3
      const double w = kPi / (2.0 * (1.0 - Af) * (1.0 - a));
      const double v = 1.0 - u;
      s = 1.0 - 2.0 * Ca * (1.0 - Af) * (1.0 - 2.0 * a) / pi2 - lin * v +
          (2.0 * Ca * (1.0 - Af) * (1.0 - a) * (1.0 - a) / pi2) * std::sin(w * v + ph);
      sd = lin - (Ca * (1.0 - a) / kPi) * std::cos(w * v + ph);
      sdd = -Ca / (2.0 * (1.0 - Af)) * std::sin(w * v + ph);
    } else {  // f4
      const double w = kPi / (2.0 * (1.0 - Af) * a);
      const double v = 1.0 - u;
      s = 1.0 - lin * v + (2.0 * Ca * (1.0 - Af) * a * a / pi2) * std::sin(w * v);
      sd = lin * (1.0 - std::cos(w * v));
      sdd = -Ca / (2.0 * (1.0 - Af)) * std::sin(w * v);
    }
  }
};

/// Elliptical path (eq. 3-38 ... 3-43) from P1 to P2 with lift δ towards the base (B = −δ since z
/// points down): P(s) = P0 + Rz(φ)·[[A,0,0],[0,1,0],[C,0,B]]·[cos πs, 0, sin πs]ᵀ, with its first
/// and second derivatives with respect to s.
struct EllipsePath {
  Vector3d P0;
  double A, B, C, cphi, sphi;
  EllipsePath(const Vector3d& P1, const Vector3d& P2, double delta)
      : P0(0.5 * (P1 + P2)),
        A(0.5 * std::hypot(P1.x() - P2.x(), P1.y() - P2.y())),
        B(-delta),
        C(0.5 * (P1.z() - P2.z())) {
    const double phi = std::atan2(P1.y() - P2.y(), P1.x() - P2.x());
    cphi = std::cos(phi);
    sphi = std::sin(phi);
  }
  /// Rz(φ)·[[A,0,0],[0,1,0],[C,0,B]]·[c, 0, s]ᵀ
  Vector3d map(double c, double s) const {
    const double lx = A * c, lz = C * c + B * s;
    return {cphi * lx, sphi * lx, lz};
  }
  void eval(double s, Vector3d& P, Vector3d& dP, Vector3d& ddP) const {
    const double c = std::cos(kPi * s), sn = std::sin(kPi * s);
    P = P0 + map(c, sn);
    dP = map(-kPi * sn, kPi * c);
    ddP = map(-kPi * kPi * c, -kPi * kPi * sn);
  }
};

// ============================== end of test-only path code =======================================

const Vector3d kP1(0.150, 0.0, 0.750), kP2(-0.150, 0.0, 0.750);
constexpr double kDelta = 0.025, kA = 0.125, kAf = 0.5;

// Self-check of the test-only motion: boundary values, continuity of s, ṡ, s̈ at the segment
// boundaries, peak speed Ca/π at u = Af, and the path's end points and apex.
TEST(TestMotion, ModifiedSineAndEllipseAreConsistent) {
  const ModifiedSine ms(kA, kAf);
  EXPECT_NEAR(ms.Ca, 5.21457, 1e-5);  // digest §7
  double s, sd, sdd;
  ms.eval(0.0, s, sd, sdd);
  EXPECT_NEAR(s, 0.0, 1e-15);
  EXPECT_NEAR(sd, 0.0, 1e-15);
  ms.eval(1.0, s, sd, sdd);
  EXPECT_NEAR(s, 1.0, 1e-15);
  EXPECT_NEAR(sd, 0.0, 1e-14);
  ms.eval(kAf, s, sd, sdd);
  EXPECT_NEAR(sd, ms.Ca / kPi, 1e-12);
  for (const double ub : {kAf * kA, kAf, 1.0 - (1.0 - kAf) * kA}) {
    double s0, v0, a0, s1, v1, a1;
    ms.eval(ub - 1e-12, s0, v0, a0);
    ms.eval(ub + 1e-12, s1, v1, a1);
    EXPECT_NEAR(s0, s1, 1e-10) << "u = " << ub;
    EXPECT_NEAR(v0, v1, 1e-9) << "u = " << ub;
    EXPECT_NEAR(a0, a1, 1e-9) << "u = " << ub;
  }
  // ṡ and s̈ are the derivatives of s (central differences)
  for (double u = 0.01; u < 1.0; u += 0.0137) {
    const double h = 1e-6;
    double sp, vp, ap, sm, vm, am;
    ms.eval(u, s, sd, sdd);
    ms.eval(u + h, sp, vp, ap);
    ms.eval(u - h, sm, vm, am);
    EXPECT_NEAR((sp - sm) / (2 * h), sd, 1e-7) << "u = " << u;
    EXPECT_NEAR((vp - vm) / (2 * h), sdd, 1e-6) << "u = " << u;
  }
  const EllipsePath path(kP1, kP2, kDelta);
  Vector3d P, dP, ddP;
  path.eval(0.0, P, dP, ddP);
  EXPECT_LT((P - kP1).norm(), 1e-15);
  EXPECT_NEAR(dP.x(), 0.0, 1e-15);  // vertical departure
  path.eval(1.0, P, dP, ddP);
  EXPECT_LT((P - kP2).norm(), 1e-15);
  path.eval(0.5, P, dP, ddP);
  EXPECT_NEAR(P.z(), 0.750 - kDelta, 1e-15);  // the lift goes towards the base (smaller z)
}

struct Row {
  double T;
  std::array<double, 3> peak_full{}, peak_simp{}, max_diff{}, pct{};
};

Row evaluate(double T) {
  const ModifiedSine ms(kA, kAf);
  const EllipsePath path(kP1, kP2, kDelta);
  const deltaplc_st::ST_DeltaGeometry geo = deltaplc_st::F_DeltaGeometryThesis(1.0);
  const deltaplc_st::ST_DeltaMass mass = robot_mass_frictionless();
  Row r;
  r.T = T;
  const int n = static_cast<int>(std::lround(T / 1e-4));  // 0.1 ms steps (the controller runs at 1 ms)
  for (int k = 0; k <= n; ++k) {
    const double u = static_cast<double>(k) / n;
    double s, sd, sdd;
    ms.eval(u, s, sd, sdd);
    Vector3d P, dP, ddP;
    path.eval(s, P, dP, ddP);
    const double sdot = sd / T, sddot = sdd / (T * T);
    const Vector3d V = dP * sdot, Acc = ddP * sdot * sdot + dP * sddot;
    const auto full = deltaplc_st::F_DeltaDynTask(geo, mass, to_vec(P), to_vec(V), to_vec(Acc));
    const auto simp = deltaplc_st::F_DeltaDynSimpTask(geo, mass, to_vec(P), to_vec(V), to_vec(Acc));
    EXPECT_EQ(full.Error, E_KinError::KinOk);
    EXPECT_EQ(simp.Error, E_KinError::KinOk);
    const Vector3d tf = from_joint(full.Total), ts = from_joint(simp.Total);
    for (int i = 0; i < 3; ++i) {
      const auto j = static_cast<std::size_t>(i);
      r.peak_full[j] = std::max(r.peak_full[j], std::fabs(tf(i)));
      r.peak_simp[j] = std::max(r.peak_simp[j], std::fabs(ts(i)));
      r.max_diff[j] = std::max(r.max_diff[j], std::fabs(ts(i) - tf(i)));
    }
  }
  for (std::size_t j = 0; j < 3; ++j) r.pct[j] = 100.0 * r.max_diff[j] / r.peak_full[j];
  return r;
}

TEST(SimplifiedVsFull, ThesisTestMotionTable) {
  std::ostringstream md;
  md << "# Simplified vs non-simplified dynamics on the thesis's test motion\n\n"
     << "Elliptical path [0.150, 0, 0.750] -> [-0.150, 0, 0.750] m, height 0.025 m (towards the base),\n"
     << "modified sine a = 0.125, Af = 0.5; robot parameters (tables 3-2, 5-1), frictionless; both\n"
     << "models computed by the compiled ST library (F_DeltaDynTask, eq. 3-37, and F_DeltaDynSimpTask,\n"
     << "1/3 of each passive arm on the platform and 2/3 on the elbow), sampled every 0.1 ms.\n"
     << "Percentages are of the peak |tau| of the full model on the same axis.\n\n"
     << "| T (s) | peak \\|tau\\| full, axis 1 / 2 / 3 (N·m) | max \\|tau_simp - tau_full\\| axis 1 / 2 / 3 (N·m) "
        "| axis 1 / 2 / 3 (% of peak) |\n"
     << "|---|---|---|---|\n";
  double worst_pct = 0.0;
  for (const double T : {0.35, 0.30, 0.25}) {
    const Row r = evaluate(T);
    char line[400];
    std::snprintf(line, sizeof line,
                  "| %.2f | %.3f / %.3f / %.3f | %.4f / %.4f / %.4f | %.2f / %.2f / %.2f |\n", r.T,
                  r.peak_full[0], r.peak_full[1], r.peak_full[2], r.max_diff[0], r.max_diff[1],
                  r.max_diff[2], r.pct[0], r.pct[1], r.pct[2]);
    md << line;
    for (std::size_t j = 0; j < 3; ++j) {
      worst_pct = std::max(worst_pct, r.pct[j]);
      // small but non-zero: the simplification is a model error, not a bug (digest §5: ~3 %)
      EXPECT_GT(r.pct[j], 0.1) << "T = " << T << " axis " << j + 1;
      EXPECT_LT(r.pct[j], 10.0) << "T = " << T << " axis " << j + 1;
    }
    // the arms at 120° and 240° are mirror images for a path in the x-z plane
    EXPECT_NEAR(r.max_diff[1], r.max_diff[2], 1e-9);
  }
  md << "\nLargest difference: " << std::fixed;
  md.precision(2);
  md << worst_pct << " % of the axis's peak torque.\n";
  std::printf("\n%s\n", md.str().c_str());

  const std::filesystem::path dir(DELTAPLC_REPORT_DIR);
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / "simplified_vs_full.md");
  out << md.str();
  ASSERT_TRUE(out.good()) << "cannot write " << (dir / "simplified_vs_full.md");
  RecordProperty("report", (dir / "simplified_vs_full.md").string());
}

}  // namespace
}  // namespace deltaplc::integration
