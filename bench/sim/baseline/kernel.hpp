// FROZEN COPY for bench/sim/bench_plant_step.cpp only: sim/…/plant/kernel.hpp as of commit c165459 (before the
// speed work of issue 5), namespace renamed to plant_baseline, so that one benchmark run can compare
// the old and the current plant. Not used by anything else; do not edit.
// deltaplc::sim::plant — the plant's forward-dynamics kernel: sim::forward_dynamics_fast (the same
// closed form of the Lagrangian, the same singularity tests, see sim/src/dynamics_fast.cpp) written
// as straight-line scalar code for the RK4 stages of DeltaRobot, taking sin/cos of the joint angles
// from the caller so that the stages can share them (angle addition, delta_robot.cpp), and solving
// the 3×3 system by the adjugate. 3× faster per call; agreement with forward_dynamics_fast to ~1e-14
// relative is tested in tests/sim/test_plant_mechanics.cpp. Set
// RobotPlantParams::use_reference_dynamics to integrate with forward_dynamics_fast itself.
#pragma once

#include "deltaplc/sim/params.hpp"

namespace deltaplc::sim::plant_baseline {

/// The kernel's constants, derived once from the rigid-body parameters.
struct DynamicsCoefficients {
  DynamicsCoefficients() = default;
  explicit DynamicsCoefficients(const RobotParams& p);
  double a = 0.0;          // active arm
  double rr = 0.0;         // R − r
  double b2 = 0.0;         // b²
  double ia = 0.0;         // Im N² + a²(ma/3 + me + mb/3)
  double mb6 = 0.0;        // mb / 6
  double mpb = 0.0;        // mp + mb
  double g_arm = 0.0;      // g·a·(ma/2 + me + mb/2)
  double g_platform = 0.0; // g·(mp + 3 mb/2)
  double tiny_n2 = 0.0;    // collinear elbows: |n|² ≤ this
  double boundary_h2 = 0.0;// spheres (nearly) touching: h² ≤ this
  double det_tol = 0.0;    // singular Jx: |det| ≤ this
};

/// q̈ = M⁻¹(τ − h − G) at the angles whose sines/cosines are s, c. False where
/// forward_dynamics_fast fails (unreachable, singular, not finite); qdd is then unspecified.
bool forward_acceleration(const DynamicsCoefficients& k, const double s[3], const double c[3],
                          const double qd[3], const double tau[3], double qdd[3]);

}  // namespace deltaplc::sim::plant_baseline
