// Explosion-generated waves (explosion.hpp; seed 000 sections 4.2-4.3).
#include "seakeep/waves/explosion.hpp"

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/bessel.hpp>
#include <boost/math/special_functions/bessel_prime.hpp>
#include <boost/math/special_functions/hankel.hpp>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/frequency.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::waves {

using core::kPi;

namespace {

bool deep(double depth) { return std::isinf(depth); }

double find_j3_maximum() {
  // bisection on J3'(x) over [3.5, 5], where J3' changes sign once
  double a = 3.5, b = 5.0;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    if (boost::math::cyl_bessel_j_prime(3, m) > 0.0) a = m; else b = m;
  }
  return 0.5 * (a + b);
}

double group_speed(double k, double depth, double g) {
  if (deep(depth)) return 0.5 * std::sqrt(g / k);
  return core::group_velocity(k, depth, g);
}

// sqrt[(V/k) / (-dV/dk)], the dispersion factor of eq. 52 (sqrt 2 in deep water).
double dispersion_factor(double k, double depth, double g) {
  if (deep(depth) || k * depth > 40.0) return std::sqrt(2.0);
  const double h = 1e-4 * k;
  const double dv = (group_speed(k + h, depth, g) - group_speed(k - h, depth, g)) / (2.0 * h);
  return std::sqrt(group_speed(k, depth, g) / k / (-dv));
}

void refuse_or_warn(const ExplosionInput& in, std::vector<std::string>& warnings, const std::string& field,
                    const std::string& message) {
  if (!in.allow_extrapolation) throw core::InputError("explosion", field, message + " (allow_extrapolation to proceed)");
  warnings.push_back(field + ": " + message);
}

}  // namespace

double j3_first_maximum_argument() {
  static const double x = find_j3_maximum();
  return x;
}
double j3_first_maximum_value() { return boost::math::cyl_bessel_j(3, j3_first_maximum_argument()); }

const char* to_string(DepthRegime r) {
  switch (r) {
    case DepthRegime::Deep: return "deep";
    case DepthRegime::Intermediate: return "intermediate";
    case DepthRegime::Shallow: return "shallow";
  }
  return "?";
}

void ExplosionInput::validate() const {
  core::check::positive(yield_kt, "yield_kt", "explosion");
  if (!std::isinf(water_depth) || water_depth < 0) core::check::positive(water_depth, "water_depth", "explosion");
  if (burst_depth) {
    core::check::finite(*burst_depth, "burst_depth", "explosion");
    if (*burst_depth > 0.0)
      throw core::InputError("explosion", "burst_depth", "Z = " + core::check::number(*burst_depth) +
                                                             " m must be <= 0 (negative below the surface)");
    if (-*burst_depth > water_depth)
      throw core::InputError("explosion", "burst_depth", "the charge is below the sea bed");
  }
  core::check::positive(eta_r_coefficient, "eta_r_coefficient", "explosion");
  if (kmax_coefficient) core::check::positive(*kmax_coefficient, "kmax_coefficient", "explosion");
  core::check::positive(g, "g", "explosion");
}

