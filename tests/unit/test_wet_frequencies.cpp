// Modal structural damping and the wet natural frequencies with a frequency-dependent added mass
// (solver/response/ModalDamping.hpp, WetFrequencies.hpp): closed forms, the characteristic
// determinant at the converged frequency, MAC tracking of coupled modes, and what is reported
// instead of thrown.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "core/Error.hpp"
#include "solver/response/ModalDamping.hpp"
#include "solver/response/WetFrequencies.hpp"

namespace {

using flexwave::InputError;
using flexwave::WetFrequencyInput;

void expect_input_error(const std::function<void()>& f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

// A table of A(w) = a0 + a1 w at the given frequencies.
WetFrequencyInput linear_table(const Eigen::MatrixXd& m, const Eigen::MatrixXd& k,
                               const Eigen::MatrixXd& a0, const Eigen::MatrixXd& a1,
                               const Eigen::VectorXd& omega) {
  WetFrequencyInput in;
  in.mass = m;
  in.stiffness = k;
  in.omega = omega;
  for (Eigen::Index i = 0; i < omega.size(); ++i) in.added_mass.push_back(a0 + omega(i) * a1);
  in.dry_omega.resize(m.rows());
  for (Eigen::Index j = 0; j < m.rows(); ++j)
    in.dry_omega(j) = k(j, j) > 0 ? std::sqrt(k(j, j) / m(j, j)) : 0.0;
  return in;
}

}  // namespace

TEST(ModalDamping, DiagonalTwoZetaOmegaMassAndNoneForRigidModes) {
  Eigen::MatrixXd m(3, 3);
  m << 5.0, 0.5, 0.0, 0.5, 2.0, 0.0, 0.0, 0.0, 3.0;
  const Eigen::Vector3d w(0.0, 2.0, 7.5);
  const Eigen::Vector3d z(0.05, 0.02, 0.1);
  const Eigen::MatrixXd b = flexwave::modal_structural_damping(m, w, z);
  ASSERT_EQ(b.rows(), 3);
  ASSERT_EQ(b.cols(), 3);
  EXPECT_EQ(b(0, 0), 0.0);  // rigid: omega 0
  EXPECT_DOUBLE_EQ(b(1, 1), 2.0 * 0.02 * 2.0 * 2.0);
  EXPECT_DOUBLE_EQ(b(2, 2), 2.0 * 0.1 * 7.5 * 3.0);
  EXPECT_EQ(b(0, 1), 0.0);
  EXPECT_EQ(b(1, 0), 0.0);
  // A single-dof oscillator with this b has the damping ratio b / (2 sqrt(k m)), k = w^2 m.
  EXPECT_NEAR(b(2, 2) / (2.0 * std::sqrt(7.5 * 7.5 * 3.0 * 3.0)), 0.1, 1e-15);
}

TEST(ModalDamping, BadInputIsAnInputError) {
  const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::Vector2d w(0.0, 1.0);
  using flexwave::modal_structural_damping;
  expect_input_error([&] { modal_structural_damping(m, w, Eigen::Vector3d(0, 0, 0)); },
                     "3 damping ratios for 2 modes");
  expect_input_error([&] { modal_structural_damping(m, Eigen::Vector3d(0, 1, 2), w); },
                     "3 dry frequencies");
  expect_input_error([&] { modal_structural_damping(Eigen::MatrixXd::Zero(2, 3), w, w); },
                     "not square");
  expect_input_error([&] { modal_structural_damping(m, w, Eigen::Vector2d(0.0, -0.01)); },
                     "mode 2: damping ratio -0.01 is not in [0, 1)");
  expect_input_error([&] { modal_structural_damping(m, w, Eigen::Vector2d(1.0, 0.0)); },
                     "mode 1: damping ratio 1 is not in [0, 1)");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_input_error([&] { modal_structural_damping(m, w, Eigen::Vector2d(nan, 0.0)); },
                     "mode 1: damping ratio");
  expect_input_error([&] { modal_structural_damping(m, Eigen::Vector2d(-1.0, 1.0), w * 0.0); },
                     "dry frequency -1");
}

TEST(WetFrequencies, InterpolationIsLinearInOmegaAndClampedOutside) {
  const Eigen::Vector3d omega(1.0, 2.0, 4.0);
  const std::vector<Eigen::MatrixXd> a = {Eigen::MatrixXd::Constant(2, 2, 10.0),
                                          Eigen::MatrixXd::Constant(2, 2, 20.0),
                                          Eigen::MatrixXd::Constant(2, 2, 0.0)};
  using flexwave::interpolate_added_mass;
  EXPECT_DOUBLE_EQ(interpolate_added_mass(omega, a, 1.25)(0, 1), 12.5);
  EXPECT_DOUBLE_EQ(interpolate_added_mass(omega, a, 2.0)(1, 0), 20.0);
  EXPECT_DOUBLE_EQ(interpolate_added_mass(omega, a, 3.0)(1, 1), 10.0);
  EXPECT_DOUBLE_EQ(interpolate_added_mass(omega, a, 0.1)(0, 0), 10.0);
  EXPECT_DOUBLE_EQ(interpolate_added_mass(omega, a, 9.0)(0, 0), 0.0);
  expect_input_error(
      [&] {
        interpolate_added_mass(omega, {a[0], a[1]}, 1.0);
      },
      "2 matrices for 3 frequencies");
  expect_input_error(
      [&] { interpolate_added_mass(omega, a, std::numeric_limits<double>::infinity()); },
      "non-finite");
}

TEST(WetFrequencies, OneDofWithConstantAddedMassHasTheClosedForm) {
  const double k = 4.0e5, m = 1.0e3, a0 = 500.0;
  const WetFrequencyInput in =
      linear_table(Eigen::MatrixXd::Constant(1, 1, m), Eigen::MatrixXd::Constant(1, 1, k),
                   Eigen::MatrixXd::Constant(1, 1, a0), Eigen::MatrixXd::Zero(1, 1),
                   Eigen::Vector3d(5.0, 10.0, 30.0));
  const auto r = flexwave::wet_natural_frequencies(in);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].converged) << r[0].message;
  EXPECT_TRUE(r[0].message.empty());
  EXPECT_EQ(r[0].mode, 0);
  EXPECT_DOUBLE_EQ(r[0].dry_omega, 20.0);
  EXPECT_NEAR(r[0].wet_omega, std::sqrt(k / (m + a0)), 1e-13 * r[0].wet_omega);
  EXPECT_FALSE(r[0].outside_table);
  EXPECT_LE(r[0].iterations, 2);  // the first solve is exact, the second confirms it
  EXPECT_NEAR(r[0].mac, 1.0, 1e-14);
  ASSERT_EQ(r[0].shape.size(), 1);
  EXPECT_NEAR(r[0].shape(0) * r[0].shape(0) * (m + a0), 1.0, 1e-13);  // v^T B v = 1
}

