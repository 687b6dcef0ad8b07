#include "transfer/NearestPanelMapping.hpp"

#include <limits>
#include <vector>

#include "core/Log.hpp"
#include "transfer/MappingChecks.hpp"

namespace flexwave {

namespace {

// The panel whose centroid is nearest to x (the first of equals), and the distance.
std::pair<int, double> nearest_panel(const FluidPanels& fluid, const Eigen::Vector3d& x) {
  Eigen::Index best = 0;
  const double d2 =
      (fluid.centroids.rowwise() - x.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return {static_cast<int>(best), std::sqrt(d2)};
}

}  // namespace

NearestPanelMapping::NearestPanelMapping(FluidPanels fluid, StructuralSurface structure,
                                         const PressureMappingOptions& options)
    : fluid_(std::move(fluid)) {
  const Stopwatch clock;
  options.validate();
  check_fluid_panels(fluid_);
  check_structural_surface(structure, fluid_.normal_modes.cols());
  const SurfaceMesh& sm = structure.mesh;
  const auto np = fluid_.centroids.rows();
  summary_.method = PressureMethod::nearest;
  std::vector<Eigen::Triplet<double>> tn, tl;
  const std::vector<int> nodes = wetted_nodes(structure);
  for (int m : nodes) {
    const auto [c, d] = nearest_panel(fluid_, sm.nodes.row(m).transpose());
    tn.emplace_back(m, c, 1.0);
    summary_.max_distance = std::max(summary_.max_distance, d);
  }
  const std::vector<GaussPoint> gp = gauss_points(sm, structure.wetted_elements);
  for (const GaussPoint& q : gp) {
    const auto [c, d] = nearest_panel(fluid_, q.x);
    const MeshElement& el = sm.elements[static_cast<std::size_t>(q.element)];
    for (int a = 0; a < el.node_count(); ++a)
      for (int k = 0; k < 3; ++k)
        tl.emplace_back(3 * el.nodes[static_cast<std::size_t>(a)] + k, c,
                        -q.weight * q.n[static_cast<std::size_t>(a)] * q.normal(k));
    summary_.max_distance = std::max(summary_.max_distance, d);
  }
  node_pick_.resize(sm.node_count(), np);
  node_pick_.setFromTriplets(tn.begin(), tn.end());
  load_.resize(3 * sm.node_count(), np);
  load_.setFromTriplets(tl.begin(), tl.end());
  h_ = structure.modes.transpose() * load_;
  fluid_weights_ = (fluid_.normal_modes.array().colwise() * fluid_.areas.array()).transpose();
  summary_.panels = static_cast<int>(np);
  summary_.structural_nodes = static_cast<int>(nodes.size());
  summary_.gauss_points = static_cast<int>(gp.size());
  summary_.modes = static_cast<int>(fluid_.normal_modes.cols());
  summary_.seconds = clock.seconds();
}

PressureMappingResult NearestPanelMapping::apply(const Eigen::MatrixXcd& pressures) const {
  if (pressures.rows() != fluid_.centroids.rows())
    throw InputError("pressure transfer", "the pressures need one row per fluid panel");
  check_finite(pressures.real(), "the panel pressures");
  check_finite(pressures.imag(), "the panel pressures");
  PressureMappingResult r;
  r.node_pressure = node_pick_ * pressures;
  r.nodal_forces = load_ * pressures;
  r.structure_forces = h_ * pressures;
  r.fluid_forces = fluid_weights_ * pressures;
  complete_result(r, pressures, fluid_);
  return r;
}

}  // namespace flexwave
