#include "seakeep/waves/transfer_function.hpp"

#include <algorithm>
#include <cmath>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::waves {

using core::kPi;

void TransferFunction::validate() const {
  const std::string where = "transfer function " + name;
  if (omega.size() < 2) throw core::InputError(where, "omega", "needs at least 2 frequencies");
  if (heading.empty()) throw core::InputError(where, "heading", "needs at least 1 heading");
  if (values.size() != omega.size() * heading.size())
    throw core::InputError(where, "values", "size " + std::to_string(values.size()) + " is not omega x heading = " +
                                                std::to_string(omega.size() * heading.size()));
  for (std::size_t i = 0; i < omega.size(); ++i) {
    core::check::non_negative(omega[i], "omega", where);
    if (i > 0 && !(omega[i] > omega[i - 1])) throw core::InputError(where, "omega", "must be strictly increasing");
  }
  for (std::size_t i = 0; i < heading.size(); ++i) {
    core::check::finite(heading[i], "heading", where);
    if (i > 0 && !(heading[i] > heading[i - 1])) throw core::InputError(where, "heading", "must be strictly increasing");
  }
  for (const auto& v : values) {
    core::check::finite(v.real(), "values", where);
    core::check::finite(v.imag(), "values", where);
  }
  core::check::non_negative(speed, "speed", where);
}

namespace {
// Amplitude / phase interpolation between a and b at fraction t.
std::complex<double> blend(std::complex<double> a, std::complex<double> b, double t) {
  const double ra = std::abs(a), rb = std::abs(b);
  if (ra == 0.0 || rb == 0.0) return a + t * (b - a);
  const double pa = std::arg(a);
  double dp = std::arg(b) - pa;
  dp -= 2.0 * kPi * std::round(dp / (2.0 * kPi));
  return std::polar(ra + t * (rb - ra), pa + t * dp);
}
}  // namespace

std::complex<double> TransferFunction::operator()(double w, double mu) const {
  if (w < omega.front() || w > omega.back()) return {0.0, 0.0};
  const std::size_t nw = omega.size();
  auto it = std::upper_bound(omega.begin(), omega.end(), w);
  std::size_t i = it == omega.end() ? nw - 2 : static_cast<std::size_t>(it - omega.begin()) - 1;
  if (i >= nw - 1) i = nw - 2;
  const double tw = (w - omega[i]) / (omega[i + 1] - omega[i]);
  auto at_heading = [&](std::size_t ih) { return blend(values[ih * nw + i], values[ih * nw + i + 1], tw); };
  if (heading.size() == 1) return at_heading(0);
  // wrap mu into [heading.front(), heading.front() + 2 pi)
  double m = heading.front() + std::fmod(mu - heading.front(), 2.0 * kPi);
  if (m < heading.front()) m += 2.0 * kPi;
  const double tol = 1e-9;
  if (m > heading.back() + tol) {
    if (std::abs(m - 2.0 * kPi - heading.front()) <= tol) m = heading.front();
    else
      throw core::InputError("transfer function " + name, "heading",
                             "heading " + core::check::number(mu * 180.0 / kPi) + " deg is outside the table");
  }
  m = std::min(m, heading.back());
  auto jt = std::upper_bound(heading.begin(), heading.end(), m);
  std::size_t j = jt == heading.end() ? heading.size() - 2 : static_cast<std::size_t>(jt - heading.begin()) - 1;
  if (j >= heading.size() - 1) j = heading.size() - 2;
  const double th = (m - heading[j]) / (heading[j + 1] - heading[j]);
  return blend(at_heading(j), at_heading(j + 1), th);
}

TransferFunction constant_transfer_function(std::string name, std::complex<double> value, double omega_lo,
                                            double omega_hi, double speed) {
  TransferFunction t;
  t.name = std::move(name);
  t.speed = speed;
  t.omega = {omega_lo, omega_hi};
  t.heading = {0.0};
  t.values = {value, value};
  t.validate();
  return t;
}

}  // namespace seakeep::waves
