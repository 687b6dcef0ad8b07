#include "solver/linalg/ComplexLu.hpp"

#include <cblas.h>
#include <lapacke.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/Error.hpp"

namespace flexwave {

namespace {

using cf = std::complex<float>;
using MatrixXcf = Eigen::Matrix<cf, Eigen::Dynamic, Eigen::Dynamic>;

constexpr int kMaxSweeps = 30;  // zcgesv's ITERMAX

// |re| + |im|, the modulus LAPACK's izamax ranks by.
double abs1(const std::complex<double>& z) { return std::abs(z.real()) + std::abs(z.imag()); }

}  // namespace

ComplexLu::ComplexLu(Eigen::MatrixXcd a, bool transposed, LuPrecision precision)
    : a_(std::move(a)), transposed_(transposed), mixed_(precision == LuPrecision::mixed) {
  const lapack_int n = static_cast<lapack_int>(a_.rows());
  pivots_.resize(static_cast<std::size_t>(n));
  // 1-norm through |z|^2 (std::abs calls hypot, 8x slower at N = 4000); it also catches NaN and
  // inf, so the LAPACKE wrappers' own scan of the matrix is skipped (the _work variants).
  // Columns in parallel (the serial pass cost 0.13 s of a 3 s frequency at N = 3872); a NaN
  // anywhere makes the sum of the column sums NaN.
  Eigen::VectorXd column_sums(n);
#pragma omp parallel for schedule(static)
  for (lapack_int j = 0; j < n; ++j) column_sums[j] = a_.col(j).cwiseAbs2().cwiseSqrt().sum();
  anorm_1_ = std::isfinite(column_sums.sum()) ? column_sums.maxCoeff()
                                              : std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(anorm_1_))
    throw NumericalError("the influence matrix has a non-finite entry (norm " +
                         std::to_string(anorm_1_) + ")");
  if (!mixed_) {
    factorise_double();
    return;
  }
  // The operator's infinity norm: the 1-norm of the matrix given when that is A^T.
  anorm_op_ = transposed_ ? anorm_1_ : a_.cwiseAbs2().cwiseSqrt().rowwise().sum().maxCoeff();
  lu32_.resize(n, n);
#pragma omp parallel for schedule(static)
  for (lapack_int j = 0; j < n; ++j) lu32_.col(j) = a_.col(j).cast<cf>();
  const lapack_int info =
      LAPACKE_cgetrf_work(LAPACK_COL_MAJOR, n, n,
                          reinterpret_cast<lapack_complex_float*>(lu32_.data()), n, pivots_.data());
  const float anorm32 = static_cast<float>(anorm_1_);
  if (info != 0 || !std::isfinite(anorm32)) {  // single breaks down: double after all
    lu32_.resize(0, 0);
    mixed_ = false;
    factorise_double();
    return;
  }
  std::vector<lapack_complex_float> work(2 * static_cast<std::size_t>(n));
  std::vector<float> rwork(2 * static_cast<std::size_t>(n));
  float rcond32 = 0.0f;
  LAPACKE_cgecon_work(LAPACK_COL_MAJOR, '1', n,
                      reinterpret_cast<const lapack_complex_float*>(lu32_.data()), n, anorm32,
                      &rcond32, work.data(), rwork.data());
  rcond_ = rcond32;
}

void ComplexLu::factorise_double() {
  const lapack_int n = static_cast<lapack_int>(a_.rows());
  auto* data = reinterpret_cast<lapack_complex_double*>(a_.data());
  const lapack_int info = LAPACKE_zgetrf_work(LAPACK_COL_MAJOR, n, n, data, n, pivots_.data());
  if (info != 0)
    throw NumericalError("the influence matrix is singular (zgetrf info " + std::to_string(info) +
                         "): check the panel mesh, or an irregular frequency without the lid");
  std::vector<lapack_complex_double> work(2 * static_cast<std::size_t>(n));
  std::vector<double> rwork(2 * static_cast<std::size_t>(n));
  LAPACKE_zgecon_work(LAPACK_COL_MAJOR, '1', n, data, n, anorm_1_, &rcond_, work.data(),
                      rwork.data());
}

void ComplexLu::solve(Eigen::MatrixXcd& b) {
  const lapack_int n = static_cast<lapack_int>(a_.rows());
  const lapack_int m = static_cast<lapack_int>(b.cols());
  if (b.rows() != n) throw NumericalError("ComplexLu::solve: right-hand side of the wrong size");
  const char trans = transposed_ ? 'T' : 'N';
  if (mixed_) {
    MatrixXcf d32 = b.cast<cf>();
    auto solve32 = [&](MatrixXcf& r) {
      const lapack_int info =
          LAPACKE_cgetrs_work(LAPACK_COL_MAJOR, trans, n, m,
                              reinterpret_cast<const lapack_complex_float*>(lu32_.data()), n,
                              pivots_.data(), reinterpret_cast<lapack_complex_float*>(r.data()), n);
      if (info != 0) throw NumericalError("cgetrs failed, info " + std::to_string(info));
    };
    solve32(d32);
    Eigen::MatrixXcd x = d32.cast<std::complex<double>>();
    Eigen::MatrixXcd r(n, m);
    const double tolerance =
        anorm_op_ * std::numeric_limits<double>::epsilon() * std::sqrt(static_cast<double>(n));
    const std::complex<double> one = 1.0, minus_one = -1.0;
    for (int sweep = 0; sweep <= kMaxSweeps; ++sweep) {
      r = b;  // r = b - A x
      cblas_zgemm(CblasColMajor, transposed_ ? CblasTrans : CblasNoTrans, CblasNoTrans, n, m, n,
                  &minus_one, a_.data(), n, x.data(), n, &one, r.data(), n);
      bool converged = r.allFinite();
      for (lapack_int c = 0; c < m && converged; ++c) {
        double rmax = 0.0, xmax = 0.0;
        for (lapack_int i = 0; i < n; ++i) {
          rmax = std::max(rmax, abs1(r(i, c)));
          xmax = std::max(xmax, abs1(x(i, c)));
        }
        converged = rmax <= xmax * tolerance;
      }
      if (converged) {
        max_sweeps_ = std::max(max_sweeps_, sweep);
        b = std::move(x);
        return;
      }
      if (sweep == kMaxSweeps || !r.allFinite()) break;
      d32 = r.cast<cf>();
      solve32(d32);
      x += d32.cast<std::complex<double>>();
    }
    // No convergence: the condition number is too large for single precision.
    lu32_.resize(0, 0);
    mixed_ = false;
    factorise_double();
  }
  const lapack_int info = LAPACKE_zgetrs_work(
      LAPACK_COL_MAJOR, trans, n, m, reinterpret_cast<const lapack_complex_double*>(a_.data()), n,
      pivots_.data(), reinterpret_cast<lapack_complex_double*>(b.data()), n);
  if (info != 0) throw NumericalError("zgetrs failed, info " + std::to_string(info));
}

}  // namespace flexwave