TEST(WetFrequencies, TwoDofFrequencyDependentAddedMassZeroesTheDeterminant) {
  Eigen::Matrix2d m, k, a0, a1;
  m << 2.0, 0.3, 0.3, 1.0;
  k << 8.0, -1.0, -1.0, 5.0;
  a0 << 0.5, 0.1, 0.1, 0.4;
  a1 << 0.1, 0.02, 0.02, 0.05;  // A grows with w: |w A'| < 2 (m + A), the fixed point contracts
  const WetFrequencyInput in = linear_table(m, k, a0, a1, Eigen::Vector3d(0.2, 1.5, 5.0));
  flexwave::WetFrequencyOptions o;
  o.tolerance = 1e-13;
  const auto r = flexwave::wet_natural_frequencies(in, o);
  ASSERT_EQ(r.size(), 2u);
  const double det_k = k.determinant();
  for (const auto& f : r) {
    EXPECT_TRUE(f.converged) << f.message;
    EXPECT_LT(f.iterations, 40);
    const double w = f.wet_omega;
    const Eigen::Matrix2d b = m + a0 + w * a1;  // A(w) evaluated directly, not from the table
    EXPECT_LT(std::abs((k - w * w * b).determinant() / det_k), 1e-10) << "mode " << f.mode;
    // The shape is the null vector of the impedance at w.
    EXPECT_LT(((k - w * w * b) * f.shape).norm(), 1e-10 * (k * f.shape).norm());
    EXPECT_FALSE(f.outside_table);
  }
  EXPECT_GT(std::abs(r[0].wet_omega - r[1].wet_omega), 0.1);
  EXPECT_GT(r[0].iterations, 2);  // A depends on w: more than one correction was needed
}

