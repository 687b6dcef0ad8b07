#include "solver/linalg/SparseCholesky.hpp"

#include <cholmod.h>

#include "core/Error.hpp"

namespace flexwave {

struct SparseCholesky::Impl {
  Eigen::SparseMatrix<double> lower;
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  // Reused workspace of cholmod_solve2 (the partial solves run once per Lanczos step).
  cholmod_dense* x_ws = nullptr;
  cholmod_dense* y_ws = nullptr;
  cholmod_dense* e_ws = nullptr;
  ~Impl() {
    cholmod_free_dense(&x_ws, &common);
    cholmod_free_dense(&y_ws, &common);
    cholmod_free_dense(&e_ws, &common);
    cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
  }
  static cholmod_dense view(Eigen::Ref<Eigen::MatrixXd> b) {
    cholmod_dense d{};
    d.nrow = static_cast<std::size_t>(b.rows());
    d.ncol = static_cast<std::size_t>(b.cols());
    d.nzmax = d.nrow * d.ncol;
    d.d = static_cast<std::size_t>(b.outerStride());
    d.x = b.data();
    d.xtype = CHOLMOD_REAL;
    d.dtype = CHOLMOD_DOUBLE;
    return d;
  }
  void solve(int sys, Eigen::Ref<Eigen::MatrixXd> b) {
    cholmod_dense in = view(b);
    if (!cholmod_solve2(sys, factor, &in, nullptr, &x_ws, nullptr, &y_ws, &e_ws, &common))
      throw NumericalError("CHOLMOD solve failed");
    b = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(x_ws->x), b.rows(), b.cols());
  }
};

SparseCholesky::SparseCholesky(const Eigen::SparseMatrix<double>& a, const std::string& failure)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.lower = a.triangularView<Eigen::Lower>();
  s.lower.makeCompressed();
  cholmod_start(&s.common);
  s.common.supernodal = CHOLMOD_SUPERNODAL;
  s.common.print = 0;
  cholmod_sparse m{};
  m.nrow = m.ncol = static_cast<std::size_t>(s.lower.rows());
  m.nzmax = static_cast<std::size_t>(s.lower.nonZeros());
  m.p = s.lower.outerIndexPtr();
  m.i = s.lower.innerIndexPtr();
  m.x = s.lower.valuePtr();
  m.stype = -1;  // symmetric, lower triangle stored
  m.itype = CHOLMOD_INT;
  m.xtype = CHOLMOD_REAL;
  m.dtype = CHOLMOD_DOUBLE;
  m.sorted = 1;
  m.packed = 1;
  s.factor = cholmod_analyze(&m, &s.common);
  if (!s.factor) throw NumericalError("CHOLMOD could not analyse the matrix (out of memory?)");
  cholmod_factorize(&m, s.factor, &s.common);
  if (s.common.status != CHOLMOD_OK || s.factor->minor < s.factor->n)
    throw NumericalError("the Cholesky factorisation failed: " + failure);
}

SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

Eigen::Index SparseCholesky::rows() const { return impl_->lower.rows(); }

double SparseCholesky::rcond() const { return cholmod_rcond(impl_->factor, &impl_->common); }

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& b) const {
  if (b.rows() != rows()) throw NumericalError("SparseCholesky::solve: wrong right-hand side size");
  Eigen::MatrixXd x = b;
  if (x.cols() > 0) impl_->solve(CHOLMOD_A, x);
  return x;
}

void SparseCholesky::apply(Part part, Eigen::Ref<Eigen::MatrixXd> b) const {
  if (b.rows() != rows()) throw NumericalError("SparseCholesky::apply: wrong right-hand side size");
  if (b.cols() == 0) return;
  const int sys = part == Part::l_inverse    ? CHOLMOD_L
                  : part == Part::lt_inverse ? CHOLMOD_Lt
                  : part == Part::permute    ? CHOLMOD_P
                                             : CHOLMOD_Pt;
  impl_->solve(sys, b);
}

}  // namespace flexwave
