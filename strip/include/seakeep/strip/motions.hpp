// Equations of motion in the frequency domain (THEORY-strip 4.2-4.4) and response amplitude
// operators. Ship axes about O, the origin in the waterplane on the vertical through G.
#pragma once

#include <span>

#include "seakeep/core/force_contribution.hpp"
#include "seakeep/strip/strip_theory.hpp"

namespace seakeep::strip {

struct MassProperties {
  double mass = 0.0;                     // kg
  double zg = 0.0;                       // height of G above the waterline at O [m] (negative below)
  double kxx = 0.0, kyy = 0.0, kzz = 0.0;  // radii of gyration about G [m]
  double ixz = 0.0;                      // product of inertia about G [kg m^2]
  void validate() const;
};

// THEORY-strip 4.2: rigid-body mass matrix about O for x_G = y_G = 0.
Matrix6d mass_matrix(const MassProperties& m);

struct MotionSystem {
  Matrix6d mass = Matrix6d::Zero();
  Matrix6d restoring = Matrix6d::Zero();           // hydrostatic + gravitational, about O
  Matrix6d external_damping = Matrix6d::Zero();    // user's linear damping
  Matrix6d external_stiffness = Matrix6d::Zero();  // user's springs (moorings)
  double roll_damping_fraction = 0.0;              // extra roll damping, fraction of critical
};

struct MotionResponse {
  Vector6cd motion = Vector6cd::Zero();  // per unit wave amplitude: m/m, rad/m; surge not computed
  double roll_damping_added = 0.0;       // the extra linear roll damping used [N m s/rad]
};

// Solves [-w^2 (M + A) + i w B + C] eta = F at |omega_e| for sway..yaw (surge is not covered by
// strip theory and is left zero). `extra` terms (foils, viscous models) are added to A, B, C, F.
MotionResponse solve_motions(const StripForces& forces, const MotionSystem& system,
                             std::span<const core::ForceContribution> extra = {});

}  // namespace seakeep::strip
