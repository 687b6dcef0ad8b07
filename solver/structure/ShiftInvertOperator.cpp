#include "solver/structure/ShiftInvertOperator.hpp"

#include <Eigen/QR>

#include "core/Error.hpp"
#include "solver/linalg/SparseCholesky.hpp"

namespace flexwave {

struct ShiftInvertOperator::Impl {
  Eigen::SparseMatrix<double> m;      // mass (full storage)
  Eigen::SparseMatrix<double> lower;  // lower triangle of K - sigma M
  std::unique_ptr<SparseCholesky> factor;
  Eigen::MatrixXd y_deflate;  // n x k orthonormal, or empty
  mutable Eigen::VectorXd t1, t2;
};

ShiftInvertOperator::ShiftInvertOperator(const Eigen::SparseMatrix<double>& k,
                                         const Eigen::SparseMatrix<double>& m, double sigma)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.m = m;
  s.lower = Eigen::SparseMatrix<double>(k - sigma * m).triangularView<Eigen::Lower>();
  s.factor = std::make_unique<SparseCholesky>(
      s.lower,
      "K - sigma M is not positive definite: the model has a mechanism (a part or a degree of "
      "freedom with neither stiffness nor mass), or the shift is not negative");
  s.t1.resize(s.lower.rows());
  s.t2.resize(s.lower.rows());
}

ShiftInvertOperator::~ShiftInvertOperator() = default;
ShiftInvertOperator::ShiftInvertOperator(ShiftInvertOperator&&) noexcept = default;
ShiftInvertOperator& ShiftInvertOperator::operator=(ShiftInvertOperator&&) noexcept = default;

Eigen::Index ShiftInvertOperator::rows() const { return impl_->lower.rows(); }

void ShiftInvertOperator::perform_op(const double* x_in, double* y_out) const {
  using P = SparseCholesky::Part;
  const Impl& s = *impl_;
  const Eigen::Index n = rows();
  Eigen::Map<const Eigen::VectorXd> x(x_in, n);
  Eigen::Map<Eigen::VectorXd> y(y_out, n);
  s.t1 = x;
  if (s.y_deflate.cols() > 0) s.t1 -= s.y_deflate * (s.y_deflate.transpose() * s.t1);
  s.factor->apply(P::lt_inverse, s.t1);  // L^-T
  s.factor->apply(P::unpermute, s.t1);   // P^T
  s.t2.noalias() = s.m * s.t1;           // M
  s.factor->apply(P::permute, s.t2);     // P
  s.factor->apply(P::l_inverse, s.t2);   // L^-1
  if (s.y_deflate.cols() > 0) s.t2 -= s.y_deflate * (s.y_deflate.transpose() * s.t2);
  y = s.t2;
}

void ShiftInvertOperator::deflate(const Eigen::MatrixXd& vectors) {
  using P = SparseCholesky::Part;
  Impl& s = *impl_;
  // L^T P r = L^-1 P (K - sigma M) r.
  Eigen::MatrixXd y(vectors.rows(), vectors.cols());
  for (Eigen::Index j = 0; j < vectors.cols(); ++j)
    y.col(j) = s.lower.selfadjointView<Eigen::Lower>() * vectors.col(j);
  s.factor->apply(P::permute, y);
  s.factor->apply(P::l_inverse, y);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(y);
  s.y_deflate = qr.householderQ() * Eigen::MatrixXd::Identity(y.rows(), y.cols());
}

Eigen::MatrixXd ShiftInvertOperator::to_physical(const Eigen::MatrixXd& y) const {
  using P = SparseCholesky::Part;
  Eigen::MatrixXd out = y;
  impl_->factor->apply(P::lt_inverse, out);
  impl_->factor->apply(P::unpermute, out);
  return out;
}

}  // namespace flexwave
