// Wave part of the infinite-depth free-surface Green function (solver/fluid/DeepWaterKernel.hpp):
// the fast evaluation against the independent long-double evaluation of
// tests/support/GreenReference.cpp on a dense grid of the quarter plane, against four published
// points of the full G (gdeepseries test data, Shan & Wu 2018), against finite differences, and
// the exact properties (Im F = 2 pi e^Y J0(X), reciprocity, far-field asymptotes).
//
// Error measure: |F_fast - F_ref| / |F_ref| for the value and
// |(F_X, F_Y)_fast - (F_X, F_Y)_ref| / |(F_X, F_Y)_ref| (complex 2-vectors) for the gradient.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/Error.hpp"
#include "solver/fluid/DeepWaterKernel.hpp"
#include "support/GreenReference.hpp"
#include "support/TestSupport.hpp"

namespace {

using flexwave::wave_green;
using flexwave::wave_green_nondimensional;
using flexwave::WaveGreenTerms;
using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

double gradient_error(const WaveGreenTerms& f, const flexwave::test::ReferenceWaveGreen& r) {
  const double norm = std::hypot(std::abs(r.f_x), std::abs(r.f_y));
  return std::hypot(std::abs(f.f_x - r.f_x), std::abs(f.f_y - r.f_y)) / norm;
}

// Regions of the fast algorithm, by m = max(X, -Y).
int region_of(double x, double y) {
  const double m = std::max(x, -y);
  return m < 1.0 / 512 ? 0 : (m < 32.0 ? 1 : 2);
}

TEST(GreenFunction, FastMatchesReferenceOnDenseGrid) {
  std::vector<double> xs = {0.0}, ys = {0.0};
  for (int i = 0; i <= 64; ++i) xs.push_back(std::pow(10.0, -5.0 + 7.0 * i / 64));  // 1e-5..100
  for (int i = 0; i <= 64; ++i) ys.push_back(-std::pow(10.0, -5.0 + 7.0 * i / 64));
  for (double x : {0.3183, 2.4048, 5.5201, 31.9999, 32.0, 77.7}) xs.push_back(x);
  for (double y : {-0.0019531, -0.0019532, -7.3, -31.9999, -32.0}) ys.push_back(y);
  const char* names[3] = {"small-r series (m < 2^-9)", "Chebyshev squares (m < 32)",
                          "far field (m >= 32)"};
  double err_f[3] = {}, err_g[3] = {};
  int count[3] = {};
  for (double x : xs) {
    for (double y : ys) {
      if (x == 0.0 && y == 0.0) continue;
      const auto ref = flexwave::test::reference_wave_green(x, y);
      const WaveGreenTerms f = wave_green_nondimensional(x, y);
      const int k = region_of(x, y);
      const double ef = std::abs(f.f - ref.f) / std::abs(ref.f);
      const double eg = gradient_error(f, ref);
      EXPECT_LE(ef, 1e-6) << "F at X = " << x << ", Y = " << y;
      EXPECT_LE(eg, 1e-6) << "grad F at X = " << x << ", Y = " << y;
      err_f[k] = std::max(err_f[k], ef);
      err_g[k] = std::max(err_g[k], eg);
      ++count[k];
    }
  }
  for (int k = 0; k < 3; ++k)
    std::printf("  %-28s %5d points: max rel. error F %.2e, grad %.2e\n", names[k], count[k],
                err_f[k], err_g[k]);
}

// Full G = 1/r + 1/r1 + G_w at four points of the gdeepseries test data (e^{+i omega t}
// convention there: conjugated here), value and gradient with respect to the field point.
TEST(GreenFunction, MatchesPublishedPointsOfFullGreenFunction) {
  const auto csv = flexwave::test::read_reference_csv(flexwave::test::reference_data_dir() /
                                                      "greenfn_infdepth_gdeepseries_points.csv");
  ASSERT_EQ(csv.rows.size(), 4u);
  auto col = [&](const std::vector<std::string>& row, const std::string& name) {
    return std::stod(row.at(csv.column(name)));
  };
  for (const auto& row : csv.rows) {
    const Eigen::Vector3d p(col(row, "px"), col(row, "py"), col(row, "pz"));
    const Eigen::Vector3d q(col(row, "qx"), col(row, "qy"), col(row, "qz"));
    const Eigen::Vector3d q_image(q.x(), q.y(), -q.z());
    const double k = col(row, "k0");
    const double r = (p - q).norm(), r1 = (p - q_image).norm();
    const flexwave::GreenValue w = wave_green(p, q, k);
    const cd value = 1.0 / r + 1.0 / r1 + w.value;
    const Eigen::Vector3cd grad =
        (-(p - q) / (r * r * r) - (p - q_image) / (r1 * r1 * r1)).cast<cd>() + w.gradient;
    const cd ref_value = std::conj(cd(col(row, "g_re"), col(row, "g_im")));
    const Eigen::Vector3cd ref_grad(std::conj(cd(col(row, "gx_re"), col(row, "gx_im"))),
                                    std::conj(cd(col(row, "gy_re"), col(row, "gy_im"))),
                                    std::conj(cd(col(row, "gz_re"), col(row, "gz_im"))));
    EXPECT_LE(std::abs(value - ref_value) / std::abs(ref_value), 1e-7) << "case " << row[0];
    EXPECT_LE((grad - ref_grad).norm() / ref_grad.norm(), 1e-7) << "case " << row[0];
  }
}

// Fourth-order central differences of the fast value, in X and Y and, through wave_green, in the
// three coordinates of the field point.
TEST(GreenFunction, DerivativesMatchFiniteDifferences) {
  const std::vector<std::pair<double, double>> points = {
      {0.004, -0.003}, {0.05, -0.2},  {0.7, -0.01}, {1.3, -1.1},  {3.0, 0.0},
      {9.5, -2.0},     {20.0, -15.0}, {0.3, -25.0}, {45.0, -3.0}, {5.0, -40.0}};
  for (const auto& [x, y] : points) {
    const double h = 2e-3 * std::min(1.0, std::hypot(x, y));
    auto f = [](double xx, double yy) { return wave_green_nondimensional(xx, yy).f; };
    const cd fx =
        (8.0 * (f(x + h, y) - f(x - h, y)) - (f(x + 2 * h, y) - f(x - 2 * h, y))) / (12.0 * h);
    // One-sided (fourth order) in Y at the free surface.
    const cd fy =
        y < -2.0 * h
            ? (8.0 * (f(x, y + h) - f(x, y - h)) - (f(x, y + 2 * h) - f(x, y - 2 * h))) / (12.0 * h)
            : (-25.0 * f(x, y) + 48.0 * f(x, y - h) - 36.0 * f(x, y - 2 * h) +
               16.0 * f(x, y - 3 * h) - 3.0 * f(x, y - 4 * h)) /
                  (-12.0 * h);
    const WaveGreenTerms t = wave_green_nondimensional(x, y);
    const double norm = std::hypot(std::abs(t.f_x), std::abs(t.f_y));
    EXPECT_LE(std::abs(t.f_x - fx) / norm, 1e-6) << "F_X at " << x << ", " << y;
    EXPECT_LE(std::abs(t.f_y - fy) / norm, 2e-6) << "F_Y at " << x << ", " << y;
  }
  // Dimensional gradient with respect to the field point.
  const double k = 0.8;
  const Eigen::Vector3d q(0.3, -0.2, -1.1);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(1.2, 0.7, -0.4), Eigen::Vector3d(-3.0, 2.0, -2.5),
        Eigen::Vector3d(0.3, -0.2, -0.5), Eigen::Vector3d(30.0, 12.0, -1.0)}) {
    const flexwave::GreenValue g = wave_green(p, q, k);
    const double h = 1e-4;
    for (int d = 0; d < 3; ++d) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[d] = h;
      auto v = [&](double s) { return wave_green(p + s * e, q, k).value; };
      const cd fd = (8.0 * (v(1) - v(-1)) - (v(2) - v(-2))) / (12.0 * h);
      EXPECT_LE(std::abs(g.gradient[d] - fd), 1e-6 * g.gradient.norm()) << "component " << d;
    }
  }
}

