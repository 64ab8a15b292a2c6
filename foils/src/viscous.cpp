#include "seakeep/foils/viscous.hpp"

#include <cmath>

#include "seakeep/core/constants.hpp"

namespace seakeep::foils {

double hoerner_drag(double alpha) {
  double deg = std::fmod(std::abs(alpha) * 180.0 / core::kPi, 180.0);
  if (deg > 90.0) deg = 180.0 - deg;
  return deg < 40.0 ? 0.0467 * deg : 1.17;
}

double strut_wave_coefficient(double nu_s) {
  if (!(nu_s > 0.0)) return 0.0;
  if (nu_s >= 1.0) return 1.07 / nu_s;
  const double p = 10.0 * nu_s;
  const int i = static_cast<int>(p);
  return kReportCw[i] + (p - i) * (kReportCw[i + 1] - kReportCw[i]);
}

}  // namespace seakeep::foils
