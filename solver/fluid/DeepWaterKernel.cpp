// Fast evaluation of the wave part F(X, Y) of the infinite-depth free-surface Green function.
//
// Notation (see DeepWaterKernel.hpp): X = K R >= 0, Y = K v <= 0, a = -Y, r = sqrt(X^2 + Y^2),
//   F(X, Y) = 2 I(X, Y) + 2 pi i e^Y J0(X),   I(X, Y) = PV int_0^inf e^{t Y} J0(t X) / (t - 1) dt.
// Exact relations used everywhere:
//   dI/dY = I + 1/r  (differentiate under the integral; int_0^inf e^{tY} J0(tX) dt = 1/r), hence
//   F_Y = F + 2/r;  Im F = 2 pi e^Y J0(X);  Im F_X = -2 pi e^Y J1(X).
// Integrating the first relation from Y = 0 (the identity of Newman 1985, J. Eng. Math. 19:57, and
// Telste & Noblesse 1986, J. Ship Res. 30:69) gives the representation used to BUILD the tables:
//   I(X, Y) = e^Y I0(X) - L(X, Y),   L = int_Y^0 e^{Y-t} (X^2 + t^2)^{-1/2} dt,
//   I0(X) = PV int_0^inf J0(t X)/(t - 1) dt = -(pi/2) [H0(X) + Y0(X)]   (H0 Struve).
// (Checked here against the direct principal-value integral to 1e-28 with mpmath.)
//
// Fast evaluation, by region of m = max(X, a):
//  * m < 2^-9: small-r expansion (derived here from the representation above, expanding e^{-t},
//    the Bessel and Struve series to second order; the odd powers of X cancel):
//      I = e^Y [ -(ln((r - Y)/2) + gamma)(1 - X^2/4) - X^2/4 - r + Y r/4 ] + O(r^3 ln r),
//    checked against the integral: error 8e-11 at r = 1.4e-3 (relative 1e-11).
//  * 2^-9 <= m < 32: Chebyshev tables of Re F and Re F_X. The quarter plane is cut into dyadic
//    rings 2^k <= m < 2^(k+1), k = -9..4, each made of 12 squares of side 2^(k-1); each square
//    is at least one side away from the origin, the only singular point, so the tensor
//    Chebyshev interpolants (kDegree x kDegree terms) converge geometrically at the same rate in
//    every ring (the singularities of I in the complex X plane lie at X = +-i a, and in the complex
//    Y plane at Y = +-i X). Squares with X >= 8 tabulate Re F + 2 pi e^Y Y0(X), which does not
//    oscillate. The interpolants are built once, at first use (~0.1 s), from the representation
//    above evaluated by Gauss-Legendre quadrature (L after the substitution t = -X sinh u).
//    Memory: 14 rings x 12 squares x 2 x 10 x 10 doubles = 269 KB.
//  * m >= 32: far-field expansion (as in Newman 1985; re-derived here by repeated integration by
//    parts of L, the Legendre series from d^n/dt^n (X^2 + t^2)^{-1/2}):
//      I ~ -pi e^Y Y0(X) - sum_{n>=0} n! P_n(a/r) / r^{n+1},
//    summed until the bound n!/r^{n+1} drops below 1e-10/r^2 (at most ~22 terms at r = 32). The
//    e^Y Y0 term is dropped for X < 8 (then a >= 32 and it is below e^-32 of F).
// J0, J1 (and Y0, Y1 on [8, 32)) come from Chebyshev tables on [0, 32) built from std::cyl_bessel_j
// and std::cyl_neumann, and from Hankel's asymptotic expansion above (Abramowitz & Stegun 9.2.5,
// 9.2.9-9.2.10).
//
// Measured accuracy (tests/unit/test_green_function.cpp, 5111 points X in {0} u [1e-5, 100],
// Y in {0} u [-100, -1e-5], against the independent long-double evaluation of
// tests/support/GreenReference.cpp), max relative error of F / of |(F_X, F_Y)|:
//   small-r series 6.4e-11 / 2.1e-9;  Chebyshev squares 7.1e-8 (absolute 4e-10, where |F| is
//   small: X = 5.52, a zero of J0) / 8.4e-9;  far field 9.5e-12 / 1.8e-9.
// Cost (bench/bench_green.cpp, AMD EPYC, GCC 12 -O3, AVX-512 clone): 57-94 ns per call of
// wave_green (value + gradient) depending on the region.
#include "solver/fluid/DeepWaterKernel.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/Error.hpp"

