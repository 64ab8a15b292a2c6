// Directional spreading functions D(theta) about the mean wave direction, integral D = 1
// (DNV-RP-C205 3.5.8; Longuet-Higgins, Cartwright & Smith 1963 for cos-2s). theta [rad] is the
// propagation direction relative to the mean one.
#pragma once

#include <vector>

namespace seakeep::waves {

class Spreading {
 public:
  virtual ~Spreading() = default;
  virtual double density(double theta) const = 0;  // [1/rad]
  virtual double half_width() const = 0;           // support is |theta| <= half_width
};

// cos^n: D = Gamma(n/2 + 1) / (sqrt(pi) Gamma(n/2 + 1/2)) cos^n(theta), |theta| <= pi/2, n > 0.
class CosPowerSpreading final : public Spreading {
 public:
  explicit CosPowerSpreading(double n);
  double density(double theta) const override;
  double half_width() const override;

 private:
  double n_, norm_;
};

// cos-2s: D = Gamma(s + 1) / (2 sqrt(pi) Gamma(s + 1/2)) cos^(2s)(theta / 2), |theta| <= pi, s > 0.
class CosTwoSSpreading final : public Spreading {
 public:
  explicit CosTwoSSpreading(double s);
  double density(double theta) const override;
  double half_width() const override;

 private:
  double s_, norm_;
};

struct DirectionBin {
  double theta;   // bin centre relative to the mean direction [rad]
  double weight;  // integral of D over the bin (weights sum to 1)
};
// `count` equal bins over the support; weights by Gauss-Kronrod integration of D, then divided by
// their sum (which differs from 1 by the quadrature error only).
std::vector<DirectionBin> discretise(const Spreading& d, int count);

}  // namespace seakeep::waves
