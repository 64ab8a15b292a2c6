// The incident wave field in earth axes (X along the craft's course, Y to port, Z up; the calm
// surface Z = 0) as the time-domain model samples it: elevation, its time derivative and slopes
// at any point and time (docs/simulation.md "Waves along the track"). Headings follow
// docs/conventions.md: mu is the propagation direction from +X towards +Y, 180 deg = head seas.
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include "seakeep/waves/explosion.hpp"
#include "seakeep/waves/realisation.hpp"

namespace seakeep::timedomain {

struct WaveSample {
  double eta = 0.0;    // elevation [m]
  double eta_t = 0.0;  // d eta / dt [m/s]
  double eta_x = 0.0;  // d eta / dX
  double eta_y = 0.0;  // d eta / dY
};

class WaveField {
 public:
  virtual ~WaveField() = default;
  virtual WaveSample at(double x, double y, double t) const = 0;
  double elevation(double x, double y, double t) const { return at(x, y, t).eta; }
};

// Still water.
class CalmWater final : public WaveField {
 public:
  WaveSample at(double, double, double) const override { return {}; }
};

// A sum of linear components zeta = sum a_n ramp(t) cos(omega_n t - k_n (X cos mu_n + Y sin mu_n)
// + eps_n), omega_n^2 = g k_n tanh(k_n d) (Airy). ramp(t) = 1 - exp(-(t / t_r)^2) with
// t_r = ramp_time / 3 (seed 000's exponential switch-on, reaching 1 - e^-9 at ramp_time); no ramp
// when ramp_time = 0. A regular wave is one component; an irregular sea a realisation
// (waves/realisation.hpp).
class ComponentWaves final : public WaveField {
 public:
  ComponentWaves(std::vector<waves::WaveComponent> components, double ramp_time);
  WaveSample at(double x, double y, double t) const override;
  const std::vector<waves::WaveComponent>& components() const { return c_; }
  double ramp(double t) const;
  double ramp_rate(double t) const;

 private:
  std::vector<waves::WaveComponent> c_;
  std::vector<double> kx_, ky_;
  double ramp_time_;
};

// Boussinesq solitary wave eta = h sech^2(alpha (s - c (t - t0))) travelling in direction mu,
// s = X cos mu + Y sin mu (seed 000 eq. 60; waves::SolitaryWave): its crest is at s = s0 at t0.
class SolitaryField final : public WaveField {
 public:
  SolitaryField(double height, double depth, double heading, double crest_time, double crest_s, double g);
  WaveSample at(double x, double y, double t) const override;

 private:
  double h_, alpha_, c_, cos_, sin_, t0_, s0_;
};

// The exact linear Cauchy-Poisson field of an explosion crater (Kajiura 1963), radially symmetric
// about the burst at (X_b, Y_b). It is tabulated once on ranges r_j covering the craft's nominal
// track +- half_width, each range's record from one FFT (waves::exact_elevation_history) up to the
// last time the track is near it. Each range has its own time step and the spacing of the ranges
// varies, both set by the shortest waves met there (steps_per_wave per period and per
// wavelength). The field is interpolated by Catmull-Rom in t on each range and by the C1 cubic
// Hermite with Catmull-Rom tangents across the ranges, its derivatives those of the interpolant;
// the record is even in t, which gives the stencil its row before t = 0. Outside the table, and at t <= 0, the field is zero.
struct ExplosionTrack {
  waves::Crater crater;
  double depth = std::numeric_limits<double>::infinity();
  double g = 9.80665;
  double burst_x = 0.0, burst_y = 0.0;  // burst position in earth axes [m]
  double speed = 0.0;                   // the craft's nominal speed along +X [m/s]
  double start = 0.0, duration = 0.0;   // the track's times start .. duration [s]; records from t = 0
  double half_width = 100.0;            // reach of the craft's points around G [m]
  double steps_per_wave = 16.0;         // grid steps per period and per wavelength
  double max_dt = 1.0, max_dr = 20.0;   // caps on the steps [s, m]
  int threads = 0;                      // tabulation workers (the table does not depend on it)
};

class ExplosionField final : public WaveField {
 public:
  explicit ExplosionField(const ExplosionTrack& track);
  WaveSample at(double x, double y, double t) const override;
  std::size_t ranges() const { return r_.size(); }  // ranges of the table
  std::size_t values() const { return eta_.size(); }

 private:
  // eta(r_j, t) and its rate at row jt by the Catmull-Rom weights w and their derivatives dw.
  void stencil(std::size_t j, long jt, const double w[4], const double dw[4], double& value, double& rate) const;
  ExplosionTrack k_;
  std::vector<double> r_, dt_;                  // each range and its time step
  std::vector<std::size_t> first_, length_;     // offset and rows of each record in eta_
  std::vector<double> eta_;
};

}  // namespace seakeep::timedomain
