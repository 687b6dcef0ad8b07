// Sparse symmetric positive definite factorisation P A P^T = L L^T (CHOLMOD, supernodal, P the
// fill-reducing permutation), factorised once and solved for any number of right-hand sides. The
// project's only file that touches CHOLMOD (SparseCholesky.cpp): the modal analysis's
// shift-invert operator (the partial solves with L, L^T, P, P^T), the static solver and the
// smoothing systems of transfer/ all go through it.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <string>

namespace flexwave {

class SparseCholesky {
 public:
  // a: symmetric, n x n (only the lower triangle is read). Throws NumericalError with `failure`
  // (what a non-positive-definite a means to the caller) if the factorisation breaks down.
  explicit SparseCholesky(const Eigen::SparseMatrix<double>& a,
                          const std::string& failure = "the matrix is not positive definite");
  ~SparseCholesky();
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;

  Eigen::Index rows() const;
  // CHOLMOD's cheap reciprocal condition estimate (min / max diagonal of L)^2; about 1e-16 or
  // less means numerically singular.
  double rcond() const;
  // x = A^-1 b, b: rows() x m.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;

  // The factors one at a time, in place on b (rows() x m): L^-1, L^-T, P, P^T.
  enum class Part { l_inverse, lt_inverse, permute, unpermute };
  void apply(Part part, Eigen::Ref<Eigen::MatrixXd> b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flexwave