namespace flexwave {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// ------------------------------------------------------------------------------------------------
// Table layout.
constexpr int kDegree = 10;   // Chebyshev terms per direction in each square
constexpr int kRingLow = -9;  // first ring: 2^-9 <= m < 2^-8
constexpr int kRingHigh = 4;  // last ring: 16 <= m < 32
constexpr int kRings = kRingHigh - kRingLow + 1;
constexpr int kSquaresPerRing = 12;
constexpr double kFarField = 32.0;          // m >= kFarField: far-field expansion
constexpr double kSeriesLimit = 1.0 / 512;  // m < 2^-9: small-r expansion
constexpr double kFarWaveMinX = 8.0;        // far field: e^Y Y0(X) term kept for X >= 8

constexpr int kBesselDegree = 16;     // Chebyshev terms per interval of width 2
constexpr int kBesselIntervals = 16;  // [0, 32)
constexpr int kNeumannFirst = 4;      // Y0, Y1 tabulated on intervals 4..15, i.e. [8, 32)

// Square (ix, iy) of a ring, side h = 2^(k-1), covering [ix h, (ix+1) h] x [iy h, (iy+1) h] in
// (X, a); the four squares with ix, iy < 2 belong to the inner rings.
constexpr std::array<int, 16> kSquareSlot = {-1, -1, 0, 1, -1, -1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};

// ------------------------------------------------------------------------------------------------
// Quadrature and special functions used only to build the tables.

struct GaussLegendre {
  std::vector<double> x, w;  // nodes and weights on [-1, 1]
};

// Newton iteration on the three-term recurrence of P_n (Golub & Welsch 1969 give the same nodes).
GaussLegendre gauss_legendre(int n) {
  GaussLegendre g{std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0, p1 = z;
      for (int j = 2; j <= n; ++j) {
        const double p2 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p0) / j;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    g.x[i] = z;
    g.w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
  return g;
}

template <class Function>
double gauss_integral(const GaussLegendre& g, double lo, double hi, Function&& f) {
  const double half = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
  double s = 0.0;
  for (std::size_t i = 0; i < g.x.size(); ++i) s += g.w[i] * f(mid + half * g.x[i]);
  return half * s;
}

// I0(X) = -(pi/2)(H0 + Y0) and dI0/dX = -1 + (pi/2)(H1 + Y1) (from H0' = 2/pi - H1, Y0' = -Y1,
// DLMF 11.4.29 and 10.6.2). Struve functions: power series (DLMF 11.2.1) for X < 6; for X >= 6
// H_nu - Y_nu = 2 (X/2)^nu / (sqrt(pi) Gamma(nu + 1/2)) int_0^inf e^{-X t} (1 + t^2)^{nu - 1/2} dt
// (DLMF 11.5.2) by composite Gauss-Legendre.
struct SurfaceKernel {
  double i0, di0;
};

SurfaceKernel surface_kernel(double x, const GaussLegendre& g) {
  const double y0 = std::cyl_neumann(0.0, x), y1 = std::cyl_neumann(1.0, x);
  double h0 = 0.0, h1 = 0.0;
  if (x < 6.0) {
    const double q = 0.25 * x * x;
    double t0 = 2.0 * x / kPi, t1 = 2.0 * x * x / (3.0 * kPi);
    for (int k = 0; k < 200 && (std::abs(t0) + std::abs(t1)) > 1e-18; ++k) {
      h0 += t0;
      h1 += t1;
      t0 *= -q / ((k + 1.5) * (k + 1.5));
      t1 *= -q / ((k + 1.5) * (k + 2.5));
    }
  } else {
    const double t_end = 45.0 / x, step = 0.25;
    double k0 = 0.0, k1 = 0.0;
    for (double lo = 0.0; lo < t_end; lo += step) {
      k0 += gauss_integral(g, lo, lo + step,
                           [x](double t) { return std::exp(-x * t) / std::sqrt(1.0 + t * t); });
      k1 += gauss_integral(g, lo, lo + step,
                           [x](double t) { return std::exp(-x * t) * std::sqrt(1.0 + t * t); });
    }
    h0 = y0 + 2.0 / kPi * k0;
    h1 = y1 + 2.0 * x / kPi * k1;
  }
  return {-0.5 * kPi * (h0 + y0), -1.0 + 0.5 * kPi * (h1 + y1)};
}

// Re F and Re F_X at (x, y), x > 0, from I = e^Y I0(X) - L. With t = -X sinh u:
//   L = int_0^U e^{-a + X sinh u} du,  dL/dX = -(1/X) int_0^U e^{-a + X sinh u} sech^2 u du,
// U = asinh(a/X); the integrand peaks at u = U with width ~1/(1 + a): panels grow geometrically
// away from U.
struct RealPart {
  double f, f_x;
};

RealPart real_part_slow(double x, double y, const SurfaceKernel& s, const GaussLegendre& g) {
  const double a = -y;
  double l = 0.0, l_x = 0.0;
  if (a > 0.0) {
    const double upper = std::asinh(a / x);
    double width = std::min(upper, 0.5 / (1.0 + a));
    double hi = upper;
    while (hi > 0.0) {
      const double lo = std::max(0.0, hi - width);
      l += gauss_integral(g, lo, hi, [&](double u) { return std::exp(-a + x * std::sinh(u)); });
      l_x += gauss_integral(g, lo, hi, [&](double u) {
        const double c = std::cosh(u);
        return std::exp(-a + x * std::sinh(u)) / (c * c);
      });
      hi = lo;
      width *= 2.0;
    }
    l_x = -l_x / x;
  }
  const double ey = std::exp(y);
  return {2.0 * (ey * s.i0 - l), 2.0 * (ey * s.di0 - l_x)};
}

double chebyshev_node(int i, int n) { return std::cos(kPi * (i + 0.5) / n); }

// ------------------------------------------------------------------------------------------------
// Tables.

struct Square {
  std::array<double, kDegree * kDegree> f, f_x;  // c[p * kDegree + q]: T_p(u) T_q(w)
};

struct BesselInterval {
  std::array<double, kBesselDegree> j0, j1, y0, y1;
};

struct Tables {
  std::vector<Square> squares;         // kRings * kSquaresPerRing
  std::vector<BesselInterval> bessel;  // kBesselIntervals, width 2
};

// Chebyshev coefficients from values at the first-kind nodes (discrete cosine transform).
template <std::size_t N>
std::array<double, N> chebyshev_coefficients(const std::array<double, N>& values) {
  std::array<double, N> c{};
  const int n = static_cast<int>(N);
  for (int p = 0; p < n; ++p) {
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += values[i] * std::cos(kPi * p * (i + 0.5) / n);
    c[p] = (p == 0 ? 1.0 : 2.0) * s / n;
  }
  return c;
}

Square build_square(double x0, double a0, double h, const GaussLegendre& g) {
  constexpr int n = kDegree;
  std::array<double, n> xs{}, as{}, t{};
  for (int i = 0; i < n; ++i) {
    t[i] = chebyshev_node(i, n);
    xs[i] = x0 + 0.5 * h * (1.0 + t[i]);
    as[i] = a0 + 0.5 * h * (1.0 + t[i]);
  }
  std::array<double, n * n> f{}, fx{};
  const bool standing_wave = x0 >= kFarWaveMinX;
  for (int i = 0; i < n; ++i) {
    const SurfaceKernel s = surface_kernel(xs[i], g);
    const double y0 = standing_wave ? std::cyl_neumann(0.0, xs[i]) : 0.0;
    const double y1 = standing_wave ? std::cyl_neumann(1.0, xs[i]) : 0.0;
    for (int j = 0; j < n; ++j) {
      const RealPart v = real_part_slow(xs[i], -as[j], s, g);
      const double ey = std::exp(-as[j]);
      f[i * n + j] = v.f + kTwoPi * ey * y0;
      fx[i * n + j] = v.f_x - kTwoPi * ey * y1;
    }
  }
  // c_pq = (2 - d_p0)(2 - d_q0)/n^2 sum_ij v_ij T_p(t_i) T_q(t_j)
  Square sq{};
  for (int p = 0; p < n; ++p) {
    for (int q = 0; q < n; ++q) {
      double sf = 0.0, sx = 0.0;
      for (int i = 0; i < n; ++i) {
        const double tp = std::cos(kPi * p * (i + 0.5) / n);
        for (int j = 0; j < n; ++j) {
          const double w = tp * std::cos(kPi * q * (j + 0.5) / n);
          sf += f[i * n + j] * w;
          sx += fx[i * n + j] * w;
        }
      }
      const double scale = (p == 0 ? 1.0 : 2.0) * (q == 0 ? 1.0 : 2.0) / (n * n);
      sq.f[p * n + q] = scale * sf;
      sq.f_x[p * n + q] = scale * sx;
    }
  }
  return sq;
}

Tables build_tables() {
  const GaussLegendre g = gauss_legendre(20);
  Tables tab;
  tab.squares.resize(kRings * kSquaresPerRing);
#pragma omp parallel for schedule(dynamic)
  for (int index = 0; index < kRings * 16; ++index) {
    const int ring = index / 16, cell = index % 16;
    if (kSquareSlot[cell] < 0) continue;
    const double h = std::ldexp(1.0, kRingLow + ring - 1);
    tab.squares[ring * kSquaresPerRing + kSquareSlot[cell]] =
        build_square((cell % 4) * h, (cell / 4) * h, h, g);
  }
  tab.bessel.resize(kBesselIntervals);
  for (int k = 0; k < kBesselIntervals; ++k) {
    std::array<double, kBesselDegree> j0{}, j1{}, y0{}, y1{};
    for (int i = 0; i < kBesselDegree; ++i) {
      const double x = 2.0 * k + 1.0 + chebyshev_node(i, kBesselDegree);
      j0[i] = std::cyl_bessel_j(0.0, x);
      j1[i] = std::cyl_bessel_j(1.0, x);
      y0[i] = k >= kNeumannFirst ? std::cyl_neumann(0.0, x) : 0.0;
      y1[i] = k >= kNeumannFirst ? std::cyl_neumann(1.0, x) : 0.0;
    }
    tab.bessel[k] = {chebyshev_coefficients(j0), chebyshev_coefficients(j1),
                     chebyshev_coefficients(y0), chebyshev_coefficients(y1)};
  }
  return tab;
}

const Tables& tables() {
  static const Tables t = build_tables();
  return t;
}

// ------------------------------------------------------------------------------------------------
// Fast kernels.

template <int N>
inline void chebyshev_basis(double u, double* t) {
  t[0] = 1.0;
  t[1] = u;
  const double u2 = 2.0 * u;
  for (int i = 2; i < N; ++i) t[i] = u2 * t[i - 1] - t[i - 2];
}

// Dot product with two partial sums (shorter dependency chain than the plain loop).
template <int N>
inline double dot(const double* a, const double* b) {
  static_assert(N % 2 == 0);
  double s0 = 0.0, s1 = 0.0;
  for (int i = 0; i < N; i += 2) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
  }
  return s0 + s1;
}

struct Bessel {
  double j0, j1, y0, y1;
};

// Hankel's expansion coefficients a_k(nu) = prod_{j<=k} (4 nu^2 - (2j - 1)^2) / (k! 8^k)
// (Abramowitz & Stegun 9.2.9-9.2.10), k = 0..11: with x >= 32 the omitted terms are < 1e-13.
constexpr int kHankelTerms = 12;
constexpr std::array<double, kHankelTerms> hankel_coefficients(double nu) {
  std::array<double, kHankelTerms> a{};
  a[0] = 1.0;
  for (int k = 1; k < kHankelTerms; ++k)
    a[k] = a[k - 1] * (4.0 * nu * nu - (2.0 * k - 1.0) * (2.0 * k - 1.0)) / (8.0 * k);
  return a;
}
constexpr auto kHankel0 = hankel_coefficients(0.0);
constexpr auto kHankel1 = hankel_coefficients(1.0);

// 1/n for the Legendre recurrence of the far field (at most kFarTerms terms: at r = 32 the bound
// n!/r^(n+1) falls below the tolerance 1e-10/r^2 at n ~ 22).
constexpr int kFarTerms = 40;
constexpr std::array<double, kFarTerms + 1> kInverse = [] {
  std::array<double, kFarTerms + 1> v{};
  for (int n = 1; n <= kFarTerms; ++n) v[n] = 1.0 / n;
  return v;
}();

// J0, J1 always; Y0, Y1 for x >= 8 (zero below).
inline Bessel bessel(double x, const Tables& tab) {
  if (x < kFarField) {
    const int k = static_cast<int>(0.5 * x);
    const BesselInterval& b = tab.bessel[k];
    double t[kBesselDegree];
    chebyshev_basis<kBesselDegree>(x - (2.0 * k + 1.0), t);
    Bessel r{dot<kBesselDegree>(b.j0.data(), t), dot<kBesselDegree>(b.j1.data(), t), 0.0, 0.0};
    if (k >= kNeumannFirst) {
      r.y0 = dot<kBesselDegree>(b.y0.data(), t);
      r.y1 = dot<kBesselDegree>(b.y1.data(), t);
    }
    return r;
  }
  // J_nu = sqrt(2/(pi x)) (P cos chi - Q sin chi), Y_nu = sqrt(2/(pi x)) (P sin chi + Q cos chi),
  // chi = x - (nu/2 + 1/4) pi, P = sum (-1)^k a_2k / x^2k, Q = sum (-1)^k a_(2k+1) / x^(2k+1).
  const double z = 1.0 / x, z2 = -z * z;
  double p0 = 0.0, q0 = 0.0, p1 = 0.0, q1 = 0.0;
  for (int k = kHankelTerms / 2 - 1; k >= 0; --k) {
    p0 = p0 * z2 + kHankel0[2 * k];
    q0 = q0 * z2 + kHankel0[2 * k + 1];
    p1 = p1 * z2 + kHankel1[2 * k];
    q1 = q1 * z2 + kHankel1[2 * k + 1];
  }
  q0 *= z;
  q1 *= z;
  const double s = std::sin(x), c = std::cos(x);
  const double amp = std::sqrt(1.0 / (kPi * x));  // sqrt(2/(pi x)) / sqrt(2)
  // cos(x - pi/4) = (c + s)/sqrt2, sin(x - pi/4) = (s - c)/sqrt2,
  // cos(x - 3pi/4) = (s - c)/sqrt2, sin(x - 3pi/4) = -(s + c)/sqrt2.
  return {amp * (p0 * (c + s) - q0 * (s - c)), amp * (p1 * (s - c) + q1 * (s + c)),
          amp * (p0 * (s - c) + q0 * (c + s)), amp * (-p1 * (s + c) + q1 * (s - c))};
}

}  // namespace

