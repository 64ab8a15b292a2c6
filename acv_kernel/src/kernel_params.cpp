#include "seakeep/acv_kernel/kernel_params.hpp"

#include <cmath>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::acv_kernel {

double KernelParams::alpha_prime() const { return core::kPi / (2.0 * alpha); }

void KernelParams::validate(const char* where) const {
  if (!deep()) {
    core::check::finite(depth, "depth", where);
    core::check::positive(depth, "depth", where);
  }
  core::check::finite(alpha, "alpha", where);
  core::check::positive(alpha, "alpha", where);
  core::check::finite(beta, "beta", where);
  core::check::positive(beta, "beta", where);
}

}  // namespace seakeep::acv_kernel
