// Wave spectra (spectrum.hpp). Formulas and sources are listed in docs/waves.md.
#include "seakeep/waves/spectrum.hpp"

#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::waves {

using core::kPi;

namespace {

// PM-type shape (5/16) Hs^2 wp^4 w^-5 exp[-(5/4)(wp/w)^4].
double pm_shape(double hs, double wp, double w) {
  if (w <= 0.0) return 0.0;
  const double r = wp / w;
  const double r4 = r * r * r * r;
  return 0.3125 * hs * hs * r4 / w * std::exp(-1.25 * r4);
}

double integrate_piece(const WaveSpectrum& s, double n, double a, double b) {
  auto f = [&](double w) { return w <= 0.0 ? 0.0 : std::pow(w, n) * s.density(w); };
  double error = 0.0;
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, a, b, 12, 1e-11, &error);
}

// Golden-section refinement of a local maximum of s inside [a, b].
double refine_maximum(const WaveSpectrum& s, double a, double b) {
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
  double f1 = s.density(x1), f2 = s.density(x2);
  for (int i = 0; i < 200 && (b - a) > 1e-13 * b; ++i) {
    if (f1 < f2) {
      a = x1; x1 = x2; f1 = f2; x2 = a + phi * (b - a); f2 = s.density(x2);
    } else {
      b = x2; x2 = x1; f2 = f1; x1 = b - phi * (b - a); f1 = s.density(x1);
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

double spectral_moment(const WaveSpectrum& s, double n, double omega_lo, double omega_hi) {
  core::check::non_negative(omega_lo, "omega_lo");
  if (!(omega_hi > omega_lo)) throw core::InputError("spectral_moment", "omega_hi", "must exceed omega_lo");
  std::vector<double> cuts{omega_lo};
  for (double p : s.breakpoints())
    for (double f : {0.5, 0.8, 1.0, 1.25, 2.0, 4.0})
      if (p * f > omega_lo && p * f < omega_hi) cuts.push_back(p * f);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) sum += integrate_piece(s, n, cuts[i], cuts[i + 1]);
  sum += integrate_piece(s, n, cuts.back(), omega_hi);
  return sum;
}

// ---------------------------------------------------------------------------- Pierson-Moskowitz
PiersonMoskowitz::PiersonMoskowitz(double hs, double tp) : hs_(hs), omega_p_(0.0) {
  core::check::positive(hs, "hs");
  core::check::positive(tp, "tp");
  omega_p_ = 2.0 * kPi / tp;
}

double PiersonMoskowitz::density(double omega) const { return pm_shape(hs_, omega_p_, omega); }
double PiersonMoskowitz::peak_period() const { return 2.0 * kPi / omega_p_; }

double pm_tz_over_tp() { return std::pow(4.0 / (5.0 * kPi), 0.25); }
double pm_t1_over_tp() { return std::pow(0.8, 0.25) / boost::math::tgamma(0.75); }

PiersonMoskowitz pierson_moskowitz_fully_developed(double hs, double g) {
  core::check::positive(hs, "hs");
  core::check::positive(g, "g");
  const double alpha = 0.0081;  // Phillips constant (Pierson & Moskowitz 1964)
  const double wp = std::sqrt(4.0 * g * std::sqrt(alpha / 5.0) / hs);
  return PiersonMoskowitz(hs, 2.0 * kPi / wp);
}
PiersonMoskowitz bretschneider_from_tp(double hs, double tp) { return PiersonMoskowitz(hs, tp); }
PiersonMoskowitz bretschneider_from_tz(double hs, double tz) {
  core::check::positive(tz, "tz");
  return PiersonMoskowitz(hs, tz / pm_tz_over_tp());
}
PiersonMoskowitz bretschneider_from_t1(double hs, double t1) {
  core::check::positive(t1, "t1");
  return PiersonMoskowitz(hs, t1 / pm_t1_over_tp());
}

// ---------------------------------------------------------------------------- JONSWAP
void JonswapParameters::validate() const {
  core::check::positive(hs, "hs");
  core::check::positive(tp, "tp");
  core::check::finite(gamma, "gamma");
  if (gamma < 1.0) throw core::InputError("jonswap", "gamma", "value " + core::check::number(gamma) + " must be >= 1");
  core::check::positive(sigma_a, "sigma_a");
  core::check::positive(sigma_b, "sigma_b");
}

Jonswap::Jonswap(const JonswapParameters& p) : p_(p), omega_p_(0.0), a_gamma_(1.0) {
  p.validate();
  omega_p_ = 2.0 * kPi / p.tp;
  a_gamma_ = 1.0 - 0.287 * std::log(p.gamma);  // DNV-RP-C205 eq. 3.5.6
  if (p.renormalise) {
    a_gamma_ = 1.0;
    const double m0 = spectral_moment(*this, 0.0);
    a_gamma_ = p.hs * p.hs / 16.0 / m0;
  }
}

double Jonswap::shape(double omega) const {
  if (omega <= 0.0) return 0.0;
  const double sigma = omega <= omega_p_ ? p_.sigma_a : p_.sigma_b;
  const double d = (omega - omega_p_) / (sigma * omega_p_);
  return pm_shape(p_.hs, omega_p_, omega) * std::pow(p_.gamma, std::exp(-0.5 * d * d));
}
double Jonswap::density(double omega) const { return a_gamma_ * shape(omega); }

double dnv_jonswap_gamma(double hs, double tp) {
  core::check::positive(hs, "hs");
  core::check::positive(tp, "tp");
  const double phi = tp / std::sqrt(hs);
  if (phi <= 3.6) return 5.0;
  if (phi >= 5.0) return 1.0;
  return std::exp(5.75 - 1.15 * phi);
}

// ---------------------------------------------------------------------------- Ochi-Hubble
OchiHubble::OchiHubble(const OchiHubblePart& low, const OchiHubblePart& high) : parts_{low, high}, omega_peak_(0) {
  for (const auto& p : parts_) {
    core::check::non_negative(p.hs, "hs");
    core::check::positive(p.omega_m, "omega_m");
    core::check::positive(p.lambda, "lambda");
  }
  if (!(low.hs > 0.0 || high.hs > 0.0)) throw core::InputError("ochi-hubble", "hs", "both parts have zero height");
  // Global maximum: the larger of the maxima found next to each part's modal frequency.
  double best = -1.0;
  for (const auto& p : parts_) {
    if (p.hs <= 0.0) continue;
    const double w = refine_maximum(*this, 0.7 * p.omega_m, 1.3 * p.omega_m);
    if (density(w) > best) { best = density(w); omega_peak_ = w; }
  }
}

double OchiHubble::density(double omega) const {
  if (omega <= 0.0) return 0.0;
  double sum = 0.0;
  for (const auto& p : parts_) {
    if (p.hs <= 0.0) continue;
    const double b = (4.0 * p.lambda + 1.0) / 4.0 * std::pow(p.omega_m, 4);
    // log form avoids overflow of B^lambda for large lambda
    const double log_term = p.lambda * std::log(b) - boost::math::lgamma(p.lambda) -
                            (4.0 * p.lambda + 1.0) * std::log(omega) - b / std::pow(omega, 4);
    sum += 0.25 * p.hs * p.hs * std::exp(log_term);
  }
  return sum;
}

double OchiHubble::significant_height() const { return std::hypot(parts_[0].hs, parts_[1].hs); }
std::vector<double> OchiHubble::breakpoints() const {
  std::vector<double> b;
  for (const auto& p : parts_) if (p.hs > 0.0) b.push_back(p.omega_m);
  return b;
}

double OchiHubble::exact_moment(double n) const {
  double sum = 0.0;
  for (const auto& p : parts_) {
    if (p.hs <= 0.0) continue;
    if (!(n < 4.0 * p.lambda)) throw core::InputError("ochi-hubble", "n", "moment diverges for n >= 4 lambda");
    const double b = (4.0 * p.lambda + 1.0) / 4.0 * std::pow(p.omega_m, 4);
    sum += p.hs * p.hs / 16.0 * std::pow(b, n / 4.0) * boost::math::tgamma(p.lambda - n / 4.0) / boost::math::tgamma(p.lambda);
  }
  return sum;
}

// ---------------------------------------------------------------------------- Torsethaugen
namespace {
// Report's fitted normalisation of the generalised JONSWAP shape: A_gamma = (1 + f1 ln(g)^f2)/g,
// f1, f2 functions of the exponents n, m (Torsethaugen 1996, STF22 A96204).
double torsethaugen_a_gamma(double gamma, double n, double m) {
  if (gamma <= 1.0) return 1.0;
  const double b1 = 2.0 * std::pow(m, 0.28) - 5.3;
  const double c1 = -1.45 * std::pow(m, 0.1) + 0.96;
  const double a2 = 2.2 / std::pow(m, 3.3) + 0.57;
  const double b2 = -0.58 * std::pow(m, 0.37) + 0.53;
  const double c2 = -1.04 / std::pow(m, 1.9) + 0.94;
  const double f1 = 4.1 * std::pow(n - b1, c1);
  const double f2 = a2 * std::pow(n, b2) + c2;
  return (1.0 + f1 * std::pow(std::log(gamma), f2)) / gamma;
}
// G0 = 1 / integral x^-n exp(-(n/m) x^-m) dx = m (n/m)^((n-1)/m) / Gamma((n-1)/m).
double torsethaugen_g0(double n, double m) {
  const double q = (n - 1.0) / m;
  return m * std::pow(n / m, q) / boost::math::tgamma(q);
}
}  // namespace

Torsethaugen::Torsethaugen(double hs, double tp, bool renormalise) : hs_(hs), tp_(tp), wind_dominated_(true), omega_peak_(0) {
  core::check::positive(hs, "hs");
  core::check::positive(tp, "tp");
  const double g = core::kGravity;
  const double tpf = 6.6 * std::cbrt(hs);  // fully developed peak period [s]
  const double n_exp = 0.5 * std::sqrt(hs) + 3.2;
  if (tp <= tpf) {
    const double tl = 2.0 * std::sqrt(hs);  // lower limit of Tp
    if (tp < tl) throw core::InputError("torsethaugen", "tp", "value " + core::check::number(tp) +
                                        " below the model's lower limit 2 sqrt(Hs) = " + core::check::number(tl));
    const double eps = (tpf - tp) / (tpf - tl);
    const double rpw = 0.3 * std::exp(-std::pow(eps / 0.5, 2)) + 0.7;
    const double hw = rpw * hs, hsw = std::sqrt(1.0 - rpw * rpw) * hs;
    const double gw = 35.0 * (1.0 + 3.5 * std::exp(-hs)) * std::pow(2.0 * kPi / g * hw / (tp * tp), 0.857);
    wind_ = {hw, tp, std::max(gw, 1.0), n_exp, 4.0, 0, 0};
    swell_ = {hsw, tpf + 2.0, 1.0, n_exp, 4.0, 0, 0};
  } else {
    wind_dominated_ = false;
    const double tu = 25.0;  // upper limit of Tp
    if (tp > tu) throw core::InputError("torsethaugen", "tp", "value " + core::check::number(tp) + " above the model's upper limit 25 s");
    const double eps = (tp - tpf) / (tu - tpf);
    const double rps = 0.4 * std::exp(-std::pow(eps / 0.3, 2)) + 0.6;
    const double hsw = rps * hs, hw = std::sqrt(1.0 - rps * rps) * hs;
    const double m_w = 4.0 * (1.0 - 0.7 * std::exp(-hs / 3.0));
    const double s4 = 0.08 * (1.0 - std::exp(-hs / 3.0));
    const double g0w = torsethaugen_g0(n_exp, m_w);
    const double tpw = std::pow(g0w * hw * hw / (16.0 * s4 * std::pow(0.4, n_exp)), 1.0 / (n_exp - 1.0));
    const double gf = 35.0 * (1.0 + 3.5 * std::exp(-hs)) * std::pow(2.0 * kPi / g * hs / (tpf * tpf), 0.857);
    swell_ = {hsw, tp, std::max(gf * (1.0 + 6.0 * eps), 1.0), n_exp, 4.0, 0, 0};
    wind_ = {hw, tpw, 1.0, n_exp, m_w, 0, 0};
  }
  for (Part* p : {&wind_, &swell_}) {
    p->g0 = torsethaugen_g0(p->n, p->m);
    p->a_gamma = torsethaugen_a_gamma(p->gamma, p->n, p->m);
  }
  if (renormalise) scale_ = hs * hs / 16.0 / spectral_moment(*this, 0.0);
  double best = -1.0;
  for (const Part* p : {&wind_, &swell_}) {
    if (p->hs <= 0.0) continue;
    const double wp = 2.0 * kPi / p->tp;
    const double w = refine_maximum(*this, 0.8 * wp, 1.2 * wp);
    if (density(w) > best) { best = density(w); omega_peak_ = w; }
  }
}

double Torsethaugen::part_density(const Part& p, double omega) const {
  if (p.hs <= 0.0) return 0.0;
  const double fn = omega * p.tp / (2.0 * kPi);  // f Tp
  const double sigma = fn <= 1.0 ? 0.07 : 0.09;
  const double peak = std::pow(p.gamma, std::exp(-(fn - 1.0) * (fn - 1.0) / (2.0 * sigma * sigma)));
  const double s_f = p.g0 * p.a_gamma * p.hs * p.hs * p.tp / 16.0 * std::pow(fn, -p.n) *
                     std::exp(-(p.n / p.m) * std::pow(fn, -p.m)) * peak;  // per Hz
  return s_f / (2.0 * kPi);                                                // per rad/s
}

double Torsethaugen::density(double omega) const {
  if (omega <= 0.0) return 0.0;
  return scale_ * (part_density(wind_, omega) + part_density(swell_, omega));
}

std::vector<double> Torsethaugen::breakpoints() const {
  return {2.0 * kPi / wind_.tp, 2.0 * kPi / swell_.tp};
}

}  // namespace seakeep::waves
