// The deep-water implementation of the GreenFunction interface
// (solver/fluid/DeepWaterGreenFunction.hpp) against the deep-water kernel it wraps
// (DeepWaterKernel.hpp, tested in test_green_function.cpp): the dispersion relation and the
// frequency parameters, the three forms of the wave part (single pair, batch, panel integrals)
// against each other and against the kernel, the reciprocity the panel solver relies on, and the
// incident wave against its closed form and finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/Error.hpp"
#include "solver/fluid/DeepWaterGreenFunction.hpp"
#include "solver/fluid/DeepWaterKernel.hpp"
#include "support/TestSupport.hpp"

namespace {

using cd = std::complex<double>;
constexpr double kG = 9.81;

// Pairs of points below the free surface within a few wavelengths of each other, K = 1.3 1/m.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> sample_pairs(int n) {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> h(-6.0, 6.0), z(-5.0, 0.0);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pairs;
  for (int i = 0; i < n; ++i)
    pairs.emplace_back(Eigen::Vector3d(h(gen), h(gen), z(gen)),
                       Eigen::Vector3d(h(gen), h(gen), i % 7 == 0 ? 0.0 : z(gen)));
  pairs.emplace_back(Eigen::Vector3d(0.3, -0.2, -0.4), Eigen::Vector3d(0.3, -0.2, -1.1));  // R = 0
  return pairs;
}

double relative(const cd& a, const cd& b) { return std::abs(a - b) / std::abs(b); }

}  // namespace

TEST(DeepWaterGreenFunction, DispersionRelationAndFrequencyParameters) {
  const flexwave::DeepWaterGreenFunction water;
  const double omega = 1.7;
  EXPECT_EQ(water.wavenumber(omega, kG), omega * omega / kG);
  EXPECT_EQ(water.name(), "deep water");
  EXPECT_TRUE(std::isinf(water.water_depth()));
  const std::vector<flexwave::RankineImage> images = water.rankine_images();
  ASSERT_EQ(images.size(), 1u);
  EXPECT_EQ(images[0].strength, 1.0);  // + 1 / |x - (xi, eta, -zeta)|
  EXPECT_EQ(images[0].z_sign, -1.0);
  EXPECT_EQ(images[0].z_offset, 0.0);
  const auto green = water.at_frequency(omega, kG);
  const double k = omega * omega / kG;
  EXPECT_EQ(green->omega(), omega);
  EXPECT_EQ(green->gravity(), kG);
  EXPECT_EQ(green->wavenumber(), k);
  EXPECT_EQ(green->free_surface_parameter(), k);
  EXPECT_EQ(green->kochin_damping_factor(), k);
  EXPECT_TRUE(green->has_wave_part());
  const flexwave::VerticalProfile z = green->vertical_profile(-2.0);
  EXPECT_EQ(z.log_value, -2.0 * k);
  EXPECT_EQ(z.log_derivative, k);
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_FALSE(flexwave::test::input_error_of([&] { water.wavenumber(bad, kG); }).empty());
    EXPECT_FALSE(flexwave::test::input_error_of([&] { water.at_frequency(1.0, bad); }).empty());
  }
}

TEST(DeepWaterGreenFunction, WavePartFormsAgreeWithTheKernelAndAreReciprocal) {
  const double omega = std::sqrt(1.3 * kG);
  const auto green = flexwave::DeepWaterGreenFunction().at_frequency(omega, kG);
  const double k = green->wavenumber();
  const auto pairs = sample_pairs(300);  // more than one batch chunk (256)
  // One field point, many sources: the batch against the single pairs.
  const Eigen::Vector3d x = pairs[0].first;
  const Eigen::Index n = static_cast<Eigen::Index>(pairs.size());
  Eigen::ArrayXd r(n), zeta(n);
  for (Eigen::Index b = 0; b < n; ++b) {
    const Eigen::Vector3d& xi = pairs[static_cast<std::size_t>(b)].second;
    r(b) = std::hypot(x.x() - xi.x(), x.y() - xi.y());
    zeta(b) = xi.z();
  }
  Eigen::ArrayXcd value(n), radial(n), dz(n), dzeta(n);
  green->wave_part(x.z(), r, zeta, value, radial, dz, dzeta);
  double worst = 0;
  for (Eigen::Index b = 0; b < n; ++b) {
    const Eigen::Vector3d& xi = pairs[static_cast<std::size_t>(b)].second;
    const flexwave::WavePartValue s = green->wave_part(x, xi);
    const flexwave::GreenValue kernel = flexwave::wave_green(x, xi, k);
    EXPECT_EQ(s.value, kernel.value);  // the kernel itself, unchanged
    EXPECT_EQ(s.gradient, kernel.gradient);
    EXPECT_EQ(s.source_gradient,
              Eigen::Vector3cd(-kernel.gradient.x(), -kernel.gradient.y(), kernel.gradient.z()));
    const double scale = s.gradient.norm();
    worst = std::max({worst, relative(value(b), s.value),
                      std::abs(radial(b) * (x.x() - xi.x()) - s.gradient.x()) / scale,
                      std::abs(radial(b) * (x.y() - xi.y()) - s.gradient.y()) / scale,
                      std::abs(dz(b) - s.gradient.z()) / scale,
                      std::abs(dzeta(b) - s.source_gradient.z()) / scale});
  }
  EXPECT_LT(worst, 1e-13);
  // Reciprocity G_w(x, xi) = G_w(xi, x), grad_xi G_w(x, xi) = grad_x G_w(xi, x), exactly.
  for (const auto& [p, q] : pairs) {
    const flexwave::WavePartValue a = green->wave_part(p, q), b = green->wave_part(q, p);
    EXPECT_EQ(a.value, b.value);
    EXPECT_EQ(a.source_gradient, b.gradient);
  }
  Eigen::ArrayXcd short_array(n - 1);
  EXPECT_THROW(green->wave_part(x.z(), r, zeta, short_array, radial, dz, dzeta),
               flexwave::InternalError);
  EXPECT_THROW(green->wave_part(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0)),
               flexwave::InternalError);
}

