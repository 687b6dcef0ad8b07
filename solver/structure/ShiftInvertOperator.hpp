// The shift-invert operator of the free-vibration problem K x = lambda M x in symmetric standard
// form, for Spectra's SymEigsSolver. With P (K - sigma M) P^T = L L^T (sigma < 0, so the matrix is
// SPD even though K is singular and M may be singular; CHOLMOD supernodal Cholesky, P the
// fill-reducing permutation):
//     C = L^-1 P M P^T L^-T,   C y = mu y  <=>  K x = lambda M x,  x = P^T L^-T y,
//     mu = 1 / (lambda - sigma)  (largest mu = lowest lambda).
// Unlike the regular-inverse generalized form, no product with K - sigma M is needed per step.
// Known eigenvectors (the rigid modes of a free structure) can be deflated: the operator is then
// Q C Q with Q = I - Y Y^T, Y an orthonormal basis of their images L^T P r.
// The factorisation is solver/linalg/SparseCholesky (CHOLMOD).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

namespace flexwave {

class ShiftInvertOperator {
 public:
  using Scalar = double;
  // Factorises K - sigma M. Throws NumericalError if it is not positive definite (a mechanism:
  // a dof with neither stiffness nor mass, or sigma >= 0).
  ShiftInvertOperator(const Eigen::SparseMatrix<double>& k, const Eigen::SparseMatrix<double>& m,
                      double sigma);
  ~ShiftInvertOperator();
  ShiftInvertOperator(ShiftInvertOperator&&) noexcept;
  ShiftInvertOperator& operator=(ShiftInvertOperator&&) noexcept;

  Eigen::Index rows() const;
  Eigen::Index cols() const { return rows(); }
  // y = Q C Q x (Q = I without deflation).
  void perform_op(const double* x_in, double* y_out) const;
  // Removes these eigenvectors of the pencil (columns, physical dofs) from the operator.
  void deflate(const Eigen::MatrixXd& vectors);
  // x = P^T L^-T y for each column: eigenvectors of C to those of the pencil, (K - sigma
  // M)-orthonormal.
  Eigen::MatrixXd to_physical(const Eigen::MatrixXd& y) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flexwave
