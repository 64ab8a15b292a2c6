// The waves the cushion raises under the craft (seed 001 eqs. 96-100, "vehicle-generated waves";
// docs/theory/acv_kernel.md 6; docs/simulation.md "Cushion-generated waves"). Each cell is a
// Doctors pressure patch of the kernel table's shape centred on the cell, and its gauge-pressure
// perturbation p - p0 drives the convolution of the impulse kernel KS over the cell's past track:
//   zeta(X, Y, t) = -(1 / rho g) sum_cells sum_n w_n [p(t - s_n) - p0] KS(|R_x|, |R_y|, s_n),
// R = the field point relative to the cell centre at t - s_n, in the craft's axes then, divided by
// the patch half-length a; s_n and w_n the report's times and Simpson weights (eqs. 98-100) in
// units of sqrt(a / g). The equilibrium's steady depression under p0 is in the equilibrium
// itself (seed 000 imposes it likewise), so calm water stays a fixed point.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "seakeep/acv_kernel/kernel_table.hpp"
#include "seakeep/timedomain/wave_field.hpp"

namespace seakeep::timedomain {

struct VehicleWaveModel {
  std::shared_ptr<const acv_kernel::KernelTable> table;
  double a = 1.0;          // patch half-length, the table's length unit [m]
  double time_unit = 1.0;  // sqrt(a / g) [s]
  double rho_g = 1.0;      // [N/m^3]
  std::vector<double> s, w;  // convolution times (table units) and weights, n = 0 .. NN
  std::vector<std::size_t> slice;  // table slice of each s_n (n >= 1)
  std::vector<double> x, y, p0;    // each cell's centre (body axes about G) [m] and p0 [Pa]
};

// The model for cells of one rectangle shape (length 2a, beam 2 beta a) and the table's history
// T = nt dtau on the report's times. InputError when a cell's shape differs from the table's
// (field "beta" / "length"), or the table lacks the convolution's times; `where` names the table.
VehicleWaveModel vehicle_wave_model(const std::string& where, std::shared_ptr<const acv_kernel::KernelTable> table,
                                    const std::vector<double>& cell_x, const std::vector<double>& cell_y,
                                    const std::vector<double>& cell_length, const std::vector<double>& cell_beam,
                                    const std::vector<double>& p0, double rho_water, double g);

// The craft's past at the accepted steps: G in earth axes, heading, cell gauge pressures.
class VehicleWaveHistory {
 public:
  explicit VehicleWaveHistory(std::size_t cells) : cells_(cells) {}
  void push(double t, double x, double y, double psi, const double* p);
  bool empty() const { return t_.empty(); }
  // The state at time t, linear between accepted steps and held after the last one; false before
  // the first (the craft was then at rest at its equilibrium: no perturbation).
  bool at(double t, double& x, double& y, double& psi, std::vector<double>& p) const;

 private:
  std::size_t cells_;
  std::vector<double> t_, x_, y_, psi_, p_;  // p_: cells_ per step
};

// The generated elevation at earth (X, Y) and time t [m], and its rate [m/s]. The rate is the
// same convolution with d KS / ds (central differences of the table's slices): with the field
// point fixed in earth axes, d/dt int p'(t - s) KS(X - X_c(t - s), s) ds = int p'(t - s) d_s KS ds
// since KS(., ., 0) = 0. Differentiating the pressure history instead gives a neutral delay loop
// through the cushion's continuity equation, which the water compliance (about ten times the
// air's for the ACV; docs/cushion.md 2.7) makes unstable.
struct VehicleWave {
  double eta = 0.0, eta_t = 0.0;
};
VehicleWave vehicle_wave(const VehicleWaveModel& m, const VehicleWaveHistory& h, double x, double y, double t);

// The incident waves plus the generated ones, for the cushion's volume and flows. The generated
// surface is smooth on the patch's scale: it is evaluated on a body-fixed grid of a / 2 spacing
// over the cells (+ a / 2) at every accepted step (update()), held over the step and
// interpolated bilinearly; its slopes are left out (the surface under a patch is nearly level).
class CushionWaveField final : public WaveField {
 public:
  CushionWaveField(const WaveField& incident, const VehicleWaveModel& m, const VehicleWaveHistory& h);
  // The grid at the accepted step t, G at (x, y) in earth axes with heading psi.
  void update(double t, double x, double y, double psi);
  WaveSample at(double x, double y, double t) const override;

 private:
  const WaveField& incident_;
  const VehicleWaveModel& m_;
  const VehicleWaveHistory& h_;
  double x0_ = 0.0, y0_ = 0.0, step_ = 1.0;  // grid origin and spacing, body axes [m]
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<VehicleWave> grid_;            // nx_ x ny_, row-major in x
  double gx_ = 0.0, gy_ = 0.0, cos_ = 1.0, sin_ = 0.0;
  bool ready_ = false;
};

}  // namespace seakeep::timedomain