TEST(GreenFunction, ImaginaryPartReciprocityAndRadiationSign) {
  for (double x : {0.0, 1e-4, 0.5, 2.4048, 7.0, 31.0, 33.0, 150.0, 2000.0}) {
    for (double y : {0.0, -1e-3, -0.7, -5.0, -40.0}) {
      if (x == 0.0 && y == 0.0) continue;
      const WaveGreenTerms t = wave_green_nondimensional(x, y);
      const double ey = std::exp(y);
      // Im F = 2 pi e^Y J0(X), Im F_X = -2 pi e^Y J1(X), Im F_Y = Im F (to rounding).
      EXPECT_NEAR(t.f.imag(), 2.0 * kPi * ey * std::cyl_bessel_j(0.0, x), 1e-13 * ey);
      EXPECT_NEAR(t.f_x.imag(), -2.0 * kPi * ey * std::cyl_bessel_j(1.0, x), 1e-13 * ey);
      EXPECT_DOUBLE_EQ(t.f_y.imag(), t.f.imag());
      EXPECT_NEAR(t.f_y.real(), t.f.real() + 2.0 / std::hypot(x, y), 1e-14 * std::abs(t.f));
    }
  }
  // Reciprocity G(p, q) = G(q, p); the horizontal gradient flips sign, the vertical one does not;
  // invariance under a horizontal rotation and translation.
  const double k = 1.7;
  const Eigen::Vector3d p(0.4, -1.3, -0.6), q(2.1, 0.5, -0.2);
  const auto a = wave_green(p, q, k), b = wave_green(q, p, k);
  EXPECT_NEAR(std::abs(a.value - b.value), 0.0, 1e-14 * std::abs(a.value));
  EXPECT_NEAR(std::abs(a.gradient.x() + b.gradient.x()), 0.0, 1e-14 * a.gradient.norm());
  EXPECT_NEAR(std::abs(a.gradient.y() + b.gradient.y()), 0.0, 1e-14 * a.gradient.norm());
  EXPECT_NEAR(std::abs(a.gradient.z() - b.gradient.z()), 0.0, 1e-14 * a.gradient.norm());
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d shift(5.0, -2.0, 0.0);
  const auto c = wave_green(rot * p + shift, rot * q + shift, k);
  EXPECT_NEAR(std::abs(c.value - a.value), 0.0, 1e-13 * std::abs(a.value));
  EXPECT_LE((c.gradient - rot.cast<cd>() * a.gradient).norm(), 1e-12 * a.gradient.norm());
  // Radiation condition for e^{-i omega t}: outgoing waves, G_w ~ 2 pi i K e^{Kv} H0^(1)(K R),
  // i.e. (F + 2/r) e^{-iX} sqrt(X) tends to the constant 2 pi i e^Y sqrt(2/pi) e^{-i pi/4}
  // (2/r: the leading non-oscillating term), with a relative correction of order 1/(8X).
  for (double x : {300.0, 3000.0, 30000.0}) {
    const cd f = wave_green_nondimensional(x, -0.3).f + 2.0 / std::hypot(x, 0.3);
    const cd limit =
        2.0 * kPi * cd(0, 1) * std::exp(-0.3) * std::sqrt(2.0 / kPi) * std::exp(cd(0, -kPi / 4));
    EXPECT_LE(std::abs(f * std::exp(cd(0, -x)) * std::sqrt(x) - limit), 0.2 / x * std::abs(limit));
  }
}