TEST(WetFrequencies, CoupledModesAreTrackedByMacNotByOrder) {
  // Dry: mode 0 at w^2 = 1 below mode 1 at w^2 = 1.2; the fluid adds much mass to mode 1 only,
  // so the wet mode 1 falls below the wet mode 0. A small coupling a01 mixes them.
  const Eigen::Matrix2d m = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d k, a;
  k << 1.0, 0.0, 0.0, 1.2;
  a << 0.0, 0.05, 0.05, 1.0;
  const WetFrequencyInput in =
      linear_table(m, k, a, Eigen::Matrix2d::Zero(), Eigen::Vector2d(0.1, 3.0));
  const auto r = flexwave::wet_natural_frequencies(in);
  ASSERT_EQ(r.size(), 2u);
  // det(K - l (M + A)) = (1 - l)(1.2 - 2 l) - (0.05 l)^2 = 0.
  const double qa = 2.0 - 0.0025, qb = -3.2, qc = 1.2;
  const double disc = std::sqrt(qb * qb - 4 * qa * qc);
  const double l_hi = (-qb + disc) / (2 * qa), l_lo = (-qb - disc) / (2 * qa);
  EXPECT_EQ(r[0].mode, 0);
  EXPECT_EQ(r[1].mode, 1);
  EXPECT_NEAR(r[0].wet_omega, std::sqrt(l_hi), 1e-12);
  EXPECT_NEAR(r[1].wet_omega, std::sqrt(l_lo), 1e-12);
  EXPECT_LT(r[1].wet_omega, r[0].wet_omega);
  for (const auto& f : r) {
    EXPECT_TRUE(f.converged) << f.message;
    EXPECT_GT(f.mac, 0.9);
    EXPECT_LE(f.mac, 1.0 + 1e-14);
    EXPECT_GT(std::abs(f.shape(f.mode)), std::abs(f.shape(1 - f.mode)));
  }
  // The two wet modes share each dry mode: mode 0's MAC with wet mode 0 plus its MAC with wet
  // mode 1 (= 1 - mac of mode 1's wet vector with e_0) is 1: check with the B-weighted formula.
  const Eigen::Matrix2d b = m + a;
  const double mac_01 = std::pow(r[1].shape.dot(b.col(0)), 2) / b(0, 0);
  EXPECT_NEAR(r[0].mac + mac_01, 1.0, 1e-12);
}

TEST(WetFrequencies, ModesWithoutStiffnessAreNotTrackedAndReportedWhenAsked) {
  // Mode 0: no stiffness (surge), mode 1: round-off stiffness, modes 2 and 3 elastic/hydrostatic.
  Eigen::MatrixXd m = Eigen::Vector4d(1.0, 1.0, 2.0, 1.0).asDiagonal();
  Eigen::MatrixXd k = Eigen::Vector4d(0.0, 1e-9, 5.0, 3.0).asDiagonal();
  WetFrequencyInput in = linear_table(m, k, 0.1 * Eigen::MatrixXd::Identity(4, 4),
                                      Eigen::MatrixXd::Zero(4, 4), Eigen::Vector2d(0.5, 4.0));
  auto r = flexwave::wet_natural_frequencies(in);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].mode, 2);
  EXPECT_EQ(r[1].mode, 3);
  EXPECT_NEAR(r[0].wet_omega, std::sqrt(5.0 / 2.1), 1e-12);
  EXPECT_NEAR(r[1].wet_omega, std::sqrt(3.0 / 1.1), 1e-12);
  in.modes = {0, 3};
  r = flexwave::wet_natural_frequencies(in);  // asked for: reported, not thrown
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].mode, 0);
  EXPECT_FALSE(r[0].converged);
  EXPECT_NE(r[0].message.find("no positive stiffness"), std::string::npos) << r[0].message;
  EXPECT_TRUE(r[1].converged);
}

