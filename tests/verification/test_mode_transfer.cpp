// Mode-transfer quality (issue 5 item 4, issue 6): the dry modes of the flexible barge and the
// flexible cylinder (cases/barge, cases/cylinder: shell model and Lanczos modal analysis as the
// modes stage builds them) transferred by pure smoothing from the wetted structural nodes to the
// fluid panels' centroids and vertices, with the case's penalties and the 1-to-1 smoothing mesh.
// Two references for the normal displacement u . n (n the panel's normal; at a vertex, that of
// a panel using it), errors relative to the mode's largest |u . n|: where a fluid point is a
// structural node (on the barge 449 of the 2089 centroids and vertices: the panels follow the
// 1.524 m bays, which 0.6096 m does not divide; on the cylinder at the structure's size every
// vertex) the nodal value is exact; at every point on a flat structural element (a triangle or a
// parallelogram) the interpolation of the element's nodal values is the FE field evaluated
// directly. Numbers in docs/VERIFICATION.md. Label verification; 16 s and 29 s (mostly the modal
// analyses).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "io/CaseReader.hpp"
#include "pipeline/CaseDomain.hpp"
#include "pipeline/CaseModels.hpp"
#include "solver/structure/ModalAnalysis.hpp"
#include "support/TestSupport.hpp"
#include "transfer/SmoothingTransfer.hpp"

