// Complex exponential integral E1(z), e^z E1(z) and the wave term
// P(u) = e^u [E1(u) + i pi sgn Im u].
//
// Hand-written: no library packaged by Debian evaluates E1 for complex arguments (GSL, Boost.Math
// and Cephes only cover real ones), so every branch below is implemented here.
//
// Notation: z = x + i y, r = |z|, d = r + x = 2 r cos^2(arg z / 2) (d = 0 on the negative real
// axis, d = 2r on the positive one; it measures how close z is to the cut). S = e^z E1(z) is the
// scaled function and P = S + i pi sgn(y) e^z the wave term; P is analytic across the negative
// real axis and satisfies P' = P - 1/z (from E1'(z) = -e^{-z}/z, DLMF 6.2.1).
//
// Regions (boundaries chosen from error and timing scans against mpmath, about 1e5 points; the
// reference data of tests/unit/core/expint_test.cpp samples them on both sides), in order of
// precedence:
//   P only: |u - u_j| < 1 about the first 8 complex zeros of P, |u - u0| < 0.01 about its real
//           zero                         Taylor series about the zero (keeps relative accuracy).
//   |z - a| <= 0.4|a|, a = -2^{j/8} the nearest node, 0.125 <= |a| <= 41.5 (a cone of half-angle
//           ~23 degrees about the negative real axis, r < 41)
//                                        Taylor series of P about a (real coefficients).
//   r < 2                                Ramanujan's series.
//   2 <= r < 41, d >= d_k (r-bin k)      continued fraction of fixed depth n = a_k + b_k / d.
//   2 <= r < 41, otherwise               Ramanujan's series.
//   41 <= r < 2048                       continued fraction, depth 10 ... 4 by r.
//   r >= 2048                            asymptotic series.
// The continued fraction converges slowly near the cut, the series lose accuracy as d grows (their
// terms reach e^{r/2} while E1 is e^{-x}/r), and the Taylor disks need a node nearby. The fixed
// depths and degrees (continued fraction, Taylor, asymptotic) are chosen a priori from error
// bounds and scans; Ramanujan's series, whose terms cancel, also certifies its truncation at run
// time and throws NumericalError if it cannot.
#include "seakeep/core/expint.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"

