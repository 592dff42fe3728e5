// deltaplc::sim::plant — the plant's forward-dynamics kernel: sim::forward_dynamics_fast (the same
// closed form of the Lagrangian, the same singularity tests, see sim/src/dynamics_fast.cpp) written
// as straight-line scalar code for the RK4 stages of DeltaRobot, taking sin/cos of the joint angles
// from the caller so that the stages can share them (angle addition, delta_robot.cpp), rearranged
// to need fewer operations (M = Ia + LᵀL − β²UᵀU, no explicit J or Jx⁻¹; sim/src/plant/kernel_impl.hpp)
// and solving the 3×3 system by the adjugate. ≈ 3.5× faster per call than forward_dynamics_fast;
// agreement with it (~1e-14 relative) and with the AD reference forward_dynamics (~1e-12) is
// tested in tests/sim/test_plant_mechanics.cpp. Set RobotPlantParams::use_reference_dynamics to
// integrate with forward_dynamics_fast itself.
#pragma once

#include "deltaplc/sim/params.hpp"

namespace deltaplc::sim::plant {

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
  // the rearranged form (kernel_impl.hpp): σ = √(mp + mb), β = (mb/6)/σ
  double sigma = 0.0;      // σ
  double beta_a = 0.0;     // β·a
  double beta2_a2 = 0.0;   // β²·a²
  double ia_minus = 0.0;   // ia − β²a²
  double mb6_a = 0.0;      // mb/6 · a
};

/// q̈ = M⁻¹(τ − h − G) at the angles whose sines/cosines are s, c. False where
/// forward_dynamics_fast fails (unreachable, singular, not finite); qdd is then unspecified.
bool forward_acceleration(const DynamicsCoefficients& k, const double s[3], const double c[3],
                          const double qd[3], const double tau[3], double qdd[3]);

}  // namespace deltaplc::sim::plant
