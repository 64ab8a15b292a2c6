// The foils in the RAO job (docs/foils.md): the hull's share of the loading, the foil terms at
// each condition with the quasi-linear iteration at zero speed (strip::solve_quasi_linear), and the
// foil tables: foil-only, hull-only and combined coefficients and excitation, estimated vs
// computed amplitudes per iteration, and the matrices of the first frequency on request.
#pragma once

#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "rao_job.hpp"
#include "seakeep/foils/foil_terms.hpp"
#include "seakeep/strip/motions.hpp"

namespace seakeep::cli {

// Mass carried by the foils' buoyancy, rho V, when they are down (else 0) [kg].
double foil_mass(const CaseFile& c);

// With loading.displacement the hull floats with the displacement less the foils' buoyancy, its
// LCB where the total moment balances about lcg: returns {hull displacement, hull lcg}.
std::pair<double, double> hull_loading(const CaseFile& c);

struct FoilSetup {
  bool active = false;  // a [foils] table with the foils down
  foils::FoilSystem system;  // ship axes
  double z_g = 0.0;          // G above O [m]
  strip::QuasiLinearCriteria criteria;
  std::optional<Eigen::Matrix<double, 6, 1>> initial;
  double rho = 1025.0, g = 9.80665;
};
// x_g, z_o: G's x and the waterline height at G in hull axes; z_g: G above O.
FoilSetup foil_setup(const CaseFile& c, double x_g, double z_o, double z_g);

struct FoilRun {
  std::vector<core::ForceContribution> terms;  // the foil terms of the final solve
  std::vector<strip::QuasiLinearStep> history;  // zero speed: the iteration
  bool converged = true;
};

// The motions at one condition with the foils' terms (the bare hull's solve when not active).
// `hull_terms` (may be empty) are the hull's own amplitude-dependent terms (viscous roll damping):
// they join the foils' in one quasi-linear iteration at the foils' criteria, at zero speed with
// the foils' drag terms, at forward speed with the foils' (linear) terms fixed. wave_amplitude [m]
// is the condition's (conditions.wave_amplitude or the wave slope's).
strip::MotionResponse solve_with_foils(const FoilSetup& s, const strip::StripForces& forces, const strip::MotionSystem& system,
                                       double speed, double heading, double omega, double wave_amplitude,
                                       const strip::AmplitudeTerms& hull_terms, FoilRun& run);

class FoilTables {
 public:
  FoilTables(const CaseFile& c, const FoilSetup& s);
  // Called in the order of the conditions.
  void add(double speed, double heading, double omega, const strip::StripForces& forces, const strip::MotionSystem& system,
           const strip::MotionResponse& motion, const FoilRun& run);
  // The files (with [output] csv) and warnings of non-convergence.
  void finish(RaoOutputs& out) const;

 private:
  bool enabled_, print_matrices_, csv_, wrote_block_ = false;
  double first_omega_;
  std::ostringstream coef_, exc_, iter_, matrices_;
  int conditions_ = 0, iterated_ = 0, worst_iterations_ = 0;
  int max_iterations_ = 0;
  std::vector<std::string> not_converged_;
};

}  // namespace seakeep::cli
