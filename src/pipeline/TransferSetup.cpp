#include "pipeline/TransferSetup.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/Error.hpp"
#include "pipeline/CaseDomain.hpp"
#include "pipeline/CaseModels.hpp"
#include "pipeline/Format.hpp"
#include "transfer/SmoothingMesh.hpp"
#include "transfer/SmoothingTransfer.hpp"

namespace flexwave {

using detail::fmt;

namespace {

// Structural elements of the wetted sets with every node at or below the still-water plane.
std::vector<int> wetted_elements_of(const CaseSpec& c, const SurfaceMesh& s, double size) {
  const std::vector<std::string> sets = wetted_sets(c);
  std::vector<int> groups;
  for (const auto& name : sets) {
    const int g = s.group_index(name);
    if (g < 0)
      throw InputError(c.file.string(), "wetted set '" + name + "' is not a set of the structure",
                       "fix [hydrostatics] wetted_sets");
    groups.push_back(g);
  }
  std::vector<int> out;
  const double tol = 1e-6 * size;
  for (int e = 0; e < s.element_count(); ++e) {
    const MeshElement& el = s.elements[static_cast<std::size_t>(e)];
    if (!groups.empty() && std::find(groups.begin(), groups.end(), el.group) == groups.end())
      continue;
    bool wet = true;
    for (int k = 0; k < el.node_count(); ++k)
      wet = wet && s.nodes(el.nodes[static_cast<std::size_t>(k)], 2) <= tol;
    if (wet) out.push_back(e);
  }
  if (out.empty())
    throw InputError(c.file.string(), "no element of the structure's wetted sets is below z = 0",
                     "check the draft and [hydrostatics] wetted_sets");
  return out;
}

// The mesh nodes of the wetted elements, in node order (the mode transfer's sources).
std::vector<int> source_nodes_of(const SurfaceMesh& s, const std::vector<int>& wetted_elements) {
  std::vector<char> used(static_cast<std::size_t>(s.node_count()), 0);
  for (int e : wetted_elements) {
    const MeshElement& el = s.elements[static_cast<std::size_t>(e)];
    for (int k = 0; k < el.node_count(); ++k)
      used[static_cast<std::size_t>(el.nodes[static_cast<std::size_t>(k)])] = 1;
  }
  std::vector<int> nodes;
  for (int n = 0; n < s.node_count(); ++n)
    if (used[static_cast<std::size_t>(n)]) nodes.push_back(n);
  return nodes;
}

// Rigid mode j (surge, sway, heave, roll, pitch, yaw about the origin) at x.
Eigen::Vector3d rigid_value(int j, const Eigen::Vector3d& x) {
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  if (j < 3)
    u(j) = 1.0;
  else
    u = Eigen::Vector3d(Eigen::Vector3d::Unit(j - 3)).cross(x);
  return u;
}

// What the smoothing transfer of the modes reports.
struct ModeTransferReport {
  double element_size = 0.0, max_target_distance = 0.0;  // m
  std::string text;
};

// Modes: structure -> fluid, one smoothing element per wetted structural element (1:1), into
// t.centroid_modes and t.node_modes.
ModeTransferReport transfer_modes(const CaseSpec& c, const ModesOutcome& m,
                                  const ParametricDomain& domain, TransferSetup& t) {
  const SurfaceMesh& s = m.model.mesh;
  const int ns = static_cast<int>(t.source_nodes.size()), np = t.fluid.element_count();
  Eigen::MatrixX3d sources(ns, 3);
  for (int q = 0; q < ns; ++q)
    sources.row(q) = s.nodes.row(t.source_nodes[static_cast<std::size_t>(q)]);
  const SmoothingSpec& sp = c.smoothing;
  ModeTransferReport rep;
  rep.element_size =
      sp.smoothing_element_size > 0
          ? sp.smoothing_element_size
          : smoothing_size_for_ratio(domain, static_cast<int>(t.wetted_elements.size()), 1.0);
  SmoothingTransferOptions mo;
  mo.smoothing.alpha = sp.displacement_alpha;
  mo.smoothing.beta = sp.displacement_beta;
  const SmoothingTransfer modes(SmoothingMesh(domain, grids_for_size(domain, rep.element_size)),
                                sources, fluid_transfer_points(t.fluid), mo);
  const Eigen::MatrixXd all = transfer_mode_shapes(modes, m.modes.shapes, t.source_nodes);
  t.centroid_modes = all.topRows(3 * np);
  t.node_modes = all.bottomRows(3 * t.fluid.node_count());
  rep.max_target_distance = modes.summary().max_target_distance;
  rep.text = std::to_string(ns) + " structural nodes -> " + std::to_string(np) + " panels; " +
             modes.summary().text();
  return rep;
}

// The transfer's error on the rigid modes, in the unit of a translation: rotations (about the
// origin) per unit displacement at L, the fluid mesh's largest half-extent, and every mode
// relative to the largest exact |psi . n| of them all (a mode whose exact psi . n vanishes, yaw
// of a sphere, is not compared with its own round-off). Unless [smoothing] rigid_modes =
// "transferred", the exact rigid modes then replace the transferred ones on the fluid mesh.
void check_and_set_rigid_modes(bool transferred, bool exact_on_panels, int nr, TransferSetup& t) {
  const int np = t.fluid.element_count(), nn = t.fluid.node_count();
  t.rotation_arm = std::max(
      1e-12,
      0.5 * (t.fluid.nodes.colwise().maxCoeff() - t.fluid.nodes.colwise().minCoeff()).maxCoeff());
  t.rigid_normal_error = Eigen::VectorXd::Zero(nr);
  double big = 0;
  for (int j = 0; j < nr; ++j) {
    const double scale = j < 3 ? 1.0 : 1.0 / t.rotation_arm;
    for (int p = 0; p < np; ++p) {
      const Eigen::Vector3d u = rigid_value(j, t.fluid.element_centroid(p));
      const Eigen::Vector3d n = t.fluid.element_normal(p);
      if (transferred) {
        big = std::max(big, scale * std::abs(u.dot(n)));
        t.rigid_normal_error(j) =
            std::max(t.rigid_normal_error(j),
                     scale * std::abs(u.dot(n) - n.dot(t.centroid_modes.block<3, 1>(3 * p, j))));
      }
      if (exact_on_panels) t.centroid_modes.block<3, 1>(3 * p, j) = u;
    }
    if (exact_on_panels)
      for (int q = 0; q < nn; ++q)
        t.node_modes.block<3, 1>(3 * q, j) = rigid_value(j, t.fluid.nodes.row(q).transpose());
  }
  if (big > 0) t.rigid_normal_error /= big;
}

// psi_j . n at the panels' centroids.
Eigen::MatrixXd mode_normals_of(const TransferSetup& t) {
  const int np = t.fluid.element_count(), nm = static_cast<int>(t.centroid_modes.cols());
  Eigen::MatrixXd normals(np, nm);
  for (int p = 0; p < np; ++p) {
    const Eigen::Vector3d n = t.fluid.element_normal(p);
    for (int j = 0; j < nm; ++j) normals(p, j) = n.dot(t.centroid_modes.block<3, 1>(3 * p, j));
  }
  return normals;
}

}  // namespace

TransferSetup build_mode_transfer(const CaseSpec& c, const ModesOutcome& m, Log& log) {
  Stopwatch watch;
  TransferSetup t;
  const SurfaceMesh& s = m.model.mesh;
  t.fluid = build_fluid_mesh(c);
  const double size = (s.nodes.colwise().maxCoeff() - s.nodes.colwise().minCoeff()).norm();
  t.wetted_elements = wetted_elements_of(c, s, size);
  t.source_nodes = source_nodes_of(s, t.wetted_elements);
  const ParametricDomain domain = build_parametric_domain(c);
  const SmoothingSpec& sp = c.smoothing;
  // The rigid modes are known exactly at the panels and are set there, unless [smoothing]
  // rigid_modes = "transferred" (the seed's section 4.4 check); the transfer's error on them is
  // kept as a check of the transfer. A rigid case with exact rigid modes needs no transfer.
  const int np = t.fluid.element_count(), nm = static_cast<int>(m.modes.shapes.cols());
  const int nr = std::min(m.modes.rigid_modes, nm);
  t.centroid_modes = Eigen::MatrixXd::Zero(3 * np, nm);
  t.node_modes = Eigen::MatrixXd::Zero(3 * t.fluid.node_count(), nm);
  ModeTransferReport rep{0.0, 0.0, "rigid modes only: set exactly at the panels"};
  const bool transfer = nm > nr || (sp.transfer_rigid_modes && nm > 0);
  if (transfer) rep = transfer_modes(c, m, domain, t);
  check_and_set_rigid_modes(transfer, !sp.transfer_rigid_modes, nr, t);
  t.mode_normals = mode_normals_of(t);
  const double seconds_modes = watch.seconds();
  log.info("transfer", "modes to the fluid mesh: " + rep.text +
                           (transfer && nr > 0
                                ? "; the rigid modes' psi.n by the transfer within " +
                                      fmt("%.2e", t.rigid_normal_error.maxCoeff()) + " of exact" +
                                      (sp.transfer_rigid_modes ? " (transferred ones used)"
                                                               : " (exact ones used)")
                                : std::string()) +
                           " (" + fmt("%.2f", seconds_modes) + " s)");
  t.summary = {.structural_source_nodes = static_cast<int>(t.source_nodes.size()),
               .wetted_structural_elements = static_cast<long long>(t.wetted_elements.size()),
               .fluid_panels = np,
               .mode_smoothing_element_size = rep.element_size,
               .rigid_mode_normal_error = t.rigid_normal_error,
               .rigid_modes_transferred = sp.transfer_rigid_modes,
               .max_fluid_point_distance = rep.max_target_distance,
               .seconds_modes = seconds_modes,
               .pressure = std::nullopt};
  return t;
}

void add_pressure_transfer(const CaseSpec& c, const ModesOutcome& m, TransferSetup& t, Log& log) {
  // Pressures: fluid -> structure, 4 panels per smoothing element (the seed's choice).
  Stopwatch watch;
  const SurfaceMesh& s = m.model.mesh;
  const SmoothingSpec& sp = c.smoothing;
  const ParametricDomain domain = build_parametric_domain(c);
  PressureMappingOptions po;
  po.smoothing.alpha = sp.pressure_alpha;
  po.smoothing.beta = sp.pressure_beta;
  po.lambda = sp.lambda;
  po.patch_elements = sp.energy_patch_elements;
  po.patch_rank_tolerance = sp.energy_rank_tolerance;
  const double h_pressure = smoothing_size_for_ratio(domain, t.fluid.element_count(), 4.0);
  // Mesh nodes come first among the FE nodes (then the quadrilaterals' centres).
  StructuralSurface st{s, t.wetted_elements,
                       translations_of(m.modes.shapes).topRows(3 * s.node_count())};
  t.pressure =
      make_pressure_mapping(sp.method, SmoothingMesh(domain, grids_for_size(domain, h_pressure)),
                            fluid_panels(t.fluid, t.centroid_modes), std::move(st), po);
  log.info("transfer", "pressures to the structure: " + t.pressure->summary().text() + " (" +
                           fmt("%.2f", watch.seconds()) + " s)");
  t.summary.pressure = PressureTransferSummary{.smoothing_element_size = h_pressure,
                                               .method = to_string(sp.method),
                                               .lambda = po.lambda,
                                               .seconds = watch.seconds()};
}

TransferSetup build_transfers(const CaseSpec& c, const ModesOutcome& m, Log& log) {
  TransferSetup t = build_mode_transfer(c, m, log);
  add_pressure_transfer(c, m, t, log);
  return t;
}

}  // namespace flexwave