ExplosionSource explosion_source(const ExplosionInput& in) {
  in.validate();
  ExplosionSource s;
  s.input = in;
  s.yield_lb = in.yield_kt * kPoundsPerKiloton;
  const double w03 = std::pow(s.yield_lb, 0.3), w13 = std::cbrt(s.yield_lb), w054 = std::pow(s.yield_lb, 0.54);
  const double d_ft = in.water_depth / kFoot;
  s.depth_over_w03 = d_ft / w03;
  s.depth_over_w13 = d_ft / w13;

  if (in.eta_r_coefficient > 18.0)
    s.warnings.push_back("eta_r_coefficient " + core::check::number(in.eta_r_coefficient) +
                         " exceeds the largest measured value (~18, seed 000 Fig. 4)");
  // k_max correlation (eq. 55) by scaled burst depth
  s.kmax_coefficient = 0.39;
  if (in.burst_depth) {
    const double z = *in.burst_depth / kFoot / w03;
    if (z > -0.25) {
      s.kmax_coefficient = 0.44;
    } else if (z <= -7.5) {
      refuse_or_warn(in, s.warnings, "burst_depth",
                     "Z/W^0.3 = " + core::check::number(z) + " ft/lb^0.3 is below the range of eq. 55 (> -7.5)");
    }
    if (std::abs(z + 0.05) > 0.2)
      s.warnings.push_back("eta_r_coefficient: Z/W^0.3 = " + core::check::number(z) +
                           " is away from the upper critical depth -0.05 that the default 10 describes; read the value for this depth from seed 000 Fig. 4");
  }
  if (in.kmax_coefficient) s.kmax_coefficient = *in.kmax_coefficient;

  if (std::isinf(in.water_depth) || s.depth_over_w03 >= 6.0) {
    s.regime = DepthRegime::Deep;
  } else if (s.depth_over_w03 > 1.0) {
    s.regime = DepthRegime::Intermediate;
    s.depth_factor = 0.5 + (s.depth_over_w03 - 1.0) / 10.0;  // eq. 56
  } else {
    s.regime = DepthRegime::Shallow;
    if (s.depth_over_w13 > 0.585 || s.depth_over_w13 < 0.088)
      refuse_or_warn(in, s.warnings, "water_depth",
                     "d/W^(1/3) = " + core::check::number(s.depth_over_w13) +
                         " ft/lb^(1/3) is outside the WES data range 0.088-0.585 of eqs. 58-59, and d/W^0.3 = " +
                         core::check::number(s.depth_over_w03) + " < 1 is outside eq. 56");
    s.beta = 0.83 * std::pow(s.depth_over_w13, 0.07);  // eq. 59
    s.crater = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    return s;
  }
  s.kmax = s.kmax_coefficient / w03 / kFoot;                               // rad/m
  s.eta_max_r = s.depth_factor * in.eta_r_coefficient * w054 * kFoot * kFoot;  // m^2
  s.crater.radius = j3_first_maximum_argument() / s.kmax;                  // eq. 53
  // eq. 54 (1.63 = 1 / (sqrt 2 J3max) in deep water; the finite-depth factor otherwise)
  s.crater.height = s.eta_max_r / (dispersion_factor(s.kmax, in.water_depth, in.g) * j3_first_maximum_value() * s.crater.radius);
  return s;
}

MaximumWave maximum_wave(const ExplosionSource& s, double range) {
  core::check::positive(range, "range", "explosion");
  const double g = s.input.g, d = s.input.water_depth;
  MaximumWave m;
  m.range = range;
  if (s.regime == DepthRegime::Shallow) {
    const double w = s.yield_lb;
    const double amp_ft = 1.44 * std::pow(s.depth_over_w13, 0.93) * std::pow(w, s.beta / 3.0 + 0.25) /
                          std::pow(range / kFoot, s.beta);  // eq. 58
    m.amplitude = amp_ft * kFoot;
    m.height = m.amplitude;
    m.period = std::numeric_limits<double>::quiet_NaN();
    m.celerity = std::sqrt(g * d) * (1.0 + m.amplitude / (2.0 * d));  // eq. 60
    m.group_velocity = m.celerity;
    m.arrival_time = range / m.celerity;
    m.range_over_radius = std::numeric_limits<double>::quiet_NaN();
    m.wavenumber = std::numeric_limits<double>::quiet_NaN();
    if (m.amplitude / d > 0.78) m.warnings.push_back("h/d = " + core::check::number(m.amplitude / d) + " exceeds 0.78: the wave breaks");
    return m;
  }
  if (!(range > s.crater.radius))
    throw core::InputError("explosion", "range", "r = " + core::check::number(range) + " m is inside the crater radius " +
                                                     core::check::number(s.crater.radius) + " m");
  m.amplitude = s.eta_max_r / range;
  m.height = 2.0 * m.amplitude;
  m.wavenumber = s.kmax;
  const double omega = core::omega_from_wavenumber(s.kmax, d, g);
  m.period = 2.0 * kPi / omega;
  m.celerity = omega / s.kmax;
  m.group_velocity = group_speed(s.kmax, d, g);
  m.arrival_time = range / m.group_velocity;
  m.range_over_radius = range / s.crater.radius;
  if (m.range_over_radius < 5.0)
    m.warnings.push_back("r/R0 = " + core::check::number(m.range_over_radius) +
                         " < 5: the far-field correlation is outside its range; use the exact Cauchy-Poisson field");
  if (m.amplitude * s.kmax / kPi > 1.0 / 7.0)
    m.warnings.push_back("H/L exceeds 1/7: the linear wave would break");
  return m;
}

