#include "transfer/SmoothingSystem.hpp"

#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "core/Log.hpp"

namespace flexwave {

void SmoothingOptions::validate() const {
  if (!(alpha > 0) || !std::isfinite(alpha))
    throw InputError("smoothing options", "alpha must be positive and finite",
                     "give alpha > 0 (the seed uses 1)");
  if (!(beta >= 0) || !std::isfinite(beta))
    throw InputError("smoothing options", "beta must be >= 0 and finite",
                     "give beta >= 0 (0 for dense data, 1e-8..1e-7 for displacements)");
}

std::string SmoothingSummary::text() const {
  std::ostringstream s;
  s << data_points << " data points, " << elements << " macroelements, " << dofs << " dofs ("
    << independent_dofs << " independent, " << relations << " constraint relations; "
    << interface.clusters << " shared points, " << interface.fold_pairs << " fold pairs, "
    << interface.smooth_pairs << " smooth pairs, " << interface.degenerate_nodes
    << " collapsed nodes), factorised in " << seconds << " s";
  return s.str();
}

Eigen::SparseMatrix<double> evaluation_matrix(const SmoothingMesh& mesh,
                                              const ParametricPoints& points) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(points.size()) * 9);
  for (int q = 0; q < points.size(); ++q) {
    const auto ev = mesh.evaluate(points.patch[static_cast<std::size_t>(q)],
                                  points.uv[static_cast<std::size_t>(q)]);
    for (int i = 0; i < 9; ++i)
      if (ev.row(i) != 0) t.emplace_back(q, ev.dofs[static_cast<std::size_t>(i)], ev.row(i));
  }
  Eigen::SparseMatrix<double> e(points.size(), mesh.dof_count());
  e.setFromTriplets(t.begin(), t.end());
  return e;
}

namespace {

// Throws InputError naming the first macroelement of the mesh that no data point touches.
void check_every_element_has_data(const SmoothingMesh& mesh, const ParametricPoints& data) {
  std::vector<int> touched(static_cast<std::size_t>(mesh.element_count()), 0);
  for (int q = 0; q < data.size(); ++q)
    for (int e : mesh.elements_touching(data.patch[static_cast<std::size_t>(q)],
                                        data.uv[static_cast<std::size_t>(q)]))
      ++touched[static_cast<std::size_t>(e)];
  for (int e = 0; e < mesh.element_count(); ++e)
    if (touched[static_cast<std::size_t>(e)] == 0)
      throw InputError(mesh.element_label(e), "has no data point and beta = 0",
                       "use a coarser smoothing mesh or a small curvature penalty beta > 0");
}

// The penalty stiffness (dofs x dofs): alpha times the gradient penalty plus beta times the
// curvature penalty of every triangle, weighted per options.weights.
Eigen::SparseMatrix<double> penalty_matrix(const SmoothingMesh& mesh,
                                           const SmoothingOptions& options) {
  const double omega = mesh.total_area();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(mesh.element_count()) * 4 * 81);
  for (int e = 0; e < mesh.element_count(); ++e) {
    const double oe = mesh.element_area(e);
    const double ca = options.weights == PenaltyWeights::area_fraction ? oe / omega : 1.0;
    const double cb = options.weights == PenaltyWeights::area_fraction ? oe * oe / omega : oe;
    for (int tri = 0; tri < 4; ++tri) {
      const SmoothingTriangle st = mesh.triangle(e, tri);
      SmoothingTriangle::Matrix k = options.alpha * ca * st.gradient_penalty();
      if (options.beta > 0) k += options.beta * cb * st.curvature_penalty();
      const auto tn = mesh.triangle_nodes(e, tri);
      for (int a = 0; a < 9; ++a)
        for (int b = 0; b < 9; ++b)
          t.emplace_back(3 * tn[static_cast<std::size_t>(a / 3)] + a % 3,
                         3 * tn[static_cast<std::size_t>(b / 3)] + b % 3, k(a, b));
    }
  }
  Eigen::SparseMatrix<double> k(mesh.dof_count(), mesh.dof_count());
  k.setFromTriplets(t.begin(), t.end());
  return k;
}

// Throws InputError where the reciprocal condition estimate rcond of the factorised system shows
// that the data do not determine the smoothed field.
void check_conditioning(double rcond) {
  if (!(rcond < 1e-12)) return;
  std::ostringstream what;
  what << "the data points do not determine the smoothed field on this smoothing mesh "
          "(reciprocal condition estimate "
       << rcond
       << "): with beta = 0 the gradient penalty leaves the C1 quadratic splines of the "
          "cross-diagonal mesh free, and data only at the macroelements' nodes (a 1-to-1 mesh) "
          "do not fix them";
  throw InputError("smoothing", what.str(),
                   "use a small curvature penalty beta > 0 (1e-8 for displacements) or a "
                   "coarser smoothing mesh");
}

}  // namespace

SmoothingSystem::SmoothingSystem(SmoothingMesh mesh, const ParametricPoints& data,
                                 const SmoothingOptions& options,
                                 const Eigen::SparseMatrix<double>& extra)
    : mesh_(std::move(mesh)) {
  options.validate();
  const Stopwatch clock;
  const int n = mesh_.dof_count();
  const int nd = data.size();
  if (nd == 0) throw InputError("smoothing", "there are no data points", "give the data to smooth");
  if (extra.size() != 0 && (extra.rows() != n || extra.cols() != n))
    throw InputError("smoothing", "the extra stiffness has the wrong size");
  if (options.beta == 0 && extra.nonZeros() == 0) check_every_element_has_data(mesh_, data);
  s_ = evaluation_matrix(mesh_, data);

  Eigen::SparseMatrix<double> k = penalty_matrix(mesh_, options);
  k += (1.0 / nd) * Eigen::SparseMatrix<double>(s_.transpose() * s_);
  if (extra.nonZeros() > 0) k += extra;

  relations_ = interface_relations(mesh_, &summary_.interface);
  constraints_ = std::make_unique<NodalConstraints>(n, relations_);
  const Eigen::SparseMatrix<double>& tr = constraints_->transform();
  const Eigen::SparseMatrix<double> kr = tr.transpose() * k * tr;
  try {
    factor_ = std::make_unique<SparseCholesky>(kr);
  } catch (const NumericalError&) {
    throw NumericalError(
        "the smoothing system is singular: the data do not determine the field on the smoothing "
        "mesh (too few or badly placed points); use a coarser smoothing mesh or beta > 0");
  }

  summary_.rcond = factor_->rcond();
  check_conditioning(summary_.rcond);
  summary_.data_points = nd;
  summary_.elements = mesh_.element_count();
  summary_.dofs = n;
  summary_.independent_dofs = constraints_->independent_count();
  summary_.relations = static_cast<int>(relations_.size());
  const Eigen::MatrixXd probe = tr * Eigen::MatrixXd::Random(tr.cols(), 2);
  summary_.max_constraint_residual = constraints_->max_residual(relations_, probe);
  summary_.seconds = clock.seconds();
}

Eigen::MatrixXd SmoothingSystem::solve(const Eigen::MatrixXd& rhs) const {
  const Eigen::SparseMatrix<double>& tr = constraints_->transform();
  return tr * factor_->solve(tr.transpose() * rhs);
}

Eigen::MatrixXd SmoothingSystem::smooth(const Eigen::MatrixXd& values) const {
  if (values.rows() != s_.rows())
    throw InputError("smoothing", "the data have the wrong number of rows",
                     "give one row per data point");
  return solve((1.0 / static_cast<double>(s_.rows())) * (s_.transpose() * values));
}

}  // namespace flexwave