TEST(GreenFunction, FarFieldAsymptotes) {
  // Along the free surface: F = 2 pi i e^Y [J0(X) + i Y0(X)] - 2/r - 2 a/r^2 + O(r^-3)
  // (Newman 1985, the Legendre series).
  for (double x : {40.0, 200.0, 1000.0}) {
    const double y = -2.0, r = std::hypot(x, y);
    const cd h0 = cd(std::cyl_bessel_j(0.0, x), std::cyl_neumann(0.0, x));
    const cd expected = 2.0 * kPi * cd(0, 1) * std::exp(y) * h0 - 2.0 / r - 2.0 * 2.0 / (r * r * r);
    EXPECT_LE(std::abs(wave_green_nondimensional(x, y).f - expected), 8.0 / std::pow(r, 3));
  }
  // Below the source: F(0, Y) = -2 e^Y Ei(-Y) ~ -2 sum_n n!/a^(n+1).
  for (double a : {50.0, 100.0, 1000.0}) {
    double expected = 0.0, term = 1.0 / a;
    for (int n = 0; n <= 6; ++n, term *= n / a) expected -= 2.0 * term;
    const WaveGreenTerms t = wave_green_nondimensional(0.0, -a);
    EXPECT_NEAR(t.f.real(), expected, 4.0 * 5040.0 / std::pow(a, 8) + 1e-14 * std::abs(expected));
    EXPECT_DOUBLE_EQ(t.f_x.real(), 0.0);
  }
}

TEST(GreenFunction, ContinuousAcrossRegionBoundariesAndRejectsBadInput) {
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {1.0 / 512, -1e-4}, {1e-4, -1.0 / 512}, {32.0, -3.0}, {5.0, -32.0}, {8.0, -20.0}}) {
    const double d = 1e-12 * std::max(x, -y);
    const auto a = wave_green_nondimensional(x - (x > -y ? d : 0), y + (x > -y ? 0 : d));
    const auto b = wave_green_nondimensional(x + (x > -y ? d : 0), y - (x > -y ? 0 : d));
    EXPECT_LE(std::abs(a.f - b.f), 1e-7 * std::abs(a.f));
    EXPECT_LE(std::hypot(std::abs(a.f_x - b.f_x), std::abs(a.f_y - b.f_y)),
              1e-7 * std::hypot(std::abs(a.f_x), std::abs(a.f_y)));
  }
  EXPECT_THROW(wave_green_nondimensional(0.0, 0.0), flexwave::InternalError);
  EXPECT_THROW(wave_green_nondimensional(-1.0, -1.0), flexwave::InternalError);
  EXPECT_THROW(wave_green_nondimensional(1.0, 0.5), flexwave::InternalError);
  EXPECT_THROW(wave_green_nondimensional(std::nan(""), -1.0), flexwave::InternalError);
  EXPECT_THROW(wave_green(Eigen::Vector3d(1, 0, -1), Eigen::Vector3d(0, 0, -1), 0.0),
               flexwave::InternalError);
  // A field point at X = 0 below the source: finite value, zero horizontal gradient.
  const auto g = wave_green(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 0, -2), 1.0);
  EXPECT_TRUE(std::isfinite(g.value.real()));
  EXPECT_EQ(g.gradient.x(), cd(0.0));
}