// GCC 12 compiles calls from this file through the target_clones dispatcher as not throwing
// (an exception raised inside a clone then terminates the program), so these callers check first.
inline void check_point(double x, double y) {
  FLEXWAVE_CHECK(
      x >= 0.0 && y <= 0.0 && !(x == 0.0 && y == 0.0) && !std::isinf(x) && !std::isinf(y),
      "wave_green_nondimensional: need finite X >= 0, Y <= 0, not X = Y = 0 (log "
      "singularity)");
}

// With GCC on x86-64 the kernel is compiled for AVX-512, AVX2+FMA and baseline x86-64 and the
// loader picks the best one for the CPU (ifunc); the results agree to rounding.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define FLEXWAVE_MULTIVERSION [[gnu::target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")]]
#else
#define FLEXWAVE_MULTIVERSION
#endif

FLEXWAVE_MULTIVERSION WaveGreenTerms wave_green_nondimensional(double x, double y) {
  check_point(x, y);
  const Tables& tab = tables();
  const double a = -y;
  const double r = std::sqrt(x * x + y * y);
  const double ey = std::exp(y);
  const double m = std::max(x, a);
  const Bessel b = bessel(x, tab);
  double re_f, re_fx;
  if (m < kSeriesLimit) {
    // Small-r expansion (see the file header), and its X derivative.
    const double lam = std::log(0.5 * (r + a)) + std::numbers::egamma;
    const double x2 = x * x, inv_r = 1.0 / r;
    re_f = 2.0 * ey * (-lam * (1.0 - 0.25 * x2) - 0.25 * x2 - r + 0.25 * y * r);
    re_fx = 2.0 * ey * x *
            (-(1.0 - 0.25 * x2) * inv_r / (r + a) + 0.5 * lam - 0.5 - inv_r + 0.25 * y * inv_r);
  } else if (m < kFarField) {
    // Ring k: 2^k <= m < 2^(k+1); square side h = 2^(k-1).
    const int k = static_cast<int>((std::bit_cast<std::uint64_t>(m) >> 52) & 0x7ff) - 1023;
    const double inv_h = std::bit_cast<double>(static_cast<std::uint64_t>(1023 + 1 - k) << 52);
    const double sx = x * inv_h, sa = a * inv_h;
    const int ix = static_cast<int>(sx), ia = static_cast<int>(sa);
    const Square& sq = tab.squares[(k - kRingLow) * kSquaresPerRing + kSquareSlot[ia * 4 + ix]];
    double tu[kDegree], tw[kDegree];
    chebyshev_basis<kDegree>(2.0 * (sx - ix) - 1.0, tu);
    chebyshev_basis<kDegree>(2.0 * (sa - ia) - 1.0, tw);
    // Contract over p first: kDegree independent accumulators (no long dependency chain).
    double acc_f[kDegree] = {}, acc_x[kDegree] = {};
    for (int p = 0; p < kDegree; ++p) {
      const double t = tu[p];
      const double* cf = &sq.f[p * kDegree];
      const double* cx = &sq.f_x[p * kDegree];
      for (int q = 0; q < kDegree; ++q) {
        acc_f[q] += cf[q] * t;
        acc_x[q] += cx[q] * t;
      }
    }
    re_f = dot<kDegree>(acc_f, tw);
    re_fx = dot<kDegree>(acc_x, tw);
    if (ix >= kFarWaveMinX * inv_h) {  // squares with X >= 8 tabulate Re F + 2 pi e^Y Y0(X)
      re_f -= kTwoPi * ey * b.y0;
      re_fx += kTwoPi * ey * b.y1;
    }
  } else {
    // Far field: S = sum_n n! P_n(c) / r^(n+1) and dS/dX = -X sum_n n! P'_(n+1)(c) / r^(n+3)
    // (from c P_n' + (n+1) P_n = P'_(n+1)), c = a/r; Legendre recurrences
    // P_(n+1) = ((2n+1) c P_n - n P_(n-1))/(n+1), P'_(n+1) = c P'_n + (n+1) P_n.
    const double inv_r = 1.0 / r, c = a * inv_r;
    const double tol = 1e-10 * inv_r * inv_r;
    double bound = inv_r;          // n!/r^(n+1)
    double p_prev = 0.0, p = 1.0;  // P_(n-1), P_n
    double dp = 0.0;               // P'_n
    double s = 0.0, s_x = 0.0;
    for (int n = 0; n < kFarTerms; ++n) {
      const double dp_next = c * dp + (n + 1) * p;
      s += bound * p;
      s_x += bound * dp_next;
      const double p_next = ((2 * n + 1) * c * p - n * p_prev) * kInverse[n + 1];
      p_prev = p;
      p = p_next;
      dp = dp_next;
      bound *= (n + 1) * inv_r;
      if (bound < tol) break;
    }
    re_f = -2.0 * s;
    re_fx = 2.0 * x * inv_r * inv_r * s_x;
    if (x >= kFarWaveMinX) {
      re_f -= kTwoPi * ey * b.y0;
      re_fx += kTwoPi * ey * b.y1;
    }
  }
  WaveGreenTerms out;
  out.f = {re_f, kTwoPi * ey * b.j0};
  out.f_x = {re_fx, -kTwoPi * ey * b.j1};
  out.f_y = out.f + 2.0 / r;
  return out;
}