namespace flexwave {
namespace {

struct ModeTransferErrors {
  std::vector<double> error;  // per mode, max |u.n - u_ref.n| / max |u_ref.n| (exact points)
  // The same against the interpolation of the nodal values on the structural element that holds
  // the point (parallelogram quads bilinear, triangles linear): the FE field evaluated directly.
  std::vector<double> interpolated;
  int exact_points = 0, interpolated_points = 0, points = 0;
  double setup_seconds = 0;
};

// Weights of the nodes of a flat element (triangle or parallelogram) at p, if p lies on it.
std::optional<std::vector<std::pair<int, double>>> element_weights(const SurfaceMesh& m, int e,
                                                                   const Eigen::Vector3d& p) {
  const MeshElement& el = m.elements[static_cast<std::size_t>(e)];
  const auto x = [&](int k) {
    return Eigen::Vector3d(m.nodes.row(el.nodes[static_cast<std::size_t>(k)]).transpose());
  };
  const Eigen::Vector3d a = x(1) - x(0), b = x(el.is_triangle() ? 2 : 3) - x(0), d = p - x(0);
  if (!el.is_triangle() && (x(0) + x(2) - x(1) - x(3)).norm() > 1e-9) return std::nullopt;
  Eigen::Matrix2d g;
  g << a.dot(a), a.dot(b), a.dot(b), b.dot(b);
  const Eigen::Vector2d r = g.ldlt().solve(Eigen::Vector2d(d.dot(a), d.dot(b)));
  if ((x(0) + r(0) * a + r(1) * b - p).norm() > 1e-6) return std::nullopt;
  const double eps = 1e-9, u = r(0), v = r(1);
  if (el.is_triangle()) {
    if (u < -eps || v < -eps || u + v > 1 + eps) return std::nullopt;
    return std::vector<std::pair<int, double>>{
        {el.nodes[0], 1 - u - v}, {el.nodes[1], u}, {el.nodes[2], v}};
  }
  if (u < -eps || v < -eps || u > 1 + eps || v > 1 + eps) return std::nullopt;
  return std::vector<std::pair<int, double>>{{el.nodes[0], (1 - u) * (1 - v)},
                                             {el.nodes[1], u * (1 - v)},
                                             {el.nodes[2], u * v},
                                             {el.nodes[3], (1 - u) * v}};
}

// wet_groups: the structural element sets facing the water (their elements at z <= 0).
ModeTransferErrors transfer_case_modes(const std::string& name,
                                       const std::vector<std::string>& wet_groups) {
  const CaseSpec c = read_case(test::source_dir() / "cases" / name / "case.toml");
  SurfaceMesh mesh = build_structural_mesh(c);
  const SurfaceMesh fluid = build_fluid_mesh(c);
  // Wetted structural nodes and elements.
  std::vector<bool> wet(static_cast<std::size_t>(mesh.node_count()), false);
  int wet_elements = 0;
  std::vector<int> wet_element_ids;
  for (const MeshElement& e : mesh.elements) {
    bool in = false;
    for (const std::string& g : wet_groups) in = in || e.group == mesh.group_index(g);
    for (int k = 0; in && k < e.node_count(); ++k)
      in = mesh.nodes(e.nodes[static_cast<std::size_t>(k)], 2) <= 1e-9;
    if (!in) continue;
    ++wet_elements;
    wet_element_ids.push_back(static_cast<int>(&e - mesh.elements.data()));
    for (int k = 0; k < e.node_count(); ++k) wet[static_cast<std::size_t>(e.nodes[k])] = true;
  }
  std::vector<int> sources;
  for (int n = 0; n < mesh.node_count(); ++n)
    if (wet[static_cast<std::size_t>(n)]) sources.push_back(n);
  Eigen::MatrixX3d source_points(static_cast<Eigen::Index>(sources.size()), 3);
  for (std::size_t q = 0; q < sources.size(); ++q)
    source_points.row(static_cast<Eigen::Index>(q)) = mesh.nodes.row(sources[q]);

  const std::vector<ShellSection> sections = build_sections(c, mesh);
  const ShellModel model = assemble_shell_model(mesh, sections);
  ModalOptions mo;
  mo.flexible_modes = c.flexible_modes;
  mo.reference_point = c.reference_point;
  mo.reference_direction = c.reference_direction;
  const ModalResult modes = run_modal_analysis(model, mo);

  const ParametricDomain dom = build_parametric_domain(c);
  SmoothingTransferOptions o;
  o.smoothing.alpha = c.smoothing.displacement_alpha;
  o.smoothing.beta = c.smoothing.displacement_beta;
  const double size = smoothing_size_for_ratio(dom, wet_elements, 1.0);
  const Eigen::MatrixX3d targets = fluid_transfer_points(fluid);
  const SmoothingTransfer tr(SmoothingMesh(dom, grids_for_size(dom, size)), source_points, targets,
                             o);
  const Eigen::MatrixXd got = transfer_mode_shapes(tr, modes.shapes, sources);

  // Normals: the panel's at its centroid, a panel's at each vertex.
  const int ne = fluid.element_count();
  Eigen::MatrixX3d normals(targets.rows(), 3);
  for (int e = 0; e < ne; ++e) {
    const Eigen::Vector3d n = fluid.element_normal(e);
    normals.row(e) = n.transpose();
    for (int k = 0; k < fluid.elements[static_cast<std::size_t>(e)].node_count(); ++k)
      normals.row(ne + fluid.elements[static_cast<std::size_t>(e)].nodes[k]) = n.transpose();
  }
  ModeTransferErrors out;
  out.points = static_cast<int>(targets.rows());
  out.setup_seconds = tr.summary().smoothing.seconds;
  std::vector<std::pair<int, int>> exact;  // (target, structural node)
  for (Eigen::Index t = 0; t < targets.rows(); ++t) {
    const int n = mesh.nearest_node(targets.row(t).transpose());
    if ((mesh.nodes.row(n) - targets.row(t)).norm() < 1e-9) exact.emplace_back(t, n);
  }
  out.exact_points = static_cast<int>(exact.size());
  std::vector<std::pair<int, std::vector<std::pair<int, double>>>> interp;
  for (Eigen::Index t = 0; t < targets.rows(); ++t)
    for (int e : wet_element_ids)
      if (auto w = element_weights(mesh, e, targets.row(t).transpose())) {
        interp.emplace_back(static_cast<int>(t), std::move(*w));
        break;
      }
  out.interpolated_points = static_cast<int>(interp.size());
  for (Eigen::Index m = 0; m < modes.shapes.cols(); ++m) {
    double err = 0, peak = 0;
    for (const auto& [t, n] : exact) {
      const Eigen::Vector3d nt = normals.row(t).transpose();
      const double ref = modes.shapes.col(m).segment<3>(6 * n).dot(nt);
      const double val = got.col(m).segment<3>(3 * t).dot(nt);
      err = std::max(err, std::abs(val - ref));
      peak = std::max(peak, std::abs(ref));
    }
    out.error.push_back(err / peak);
    double ei = 0, pi = 0;
    for (const auto& [t, w] : interp) {
      const Eigen::Vector3d nt = normals.row(t).transpose();
      double ref = 0;
      for (const auto& [n, wn] : w) ref += wn * modes.shapes.col(m).segment<3>(6 * n).dot(nt);
      ei = std::max(ei, std::abs(got.col(m).segment<3>(3 * t).dot(nt) - ref));
      pi = std::max(pi, std::abs(ref));
    }
    out.interpolated.push_back(ei / pi);
  }
  std::printf(
      "%s: %d structural nodes -> %d fluid points (%d are structural nodes, %d on a flat "
      "structural element), %d smoothing elements (h = %.4f m), smoothing set up in %.2f "
      "s\n",
      name.c_str(), static_cast<int>(sources.size()), out.points, out.exact_points,
      out.interpolated_points, tr.system().mesh().element_count(), size, out.setup_seconds);
  for (std::size_t m = 0; m < out.error.size(); ++m)
    std::printf(
        "  mode %2zu (%-8s %8.4f Hz): max relative error of u.n: at nodes %.3e, vs interpolation "
        "%.3e\n",
        m + 1, modes.kind[m].c_str(),
        modes.omega(static_cast<Eigen::Index>(m)) / (2 * 3.14159265358979323846), out.error[m],
        out.interpolated[m]);
  return out;
}

// Bounds about twice the values measured (docs/VERIFICATION.md). The rigid modes are linear
// fields, exact on the barge's planes up to round-off. At the structural nodes the smoothed field
// nearly interpolates the data (one data point per smoothing node on the 1-to-1 mesh). Inside the
// structural elements the smoothed field and the bilinear interpolation of the nodal values are
// two approximations of the shell mode; they differ where the mode bends within an element (the
// plating between massless bulkheads): by 1e-3 .. 1e-2 of the peak on the barge, up to 4e-2 on
// the cylinder's fourth flexible mode.
TEST(ModeTransfer, BargeModesToTheFluidPanels) {
  const ModeTransferErrors e = transfer_case_modes("barge", {"bottom", "side", "end"});
  ASSERT_EQ(e.error.size(), 10u);
  // The 0.6096 m panels' vertices and centroids all lie on structural elements (flat
  // rectangles); those that are structural nodes are the exact reference.
  EXPECT_GT(e.exact_points, 400);
  EXPECT_EQ(e.interpolated_points, e.points);
  for (std::size_t m = 0; m < 6; ++m) {
    EXPECT_LT(e.error[m], 1e-10) << m;
    EXPECT_LT(e.interpolated[m], 1e-7) << m;
  }
  for (std::size_t m = 6; m < 10; ++m) {
    EXPECT_LT(e.error[m], 1e-5) << m;
    EXPECT_LT(e.interpolated[m], 2e-2) << m;
  }
}

TEST(ModeTransfer, CylinderModesToTheFluidPanels) {
  const ModeTransferErrors e = transfer_case_modes("cylinder", {"shell", "end"});
  ASSERT_EQ(e.error.size(), 10u);
  // Panels at the structure's size: every fluid vertex is a structural node.
  EXPECT_GT(e.exact_points, 3000);
  // Rigid rotations on the curved shell: the interpolation error of sin, cos (unit test
  // SmoothingTransfer.FlexibleCylinderRigidModesAndSmoothField: ~2e-5 R).
  for (std::size_t m = 0; m < 6; ++m) {
    EXPECT_LT(e.error[m], 1e-6) << m;
    EXPECT_LT(e.interpolated[m], 5e-5) << m;
  }
  for (std::size_t m = 6; m < 10; ++m) {
    EXPECT_LT(e.error[m], 1e-4) << m;
    EXPECT_LT(e.interpolated[m], 8e-2) << m;
  }
}

}  // namespace
}  // namespace flexwave