// The batched form (eight points at a time through the tables, the other regions by the scalar
// kernel) against the scalar kernel and the reference, on the dense grid of all three regions in
// scrambled order, with a length that is not a multiple of eight; bad points throw as there.
TEST(GreenFunction, BatchedFormMatchesScalarKernel) {
  std::vector<double> xs = {0.0}, ys = {0.0};
  for (int i = 0; i <= 48; ++i) xs.push_back(std::pow(10.0, -5.0 + 7.0 * i / 48));
  for (int i = 0; i <= 48; ++i) ys.push_back(-std::pow(10.0, -5.0 + 7.0 * i / 48));
  for (double x : {5.5201, 7.9999, 8.0, 31.9999, 32.0}) xs.push_back(x);
  for (double y : {-0.0019531, -0.0019532, -31.9999, -32.0}) ys.push_back(y);
  std::vector<std::pair<double, double>> points;
  for (double x : xs)
    for (double y : ys)
      if (x != 0.0 || y != 0.0) points.emplace_back(x, y);
  for (std::size_t i = 0; i < points.size(); ++i)  // scramble: neighbours in other squares
    std::swap(points[i], points[(i * 7919) % points.size()]);
  const Eigen::Index n = static_cast<Eigen::Index>(points.size()) - 3;
  ASSERT_NE(n % 8, 0);
  Eigen::ArrayXd x(n), y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    x(i) = points[static_cast<std::size_t>(i)].first;
    y(i) = points[static_cast<std::size_t>(i)].second;
  }
  Eigen::ArrayXcd f(n), f_x(n);
  wave_green_nondimensional(x, y, f, f_x);
  double worst = 0.0, worst_ref = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const WaveGreenTerms s = wave_green_nondimensional(x(i), y(i));
    const double ef = std::abs(f(i) - s.f) / std::abs(s.f);
    const double scale = std::hypot(std::abs(s.f_x), std::abs(s.f_y));
    EXPECT_LE(ef, 1e-13) << "F at X = " << x(i) << ", Y = " << y(i);
    EXPECT_LE(std::abs(f_x(i) - s.f_x), 1e-13 * scale) << "F_X at X = " << x(i) << ", Y = " << y(i);
    worst = std::max({worst, ef, std::abs(f_x(i) - s.f_x) / scale});
    if (i % 17 == 0) {  // and a sample against the independent reference
      const auto ref = flexwave::test::reference_wave_green(x(i), y(i));
      const WaveGreenTerms b{f(i), f_x(i), f(i) + 2.0 / std::hypot(x(i), y(i))};
      const double e = std::max(std::abs(b.f - ref.f) / std::abs(ref.f), gradient_error(b, ref));
      EXPECT_LE(e, 1e-6) << "X = " << x(i) << ", Y = " << y(i);
      worst_ref = std::max(worst_ref, e);
    }
  }
  std::printf("  %d points: batched vs scalar max rel. difference %.1e, vs reference %.1e\n",
              static_cast<int>(n), worst, worst_ref);
  Eigen::ArrayXd bad_x(9), bad_y(9);
  bad_x.setConstant(1.0);
  bad_y.setConstant(-1.0);
  bad_y(5) = 0.5;  // above the free surface, in a lane that would otherwise take the tables
  EXPECT_THROW(wave_green_nondimensional(bad_x, bad_y, f.head(9), f_x.head(9)),
               flexwave::InternalError);
  bad_y(5) = -1.0;
  bad_x(8) = -0.5;
  EXPECT_THROW(wave_green_nondimensional(bad_x, bad_y, f.head(9), f_x.head(9)),
               flexwave::InternalError);
  EXPECT_THROW(wave_green_nondimensional(bad_x, bad_y, f.head(8), f_x.head(9)),
               flexwave::InternalError);
}

}  // namespace