namespace {

// Eight points of the batched form. Steps 1-3 and 5 run across the points (vectorised by the
// compiler, the Bessel coefficients gathered); step 4, the square's 10 x 10 contraction, runs
// point by point on contiguous coefficient rows as in the scalar kernel. Returns the mask of the
// points outside the squares (small r, far field, invalid), which the caller redoes with the
// scalar kernel (outside this multiversioned function, which does not throw).
constexpr int kLanes = 8;

// One value per lane, and a Chebyshev basis of N terms per lane.
using LaneDoubles = double[kLanes];
using LaneInts = int[kLanes];
using LaneFlags = bool[kLanes];
template <int N>
using LaneBasis = double[N][kLanes];

// The helpers of wave_green_lanes are inlined into each of its clones (and so compiled for the
// clone's instruction set). Steps 1 and 3 stay in wave_green_lanes itself: as helpers, together
// they change GCC 12's vectorisation (and FMA contraction) of the AVX-512 clone.
#if defined(__GNUC__)
#define FLEXWAVE_LANE_INLINE [[gnu::always_inline]] inline
#else
#define FLEXWAVE_LANE_INLINE inline
#endif

// Step 2: the Chebyshev bases of the Bessel interval (tb, from its first two terms) and of the
// square (tu at u, tw at w).
FLEXWAVE_LANE_INLINE void chebyshev_lanes(const LaneDoubles& u, const LaneDoubles& w,
                                          LaneBasis<kBesselDegree>& tb, LaneBasis<kDegree>& tu,
                                          LaneBasis<kDegree>& tw) {
  for (int i = 2; i < kBesselDegree; ++i)
    for (int l = 0; l < kLanes; ++l) tb[i][l] = 2.0 * tb[1][l] * tb[i - 1][l] - tb[i - 2][l];
  for (int l = 0; l < kLanes; ++l) {
    tu[0][l] = 1.0;
    tu[1][l] = u[l];
    tw[0][l] = 1.0;
    tw[1][l] = w[l];
  }
  for (int i = 2; i < kDegree; ++i)
    for (int l = 0; l < kLanes; ++l) {
      tu[i][l] = 2.0 * u[l] * tu[i - 1][l] - tu[i - 2][l];
      tw[i][l] = 2.0 * w[l] * tw[i - 1][l] - tw[i - 2][l];
    }
}

// Step 4: each point's square interpolant Re F (re_f) and Re F_X (re_fx), point by point on
// contiguous coefficient rows as in the scalar kernel: for q < 8 one 8-wide vector per
// coefficient row (GCC vector extension; split into narrower vectors in the baseline clone).
FLEXWAVE_LANE_INLINE void square_lanes(const Tables& tab, const LaneInts& square,
                                       const LaneBasis<kDegree>& tu, const LaneBasis<kDegree>& tw,
                                       LaneDoubles& re_f, LaneDoubles& re_fx) {
  for (int l = 0; l < kLanes; ++l) {
    const Square& sq = tab.squares[static_cast<std::size_t>(square[l])];
#if defined(__GNUC__)
    static_assert(kDegree == 10);
    using V8 = double __attribute__((vector_size(64)));
    V8 vf = {}, vx = {};
    double f8 = 0.0, f9 = 0.0, x8 = 0.0, x9 = 0.0;
    for (int p = 0; p < kDegree; ++p) {
      const double t = tu[p][l];
      const double* cf = &sq.f[p * kDegree];
      const double* cx = &sq.f_x[p * kDegree];
      V8 rf, rx;
      std::memcpy(&rf, cf, sizeof rf);
      std::memcpy(&rx, cx, sizeof rx);
      vf += rf * t;
      vx += rx * t;
      f8 += cf[8] * t;
      f9 += cf[9] * t;
      x8 += cx[8] * t;
      x9 += cx[9] * t;
    }
    double sf0 = f8 * tw[8][l], sf1 = f9 * tw[9][l], sx0 = x8 * tw[8][l], sx1 = x9 * tw[9][l];
    for (int q = 0; q < 8; q += 2) {
      sf0 += vf[q] * tw[q][l];
      sf1 += vf[q + 1] * tw[q + 1][l];
      sx0 += vx[q] * tw[q][l];
      sx1 += vx[q + 1] * tw[q + 1][l];
    }
#else
    double acc_f[kDegree] = {}, acc_x[kDegree] = {};
    for (int p = 0; p < kDegree; ++p) {
      const double t = tu[p][l];
      const double* cf = &sq.f[p * kDegree];
      const double* cx = &sq.f_x[p * kDegree];
      for (int q = 0; q < kDegree; ++q) {
        acc_f[q] += cf[q] * t;
        acc_x[q] += cx[q] * t;
      }
    }
    double sf0 = 0.0, sf1 = 0.0, sx0 = 0.0, sx1 = 0.0;
    for (int q = 0; q < kDegree; q += 2) {
      sf0 += acc_f[q] * tw[q][l];
      sf1 += acc_f[q + 1] * tw[q + 1][l];
      sx0 += acc_x[q] * tw[q][l];
      sx1 += acc_x[q + 1] * tw[q + 1][l];
    }
#endif
    re_f[l] = sf0 + sf1;
    re_fx[l] = sx0 + sx1;
  }
}

// Step 5: squares with X >= 8 (standing) tabulate Re F + 2 pi e^Y Y0(X); then F, F_X of the
// first len points. Returns the mask of the points outside the squares (not table).
FLEXWAVE_LANE_INLINE int finish_lanes(int len, std::complex<double>* f, std::complex<double>* f_x,
                                      const LaneDoubles& ey, const LaneFlags& standing,
                                      const LaneFlags& table, const LaneDoubles& y0,
                                      const LaneDoubles& y1, LaneDoubles& re_f, LaneDoubles& re_fx,
                                      LaneDoubles& j0, LaneDoubles& j1) {
  for (int l = 0; l < kLanes; ++l) {
    const double e = kTwoPi * ey[l];
    if (standing[l]) {
      re_f[l] -= e * y0[l];
      re_fx[l] += e * y1[l];
    }
    j0[l] *= e;
    j1[l] *= -e;
  }
  int outside = 0;
  for (int l = 0; l < len; ++l) {
    f[l] = {re_f[l], j0[l]};
    f_x[l] = {re_fx[l], j1[l]};
    outside |= table[l] ? 0 : 1 << l;
  }
  return outside;
}

// Eight points of the batched form (see above kLanes); steps 1 and 3 here, 2, 4, 5 above.
FLEXWAVE_MULTIVERSION int wave_green_lanes(const double* xin, const double* yin, int len,
                                           std::complex<double>* f, std::complex<double>* f_x,
                                           const Tables& tab) {
  alignas(64) double x[kLanes], y[kLanes], ey[kLanes], u[kLanes], w[kLanes];
  alignas(64) double j0[kLanes], j1[kLanes], y0[kLanes], y1[kLanes], re_f[kLanes], re_fx[kLanes];
  alignas(64) double tb[kBesselDegree][kLanes], tu[kDegree][kLanes], tw[kDegree][kLanes];
  alignas(64) int bessel_index[kLanes], square[kLanes];
  alignas(64) bool table[kLanes], standing[kLanes];
  for (int l = 0; l < kLanes; ++l) {  // pad with the first point
    x[l] = xin[l < len ? l : 0];
    y[l] = yin[l < len ? l : 0];
  }
  for (int l = 0; l < kLanes; ++l) ey[l] = std::exp(y[l]);
  // 1. Square and local coordinates; a point outside the squares gets square 0, u = w = 0.
  for (int l = 0; l < kLanes; ++l) {
    const double a = -y[l];
    const double m = std::max(x[l], a);
    const bool in = x[l] >= 0.0 && y[l] <= 0.0 && m >= kSeriesLimit && m < kFarField;
    table[l] = in;
    const double mm = in ? m : 1.0;
    const int k = static_cast<int>((std::bit_cast<std::uint64_t>(mm) >> 52) & 0x7ff) - 1023;
    const double inv_h = std::bit_cast<double>(static_cast<std::uint64_t>(1023 + 1 - k) << 52);
    const double sx = in ? x[l] * inv_h : 0.5, sa = in ? a * inv_h : 0.5;
    const int ix = static_cast<int>(sx), ia = static_cast<int>(sa);
    const int slot = kSquareSlot[ia * 4 + ix];
    square[l] = in ? (k - kRingLow) * kSquaresPerRing + slot : 0;
    standing[l] = in && ix >= kFarWaveMinX * inv_h;
    u[l] = 2.0 * (sx - ix) - 1.0;
    w[l] = 2.0 * (sa - ia) - 1.0;
    const double xb = in ? x[l] : 1.0;  // Bessel interval of width 2
    const int kb = static_cast<int>(0.5 * xb);
    bessel_index[l] = kb;
    tb[0][l] = 1.0;
    tb[1][l] = xb - (2.0 * kb + 1.0);
  }
  chebyshev_lanes(u, w, tb, tu, tw);  // 2.
  // 3. J0, J1, Y0, Y1 (Y0 = Y1 = 0 below X = 8: zero coefficients there).
  for (int l = 0; l < kLanes; ++l) {
    j0[l] = 0.0;
    j1[l] = 0.0;
    y0[l] = 0.0;
    y1[l] = 0.0;
  }
  for (int i = 0; i < kBesselDegree; ++i)
    for (int l = 0; l < kLanes; ++l) {
      const BesselInterval& b = tab.bessel[static_cast<std::size_t>(bessel_index[l])];
      const double t = tb[i][l];
      j0[l] += b.j0[i] * t;
      j1[l] += b.j1[i] * t;
      y0[l] += b.y0[i] * t;
      y1[l] += b.y1[i] * t;
    }
  square_lanes(tab, square, tu, tw, re_f, re_fx);  // 4.
  return finish_lanes(len, f, f_x, ey, standing, table, y0, y1, re_f, re_fx, j0, j1);
}

}  // namespace

