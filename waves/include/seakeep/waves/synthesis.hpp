// Time series as sums of harmonics r(t) = Re sum_n c_n exp(i w_n t) (time factor e^{+i omega t},
// docs/conventions.md), by direct summation or by FFT on a uniform grid, and the linear response
// of a ship at speed U to a sea realisation through transfer-function tables.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "seakeep/waves/realisation.hpp"
#include "seakeep/waves/transfer_function.hpp"

namespace seakeep::waves {

struct Harmonic {
  double omega = 0.0;                 // rad/s (may be negative: overtaking following seas)
  std::complex<double> amplitude;     // c_n
};

// Direct sum at t_j = t0 + j dt, j < count, for several harmonic sets sharing their frequencies
// (e.g. 6 responses to the same sea): amplitudes[r][n] belongs to frequency omega[n]. Exact
// cos/sin every 64 samples and complex rotation in between (error ~1e-14 relative).
std::vector<std::vector<double>> synthesise_direct(const std::vector<double>& omega,
                                                   const std::vector<std::vector<std::complex<double>>>& amplitudes,
                                                   double t0, double dt, std::size_t count);
std::vector<double> synthesise_direct(const std::vector<Harmonic>& h, double t0, double dt, std::size_t count);

// FFT synthesis (Eigen's FFT module, kissfft backend). Every omega_n must be an integer multiple
// j_n of d_omega = 2 pi / (fft_size dt) (to 1e-9 relative) with |j_n| < fft_size / 2; the record
// repeats with period fft_size dt, and count may exceed fft_size (the record is then periodic).
std::vector<std::vector<double>> synthesise_fft(const std::vector<double>& omega,
                                                const std::vector<std::vector<std::complex<double>>>& amplitudes,
                                                double t0, double dt, std::size_t count, std::size_t fft_size);
std::vector<double> synthesise_fft(const std::vector<Harmonic>& h, double t0, double dt, std::size_t count,
                                   std::size_t fft_size);

// Smallest 2^a 3^b 5^c >= n (fast kissfft sizes).
std::size_t fft_friendly_size(std::size_t n);

enum class SynthesisMethod { Auto, Direct, Fft };

struct ResponsePoint {
  double x = 0.0, y = 0.0;  // ship axes [m] (for the wave elevation at a point); 0 = the origin
};

struct ResponseRecord {
  std::vector<std::string> names;
  double t0 = 0.0, dt = 0.0;
  std::vector<std::vector<double>> values;  // values[response][sample]
  double repeat_period = 0.0;                // s (+inf if none)
  std::string method;                        // "fft" or "direct"
};

// Time series of linear responses of a ship moving at speed U along +x to a realisation
// (component headings relative to the ship): each component meets the origin at the encounter
// frequency omega_e = omega - k U cos mu and contributes Re{H(omega, mu) a exp(i(omega_e t + eps))}.
// The wave elevation itself at ship-axes points is added with `elevation_points` (names
// "zeta@x,y"): phase eps - k (x cos mu + y sin mu). Auto uses FFT when every encounter frequency is
// on the grid (zero speed with an FftGrid realisation) and the direct sum otherwise.
ResponseRecord response_time_series(const SeaRealisation& sea, const std::vector<TransferFunction>& responses,
                                    double speed, double t0, double dt, std::size_t count,
                                    SynthesisMethod method = SynthesisMethod::Auto,
                                    const std::vector<ResponsePoint>& elevation_points = {},
                                    std::size_t fft_size = 0);

}  // namespace seakeep::waves
