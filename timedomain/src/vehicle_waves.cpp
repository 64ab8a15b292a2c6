// Cushion-generated waves by the kernel-table convolution (vehicle_waves.hpp).
#include "seakeep/timedomain/vehicle_waves.hpp"

#include <algorithm>
#include <cmath>

#include "seakeep/acv_kernel/vehicle_waves.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::timedomain {

VehicleWaveModel vehicle_wave_model(const std::string& where, std::shared_ptr<const acv_kernel::KernelTable> table,
                                    const std::vector<double>& cell_x, const std::vector<double>& cell_y,
                                    const std::vector<double>& cell_length, const std::vector<double>& cell_beam,
                                    const std::vector<double>& p0, double rho_water, double g) {
  if (!table || cell_x.empty()) throw core::InputError(where, "cells", "needs a table and cushion cells");
  VehicleWaveModel m;
  const double beta = table->spec.params.beta;
  m.a = 0.5 * cell_length[0];
  for (std::size_t i = 0; i < cell_x.size(); ++i) {
    if (std::abs(0.5 * cell_length[i] - m.a) > 1e-9 * m.a)
      throw core::InputError(where, "length", "every cell must have the same length for one table (cell " +
                                                           std::to_string(i + 1) + ")");
    if (std::abs(cell_beam[i] / cell_length[i] - beta) > 1e-6 * beta)
      throw core::InputError(where, "beta", "the table's beta " + core::check::number(beta) +
                                                         " is not cell " + std::to_string(i + 1) + "'s beam / length " +
                                                         core::check::number(cell_beam[i] / cell_length[i]));
  }
  m.time_unit = std::sqrt(m.a / g);
  m.rho_g = rho_water * g;
  // The report's times: s_1..s_4 = dtau/2 .. 2 dtau, then dtau steps; dtau and nt from the table.
  const auto& times = table->spec.times;
  if (times.size() < 5) throw core::InputError(where, "times", "needs the convolution times (eq. 98), 5 or more");
  const double dtau = 2.0 * times[0];
  const int nt = static_cast<int>(times.size()) - 2;
  if (nt % 2 != 0) throw core::InputError(where, "times", "needs an even number of dtau steps (eq. 99)");
  m.s = acv_kernel::convolution_times(dtau, nt);
  m.w = acv_kernel::convolution_weights(dtau, nt);
  m.slice.assign(m.s.size(), 0);
  for (std::size_t n = 1; n < m.s.size(); ++n) {
    if (std::abs(times[n - 1] - m.s[n]) > 1e-9)
      throw core::InputError(where, "times", "slice " + std::to_string(n) + " is at " +
                                                          core::check::number(times[n - 1]) + ", the convolution needs " +
                                                          core::check::number(m.s[n]) + " (eq. 98)");
    m.slice[n] = n - 1;
  }
  m.table = std::move(table);
  m.x = cell_x;
  m.y = cell_y;
  m.p0 = p0;
  return m;
}

void VehicleWaveHistory::push(double t, double x, double y, double psi, const double* p) {
  t_.push_back(t);
  x_.push_back(x);
  y_.push_back(y);
  psi_.push_back(psi);
  p_.insert(p_.end(), p, p + cells_);
}

bool VehicleWaveHistory::at(double t, double& x, double& y, double& psi, std::vector<double>& p) const {
  if (t_.empty() || t < t_.front()) return false;
  p.resize(cells_);
  const std::size_t last = t_.size() - 1;
  std::size_t j = last;
  double f = 0.0;
  if (t < t_[last]) {
    j = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
    f = (t - t_[j]) / (t_[j + 1] - t_[j]);
  }
  const std::size_t k = std::min(j + 1, last);
  x = x_[j] + f * (x_[k] - x_[j]);
  y = y_[j] + f * (y_[k] - y_[j]);
  psi = psi_[j] + f * (psi_[k] - psi_[j]);
  for (std::size_t i = 0; i < cells_; ++i) p[i] = p_[j * cells_ + i] + f * (p_[k * cells_ + i] - p_[j * cells_ + i]);
  return true;
}

