#include "seakeep/acv_kernel/ks_kernel.hpp"
#include "seakeep/core/error.hpp"

namespace seakeep::acv_kernel {

KernelMethod parse_kernel_method(const std::string& name, const std::string& where) {
  if (name == "series") return KernelMethod::series;
  if (name == "direct") return KernelMethod::direct;
  if (name == "fft") return KernelMethod::fft;
  throw core::InputError(where, "method", "unknown method '" + name + "' (series, direct, fft)");
}

const char* to_string(KernelMethod m) {
  switch (m) {
    case KernelMethod::series: return "series";
    case KernelMethod::direct: return "direct";
    case KernelMethod::fft: return "fft";
  }
  return "?";
}

KernelValue ks_evaluate(KernelMethod m, const KernelParams& p, double rx, double ry, double t,
                        const KernelOptions& o) {
  switch (m) {
    case KernelMethod::series: return ks_series(p, rx, ry, t, o);
    case KernelMethod::direct: return ks_direct(p, rx, ry, t, o);
    case KernelMethod::fft: return ks_fft_points(p, t, {{rx, ry}}, o).front();
  }
  return {};
}

}  // namespace seakeep::acv_kernel
