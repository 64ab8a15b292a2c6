#include "seakeep/strip/motions.hpp"

#include <cmath>

#include "seakeep/core/validate.hpp"

namespace seakeep::strip {

using cd = std::complex<double>;

void MassProperties::validate() const {
  core::check::positive(mass, "mass");
  core::check::finite(zg, "kg");
  core::check::positive(kxx, "gyration[0] (kxx)");
  core::check::positive(kyy, "gyration[1] (kyy)");
  core::check::positive(kzz, "gyration[2] (kzz)");
  core::check::finite(ixz, "ixz");
}

Matrix6d mass_matrix(const MassProperties& p) {
  Matrix6d m = Matrix6d::Zero();
  const double d = p.mass, zg = p.zg;
  m(0, 0) = m(1, 1) = m(2, 2) = d;
  m(0, 4) = m(4, 0) = d * zg;
  m(1, 3) = m(3, 1) = -d * zg;
  m(3, 3) = d * (p.kxx * p.kxx + zg * zg);
  m(4, 4) = d * (p.kyy * p.kyy + zg * zg);
  m(5, 5) = d * p.kzz * p.kzz;
  m(3, 5) = m(5, 3) = -p.ixz;
  return m;
}

MotionResponse solve_motions(const StripForces& f, const MotionSystem& s,
                             std::span<const core::ForceContribution> extra) {
  MotionResponse out;
  const double w = std::abs(f.omega_e);
  Matrix6d added_mass = f.added_mass;
  Matrix6d damping = f.damping + s.external_damping;
  Matrix6d stiffness = s.restoring + s.external_stiffness;
  Vector6cd force = f.excitation;
  for (const auto& c : extra) {
    added_mass += c.added_mass;
    damping += c.damping;
    stiffness += c.stiffness;
    force += c.force;
  }
  const double c44 = stiffness(3, 3);
  if (s.roll_damping_fraction > 0.0 && c44 > 0.0) {
    out.roll_damping_added = 2.0 * s.roll_damping_fraction * std::sqrt((s.mass(3, 3) + added_mass(3, 3)) * c44);
    damping(3, 3) += out.roll_damping_added;
  }
  const core::Matrix6cd system = (-w * w * (s.mass + added_mass) + stiffness).cast<cd>() + cd(0.0, w) * damping.cast<cd>();
  // Sway..yaw (indices 1..5); surge decoupled and not modelled.
  const Eigen::Matrix<cd, 5, 5> a = system.block<5, 5>(1, 1);
  const Eigen::Matrix<cd, 5, 1> b = force.segment<5>(1);
  out.motion.segment<5>(1) = a.fullPivLu().solve(b);
  return out;
}

}  // namespace seakeep::strip