TEST(WetFrequencies, RigidStartAndOutsideTableAreFlagged) {
  // A heave-like mode (dry omega 0) whose wet frequency lies above the table: A clamped at the
  // last value.
  const double k = 9.0, m = 1.0;
  WetFrequencyInput in;
  in.mass = Eigen::MatrixXd::Constant(1, 1, m);
  in.stiffness = Eigen::MatrixXd::Constant(1, 1, k);
  in.omega = Eigen::Vector2d(0.5, 1.0);
  in.added_mass = {Eigen::MatrixXd::Constant(1, 1, 3.0), Eigen::MatrixXd::Constant(1, 1, 0.44)};
  in.dry_omega = Eigen::VectorXd::Zero(1);
  const auto r = flexwave::wet_natural_frequencies(in);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].converged) << r[0].message;
  EXPECT_TRUE(r[0].outside_table);
  EXPECT_NEAR(r[0].wet_omega, std::sqrt(k / (m + 0.44)), 1e-12);
  EXPECT_EQ(r[0].dry_omega, 0.0);
}

TEST(WetFrequencies, NonConvergentFixedPointIsReportedNotThrown) {
  // 1 dof, A(w) = w^4 (tabulated finely on [0.5, 2]): at the root of w^2 (1 + w^4) = k the map
  // w -> sqrt(k / (1 + A(w))) has slope -2 A / (1 + A) < -1 (A = 2.07 at w = 1.2): the iteration
  // runs off into a cycle between the ends of the table.
  const double w_root = 1.2;
  const double k = w_root * w_root * (1.0 + std::pow(w_root, 4));
  WetFrequencyInput in;
  in.mass = Eigen::MatrixXd::Constant(1, 1, 1.0);
  in.stiffness = Eigen::MatrixXd::Constant(1, 1, k);
  in.omega = Eigen::VectorXd::LinSpaced(301, 0.5, 2.0);
  for (Eigen::Index i = 0; i < in.omega.size(); ++i)
    in.added_mass.push_back(Eigen::MatrixXd::Constant(1, 1, std::pow(in.omega(i), 4)));
  in.dry_omega = Eigen::VectorXd::Constant(1, std::sqrt(k));
  flexwave::WetFrequencyOptions o;
  o.max_iterations = 60;
  std::vector<flexwave::WetFrequency> r;
  ASSERT_NO_THROW(r = flexwave::wet_natural_frequencies(in, o));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].converged);
  EXPECT_EQ(r[0].iterations, 60);
  EXPECT_NE(r[0].message.find("no convergence in 60 iterations"), std::string::npos)
      << r[0].message;
  EXPECT_TRUE(std::isfinite(r[0].wet_omega));
}

TEST(WetFrequencies, BadInputIsAnInputError) {
  const Eigen::Matrix2d m = Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d k = Eigen::Vector2d(1.0, 2.0).asDiagonal();
  const WetFrequencyInput good =
      linear_table(m, k, Eigen::Matrix2d::Zero(), Eigen::Matrix2d::Zero(), Eigen::Vector2d(1, 2));
  using flexwave::wet_natural_frequencies;
  auto bad = good;
  bad.omega = Eigen::Vector2d(2.0, 2.0);
  expect_input_error([&] { wet_natural_frequencies(bad); }, "not strictly increasing");
  bad = good;
  bad.omega = Eigen::VectorXd();
  bad.added_mass.clear();
  expect_input_error([&] { wet_natural_frequencies(bad); }, "no frequency");
  bad = good;
  bad.added_mass.pop_back();
  expect_input_error([&] { wet_natural_frequencies(bad); }, "1 matrices for 2 frequencies");
  bad = good;
  bad.added_mass[1] = Eigen::Matrix3d::Zero();
  expect_input_error([&] { wet_natural_frequencies(bad); }, "added-mass matrix 2 is 3 x 3");
  bad = good;
  bad.stiffness(0, 1) = 0.5;  // asymmetric
  expect_input_error([&] { wet_natural_frequencies(bad); }, "not symmetric");
  flexwave::WetFrequencyOptions loose;
  loose.symmetry_tolerance = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(wet_natural_frequencies(bad, loose));
  bad = good;
  bad.modes = {2};
  expect_input_error([&] { wet_natural_frequencies(bad); }, "tracked mode 2 is not a mode");
  bad = good;
  bad.mass(1, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_input_error([&] { wet_natural_frequencies(bad); }, "non-finite");
  flexwave::WetFrequencyOptions o;
  o.max_iterations = 0;
  expect_input_error([&] { wet_natural_frequencies(good, o); }, "max_iterations");
}
