#include "solver/structure/StaticSolver.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "core/Error.hpp"
#include "solver/linalg/SparseCholesky.hpp"
#include "solver/structure/ModalAnalysis.hpp"

namespace flexwave {

std::array<int, 6> determinate_support(const ShellModel& model) {
  const Eigen::MatrixX3d& x = model.fe_nodes;
  const Eigen::Index n = x.rows();
  if (n < 3) throw InputError("static analysis", "the model has fewer than three nodes");
  Eigen::Index a = 0, b = 0, c = 0;
  for (Eigen::Index i = 1; i < n; ++i)  // lexicographically smallest node
    if (x(i, 0) < x(a, 0) || (x(i, 0) == x(a, 0) && x(i, 1) < x(a, 1)) ||
        (x(i, 0) == x(a, 0) && x(i, 1) == x(a, 1) && x(i, 2) < x(a, 2)))
      a = i;
  (x.rowwise() - x.row(a)).rowwise().squaredNorm().maxCoeff(&b);
  const Eigen::Vector3d ab = (x.row(b) - x.row(a)).transpose();
  double best = -1.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = ab.cross((x.row(i) - x.row(a)).transpose()).squaredNorm();
    if (d > best) best = d, c = i;
  }
  const Eigen::Vector3d normal = ab.cross((x.row(c) - x.row(a)).transpose());
  if (!(normal.norm() > 1e-9 * ab.squaredNorm()))
    throw InputError("static analysis", "the model's nodes are collinear",
                     "a shell model needs nodes off one line");
  int along = 0, across = 0;
  ab.cwiseAbs().maxCoeff(&along);
  normal.cwiseAbs().maxCoeff(&across);
  std::array<int, 6> s{};
  const int na = static_cast<int>(a), nb = static_cast<int>(b), nc = static_cast<int>(c);
  s[0] = 6 * na, s[1] = 6 * na + 1, s[2] = 6 * na + 2;
  int k = 3;
  for (int d = 0; d < 3; ++d)
    if (d != along) s[static_cast<std::size_t>(k++)] = 6 * nb + d;
  s[5] = 6 * nc + across;
  return s;
}

FreeBodyStaticResult solve_free_body_static(const ShellModel& model, const Eigen::VectorXd& load,
                                            bool inertia_relief) {
  const int n = model.dof_count();
  if (load.size() != n)
    throw InputError("static analysis", "the load has " + std::to_string(load.size()) +
                                            " entries, the model " + std::to_string(n) + " dofs");
  FreeBodyStaticResult r;
  const Eigen::MatrixXd rigid = rigid_body_modes(model);
  r.load_resultant = rigid.transpose() * load;
  r.acceleration.setZero();
  r.applied = load;
  if (inertia_relief) {
    const Eigen::MatrixXd mr = model.mass * rigid;
    const Eigen::Matrix<double, 6, 6> m6 = rigid.transpose() * mr;
    Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(m6);
    if (!lu.isInvertible() || !(m6.diagonal().head<3>().minCoeff() > 0.0))
      throw InputError("static analysis", "inertia relief needs a model with mass",
                       "give the element sets a density");
    r.acceleration = lu.solve(r.load_resultant);
    r.applied -= mr * r.acceleration;
  }

  // The support: rows and columns of its dofs replaced by a unit-scaled identity.
  r.support = determinate_support(model);
  {
    const Eigen::Matrix<double, 6, 6> rs = [&] {
      Eigen::Matrix<double, 6, 6> m;
      for (int i = 0; i < 6; ++i) m.row(i) = rigid.row(r.support[static_cast<std::size_t>(i)]);
      return m;
    }();
    const double length =
        (model.fe_nodes.colwise().maxCoeff() - model.fe_nodes.colwise().minCoeff()).norm();
    Eigen::Matrix<double, 6, 6> scaled = rs;
    scaled.rightCols<3>() /= length;
    const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(scaled);
    if (!(svd.singularValues()(5) > 1e-6 * svd.singularValues()(0)))
      throw InputError("static analysis", "no statically determinate support found",
                       "the model's nodes must span a plane");
  }
  std::vector<char> fixed(static_cast<std::size_t>(n), 0);
  for (int d : r.support) fixed[static_cast<std::size_t>(d)] = 1;
  SparseMatrix k = model.stiffness;
  const double diag = k.diagonal().cwiseAbs().mean();
  for (int col = 0; col < k.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(k, col); it; ++it)
      if (fixed[static_cast<std::size_t>(it.row())] || fixed[static_cast<std::size_t>(col)])
        it.valueRef() = it.row() == col ? diag : 0.0;
  Eigen::VectorXd rhs = r.applied;
  for (int d : r.support) rhs(d) = 0.0;
  const SparseCholesky chol(
      k,
      "the supported stiffness is not positive definite: the model has a mechanism (a part or a "
      "degree of freedom without stiffness)");
  r.displacement = chol.solve(rhs);
  for (int d : r.support) r.displacement(d) = 0.0;
  const Eigen::VectorXd residual = model.stiffness * r.displacement - r.applied;
  for (int i = 0; i < 6; ++i) r.reactions(i) = residual(r.support[static_cast<std::size_t>(i)]);
  return r;
}

}  // namespace flexwave
