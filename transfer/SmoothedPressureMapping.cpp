#include "transfer/SmoothedPressureMapping.hpp"

#include <algorithm>

#include "core/Error.hpp"
#include "transfer/MappingChecks.hpp"

namespace flexwave {

namespace {

// n_nodes x n_dofs: the field at the wetted nodes (located as `located`, in the order of
// `wetted`), zero rows for the other nodes.
Eigen::SparseMatrix<double> node_evaluation(const SmoothingMesh& mesh,
                                            const ParametricPoints& located,
                                            const std::vector<int>& wetted, int node_count) {
  const Eigen::SparseMatrix<double> ew = evaluation_matrix(mesh, located);
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t k = 0; k < wetted.size(); ++k)
    t.emplace_back(wetted[k], static_cast<int>(k), 1.0);
  Eigen::SparseMatrix<double> r(node_count, static_cast<Eigen::Index>(wetted.size()));
  r.setFromTriplets(t.begin(), t.end());
  return r * ew;
}

// L: (3 n_nodes) x n_gauss, f = L p(gauss): -w_g N_a(g) normal_g (n = -normal into the structure).
Eigen::SparseMatrix<double> gauss_loads(const SurfaceMesh& sm, const std::vector<GaussPoint>& gp) {
  const int ng = static_cast<int>(gp.size());
  Eigen::SparseMatrix<double> l(3 * sm.node_count(), ng);
  std::vector<Eigen::Triplet<double>> t;
  for (int g = 0; g < ng; ++g) {
    const GaussPoint& q = gp[static_cast<std::size_t>(g)];
    const MeshElement& el = sm.elements[static_cast<std::size_t>(q.element)];
    for (int a = 0; a < el.node_count(); ++a)
      for (int k = 0; k < 3; ++k)
        t.emplace_back(3 * el.nodes[static_cast<std::size_t>(a)] + k, g,
                       -q.weight * q.n[static_cast<std::size_t>(a)] * q.normal(k));
  }
  l.setFromTriplets(t.begin(), t.end());
  return l;
}

}  // namespace

SmoothedPressureMapping::SmoothedPressureMapping(PressureMethod method, SmoothingMesh mesh,
                                                 FluidPanels fluid, StructuralSurface structure,
                                                 const PressureMappingOptions& options)
    : fluid_(std::move(fluid)), structure_(std::move(structure)), options_(options) {
  options_.validate();
  check_fluid_panels(fluid_);
  check_structural_surface(structure_, fluid_.normal_modes.cols());
  summary_.method = method;
  locate_and_assemble(std::move(mesh));
}

void SmoothedPressureMapping::locate_and_assemble(SmoothingMesh mesh) {
  setup_ = std::make_unique<MappingSetup>(std::move(mesh));
  MappingSetup& s = *setup_;
  const ParametricDomain& dom = s.mesh.domain();
  const SurfaceMesh& sm = structure_.mesh;
  s.tolerance =
      options_.projection_tolerance > 0 ? options_.projection_tolerance : 0.02 * dom.size();
  s.panels = dom.locate(fluid_.centroids, s.tolerance, "fluid panel centroid");

  // Wetted nodes and Gauss points on the parametric domain.
  const std::vector<int> wetted = wetted_nodes(structure_);
  Eigen::MatrixX3d xw(static_cast<Eigen::Index>(wetted.size()), 3);
  for (std::size_t k = 0; k < wetted.size(); ++k)
    xw.row(static_cast<Eigen::Index>(k)) = sm.nodes.row(wetted[k]);
  const ParametricPoints nodes = dom.locate(xw, s.tolerance, "structural node");
  s.points = gauss_points(sm, structure_.wetted_elements);
  const int ng = static_cast<int>(s.points.size());
  Eigen::MatrixX3d xg(ng, 3);
  for (int g = 0; g < ng; ++g) xg.row(g) = s.points[static_cast<std::size_t>(g)].x.transpose();
  s.gauss = dom.locate(xg, s.tolerance, "structural Gauss point");

  node_eval_ = node_evaluation(s.mesh, nodes, wetted, sm.node_count());
  s.e_g = evaluation_matrix(s.mesh, s.gauss);
  s.l = gauss_loads(sm, s.points);
  load_ = s.l * s.e_g;
  h_struct_ = structure_.modes.transpose() * load_;  // W = Psi^T f
  fluid_weights_ = (fluid_.normal_modes.array().colwise() * fluid_.areas.array()).transpose();

  summary_.panels = static_cast<int>(fluid_.centroids.rows());
  summary_.structural_nodes = static_cast<int>(wetted.size());
  summary_.gauss_points = ng;
  summary_.modes = mode_count();
  summary_.max_distance =
      std::max({s.panels.max_distance(), nodes.max_distance(), s.gauss.max_distance()});
}

const MappingSetup& SmoothedPressureMapping::setup() const {
  FLEXWAVE_CHECK(setup_, "the set-up is released by factorise()");
  return *setup_;
}

const SmoothingSystem& SmoothedPressureMapping::system() const {
  FLEXWAVE_CHECK(system_, "the method's constructor calls factorise()");
  return *system_;
}

void SmoothedPressureMapping::factorise(const Eigen::SparseMatrix<double>& extra) {
  FLEXWAVE_CHECK(setup_ && !system_, "factorise() once per mapping");
  system_ = std::make_unique<SmoothingSystem>(std::move(setup_->mesh), setup_->panels,
                                              options_.smoothing, extra);
  summary_.factorisations = 1;
  setup_.reset();
}

void SmoothedPressureMapping::finish_setup() {
  summary_.smoothing = system_->summary();
  summary_.seconds = clock_.seconds();
}

Eigen::MatrixXd SmoothedPressureMapping::data_rhs(const Eigen::MatrixXd& pressures) const {
  const Eigen::SparseMatrix<double>& s = system_->data_matrix();
  return (1.0 / static_cast<double>(s.rows())) * (s.transpose() * pressures);
}

Eigen::MatrixXd SmoothedPressureMapping::smooth(const Eigen::MatrixXd& pressures) const {
  if (pressures.rows() != fluid_.centroids.rows())
    throw InputError("pressure transfer", "the pressures need one row per fluid panel");
  check_finite(pressures, "the panel pressures");
  return dofs(pressures);
}

PressureMappingResult SmoothedPressureMapping::apply(const Eigen::MatrixXcd& pressures) const {
  const Eigen::Index nf = pressures.cols();
  Eigen::MatrixXd p(pressures.rows(), 2 * nf);
  p << pressures.real(), pressures.imag();
  const Eigen::MatrixXd d = smooth(p);
  const auto cplx = [nf](const Eigen::MatrixXd& m) {
    Eigen::MatrixXcd c(m.rows(), nf);
    c.real() = m.leftCols(nf);
    c.imag() = m.rightCols(nf);
    return c;
  };
  PressureMappingResult r;
  r.node_pressure = cplx(node_eval_ * d);
  r.nodal_forces = cplx(load_ * d);
  r.structure_forces = cplx(h_struct_ * d);
  r.fluid_forces = fluid_weights_ * pressures;
  complete_result(r, pressures, fluid_);
  return r;
}

}  // namespace flexwave