VehicleWave vehicle_wave(const VehicleWaveModel& m, const VehicleWaveHistory& h, double x, double y, double t) {
  double sum = 0.0, rate = 0.0, gx = 0.0, gy = 0.0, psi = 0.0;
  std::vector<double> p;
  const std::size_t last = m.s.size() - 1;
  for (std::size_t n = 1; n <= last; ++n) {  // KS(., ., 0) = 0
    if (!h.at(t - m.s[n] * m.time_unit, gx, gy, psi, p)) break;  // earlier: at rest, no perturbation
    const double c = std::cos(psi), sn = std::sin(psi);
    // Neighbouring slices for d KS / ds (KS = 0 at s = 0; one-sided at the last).
    const std::size_t lo = n - 1, hi = std::min(n + 1, last);
    for (std::size_t i = 0; i < m.x.size(); ++i) {
      const double dp = p[i] - m.p0[i];
      if (dp == 0.0) continue;
      // The cell centre then, and the field point in the craft's axes then (eq. 97).
      const double cx = gx + c * m.x[i] - sn * m.y[i], cy = gy + sn * m.x[i] + c * m.y[i];
      const double rx = std::abs(c * (x - cx) + sn * (y - cy)) / m.a, ry = std::abs(-sn * (x - cx) + c * (y - cy)) / m.a;
      auto ks = [&](std::size_t k) {
        return k == 0 ? 0.0 : acv_kernel::interpolate(*m.table, m.slice[k], rx, ry, acv_kernel::Interpolation::cubic);
      };
      const double here = ks(n);
      sum += m.w[n] * dp * here;
      rate += m.w[n] * dp * (ks(hi) - (lo == n ? here : ks(lo))) / (m.s[hi] - m.s[lo]);
    }
  }
  return {-sum / m.rho_g, -rate / (m.rho_g * m.time_unit)};
}

CushionWaveField::CushionWaveField(const WaveField& incident, const VehicleWaveModel& m, const VehicleWaveHistory& h)
    : incident_(incident), m_(m), h_(h) {
  // The cells' extent (centres +- a by +- beta a) widened by a / 2.
  const double beta = m.table->spec.params.beta;
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
  for (std::size_t i = 0; i < m.x.size(); ++i) {
    x_lo = std::min(x_lo, m.x[i] - m.a);
    x_hi = std::max(x_hi, m.x[i] + m.a);
    y_lo = std::min(y_lo, m.y[i] - beta * m.a);
    y_hi = std::max(y_hi, m.y[i] + beta * m.a);
  }
  step_ = 0.5 * m.a;
  x0_ = x_lo - step_;
  y0_ = y_lo - step_;
  nx_ = static_cast<std::size_t>(std::ceil((x_hi - x_lo) / step_)) + 3;
  ny_ = static_cast<std::size_t>(std::ceil((y_hi - y_lo) / step_)) + 3;
  grid_.assign(nx_ * ny_, {});
}

void CushionWaveField::update(double t, double x, double y, double psi) {
  gx_ = x;
  gy_ = y;
  cos_ = std::cos(psi);
  sin_ = std::sin(psi);
  for (std::size_t i = 0; i < nx_; ++i)
    for (std::size_t j = 0; j < ny_; ++j) {
      const double bx = x0_ + static_cast<double>(i) * step_, by = y0_ + static_cast<double>(j) * step_;
      grid_[i * ny_ + j] = vehicle_wave(m_, h_, gx_ + cos_ * bx - sin_ * by, gy_ + sin_ * bx + cos_ * by, t);
    }
  ready_ = true;
}

WaveSample CushionWaveField::at(double x, double y, double t) const {
  WaveSample s = incident_.at(x, y, t);
  if (!ready_) return s;
  // Body axes of the last accepted step, then the grid cell (clamped to the grid).
  const double bx = cos_ * (x - gx_) + sin_ * (y - gy_), by = -sin_ * (x - gx_) + cos_ * (y - gy_);
  const double fx = std::clamp((bx - x0_) / step_, 0.0, static_cast<double>(nx_ - 1) - 1e-9);
  const double fy = std::clamp((by - y0_) / step_, 0.0, static_cast<double>(ny_ - 1) - 1e-9);
  const auto i = static_cast<std::size_t>(fx), j = static_cast<std::size_t>(fy);
  const double u = fx - static_cast<double>(i), v = fy - static_cast<double>(j);
  const VehicleWave &a = grid_[i * ny_ + j], &b = grid_[(i + 1) * ny_ + j], &c = grid_[i * ny_ + j + 1],
                    &d = grid_[(i + 1) * ny_ + j + 1];
  s.eta += (1 - u) * (1 - v) * a.eta + u * (1 - v) * b.eta + (1 - u) * v * c.eta + u * v * d.eta;
  s.eta_t += (1 - u) * (1 - v) * a.eta_t + u * (1 - v) * b.eta_t + (1 - u) * v * c.eta_t + u * v * d.eta_t;
  return s;
}

}  // namespace seakeep::timedomain