void wave_green_nondimensional(const Eigen::Ref<const Eigen::ArrayXd>& x,
                               const Eigen::Ref<const Eigen::ArrayXd>& y,
                               Eigen::Ref<Eigen::ArrayXcd> f, Eigen::Ref<Eigen::ArrayXcd> f_x) {
  const Eigen::Index n = x.size();
  FLEXWAVE_CHECK(y.size() == n && f.size() == n && f_x.size() == n,
                 "wave_green_nondimensional: x, y, f, f_x differ in size");
  for (Eigen::Index i = 0; i < n; ++i) check_point(x(i), y(i));
  const Tables& tab = tables();
  for (Eigen::Index s = 0; s < n; s += kLanes) {
    const int len = static_cast<int>(std::min<Eigen::Index>(kLanes, n - s));
    const int outside =
        wave_green_lanes(x.data() + s, y.data() + s, len, f.data() + s, f_x.data() + s, tab);
    for (int l = 0; outside != 0 && l < len; ++l)
      if (outside & (1 << l)) {
        const WaveGreenTerms t = wave_green_nondimensional(x(s + l), y(s + l));
        f(s + l) = t.f;
        f_x(s + l) = t.f_x;
      }
  }
}

GreenValue wave_green(const Eigen::Vector3d& p, const Eigen::Vector3d& q, double k) {
  FLEXWAVE_CHECK(k > 0.0, "wave_green: wavenumber must be positive");
  const double dx = p.x() - q.x(), dy = p.y() - q.y();
  const double horizontal = std::sqrt(dx * dx + dy * dy);
  check_point(k * horizontal, k * (p.z() + q.z()));
  const WaveGreenTerms t = wave_green_nondimensional(k * horizontal, k * (p.z() + q.z()));
  GreenValue g;
  g.value = k * t.f;
  const double k2 = k * k;
  const std::complex<double> radial =
      horizontal > 0.0 ? k2 * t.f_x / horizontal : std::complex<double>(0.0);
  g.gradient = Eigen::Vector3cd(radial * dx, radial * dy, k2 * t.f_y);
  return g;
}

}  // namespace flexwave