TEST(DeepWaterGreenFunction, PanelIntegralsAreTheWeightedSums) {
  const auto green = flexwave::DeepWaterGreenFunction().at_frequency(std::sqrt(0.8 * kG), kG);
  const Eigen::Vector3d x(0.4, -0.3, -0.7), normal = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (int m : {4, 36, 1100}) {  // a far rule, a subdivided one, beyond the batch's largest rule
    std::vector<Eigen::Vector3d> points;
    std::vector<double> weights;
    for (int q = 0; q < m; ++q) {
      points.emplace_back(1.5 + 0.3 * std::cos(q), 0.2 * std::sin(2.0 * q), -0.1 - 0.01 * (q % 9));
      weights.push_back(0.01 * (1.0 + 0.5 * std::sin(3.0 * q)));
    }
    cd source_sum = 0.0, dipole_sum = 0.0;
    for (int q = 0; q < m; ++q) {
      const flexwave::WavePartValue v = green->wave_part(x, points[static_cast<std::size_t>(q)]);
      source_sum += weights[static_cast<std::size_t>(q)] * v.value;
      dipole_sum += weights[static_cast<std::size_t>(q)] * normal.cast<cd>().dot(v.source_gradient);
    }
    cd source, dipole;
    green->wave_part_integrals(x, points, weights, normal, source, dipole);
    EXPECT_LT(relative(source, source_sum), 1e-13) << m << " points";
    EXPECT_LT(relative(dipole, dipole_sum), 1e-13) << m << " points";
  }
}

TEST(DeepWaterGreenFunction, IncidentWaveClosedFormAndNormalDerivative) {
  const double omega = 1.9, k = omega * omega / kG, beta = 0.6;
  const auto green = flexwave::DeepWaterGreenFunction().at_frequency(omega, kG);
  Eigen::Matrix3Xd points(3, 3), normals(3, 3);
  points << 0.4, -1.2, 2.0, 0.7, 0.3, -0.8, -0.5, -1.5, 0.0;
  normals << 0.6, 0.0, -0.48, 0.0, 0.6, 0.6, -0.8, -0.8, 0.64;
  Eigen::VectorXcd phi(3), dphi(3);
  green->incident_wave(points, normals, beta, phi, dphi);
  const double h = 1e-5;
  for (int p = 0; p < 3; ++p) {
    const Eigen::Vector3d c = points.col(p);
    const cd exact = cd(0.0, -kG / omega) * std::exp(k * c.z()) *
                     std::exp(cd(0.0, k * (c.x() * std::cos(beta) + c.y() * std::sin(beta))));
    EXPECT_LT(relative(phi(p), exact), 1e-14);
    Eigen::Matrix3Xd shifted(3, 2);
    shifted.col(0) = c + h * normals.col(p);
    shifted.col(1) = c - h * normals.col(p);
    Eigen::VectorXcd phi_s(2), unused(2);
    green->incident_wave(shifted, Eigen::Matrix3Xd(normals.leftCols(2)), beta, phi_s, unused);
    EXPECT_LT(relative(dphi(p), (phi_s(0) - phi_s(1)) / (2 * h)), 1e-8) << "point " << p;
  }
  Eigen::VectorXcd short_vector(2);
  EXPECT_THROW(green->incident_wave(points, normals, beta, short_vector, dphi),
               flexwave::InternalError);
}