LocalWave far_field_local_wave(const Crater& c, double r, double t, double depth, double g) {
  core::check::positive(c.radius, "crater radius");
  core::check::finite(c.height, "crater height");
  core::check::positive(r, "r");
  LocalWave w;
  if (!(t > 0.0)) return w;
  const double v = r / t;
  double k = 0.0;
  if (deep(depth)) {
    k = g * t * t / (4.0 * r * r);
  } else {
    if (v >= std::sqrt(g * depth)) return w;  // ahead of the fastest (shallow-water) waves
    double hi = g * t * t / (4.0 * r * r);
    while (group_speed(hi, depth, g) > v) hi *= 2.0;
    double lo = hi;
    while (group_speed(lo, depth, g) < v) lo *= 0.5;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
      const double m = 0.5 * (lo + hi);
      if (group_speed(m, depth, g) > v) lo = m; else hi = m;
    }
    k = 0.5 * (lo + hi);
  }
  w.exists = true;
  w.wavenumber = k;
  w.omega = core::omega_from_wavenumber(k, depth, g);
  w.amplitude = -(c.height * c.radius / r) * dispersion_factor(k, depth, g) * boost::math::cyl_bessel_j(3, k * c.radius);
  w.phase = k * r - w.omega * t;
  return w;
}

double far_field_elevation(const Crater& c, double r, double t, double depth, double g) {
  const LocalWave w = far_field_local_wave(c, r, t, depth, g);
  return w.exists ? w.amplitude * std::cos(w.phase) : 0.0;
}

