#include "solver/structure/ShellModel.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/Error.hpp"
#include "solver/structure/ModalAnalysis.hpp"
#include "solver/structure/ShellTriangle.hpp"

namespace flexwave {
namespace {

std::string element_where(const SurfaceMesh& mesh, int e) {
  const int g = mesh.elements[static_cast<std::size_t>(e)].group;
  std::string name = (g >= 0 && g < static_cast<int>(mesh.group_names.size()))
                         ? mesh.group_names[static_cast<std::size_t>(g)]
                         : "?";
  return "structural mesh, element " + std::to_string(e + 1) + " (set '" + name + "')";
}

void check_input(const SurfaceMesh& mesh, const std::vector<ShellSection>& sections) {
  if (mesh.element_count() == 0)
    throw InputError("structural mesh", "has no elements", "give a mesh file or a generator");
  if (sections.size() != mesh.group_names.size())
    throw InputError("structural model",
                     "has " + std::to_string(mesh.group_names.size()) + " element sets but " +
                         std::to_string(sections.size()) + " sections",
                     "give one section per element set");
  for (std::size_t g = 0; g < sections.size(); ++g) {
    const ShellSection& s = sections[g];
    const std::string where = "element set '" + mesh.group_names[g] + "'";
    if (!(s.thickness > 0.0) || !std::isfinite(s.thickness))
      throw InputError(where, "thickness " + std::to_string(s.thickness) + " m is not positive",
                       "give a thickness > 0");
    if (!(s.youngs_modulus > 0.0) || !std::isfinite(s.youngs_modulus))
      throw InputError(where, "Young's modulus is not positive", "give youngs_modulus > 0 (Pa)");
    if (!(s.poisson_ratio >= 0.0 && s.poisson_ratio < 0.5))
      throw InputError(where, "Poisson ratio outside [0, 0.5)", "give poisson_ratio in [0, 0.5)");
    if (!(s.density >= 0.0) || !std::isfinite(s.density))
      throw InputError(where, "density is negative or not finite", "give density >= 0 (kg/m^3)");
  }
  for (int e = 0; e < mesh.element_count(); ++e) {
    const MeshElement& el = mesh.elements[static_cast<std::size_t>(e)];
    if (el.group < 0 || el.group >= static_cast<int>(sections.size()))
      throw InputError(element_where(mesh, e), "has no element set", "assign it to a set");
    for (int k = 0; k < el.node_count(); ++k)
      if (el.nodes[static_cast<std::size_t>(k)] < 0 ||
          el.nodes[static_cast<std::size_t>(k)] >= mesh.node_count())
        throw InputError(element_where(mesh, e), "refers to a node that does not exist",
                         "check the connectivity");
    if (!std::isfinite(mesh.element_area(e)))
      throw InputError(element_where(mesh, e), "has non-finite coordinates", "check the nodes");
  }
  if (!mesh.nodes.allFinite())
    throw InputError("structural mesh", "has non-finite node coordinates", "check the nodes");
}

// One flat triangle of the finite-element model: three fe nodes and its section.
struct FeTriangle {
  std::array<int, 3> nodes;
  int element;  // mesh element it belongs to
};

// Finite-element nodes: the mesh nodes, then a centre node for every quadrilateral, which is
// split into four triangles about it. Fills model.fe_nodes and model.quad_centre.
std::vector<FeTriangle> fe_triangles(ShellModel& model) {
  const SurfaceMesh& m = model.mesh;
  int n_quads = 0;
  for (const MeshElement& el : m.elements) n_quads += el.is_triangle() ? 0 : 1;
  model.fe_nodes.resize(m.node_count() + n_quads, 3);
  model.fe_nodes.topRows(m.node_count()) = m.nodes;
  model.quad_centre.assign(m.elements.size(), -1);
  std::vector<FeTriangle> triangles;
  triangles.reserve(m.elements.size() * 4);
  int next = m.node_count();
  for (int e = 0; e < m.element_count(); ++e) {
    const MeshElement& el = m.elements[static_cast<std::size_t>(e)];
    if (el.is_triangle()) {
      triangles.push_back({{el.nodes[0], el.nodes[1], el.nodes[2]}, e});
      continue;
    }
    Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 4; ++k) c += m.nodes.row(el.nodes[static_cast<std::size_t>(k)]);
    model.fe_nodes.row(next) = c / 4.0;
    model.quad_centre[static_cast<std::size_t>(e)] = next;
    for (int k = 0; k < 4; ++k)
      triangles.push_back({{el.nodes[static_cast<std::size_t>(k)],
                            el.nodes[static_cast<std::size_t>((k + 1) % 4)], next},
                           e});
    ++next;
  }
  return triangles;
}

// Block sparsity pattern: 6 x 6 blocks between fe nodes that share a triangle, column-major.
struct BlockPattern {
  std::vector<std::vector<int>> adj;  // per fe node: the fe nodes it couples to, ascending
  std::vector<int> outer;             // n_dof + 1 column starts
};

BlockPattern block_pattern(const std::vector<FeTriangle>& triangles, int n_nodes) {
  BlockPattern bp;
  bp.adj.resize(static_cast<std::size_t>(n_nodes));
  for (const FeTriangle& t : triangles)
    for (int a : t.nodes)
      for (int b : t.nodes) bp.adj[static_cast<std::size_t>(b)].push_back(a);
  for (auto& v : bp.adj) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  bp.outer.assign(static_cast<std::size_t>(6 * n_nodes) + 1, 0);
  for (int b = 0; b < n_nodes; ++b)
    for (int j = 0; j < 6; ++j)
      bp.outer[static_cast<std::size_t>(6 * b + j + 1)] =
          bp.outer[static_cast<std::size_t>(6 * b + j)] +
          6 * static_cast<int>(bp.adj[static_cast<std::size_t>(b)].size());
  return bp;
}

// A with the pattern's storage, all values zero (K and M share the pattern; values are summed in
// place in their storage).
void allocate(SparseMatrix& a, const BlockPattern& bp) {
  const int n_dof = static_cast<int>(bp.outer.size()) - 1;
  const std::size_t nnz = static_cast<std::size_t>(bp.outer.back());
  a.resize(n_dof, n_dof);
  a.resizeNonZeros(static_cast<Eigen::Index>(nnz));
  std::copy(bp.outer.begin(), bp.outer.end(), a.outerIndexPtr());
  int* inner = a.innerIndexPtr();
  for (std::size_t b = 0; b < bp.adj.size(); ++b)
    for (int j = 0; j < 6; ++j) {
      int p = bp.outer[6 * b + static_cast<std::size_t>(j)];
      for (int nb : bp.adj[b])
        for (int i = 0; i < 6; ++i) inner[p++] = 6 * nb + i;
    }
  std::fill_n(a.valuePtr(), nnz, 0.0);
}

// Adds one triangle's 18 x 18 stiffness and mass into the values of K and M.
void scatter(const FeTriangle& tri, const Mat18& ke, const Mat18& me, const BlockPattern& bp,
             double* kval, double* mval) {
  for (int bb = 0; bb < 3; ++bb) {
    const int b = tri.nodes[static_cast<std::size_t>(bb)];
    const auto& nb = bp.adj[static_cast<std::size_t>(b)];
    for (int aa = 0; aa < 3; ++aa) {
      const int a = tri.nodes[static_cast<std::size_t>(aa)];
      const int pos = static_cast<int>(std::lower_bound(nb.begin(), nb.end(), a) - nb.begin());
      for (int j = 0; j < 6; ++j) {
        const std::size_t base =
            static_cast<std::size_t>(bp.outer[static_cast<std::size_t>(6 * b + j)] + 6 * pos);
        for (int i = 0; i < 6; ++i) {
          kval[base + static_cast<std::size_t>(i)] += ke(6 * aa + i, 6 * bb + j);
          mval[base + static_cast<std::size_t>(i)] += me(6 * aa + i, 6 * bb + j);
        }
      }
    }
  }
}

// Element matrices computed in parallel in chunks, added serially (in triangle order, so the sums
// do not depend on the thread count). Throws InputError naming a degenerate element.
void add_element_matrices(ShellModel& model, const std::vector<FeTriangle>& triangles,
                          const BlockPattern& bp) {
  const SurfaceMesh& m = model.mesh;
  double* kval = model.stiffness.valuePtr();
  double* mval = model.mass.valuePtr();
  const std::size_t chunk = 4096;
  std::vector<Mat18> ke(chunk), me(chunk);
  std::vector<char> bad(chunk);
  for (std::size_t first = 0; first < triangles.size(); first += chunk) {
    const std::size_t count = std::min(chunk, triangles.size() - first);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t q = 0; q < static_cast<std::ptrdiff_t>(count); ++q) {
      const std::size_t t = first + static_cast<std::size_t>(q);
      const FeTriangle& tri = triangles[t];
      Eigen::Matrix3d xyz;
      for (int k = 0; k < 3; ++k)
        xyz.row(k) = model.fe_nodes.row(tri.nodes[static_cast<std::size_t>(k)]);
      const ShellSection& sec = model.sections[static_cast<std::size_t>(
          m.elements[static_cast<std::size_t>(tri.element)].group)];
      bad[static_cast<std::size_t>(q)] = 0;
      try {
        ke[static_cast<std::size_t>(q)] = shell_triangle_stiffness(xyz, sec);
        me[static_cast<std::size_t>(q)] = shell_triangle_mass(xyz, sec);
      } catch (const InputError&) {
        bad[static_cast<std::size_t>(q)] = 1;
      }
    }
    for (std::size_t q = 0; q < count; ++q) {
      const FeTriangle& tri = triangles[first + q];
      if (bad[q])
        throw InputError(element_where(m, tri.element),
                         "is degenerate (zero area or coincident nodes)",
                         "remove it or fix its nodes");
      scatter(tri, ke[q], me[q], bp, kval, mval);
    }
  }
}

}  // namespace