namespace seakeep::core {

namespace {

// Minimal complex arithmetic on plain doubles: the hot loops must not go through libgcc's
// __muldc3/__divdc3 (Annex G NaN handling), which std::complex<double> uses without -ffast-math.
struct cplx {
  double re, im;
};
inline cplx operator+(cplx a, cplx b) { return {a.re + b.re, a.im + b.im}; }
inline cplx operator-(cplx a, cplx b) { return {a.re - b.re, a.im - b.im}; }
inline cplx operator*(cplx a, cplx b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
inline double norm1(cplx a) { return std::abs(a.re) + std::abs(a.im); }
inline std::complex<double> to_std(cplx a) { return {a.re, a.im}; }

// Binary exponent of v >= 0 (ilogb for normal v; -1023 for zero and subnormals).
inline int exponent_of(double v) {
  return static_cast<int>((std::bit_cast<std::uint64_t>(v) >> 52) & 0x7ff) - 1023;
}

// Scale by a factor that may overflow, keeping exact zeros (inf * 0 would give NaN).
inline cplx scale_keep_zero(double s, cplx a) {
  return {a.re == 0.0 ? 0.0 : s * a.re, a.im == 0.0 ? 0.0 : s * a.im};
}

// sum_{m=0}^{degree} c[m] h^m for real c and complex h (Horner split into interleaved chains so
// that the multiplications of consecutive terms overlap; about two cycles per term).
// Short polynomials: even and odd parts in h^2.
inline cplx real_poly_short(const double* c, int degree, cplx h) {
  const cplx w = h * h;
  int j = degree / 2;  // even chain holds c[0], c[2], ..., c[2j]
  cplx even{c[2 * j], 0.0};
  cplx odd{2 * j + 1 <= degree ? c[2 * j + 1] : 0.0, 0.0};
  for (--j; j >= 0; --j) {
    even = even * w + cplx{c[2 * j], 0.0};
    odd = odd * w + cplx{c[2 * j + 1], 0.0};
  }
  return even + h * odd;
}

// Long ones: four chains in h^4. The degree is rounded up to 4k + 3, so c[] must hold (correct)
// coefficients up to there; extra terms only add accuracy.
inline cplx real_poly(const double* c, int degree, cplx h) {
  if (degree < 12) return real_poly_short(c, degree, h);
  const cplx h2 = h * h, w = h2 * h2;
  int j = degree / 4;
  cplx a{c[4 * j], 0.0}, b{c[4 * j + 1], 0.0}, e{c[4 * j + 2], 0.0}, f{c[4 * j + 3], 0.0};
  for (--j; j >= 0; --j) {
    a = a * w + cplx{c[4 * j], 0.0};
    b = b * w + cplx{c[4 * j + 1], 0.0};
    e = e * w + cplx{c[4 * j + 2], 0.0};
    f = f * w + cplx{c[4 * j + 3], 0.0};
  }
  return (a + h * b) + h2 * (e + h * f);
}

// ------------------------------------------------------------------------------------------------
// Tables, built once on first use (thread-safe function-local static).

constexpr int kRamanujanMax = 160;  // coefficients kept (tail sums need more than are evaluated)
constexpr int kRamanujanTermsMax = 96;
constexpr int kRamanujanBinLo = -64;  // bins: ilogb(r^2) in [-64, 8]  (r < sqrt(512) = 22.6)
constexpr int kRamanujanBinHi = 8;

constexpr std::array<int, 24> kDepths = {3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 14, 16,
                                         18, 20, 24, 28, 32, 36, 40, 48, 56, 64, 72, 80};
constexpr int kDepthMax = 80;

// Taylor nodes a_j = -2^{j/8}, j = -24 ... 43 (|a| from 0.125 to 41.5), eight per octave.
constexpr int kTaylorPerOctave = 8;
constexpr int kTaylorNodeMin = -24;
constexpr int kTaylorNodeMax = 43;
constexpr int kTaylorDegreeMax = 44;
constexpr double kTaylorRhoMax = 0.4;  // used for |z - a| <= 0.4 |a|
constexpr int kTaylorRhoBins = 64;     // M(rho) tabulated on rho^2 in [0, 0.16]
constexpr int kMantissaBuckets = 32;   // nearest node from the top mantissa bits

constexpr int kZeroDegree = 12;         // real zero, |u - u0| < 0.01
constexpr int kComplexZeroDegree = 22;  // complex zeros, |u - u_j| < 1

// Zeros of P in the upper half plane (E1(u) = -i pi), computed with mpmath to 40 digits and split
// into double hi + lo parts; the lower half plane has their conjugates. P(u) = 0 where
// pi |u| e^{Re u} ~ 1, so Re u ~ -ln(pi |Im u|) and Im u ~ 2 pi k.
struct zero_location {
  double re_hi, re_lo, im_hi, im_lo;
};
constexpr std::array<zero_location, 8> kComplexZeros = {{
    {-3.0072645995978013, 1.2412470102198562e-16, 5.966717086188476, 2.005793395628345e-16},
    {-3.687813039888168, -1.8812141418415906e-17, 12.353797542036729, -2.7851156382456503e-16},
    {-4.08871883924332, 1.4790620974540558e-16, 18.68635650625257, -1.404182723065215e-16},
    {-4.374131725107937, 3.111292031090771e-16, 24.99887561746113, 9.11436961069804e-16},
    {-4.595952661102481, 1.470693818207278e-16, 31.30171322897218, 7.6544240498426265e-16},
    {-4.777424240054936, 1.2003250182042285e-16, 37.599084757870216, -2.685632311687498e-15},
    {-4.930990855456616, 3.376798792643619e-16, 43.893045460929386, 2.282343677711799e-15},
    {-5.064100769807604, 2.1052367748817965e-17, 50.1847239403704, -1.7868931721337634e-15},
}};
constexpr int kComplexZeroCount = static_cast<int>(kComplexZeros.size());

struct gl_rule {
  std::vector<double> node, weight;
};

struct tables {
  // Ramanujan's series: coefficient[n] = h_n / (n! 2^{n-1}), h_n = sum_{k < n/2} 1/(2k+1).
  std::array<double, kRamanujanMax + 1> ramanujan{};
  struct series_bin {
    int terms;
    double tail_bound;  // sum_{n > terms} coefficient[n] r_hi^n
  };
  std::array<series_bin, kRamanujanBinHi - kRamanujanBinLo + 1> ramanujan_bin{};
  // Gauss-Laguerre rules = continued-fraction approximants, one per entry of kDepths.
  std::array<gl_rule, kDepths.size()> rule;
  std::array<int, kDepthMax + 1> rule_for_depth{};  // smallest tabulated depth >= n
  // Taylor coefficients of P about the nodes a_j (and the nodes themselves).
  static constexpr int kNodes = kTaylorNodeMax - kTaylorNodeMin + 1;
  std::array<std::array<double, kTaylorDegreeMax + 4>, kNodes> taylor{};
  std::array<double, kNodes> taylor_node{};
  std::array<int, kMantissaBuckets> nearest_node{};  // offset in eighths of an octave, 0 ... 8
  std::array<int, kTaylorRhoBins> taylor_degree{};
  // Taylor coefficients of P about its real zero and about its first complex zeros.
  std::array<double, kZeroDegree + 4> zero{};
  std::array<std::array<cplx, kComplexZeroDegree + 1>, kComplexZeroCount> complex_zero{};
  // Asymptotic series coefficients (-1)^n n!.
  std::array<double, 12> asymptotic{};

  tables();
};

// q_n = n! L_n(t) and q_{n-1} from the Laguerre recurrence (A&S 22.7.12) multiplied through by
// n!, q_{k+1} = (2k+1-t) q_k - k^2 q_{k-1}: no divisions, same zeros.
template <class T>
std::pair<T, T> scaled_laguerre(int n, T t) {
  T previous = 0, current = 1;
  for (int k = 0; k < n; ++k) {
    const T next = (2 * k + 1 - t) * current - static_cast<T>(k) * k * previous;
    previous = current;
    current = next;
  }
  return {current, previous};
}

// n-point Gauss-Laguerre rule (A&S 25.4.45): the nodes are the zeros of L_n, bracketed on a grid
// in sqrt(t), where they are nearly equispaced (at least 0.15 apart for n <= 96, grid step 0.04),
// and polished by safeguarded Newton steps in long double, L_n'/L_n = n (1 - L_{n-1}/L_n) / t.
// Weights w = t / ((n+1) L_{n+1}(t))^2.
gl_rule make_gauss_laguerre(int n) {
  gl_rule rule;
  const double s_max = std::sqrt(4.0 * n + 6.0);  // all zeros lie below 4n + 2
  const double ds = 0.04;
  double s_prev = 0.0, f_prev = 1.0;
  for (int i = 1; i * ds <= s_max && static_cast<int>(rule.node.size()) < n; ++i) {
    const double s = i * ds;
    const double f = scaled_laguerre(n, s * s).first;
    if ((f > 0) != (f_prev > 0)) {
      long double lo = s_prev * s_prev, hi = s * s, t = 0.5L * (lo + hi);
      bool converged = false;
      for (int it = 0; it < 100 && !converged; ++it) {
        const auto [q, q1] = scaled_laguerre<long double>(n, t);  // q1 = (n-1)! L_{n-1}
        if ((q > 0) == (f_prev > 0)) lo = t; else hi = t;
        const long double step = q * t / (n * (q - n * q1));
        // Quadratic convergence makes t - step final; rounding noise of the recurrence can keep
        // the step near 1e-17 t, but by then the sign changes have closed the bracket.
        converged = std::abs(step) <= 1e-17L * t || hi - lo <= 1e-18L * hi;
        t = (converged || (t - step > lo && t - step < hi)) ? t - step : 0.5L * (lo + hi);
      }
      if (!converged)
        throw NumericalError("expint: Newton iteration for a Laguerre zero did not converge");
      long double l1 = scaled_laguerre<long double>(n + 1, t).first;  // (n+1)! L_{n+1}
      for (int k = 2; k <= n; ++k) l1 /= k;                            // -> (n+1) L_{n+1}
      rule.node.push_back(static_cast<double>(t));
      rule.weight.push_back(static_cast<double>(t / (l1 * l1)));
    }
    s_prev = s;
    f_prev = f;
  }
  if (static_cast<int>(rule.node.size()) != n)
    throw NumericalError("expint: Gauss-Laguerre rule of order " + std::to_string(n) +
                         " found only " + std::to_string(rule.node.size()) + " nodes");
  return rule;
}

constexpr long double kEulerGammaLong = 0.577215664901532860606512090082402431L;

// P(-x) = -e^{-x} Ei(x) for x > 0, Ei from its power series (DLMF 6.6.1; all terms positive).
long double wave_term_on_axis(long double x) {
  long double term = 1.0L, sum = 0.0L;
  for (int n = 1; n < 400; ++n) {
    term *= x / n;
    sum += term / n;
    if (term < 1e-22L * sum) return -std::exp(-x) * (kEulerGammaLong + std::log(x) + sum);
  }
  throw NumericalError("expint: Ei series did not converge while building tables");
}

tables::tables() {
  // Ramanujan's coefficients and, per bin of r^2, the number of terms that makes the tail smaller
  // than 2e-17 * m(r) with m(r) = 0.1 max(1, e^{r/2-3}/r), a lower bound of e^{x/2}|E1(z)| over
  // the points the series serves (checked at run time against the actual |E1|).
  long double q = 2.0L, h = 0.0L;
  for (int n = 1; n <= kRamanujanMax; ++n) {
    q /= 2.0L * n;
    if (n % 2 == 1) h += 1.0L / n;
    ramanujan[n] = static_cast<double>(q * h);
  }
  for (int bin = kRamanujanBinLo; bin <= kRamanujanBinHi; ++bin) {
    const double r_hi = std::sqrt(std::ldexp(1.0, bin + 1));
    const double m = 0.1 * std::max(1.0, std::exp(0.5 * r_hi - 3.0) / r_hi);
    std::array<double, kRamanujanMax + 2> tail{};  // tail[N] = sum_{n > N} coefficient[n] r_hi^n
    double power = 1.0;
    std::array<double, kRamanujanMax + 1> term{};
    for (int n = 1; n <= kRamanujanMax; ++n) term[n] = ramanujan[n] * (power *= r_hi);
    for (int n = kRamanujanMax; n >= 1; --n) tail[n - 1] = tail[n] + term[n];
    int terms = 1;
    while (terms < kRamanujanTermsMax && tail[terms] > 2e-17 * m) ++terms;
    ramanujan_bin[bin - kRamanujanBinLo] = {terms, tail[terms]};
  }

  for (std::size_t i = 0; i < kDepths.size(); ++i) rule[i] = make_gauss_laguerre(kDepths[i]);
  for (int n = 0, i = 0; n <= kDepthMax; ++n) {
    while (kDepths[i] < n) ++i;
    rule_for_depth[n] = i;
  }

  // P about a: c_0 = P(a), c_{m+1} = (c_m - (-1)^m a^{-(m+1)}) / (m+1) from P' = P - 1/u. With
  // a = -v < 0 the inhomogeneous term is -v^{-(m+1)}. Rounding errors of this forward recurrence
  // do not grow in the sum (checked against coefficients computed with mpmath).
  for (int j = kTaylorNodeMin; j <= kTaylorNodeMax; ++j) {
    const long double v = std::exp2(static_cast<long double>(j) / kTaylorPerOctave);
    taylor_node[j - kTaylorNodeMin] = -static_cast<double>(v);
    const long double vd = static_cast<double>(v);  // the node actually used
    auto& c = taylor[j - kTaylorNodeMin];
    long double cm = wave_term_on_axis(vd), inv_power = 1.0L / vd;  // v^{-(m+1)}
    for (std::size_t m = 0; m < c.size(); ++m) {
      c[m] = static_cast<double>(cm);
      cm = (cm + inv_power) / static_cast<long double>(m + 1);
      inv_power /= vd;
    }
  }
  for (int b = 0; b < kMantissaBuckets; ++b) {  // mantissa in [1 + b/32, 1 + (b+1)/32)
    const double m = 1.0 + (b + 0.5) / kMantissaBuckets;
    nearest_node[b] = static_cast<int>(std::lround(kTaylorPerOctave * std::log2(m)));
  }
  // Degree for rho = |z - a|/|a|: |c_m| |a|^m <= 5 max(|P(a)|, 1/|a|) on all nodes, so the
  // relative tail is about rho^{M+1} / (1 - rho); asking 1e-18 for it leaves the measured
  // truncation error below 4e-16 even next to the real zero of P.
  for (int i = 0; i < kTaylorRhoBins; ++i) {
    const double rho = kTaylorRhoMax * std::sqrt((i + 1.0) / kTaylorRhoBins);
    int degree = 4;
    while (degree < kTaylorDegreeMax && std::pow(rho, degree + 1) > 1e-18 * (1.0 - rho)) ++degree;
    taylor_degree[i] = degree;
  }

  // P about its zero u0 = -x0, Ei(x0) = 0: c_0 = 0, same recurrence with a = u0.
  {
    const long double a = -0.372507410781366634461991866580119133535689497771654051555657435242L;
    long double cm = 0.0L, inv_power = 1.0L / a, sign = 1.0L;  // sign = (-1)^m
    for (std::size_t m = 0; m < zero.size(); ++m) {
      zero[m] = static_cast<double>(cm);
      cm = (cm - sign * inv_power) / (m + 1);
      inv_power /= a;
      sign = -sign;
    }
  }

  for (int j = 0; j < kComplexZeroCount; ++j) {
    const auto& z0 = kComplexZeros[j];
    const std::complex<long double> a(static_cast<long double>(z0.re_hi) + z0.re_lo,
                                      static_cast<long double>(z0.im_hi) + z0.im_lo);
    std::complex<long double> cm = 0.0L, inv_power = 1.0L / a;
    long double sign = 1.0L;
    for (int m = 0; m <= kComplexZeroDegree; ++m) {
      complex_zero[j][m] = {static_cast<double>(cm.real()), static_cast<double>(cm.imag())};
      cm = (cm - sign * inv_power) / static_cast<long double>(m + 1);
      inv_power /= a;
      sign = -sign;
    }
  }

  double factorial = 1.0;
  for (std::size_t n = 0; n < asymptotic.size(); ++n) {
    if (n > 0) factorial *= static_cast<double>(n);
    asymptotic[n] = n % 2 == 0 ? factorial : -factorial;
  }
}

const tables& table() {
  static const tables instance;
  return instance;
}

// ------------------------------------------------------------------------------------------------
// What the caller wants; every branch delivers one of S = e^z E1, P or E1 and converts.

enum class want { e1, scaled, wave };

inline double sgn_im(double y) { return std::signbit(y) ? -1.0 : 1.0; }

// e^{i y}. Kept out of line so that the compiler always fuses the two calls into one sincos
// (inlined copies of it were not always combined).
[[gnu::noinline]] cplx cis(double y) { return {std::cos(y), std::sin(y)}; }

// i pi sgn(y) e^z from e^x, overflow-safe (no inf * 0 for y = 0 and large x).
inline cplx i_pi_sgn_exp(double exp_x, double y) {
  const cplx e = cis(y);
  return scale_keep_zero(sgn_im(y) * kPi * exp_x, {-e.im, e.re});
}

// e^{-z} v, with e^{-x} split in halves so that it overflows only if the result does.
inline cplx times_exp_minus_z(cplx v, double x, double y) {
  const double half = std::exp(-0.5 * x);
  const cplx e = cis(y);
  return scale_keep_zero(half, scale_keep_zero(half, cplx{e.re, -e.im} * v));
}

// From S = e^z E1(z) (continued fraction, asymptotic series).
template <want W>
cplx from_scaled(cplx s, double x, double y) {
  if constexpr (W == want::scaled) {
    return s;
  } else if constexpr (W == want::e1) {  // E1 = e^{-z} S
    return times_exp_minus_z(s, x, y);
  } else {  // P = S + i pi sgn(y) e^z; skip the rotation when it is below rounding
    const double exp_x = std::exp(x);
    if (kPi * exp_x <= 1e-18 * norm1(s)) return s;
    return s + i_pi_sgn_exp(exp_x, y);
  }
}

// From P (Taylor branches, and the continued fraction on the negative real axis).
template <want W>
cplx from_wave(cplx p, double x, double y) {
  if constexpr (W == want::wave) {
    return p;
  } else if constexpr (W == want::scaled) {  // S = P - i pi sgn(y) e^z
    return p - i_pi_sgn_exp(std::exp(x), y);
  } else {  // E1 = e^{-z} P - i pi sgn(y)
    return times_exp_minus_z(p, x, y) - cplx{0.0, sgn_im(y) * kPi};
  }
}

// ------------------------------------------------------------------------------------------------
// Branch 1: power series. A&S 5.1.11 / DLMF 6.6.2, E1 = -gamma - ln z + Ein(z) with
// Ein(z) = -sum (-z)^n/(n n!), summed in Ramanujan's rearrangement (his series for Ei, Andrews &
// Berndt, Ramanujan's Lost Notebook, p. 130, entry 24.16, with x = -z):
//   Ein(z) = e^{-z/2} sum_{n>=1} h_n z^n / (n! 2^{n-1}),
//   h_n = sum_{k=0}^{floor((n-1)/2)} 1/(2k+1).
// Its terms peak at e^{r/2} instead of e^r, so it needs about half as many terms, and rounding
// grows like e^{d/2} r instead of e^d away from the cut.
// For P the logarithm is taken as ln(-z): E1 + i pi sgn(y) = -gamma - ln(-z) + ..., so the +-i pi
// terms cancel analytically (P is then manifestly analytic across the negative real axis).
template <want W>
cplx ramanujan_branch(double x, double y, double r2) {
  const tables& t = table();
  const int bin = std::clamp(exponent_of(r2), kRamanujanBinLo, kRamanujanBinHi);
  const auto& b = t.ramanujan_bin[bin - kRamanujanBinLo];

  const double log_r = r2 > 1e-300 ? 0.5 * std::log(r2) : std::log(std::hypot(x, y));
  const double eh = std::exp(0.5 * x);
  const cplx half_turn = cis(0.5 * y);
  const double ch = half_turn.re, sh = half_turn.im;
  const double inv_eh = 1.0 / eh;
  const cplx z{x, y};
  const cplx emh{inv_eh * ch, -inv_eh * sh};  // e^{-z/2}

  auto sum = [&](int terms) { return emh * (z * real_poly_short(&t.ramanujan[1], terms - 1, z)); };
  const double arg = W == want::wave ? std::atan2(-y, -x) : std::atan2(y, x);  // arg z or arg(-z)
  const cplx base{-kEulerGamma - log_r, -arg};
  cplx f = base + sum(b.terms);

  // Certify the truncation: |tail| e^{-x/2} <= 2e-16 |E1| (E1 = F - i pi sgn y for P).
  const cplx e1 = W == want::wave ? cplx{f.re, f.im - sgn_im(y) * kPi} : f;
  const double size = std::max(std::abs(e1.re), std::abs(e1.im));
  if (b.tail_bound * inv_eh > 2e-16 * size) {
    double bound = 0.0;  // retry with all terms, bound from r itself
    for (int n = kRamanujanMax; n > kRamanujanTermsMax; --n)
      bound += t.ramanujan[n] * std::exp(n * log_r);
    if (bound * inv_eh > 2e-16 * size)
      throw NumericalError("expint: Ramanujan series not converged at z = (" + std::to_string(x) +
                           ", " + std::to_string(y) + ")");
    f = base + sum(kRamanujanTermsMax);
  }
  if constexpr (W == want::e1) return f;
  const cplx ez{eh * eh * (ch * ch - sh * sh), eh * eh * 2.0 * ch * sh};  // e^z = (e^{z/2})^2
  return ez * f;
}

// Near the real zero u0 of P the series for F = e^{-u} P cancels to nothing; there P is summed as
// its own Taylor series about u0 (c_0 = 0), which keeps full relative accuracy.
constexpr double kZeroHi = -0.3725074107813666;
constexpr double kZeroLo = -1.3140183414386028e-17;  // u0 = kZeroHi + kZeroLo
constexpr double kZeroRadius = 0.01;

inline bool near_real_zero(double x, double y) {
  const double dx = x - kZeroHi;  // exact (Sterbenz) when it matters
  return dx * dx + y * y < kZeroRadius * kZeroRadius;
}

cplx wave_near_zero(double x, double y) {
  const cplx h{(x - kZeroHi) - kZeroLo, y};
  return real_poly(table().zero.data(), kZeroDegree, h);
}

// The same for the complex zeros u_j (|Im u_j| < 51): P = e^u [E1 + i pi sgn] is a difference of
// two terms of size pi |e^u| there, so the other branches (accurate relative to |E1| ~ pi) lose
// about 1/|u - u_j| in relative terms. Returns false if u is not within 1 of one of them; the
// disks are also the cheapest branch where they apply (radius of convergence |u_j| >= 6.7).
constexpr double kComplexZeroRadius = 1.0;

bool wave_near_complex_zero(double x, double y, cplx& p) {
  if (!(x > -6.1 && x < -2.0)) return false;
  const double ay = std::abs(y);
  const int j = static_cast<int>((ay - kComplexZeros[0].im_hi) / 6.3 + 0.5);
  if (j < 0 || j >= kComplexZeroCount) return false;
  const zero_location& z0 = kComplexZeros[j];
  const cplx h{(x - z0.re_hi) - z0.re_lo, (ay - z0.im_hi) - z0.im_lo};
  if (h.re * h.re + h.im * h.im >= kComplexZeroRadius * kComplexZeroRadius) return false;
  const auto& c = table().complex_zero[j];  // Horner, even and odd parts in h^2
  static_assert(kComplexZeroDegree % 2 == 0);
  const cplx w = h * h;
  cplx even = c[kComplexZeroDegree], odd = c[kComplexZeroDegree - 1];
  for (int m = kComplexZeroDegree - 2; m >= 2; m -= 2) {
    even = even * w + c[m];
    odd = odd * w + c[m - 1];
  }
  const cplx sum = (even * w + c[0]) + h * odd;
  p = std::signbit(y) ? cplx{sum.re, -sum.im} : sum;  // P(conj u) = conj P(u)
  return true;
}

// ------------------------------------------------------------------------------------------------
// Branch 2: Taylor series of P about a point a = -2^{j/8} of the negative real axis,
// P(a+h) = sum c_m h^m with the coefficients of P' = P - 1/u (tables above; P(a) = -e^a Ei(-a),
// DLMF 6.6.1). P is analytic there, so the disk may straddle the cut; the radius of convergence is
// |a| and the series is used for |h| <= 0.4 |a|, with the degree from rho = |h|/|a|. No
// transcendental function is needed for P itself.
template <want W>
bool taylor_branch(double x, double y, cplx& out) {
  const tables& t = table();
  const double v = -x;  // 0.11 < v < 41.5 here
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
  const int octave = static_cast<int>(bits >> 52) - 1023;
  const int bucket = static_cast<int>((bits >> (52 - 5)) & (kMantissaBuckets - 1));
  const int node = kTaylorPerOctave * octave + t.nearest_node[bucket] - kTaylorNodeMin;
  if (node < 0 || node > kTaylorNodeMax - kTaylorNodeMin) return false;
  const double a = t.taylor_node[node];
  const cplx h{x - a, y};  // x - a exact (Sterbenz)
  const double rho2 = (h.re * h.re + h.im * h.im) / (a * a);
  if (!(rho2 <= kTaylorRhoMax * kTaylorRhoMax)) return false;
  constexpr double kBinsPerRho2 = kTaylorRhoBins / (kTaylorRhoMax * kTaylorRhoMax);
  const int bin = std::min(kTaylorRhoBins - 1, static_cast<int>(rho2 * kBinsPerRho2));
  out = from_wave<W>(real_poly(t.taylor[node].data(), t.taylor_degree[bin], h), x, y);
  return true;
}

// ------------------------------------------------------------------------------------------------
// Branch 3: continued fraction (A&S 5.1.22 / DLMF 6.9.1 in the even form of Numerical Recipes
// 3rd ed. sec. 6.3)  S = e^z E1(z) = 1/(z+1- 1/(z+3- 4/(z+5- ...))),
// evaluated at a fixed depth n chosen by region instead of adaptively (Lentz, NR sec. 5.2). Its
// n-th approximant is the n-point Gauss-Laguerre rule applied to S = int_0^inf e^{-t}/(z+t) dt
// (the J-fraction of the Laguerre weight), so it is summed as the partial fractions
// sum_k w_k/(z + t_k): independent real divisions instead of a chain of complex ones.
cplx gauss_laguerre(int depth, double x, double y) {
  const gl_rule& g = table().rule[table().rule_for_depth[depth]];
  const std::size_t n = g.node.size();
  const double y2 = y * y;
  double re = 0.0, im = 0.0;
  std::size_t k = 0;
  for (; k + 1 < n; k += 2) {  // two nodes per division: 1/A = B/(AB), 1/B = A/(AB)
    const double a1 = x + g.node[k], a2 = x + g.node[k + 1];
    const double d1 = a1 * a1 + y2, d2 = a2 * a2 + y2;
    const double inv = 1.0 / (d1 * d2);
    const double q1 = g.weight[k] * d2 * inv, q2 = g.weight[k + 1] * d1 * inv;
    re += a1 * q1 + a2 * q2;
    im += q1 + q2;
  }
  if (k < n) {
    const double a = x + g.node[k];
    const double q = g.weight[k] / (a * a + y2);
    re += a * q;
    im += q;
  }
  return {re, -y * im};
}

// Depth for 41 <= r < 2048: n!^2 / r^{2n} type error (checked against mpmath, +1 level margin).
int large_r_depth(double r) {
  if (r < 45.0) return 10;
  if (r < 51.0) return 9;
  if (r < 64.0) return 8;
  if (r < 94.0) return 7;
  if (r < 180.0) return 6;
  if (r < 400.0) return 5;
  return 4;
}

// ------------------------------------------------------------------------------------------------
// Branch 4: asymptotic series (A&S 5.1.51, DLMF 6.12.1)  S ~ sum_{n<N} (-1)^n n! / z^{n+1}.
// Used for r >= 2048, where N <= 6 terms give 1e-17; the reciprocal is scaled so that huge |z|
// does not overflow.
cplx asymptotic(double x, double y, double r) {
  const double s = 1.0 / std::max(std::abs(x), std::abs(y));
  const double xs = x * s, ys = y * s, q = s / (xs * xs + ys * ys);
  const cplx w{xs * q, -ys * q};  // 1/z
  const int terms = r < 4096.0 ? 6 : r < 1.5e5 ? 5 : r < 1e8 ? 4 : r < 1e17 ? 3 : 2;
  return w * real_poly(table().asymptotic.data(), terms - 1, w);
}

// ------------------------------------------------------------------------------------------------
// Mid-range continued-fraction region, per bin k of r (bin edges 2^{1 + k/4}, k = ilogb(r^4) - 4):
// the continued fraction is used for d >= d_min, with depth ceil(a + b/d) rounded up to a tabulated
// one; below d_min (and outside the Taylor disks) Ramanujan's series. Fitted on a 43000-point
// mpmath scan: the continued fraction reaches 1e-15 wherever it is used, the series is kept where
// its rounding error stays below ~1e-14, and the split minimises the cost of P (1.35 ns per
// level against 1.2 ns per term plus the logarithm).
struct cf_bin {
  double d_min;
  double a, b;
};
constexpr std::array<cf_bin, 18> kCfBins = {{
    {3.98, 56, 0},    // [2.00, 2.38)
    {4.22, 48, 0},    // [2.38, 2.83)
    {4.47, 48, 0},    // [2.83, 3.36)
    {4.73, 40, 0},    // [3.36, 4.00)
    {4.73, 13, 145},  // [4.00, 4.76)
    {4.47, 13, 140},  // [4.76, 5.66)
    {4.73, 12, 135},  // [5.66, 6.73)
    {5.31, 11, 140},  // [6.73, 8.00)
    {4.47, 12, 120},  // [8.00, 9.51)
    {3.55, 13, 105},  // [9.51, 11.3)
    {3.98, 9, 120},   // [11.3, 13.5)
    {1.68, 10, 100},  // [13.5, 16.0)
    {1.33, 11, 80},   // [16.0, 19.0)
    {0.0, 10, 65},    // [19.0, 22.6)
    {0.0, 9, 50},     // [22.6, 26.9)
    {0.0, 9, 35},     // [26.9, 32.0)
    {0.0, 9, 15},     // [32.0, 38.1)
    {0.0, 9, 0},      // [38.1, 41.0)
}};

template <want W>
std::complex<double> evaluate(std::complex<double> zc) {
  const double x = zc.real(), y = zc.imag();
  if (!std::isfinite(x) || !std::isfinite(y)) return {std::nan(""), std::nan("")};
  if (x == 0.0 && y == 0.0) throw std::domain_error("expint: E1(z) is singular at z = 0");
  const double r2 = x * x + y * y;
  if constexpr (W == want::wave) {
    cplx p;
    if (wave_near_complex_zero(x, y, p)) return to_std(p);
  }

  if (W == want::wave && r2 < 4.0 && near_real_zero(x, y)) return to_std(wave_near_zero(x, y));
  if (x < -0.11 && r2 < 41.0 * 41.0) {  // Taylor disk about the negative axis?
    cplx p;
    if (taylor_branch<W>(x, y, p)) return to_std(p);
  }
  if (r2 < 4.0) return to_std(ramanujan_branch<W>(x, y, r2));
  const double r = std::sqrt(r2);
  if (r >= 41.0) {
    const cplx s = r >= 2048.0 ? asymptotic(x, y, r) : gauss_laguerre(large_r_depth(r), x, y);
    // On the negative real axis the (real) approximant is the principal value, i.e. P; elsewhere
    // S and P differ by pi e^x <= pi e^{-41} |z| |S| there, or the approximant is S.
    if (y == 0.0 && x < 0.0) return to_std(from_wave<W>(s, x, y));
    return to_std(from_scaled<W>(s, x, y));
  }

  const double d = x < 0.0 ? y * y / (r - x) : r + x;
  const cf_bin& bin = kCfBins[exponent_of(r2 * r2) - 4];
  if (d >= bin.d_min) {
    const int depth = static_cast<int>(std::ceil(bin.a + bin.b / d));
    if (depth > kDepthMax) throw NumericalError("expint: continued-fraction depth table exceeded");
    return to_std(from_scaled<W>(gauss_laguerre(depth, x, y), x, y));
  }
  return to_std(ramanujan_branch<W>(x, y, r2));
}

}  // namespace

std::complex<double> expint_e1(std::complex<double> z) { return evaluate<want::e1>(z); }
std::complex<double> expint_e1_scaled(std::complex<double> z) { return evaluate<want::scaled>(z); }
std::complex<double> wave_term_p(std::complex<double> u) { return evaluate<want::wave>(u); }

}  // namespace seakeep::core
