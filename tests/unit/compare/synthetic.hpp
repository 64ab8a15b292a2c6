// A known transfer function for the compare tests: a damped single-degree-of-freedom heave
// H(omega) = 1 / (1 - r^2 + 2 i zeta r), r = omega / omega_n (omega_n = 1 rad/s, zeta = 0.1;
// |H| peaks at omega_n sqrt(1 - 2 zeta^2), |H(omega_n)| = 1 / (2 zeta) = 5), and pitch
// 0.3 H rad/m, on the wave-frequency grid 0.5, 0.55, ..., 1.5 rad/s, one condition
// (speed U, head seas), as a PredictedSet in memory or as a seakeep rao output directory.
#pragma once

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "seakeep/compare/predicted.hpp"

namespace seakeep::test {

inline constexpr double kPiT = 3.14159265358979323846;

inline std::complex<double> heave_h(double omega) {
  const double r = omega / 1.0, zeta = 0.1;
  return 1.0 / std::complex<double>(1.0 - r * r, 2.0 * zeta * r);
}

inline double grid_omega(int k) { return 0.5 + 0.05 * k; }  // k = 0..20

inline compare::ModelDimensions synthetic_dims() {
  compare::ModelDimensions d;
  d.length = 3.0;
  d.g = 9.81;
  d.rho = 1000.0;
  d.volume = 0.078;
  d.c33 = 6000.0;
  d.c55 = 2800.0;
  return d;
}

inline compare::PredictedSet synthetic_prediction(double speed = 0.0) {
  compare::PredictedSet p;
  p.directory = "synthetic";
  p.dims = synthetic_dims();
  compare::PredictedCondition c;
  c.speed = speed;
  c.heading = kPiT;
  for (int k = 0; k <= 20; ++k) {
    const double w = grid_omega(k);
    c.omega.push_back(w);
    c.omega_e.push_back(compare::wave_point(w, speed, kPiT, p.dims.g).omega_e);
    c.clipped.push_back(false);
    c.values["heave"].push_back(heave_h(w));
    c.values["pitch"].push_back(0.3 * heave_h(w));
    c.values["a33"].push_back(40.0 + 20.0 * w);  // linear in omega: interpolation is exact
    c.values["vertical_acceleration@1"].push_back(-w * w * heave_h(w));
  }
  p.conditions.push_back(c);
  return p;
}

// The same prediction as files of `seakeep rao` (rao.csv, coefficients.csv, hydrostatics.json).
inline void write_synthetic_prediction(const std::filesystem::path& dir, double speed = 0.0) {
  std::filesystem::create_directories(dir);
  const auto p = synthetic_prediction(speed);
  const auto& c = p.conditions.front();
  std::ofstream rao(dir / "rao.csv"), coef(dir / "coefficients.csv"), hydro(dir / "hydrostatics.json");
  rao << "speed,heading,omega,omega_e,mode,amplitude,phase,amplitude_nd,amplitude_nd_name,clipped\n";
  coef << "speed,heading,omega,omega_e,i,j,added_mass,damping\n";
  char line[400];
  for (std::size_t k = 0; k < c.omega.size(); ++k) {
    for (const char* mode : {"heave", "pitch"}) {
      const auto v = c.values.at(mode)[k];
      std::snprintf(line, sizeof line, "%.17g,180,%.17g,%.17g,%s,%.17g,%.17g,0,per_wave_amplitude,0\n", speed, c.omega[k],
                    c.omega_e[k], mode, std::abs(v), std::arg(v) * 180.0 / kPiT);
      rao << line;
    }
    std::snprintf(line, sizeof line, "%.17g,180,%.17g,%.17g,3,3,%.17g,0\n", speed, c.omega[k], c.omega_e[k], c.values.at("a33")[k].real());
    coef << line;
  }
  hydro << "{\"length_waterline\": 3, \"volume\": 0.078, \"rho\": 1000, \"g\": 9.81, \"restoring\": "
           "[[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,6000,0,0,0],[0,0,0,0,0,0],[0,0,0,0,2800,0],[0,0,0,0,0,0]]}\n";
}

}  // namespace seakeep::test
