// ComplexLu: the LAPACK LU of the influence matrix (zgetrf / zgetrs / zgecon, or cgetrf with
// refinement in double), plain or transposed,
// and its refusal of a matrix with a non-finite entry.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/QR>

#include <cmath>
#include <limits>

#include "core/Error.hpp"
#include "solver/linalg/ComplexLu.hpp"

namespace {

Eigen::MatrixXcd test_matrix(int n) {
  Eigen::MatrixXcd a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = {std::sin(1.0 + i + 3.0 * j), std::cos(2.0 * i - j)};
  a.diagonal().array() += 2.0 * n;
  return a;
}

}  // namespace

TEST(ComplexLu, SolvesPlainAndTransposedSystems) {
  const int n = 40;
  const Eigen::MatrixXcd a = test_matrix(n);
  const Eigen::MatrixXcd x = Eigen::MatrixXcd::Random(n, 3);
  Eigen::MatrixXcd b = a * x;
  flexwave::ComplexLu(a, false).solve(b);
  EXPECT_LT((b - x).norm() / x.norm(), 1e-13);
  Eigen::MatrixXcd bt = a.transpose() * x;
  flexwave::ComplexLu(a, true).solve(bt);  // the transposed system A^T x = b
  EXPECT_LT((bt - x).norm() / x.norm(), 1e-13);
}

TEST(ComplexLu, ConditionEstimateWithinAFactorOfTheTrueOne) {
  const Eigen::MatrixXcd a = test_matrix(30);
  const double norm1 = a.cwiseAbs().colwise().sum().maxCoeff();
  const double inv_norm1 = a.inverse().cwiseAbs().colwise().sum().maxCoeff();
  const double rcond = 1.0 / (norm1 * inv_norm1);
  const flexwave::ComplexLu lu(a, false);
  EXPECT_GT(lu.reciprocal_condition(), 0.3 * rcond);
  EXPECT_LT(lu.reciprocal_condition(), 3.0 * rcond);
}

TEST(ComplexLu, RefusesNonFiniteEntries) {
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Eigen::MatrixXcd a = test_matrix(20);
    a(7, 13) = {0.0, bad};
    EXPECT_THROW(flexwave::ComplexLu(a, false), flexwave::NumericalError) << bad;
  }
}

// Mixed precision (cgetrf + refinement in double against the double matrix): the double
// backward error, plain and transposed, after a few refinement sweeps.
TEST(ComplexLu, MixedPrecisionReachesTheDoubleAccuracy) {
  const int n = 60;
  const Eigen::MatrixXcd a = test_matrix(n);
  const Eigen::MatrixXcd x = Eigen::MatrixXcd::Random(n, 4);
  for (bool transposed : {false, true}) {
    Eigen::MatrixXcd b = transposed ? Eigen::MatrixXcd(a.transpose() * x) : Eigen::MatrixXcd(a * x);
    flexwave::ComplexLu lu(a, transposed, flexwave::LuPrecision::mixed);
    lu.solve(b);
    EXPECT_LT((b - x).norm() / x.norm(), 1e-13) << transposed;
    EXPECT_FALSE(lu.uses_double_factors());
    EXPECT_GE(lu.refinement_sweeps(), 1);  // the single solve alone is only 1e-7 accurate
    EXPECT_LE(lu.refinement_sweeps(), 5);
  }
}

// A condition number beyond 1 / eps_32 (1e10 here): refinement cannot converge, the object falls
// back to the double factorisation and gives the double answer (backward error ~ eps_64).
TEST(ComplexLu, MixedPrecisionFallsBackToDoubleWhenIllConditioned) {
  const int n = 40;
  const Eigen::MatrixXcd q1 = Eigen::MatrixXcd::Random(n, n).householderQr().householderQ();
  const Eigen::MatrixXcd q2 = Eigen::MatrixXcd::Random(n, n).householderQr().householderQ();
  Eigen::VectorXd s(n);
  for (int i = 0; i < n; ++i) s[i] = std::pow(1e-10, static_cast<double>(i) / (n - 1));
  const Eigen::MatrixXcd a = q1 * s.cast<std::complex<double>>().asDiagonal() * q2.adjoint();
  const Eigen::MatrixXcd x = Eigen::MatrixXcd::Random(n, 2);
  const Eigen::MatrixXcd b0 = a * x;
  Eigen::MatrixXcd b = b0;
  flexwave::ComplexLu lu(a, false, flexwave::LuPrecision::mixed);
  lu.solve(b);
  EXPECT_TRUE(lu.uses_double_factors());
  const double backward = (a * b - b0).norm() / (a.norm() * b.norm());
  EXPECT_LT(backward, 1e-14);
  EXPECT_LT(lu.reciprocal_condition(), 1e-8);
}