namespace {

// Taylor coefficients f^(n)(k0)/n!, n = 0..degree, of a function analytic in |k - k0| < k0, from
// Chebyshev interpolation on [k0 - k0/2, k0 + k0/2] (28 nodes: converged to rounding because the
// nearest singularity, k = 0, is two half-widths away).
template <class T, class F>
std::vector<T> taylor_coefficients(F f, double k0, int degree) {
  constexpr int n = 28;
  const double delta = 0.5 * k0;
  std::vector<T> cheb(n, T{});
  for (int j = 0; j < n; ++j) {
    const double theta = kPi * (j + 0.5) / n;
    const T fj = f(k0 + delta * std::cos(theta));
    for (int m = 0; m < n; ++m) cheb[m] += fj * (2.0 / n * std::cos(m * theta));
  }
  cheb[0] *= 0.5;
  // monomial coefficients of T_m(y), by T_{m+1} = 2 y T_m - T_{m-1}
  std::vector<double> tm1(n + 1, 0.0), tm(n + 1, 0.0);
  tm1[0] = 1.0;
  tm[1] = 1.0;
  std::vector<T> mono(n, T{});
  mono[0] += cheb[0];
  for (int i = 0; i <= 1; ++i) mono[i] += cheb[1] * tm[i];
  for (int m = 2; m < n; ++m) {
    std::vector<double> next(n + 1, 0.0);
    for (int i = 0; i < n; ++i) next[i + 1] += 2.0 * tm[i];
    for (int i = 0; i <= n; ++i) next[i] -= tm1[i];
    tm1 = tm;
    tm = next;
    for (int i = 0; i <= m; ++i) mono[i] += cheb[m] * tm[i];
  }
  std::vector<T> out(degree + 1, T{});
  for (int i = 0; i <= degree && i < n; ++i) out[i] = mono[i] / std::pow(delta, i);
  return out;
}

// Polynomial product truncated at degree d.
template <class A, class B>
auto truncated_product(const std::vector<A>& a, const std::vector<B>& b, std::size_t d) {
  std::vector<decltype(A{} * B{})> c(d + 1);
  for (std::size_t i = 0; i < a.size() && i <= d; ++i)
    for (std::size_t j = 0; j < b.size() && i + j <= d; ++j) c[i + j] += a[i] * b[j];
  return c;
}

// integral b(k) e^{i psi(k)} dk, psi = k rs - omega(k) t, about its stationary point k0 to jmax
// corrections (Hormander 1983, Thm 7.7.5 in one dimension):
// ~ e^{i psi0} sqrt(2 pi/psi2) e^{i pi/4} sum_j L_j,
// L_j = sum_{mu=0}^{2j} i^{-j} (-1/(2 psi2))^nu (2 nu)! [x^{2 nu}](g^mu b) / (mu! nu!), nu = j + mu,
// g = psi - psi0 - psi2 x^2/2. `last` receives |the last term| times the prefactor (error estimate).
template <class F>
std::complex<double> stationary_phase(F b, double k0, double rs, double t, double depth, double g, int jmax, double& last) {
  using Complex = std::complex<double>;
  const std::size_t top = std::max<std::size_t>(2, 6 * static_cast<std::size_t>(jmax));  // largest 2 nu
  const auto p = taylor_coefficients<double>(
      [&](double k) { return k * rs - core::omega_from_wavenumber(k, depth, g) * t; }, k0, static_cast<int>(top));
  const auto u = taylor_coefficients<Complex>(b, k0, static_cast<int>(top));
  const double psi2 = 2.0 * p[2];
  std::vector<double> cubic(p.begin(), p.end());
  cubic[0] = cubic[1] = cubic[2] = 0.0;
  std::vector<std::vector<double>> gpow{{1.0}};  // g^mu, truncated at degree top
  for (int mu = 1; mu <= 2 * jmax; ++mu) gpow.push_back(truncated_product(gpow.back(), cubic, top));
  Complex sum = u[0];
  Complex term = u[0];
  for (int j = 1; j <= jmax; ++j) {
    Complex lj = 0.0;
    for (int mu = 0; mu <= 2 * j; ++mu) {
      const int nu = j + mu;
      lj += truncated_product(gpow[mu], u, 2 * nu)[2 * nu] * std::pow(-1.0 / (2.0 * psi2), nu) *
            std::tgamma(2.0 * nu + 1.0) / (std::tgamma(mu + 1.0) * std::tgamma(nu + 1.0));
    }
    term = lj * std::pow(Complex(0.0, -1.0), j);
    sum += term;
  }
  const double pre = std::sqrt(2.0 * kPi / std::abs(psi2));
  last = pre * std::abs(term);
  return std::polar(pre, p[0] + 0.25 * kPi) * sum;
}

}  // namespace

