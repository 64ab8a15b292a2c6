// The interface through which linear transfer functions (RAOs of any response: motion at the
// origin or at a point, acceleration, relative motion) reach the waves part, so that waves does
// not depend on strip. Conventions (docs/conventions.md): H is given per WAVE frequency omega and
// heading mu (angle from ship +x to the wave propagation direction, pi = head seas), at one forward
// speed, such that the response to the wave zeta = Re{zeta_a exp(i omega_e t)} at the origin is
// r(t) = Re{H zeta_a exp(i omega_e t)}, omega_e = omega - k U cos mu (signed; phase lead).
#pragma once

#include <complex>
#include <string>
#include <vector>

namespace seakeep::waves {

struct TransferFunction {
  std::string name;                          // e.g. "heave", "az_bridge"
  double speed = 0.0;                        // m/s, the speed the table was computed for
  std::vector<double> omega;                 // wave frequencies [rad/s], strictly increasing
  std::vector<double> heading;               // headings mu [rad], strictly increasing
  std::vector<std::complex<double>> values;  // values[ih * omega.size() + iw], response per m of wave

  // Checks sizes, ordering and finiteness (InputError naming the table and field).
  void validate() const;
  // H(omega, mu): linear interpolation of amplitude and (shortest-way) phase in omega, then in
  // heading; heading is wrapped modulo 2 pi into the table's range; a single-heading table applies
  // to every heading. Zero outside [omega.front(), omega.back()] (no extrapolation). InputError for
  // a heading outside the table's range after wrapping.
  std::complex<double> operator()(double omega, double mu) const;
  double amplitude_squared(double w, double mu) const { return std::norm((*this)(w, mu)); }
};

// A table of constant value (e.g. 1 for the wave elevation itself) on [omega_lo, omega_hi].
TransferFunction constant_transfer_function(std::string name, std::complex<double> value, double omega_lo,
                                            double omega_hi, double speed = 0.0);

}  // namespace seakeep::waves