ShellModel assemble_shell_model(SurfaceMesh mesh, std::vector<ShellSection> sections) {
  check_input(mesh, sections);
  ShellModel model;
  model.mesh = std::move(mesh);
  model.sections = std::move(sections);
  const std::vector<FeTriangle> triangles = fe_triangles(model);

  // The block pattern, then the element matrices added in place: O(nnz) work and memory, no
  // triplet list.
  const BlockPattern bp = block_pattern(triangles, static_cast<int>(model.fe_nodes.rows()));
  allocate(model.stiffness, bp);
  allocate(model.mass, bp);
  add_element_matrices(model, triangles, bp);
  model.mass.prune(0.0);  // massless plates and drilling dofs: keep M's products cheap
  return model;
}

MassProperties mass_properties(const ShellModel& model) {
  // Rigid-body mass matrix R^T M R about the origin: [m I, -m [c]x; m [c]x, I_o].
  const Eigen::MatrixXd r = rigid_body_modes(model);
  const Eigen::MatrixXd mr = r.transpose() * (model.mass * r);
  MassProperties p;
  p.mass = (mr(0, 0) + mr(1, 1) + mr(2, 2)) / 3.0;
  if (p.mass > 0.0) p.centre_of_gravity = Eigen::Vector3d(mr(1, 5), -mr(0, 5), mr(0, 4)) / p.mass;
  p.inertia_origin = 0.5 * (mr.block<3, 3>(3, 3) + mr.block<3, 3>(3, 3).transpose());
  const Eigen::Vector3d& c = p.centre_of_gravity;
  p.inertia_cog = p.inertia_origin -
                  p.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  return p;
}

}  // namespace flexwave