namespace {

void check_far_field(const Crater& c, double r, int corrections) {
  core::check::positive(c.radius, "crater radius");
  core::check::positive(r, "r");
  if (corrections < 0 || corrections > 4)
    throw core::InputError("far field", "corrections", "must be 0..4 (got " + std::to_string(corrections) + ")");
}

// The stationary part of J3(kR0) J0(kr) cos(omega t) is sum_s (1/4) Re{B_s(k) e^{i(k r_s - omega t)}},
// r_s = r + s R0, B_s = H0^(1)(kr) e^{-ikr} H3^(s)(kR0) e^{-i s k R0} (H^(+) = H^(1), H^(-) = H^(2)):
// one wave from each crater rim, each with a slowly varying amplitude. Returns that sum; `last` the
// size of its last terms.
double rim_wave_sum(const Crater& c, double r, double t, double depth, double g, int corrections, double& last) {
  using Complex = std::complex<double>;
  const double r0 = c.radius;
  double sum = 0.0;
  last = 0.0;
  for (int s : {+1, -1}) {
    const double rs = r + s * r0;
    const LocalWave w = far_field_local_wave(c, rs, t, depth, g);  // its stationary wavenumber
    if (!w.exists) continue;
    auto b = [&](double k) {
      const Complex h0 = boost::math::cyl_hankel_1(0, k * r) * std::polar(1.0, -k * r);
      const Complex h3 = (s > 0 ? boost::math::cyl_hankel_1(3, k * r0) : boost::math::cyl_hankel_2(3, k * r0)) *
                         std::polar(1.0, -s * k * r0);
      return h0 * h3;
    };
    double l = 0.0;
    sum += 0.25 * stationary_phase(b, w.wavenumber, rs, t, depth, g, corrections, l).real();
    last += 0.25 * l;
  }
  return sum;
}

}  // namespace

double far_field_elevation_rim_waves(const Crater& c, double r, double t, double depth, double g, int corrections) {
  check_far_field(c, r, corrections);
  if (!(t > 0.0) || !(r > c.radius)) return 0.0;
  double last = 0.0;
  return -c.height * c.radius * rim_wave_sum(c, r, t, depth, g, corrections, last);
}

double far_field_elevation_asymptotic(const Crater& c, double r, double t, double depth, double g, int corrections) {
  check_far_field(c, r, corrections);
  if (!(t > 0.0) || !(r > c.radius)) return 0.0;
  double rim_last = 0.0;
  const double rim = rim_wave_sum(c, r, t, depth, g, corrections, rim_last);
  // For the leading long waves (k R0 of order 1 and below) H3(kR0) is far from slowly varying while
  // J3(kR0) is: there the single wave (1/2) Re{J3(kR0) H0^(1)(kr) e^{-i omega t}} about c_g = r/t
  // is the better expansion. Take the one whose last term (the truncation error estimate) is smaller.
  const LocalWave w = far_field_local_wave(c, r, t, depth, g);
  if (w.exists) {
    auto a = [&](double k) {
      return boost::math::cyl_bessel_j(3, k * c.radius) * boost::math::cyl_hankel_1(0, k * r) * std::polar(1.0, -k * r);
    };
    double last = 0.0;
    const double single = 0.5 * stationary_phase(a, w.wavenumber, r, t, depth, g, corrections, last).real();
    if (0.5 * last < rim_last) return -c.height * c.radius * single;
  }
  return -c.height * c.radius * rim;
}

double far_field_elevation_second_order(const Crater& c, double r, double t, double depth, double g) {
  return far_field_elevation_rim_waves(c, r, t, depth, g, 1);
}

