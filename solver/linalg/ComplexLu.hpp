// Dense complex LU factorisation with partial pivoting (LAPACK through OpenBLAS, threaded):
// factorise once per frequency, solve for every right-hand side. The only file that calls LAPACK.
//
// Two precisions:
// - double: zgetrf / zgetrs, the factors of the matrix in double precision;
// - mixed (the default of the panel solver): the matrix rounded to single precision and factorised
//   by cgetrf (about half the time of zgetrf), each solution refined in double precision against
//   the double matrix, x += A_32^-1 (b - A x), until the residual of every column is below
//   ||x||_inf ||A||_inf eps_64 sqrt(n), the stopping rule of LAPACK's zcgesv (Langou et al. 2006,
//   "Exploiting the performance of 32 bit floating point arithmetic in obtaining 64 bit accuracy",
//   and the zcgesv documentation). The result has the backward error of a double factorisation;
//   where refinement does not converge in 30 sweeps (condition number near 1 / eps_32), or the
//   single factorisation breaks down, the matrix is factorised in double precision after all, as
//   zcgesv does, so mixed never gives a less accurate answer, only a slower one.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace flexwave {

enum class LuPrecision { double_precision, mixed };

class ComplexLu {
 public:
  // Takes the matrix (n x n) and factorises it. transposed: the matrix given is A^T (the assembly
  // writes rows of A as contiguous columns) and solve() still solves A X = B. Throws
  // NumericalError if it is singular or holds a non-finite entry.
  explicit ComplexLu(Eigen::MatrixXcd a, bool transposed = false,
                     LuPrecision precision = LuPrecision::double_precision);
  // Solves A X = B in place (B: n x m). In mixed precision it may switch the object to the double
  // factorisation (see above), hence not const.
  void solve(Eigen::MatrixXcd& b);
  Eigen::Index size() const { return a_.rows(); }
  // Reciprocal condition estimate (LAPACK zgecon, or cgecon on the single factors) of the matrix
  // given, in the 1-norm (that of A in the infinity norm when transposed), for the summary.
  double reciprocal_condition() const { return rcond_; }
  // Mixed precision: the largest number of refinement sweeps any solve took, and whether the
  // object fell back to the double factorisation.
  int refinement_sweeps() const { return max_sweeps_; }
  bool uses_double_factors() const { return !mixed_; }

 private:
  void factorise_double();  // a_ -> its double LU factors, in place
  // Double: the LU factors. Mixed: the matrix itself (for the residuals).
  Eigen::MatrixXcd a_;
  Eigen::Matrix<std::complex<float>, Eigen::Dynamic, Eigen::Dynamic> lu32_;  // mixed only
  std::vector<int> pivots_;
  bool transposed_ = false;
  bool mixed_ = false;
  double anorm_1_ = 0.0;   // 1-norm of the matrix given
  double anorm_op_ = 0.0;  // infinity norm of the operator A solved (refinement's rule)
  double rcond_ = 0.0;
  int max_sweeps_ = 0;
};

}  // namespace flexwave
