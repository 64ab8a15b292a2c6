#include "seakeep/waves/spreading.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::waves {

using core::kPi;

CosPowerSpreading::CosPowerSpreading(double n) : n_(n), norm_(0.0) {
  core::check::positive(n, "spreading n");
  norm_ = boost::math::tgamma(0.5 * n + 1.0) / (std::sqrt(kPi) * boost::math::tgamma(0.5 * n + 0.5));
}
double CosPowerSpreading::density(double theta) const {
  if (std::abs(theta) > 0.5 * kPi) return 0.0;
  return norm_ * std::pow(std::max(std::cos(theta), 0.0), n_);
}
double CosPowerSpreading::half_width() const { return 0.5 * kPi; }

CosTwoSSpreading::CosTwoSSpreading(double s) : s_(s), norm_(0.0) {
  core::check::positive(s, "spreading s");
  norm_ = boost::math::tgamma(s + 1.0) / (2.0 * std::sqrt(kPi) * boost::math::tgamma(s + 0.5));
}
double CosTwoSSpreading::density(double theta) const {
  if (std::abs(theta) > kPi) return 0.0;
  return norm_ * std::pow(std::max(std::cos(0.5 * theta), 0.0), 2.0 * s_);
}
double CosTwoSSpreading::half_width() const { return kPi; }

std::vector<DirectionBin> discretise(const Spreading& d, int count) {
  core::check::positive_count(count, 1, "direction count");
  const double w = d.half_width();
  const double h = 2.0 * w / count;
  std::vector<DirectionBin> bins;
  double sum = 0.0;
  for (int i = 0; i < count; ++i) {
    const double a = -w + i * h, b = a + h;
    const double weight = boost::math::quadrature::gauss_kronrod<double, 31>::integrate(
        [&](double t) { return d.density(t); }, a, b, 10, 1e-12);
    bins.push_back({0.5 * (a + b), weight});
    sum += weight;
  }
  for (auto& bin : bins) bin.weight /= sum;
  return bins;
}

}  // namespace seakeep::waves