double exact_elevation(const Crater& c, double r, double t, double depth, double g) {
  core::check::positive(c.radius, "crater radius");
  core::check::finite(c.height, "crater height");
  core::check::positive(r, "r");
  core::check::non_negative(t, "t");
  const double r0 = c.radius;
  // Upper end K: well past the stationary wavenumbers g t^2 / (4 (r -+ R0)^2) and far enough for the
  // Bessel asymptotic forms (k R0, k r >= 60).
  double kend = std::max(150.0 / r0, 60.0 / r);
  const double dist = std::abs(r - r0);
  if (t > 0.0 && dist > 0.0) kend = std::max(kend, 3.0 * g * t * t / (4.0 * dist * dist));
  kend = std::min(kend, 2e4 / std::min(r0, r));
  const double kmin = 1e-3 / r0;  // J3 < 3e-11 below
  using Gauss = boost::math::quadrature::gauss<double, 10>;
  const auto& x = Gauss::abscissa();
  const auto& wt = Gauss::weights();
  auto integrand = [&](double k) {
    const double omega = core::omega_from_wavenumber(k, depth, g);
    return boost::math::cyl_bessel_j(3, k * r0) * boost::math::cyl_bessel_j(0, k * r) * std::cos(omega * t);
  };
  double sum = 0.0;
  double k = kmin;
  while (k < kend) {
    const double rate = r + r0 + t * group_speed(k, depth, g);  // bound on the phase derivative on the panel
    const double b = std::min(kend, k + kPi / rate);
    const double half = 0.5 * (b - k), mid = 0.5 * (b + k);
    double panel = 0.0;
    for (std::size_t q = 0; q < x.size(); ++q) panel += wt[q] * (integrand(mid - half * x[q]) + integrand(mid + half * x[q]));
    sum += half * panel;
    k = b;
  }
  // Tail beyond K from J_n(x) ~ sqrt(2/(pi x)) cos(x - n pi/2 - pi/4):
  // J3(kR0) J0(kr) cos(wt) ~ [cos(k(R0+r) + wt) + cos(k(R0+r) - wt) - sin(k(R0-r) + wt) - sin(k(R0-r) - wt)]
  //                          / (2 pi k sqrt(R0 r)),
  // and integral_K^inf a cos(psi) = -a sin(psi(K))/psi'(K) + O(a / (K psi'^2)) (sin: +a cos/psi').
  const double a = 1.0 / (2.0 * kPi * kend * std::sqrt(r0 * r));
  const double wt_k = core::omega_from_wavenumber(kend, depth, g) * t;
  const double cgt = group_speed(kend, depth, g) * t;
  auto tail_cos = [&](double psi, double dpsi) { return std::abs(dpsi) > 1e-12 ? -a * std::sin(psi) / dpsi : 0.0; };
  auto tail_sin = [&](double psi, double dpsi) { return std::abs(dpsi) > 1e-12 ? a * std::cos(psi) / dpsi : 0.0; };
  sum += tail_cos(kend * (r0 + r) + wt_k, (r0 + r) + cgt) + tail_cos(kend * (r0 + r) - wt_k, (r0 + r) - cgt) -
         tail_sin(kend * (r0 - r) + wt_k, (r0 - r) + cgt) - tail_sin(kend * (r0 - r) - wt_k, (r0 - r) - cgt);
  return -c.height * r0 * sum;
}

ExplosionRecord explosion_record_at_craft(const Crater& c, const CraftTrack& track,
                                          const std::vector<TransferFunction>& responses, double t0, double dt,
                                          std::size_t count, double depth, double g) {
  core::check::non_negative(track.speed, "speed", "craft track");
  core::check::positive(dt, "dt", "craft track");
  for (const auto& h : responses) {
    h.validate();
    if (std::abs(h.speed - track.speed) > 1e-9 * std::max(1.0, track.speed))
      throw core::InputError("transfer function " + h.name, "speed", "table speed differs from the craft's speed");
  }
  ExplosionRecord rec;
  rec.responses.assign(responses.size(), std::vector<double>(count, 0.0));
  for (std::size_t j = 0; j < count; ++j) {
    const double t = t0 + static_cast<double>(j) * dt;
    const double px = track.x0 + track.speed * t * std::cos(track.course);
    const double py = track.y0 + track.speed * t * std::sin(track.course);
    const double r = std::hypot(px, py);
    rec.time.push_back(t);
    const LocalWave w = far_field_local_wave(c, r, t, depth, g);
    if (!w.exists) {
      rec.elevation.push_back(0.0);
      continue;
    }
    // zeta = Re{A exp(i(omega t - k r))}; waves travel radially outwards
    const std::complex<double> incident = std::polar(1.0, -w.phase) * w.amplitude;
    rec.elevation.push_back(incident.real());
    const double mu = std::atan2(py, px) - track.course;
    for (std::size_t i = 0; i < responses.size(); ++i) rec.responses[i][j] = (responses[i](w.omega, mu) * incident).real();
  }
  return rec;
}

}  // namespace seakeep::waves
