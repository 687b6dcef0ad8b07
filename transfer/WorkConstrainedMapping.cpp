#include "transfer/WorkConstrainedMapping.hpp"

#include <Eigen/QR>

namespace flexwave {

void WorkConstrainedMapping::constrain(const Eigen::MatrixXd& h) {
  const double tolerance = options().constraint_tolerance;
  const double hmax = h.rows() ? h.rowwise().norm().maxCoeff() : 0.0;
  for (int i = 0; i < h.rows(); ++i)
    if (hmax > 0 && h.row(i).norm() > tolerance * hmax) kept_.push_back(i);
  const auto kept = static_cast<Eigen::Index>(kept_.size());
  h_.resize(kept, h.cols());
  weights_.resize(kept, fluid_weights().cols());
  for (Eigen::Index k = 0; k < kept; ++k) {
    h_.row(k) = h.row(kept_[static_cast<std::size_t>(k)]);
    weights_.row(k) = fluid_weights().row(kept_[static_cast<std::size_t>(k)]);
  }
  PressureMappingSummary& summary = mutable_summary();
  summary.constrained_modes = static_cast<int>(kept);
  if (kept_.empty()) return;
  y_ = system().solve(h_.transpose());
  const Eigen::MatrixXd s = h_ * y_;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(s);
  cod.setThreshold(tolerance);
  schur_pinv_ = cod.pseudoInverse();
  summary.constraint_rank = static_cast<int>(cod.rank());
}

Eigen::MatrixXd WorkConstrainedMapping::dofs(const Eigen::MatrixXd& pressures) const {
  Eigen::MatrixXd d = system().solve(data_rhs(pressures));
  if (kept_.empty()) return d;
  Eigen::MatrixXd ff(static_cast<Eigen::Index>(kept_.size()), pressures.cols());
  for (Eigen::Index k = 0; k < ff.rows(); ++k) ff.row(k) = weights_.row(k) * pressures;
  d -= y_ * (schur_pinv_ * (h_ * d - ff));
  return d;
}

}  // namespace flexwave
