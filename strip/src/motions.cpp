#include "seakeep/strip/motions.hpp"

#include <cmath>
#include <string>

#include "seakeep/core/error.hpp"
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
  out.motion = system.fullPivLu().solve(force);
  return out;
}

void QuasiLinearCriteria::validate() const {
  for (int j = 0; j < 6; ++j) {
    core::check::non_negative(relative[j], "relative[" + std::to_string(j) + "]");
    core::check::non_negative(absolute[j], "absolute[" + std::to_string(j) + "]");
  }
  if (max_iterations < 1) throw core::InputError("quasi-linear criteria", "max_iterations", "must be at least 1");
  if (!(relaxation > 0.0 && relaxation <= 1.0))
    throw core::InputError("quasi-linear criteria", "relaxation", "must lie in (0, 1]");
  core::check::positive(start_cap_roll, "start_cap_roll");
}

QuasiLinearResponse solve_quasi_linear(const StripForces& forces, const MotionSystem& system, double wave_amplitude,
                                       const AmplitudeTerms& terms, const QuasiLinearCriteria& criteria,
                                       std::span<const core::ForceContribution> fixed,
                                       const std::optional<Eigen::Matrix<double, 6, 1>>& initial) {
  criteria.validate();
  core::check::positive(wave_amplitude, "wave_amplitude");
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  QuasiLinearResponse out;
  std::vector<core::ForceContribution> all(fixed.begin(), fixed.end());
  const std::size_t n_fixed = all.size();

  // Estimated motion, complex: the phases of the previous solution are kept for the terms that
  // need relative velocities (foils); amplitudes drive the convergence test.
  Vector6cd estimate;
  if (initial) {
    estimate = initial->cast<cd>();
  } else {
    estimate = solve_motions(forces, system, all).motion * wave_amplitude;
    // Undamped resonance gives no finite start: zero, and the roll cap for roll.
    for (int j = 0; j < 6; ++j)
      if (!std::isfinite(std::abs(estimate(j)))) estimate(j) = j == 3 ? criteria.start_cap_roll : 0.0;
    const double roll = std::abs(estimate(3));
    if (roll > criteria.start_cap_roll) estimate(3) *= criteria.start_cap_roll / roll;
  }
  for (int it = 0; it < criteria.max_iterations; ++it) {
    all.resize(n_fixed);
    out.terms = terms(estimate);
    all.insert(all.end(), out.terms.begin(), out.terms.end());
    out.response = solve_motions(forces, system, all);
    const Vector6cd computed = out.response.motion * wave_amplitude;
    const Vector6d est_amp = estimate.cwiseAbs(), new_amp = computed.cwiseAbs();
    out.history.push_back({est_amp, new_amp});
    bool ok = true;
    for (int j = 0; j < 6; ++j) {
      const double tol = std::max(criteria.relative[j] * new_amp(j), criteria.absolute[j]);
      if (!(std::abs(new_amp(j) - est_amp(j)) <= tol)) ok = false;
    }
    if (ok) {
      out.converged = true;
      break;
    }
    // Relax amplitudes; take the phases of the new solution.
    for (int j = 0; j < 6; ++j) {
      const double a = est_amp(j) + criteria.relaxation * (new_amp(j) - est_amp(j));
      estimate(j) = new_amp(j) > 0.0 ? computed(j) * (a / new_amp(j)) : cd(a, 0.0);
    }
  }
  return out;
}

}  // namespace seakeep::strip
