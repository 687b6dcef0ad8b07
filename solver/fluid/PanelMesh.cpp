#include "solver/fluid/PanelMesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "core/Error.hpp"

namespace flexwave {

double PanelMesh::total_area() const {
  double a = 0.0;
  for (const PanelGeometry& p : panels) a += p.area;
  return a;
}

Eigen::MatrixX3d PanelMesh::centroids() const {
  Eigen::MatrixX3d c(panel_count(), 3);
  for (int i = 0; i < panel_count(); ++i) c.row(i) = panels[i].centroid.transpose();
  return c;
}

Eigen::MatrixX3d PanelMesh::normals() const {
  Eigen::MatrixX3d n(panel_count(), 3);
  for (int i = 0; i < panel_count(); ++i) n.row(i) = panels[i].normal.transpose();
  return n;
}

Eigen::VectorXd PanelMesh::areas() const {
  Eigen::VectorXd a(panel_count());
  for (int i = 0; i < panel_count(); ++i) a(i) = panels[i].area;
  return a;
}

namespace {

std::string label(const SurfaceMesh& m, const std::string& source, int e) {
  std::ostringstream s;
  s << source << ", panel " << e + 1;
  const int g = m.elements[e].group;
  if (g >= 0 && g < static_cast<int>(m.group_names.size()))
    s << " (group " << m.group_names[g] << ")";
  return s.str();
}

std::string point_string(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

// Canonical node index: nodes within `tol` of each other map to the smallest index among them
// (sweep over the nodes sorted by x).
std::vector<int> merge_coincident_nodes(const Eigen::MatrixX3d& nodes, double tol) {
  const int n = static_cast<int>(nodes.rows());
  std::vector<int> order(n), canon(n);
  std::iota(order.begin(), order.end(), 0);
  std::iota(canon.begin(), canon.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return nodes(a, 0) < nodes(b, 0); });
  for (int i = 0; i < n; ++i) {
    const int a = order[i];
    for (int j = i + 1; j < n && nodes(order[j], 0) - nodes(a, 0) <= tol; ++j) {
      const int b = order[j];
      if ((nodes.row(a) - nodes.row(b)).norm() <= tol) {
        const int lo = std::min(canon[a], canon[b]);
        canon[a] = canon[b] = lo;
      }
    }
  }
  // Resolve chains to a fixed point (clusters smaller than tol are the only practical case).
  for (int i = 0; i < n; ++i)
    while (canon[canon[i]] != canon[i]) canon[i] = canon[canon[i]];
  return canon;
}

// The corners of panel e of the wetted surface, checked: node numbers in range, distinct
// corners (more than same_tol apart), none above z = z_tol.
Eigen::Matrix<double, Eigen::Dynamic, 3> panel_corners(const SurfaceMesh& wetted,
                                                       const std::string& source_name, int e,
                                                       double same_tol, double z_tol) {
  const MeshElement& el = wetted.elements[e];
  const int nv = el.node_count(), n_nodes = wetted.node_count();
  for (int k = 0; k < nv; ++k)
    if (el.nodes[k] < 0 || el.nodes[k] >= n_nodes)
      throw InputError(label(wetted, source_name, e),
                       "corner " + std::to_string(k + 1) + " refers to node " +
                           std::to_string(el.nodes[k]) + ", outside the " +
                           std::to_string(n_nodes) + " nodes",
                       "fix the panel's node numbers");
  Eigen::Matrix<double, Eigen::Dynamic, 3> v(nv, 3);
  for (int k = 0; k < nv; ++k) v.row(k) = wetted.nodes.row(el.nodes[k]);
  for (int a = 0; a < nv; ++a)
    for (int b = a + 1; b < nv; ++b)
      if (el.nodes[a] == el.nodes[b] || (v.row(a) - v.row(b)).norm() <= same_tol)
        throw InputError(label(wetted, source_name, e),
                         "degenerate panel: corners " + std::to_string(a + 1) + " and " +
                             std::to_string(b + 1) + " are the same point " +
                             point_string(v.row(a).transpose()),
                         "remove the panel, or make it a triangle with three distinct corners");
  for (int k = 0; k < nv; ++k)
    if (v(k, 2) > z_tol)
      throw InputError(label(wetted, source_name, e),
                       "the panel is above the still-water plane: corner " + std::to_string(k + 1) +
                           " at " + point_string(v.row(k).transpose()) + " has z > 0",
                       "give the wetted surface only (cut the mesh at z = 0, z up, origin on "
                       "the still-water plane)");
  return v;
}

// The geometry of panel e of the wetted surface (of body size `size`), checked: valid corners
// (panel_corners), nonzero area, warp within kMaxPanelWarp of the diameter.
PanelGeometry checked_panel(const SurfaceMesh& wetted, const std::string& source_name, int e,
                            double size) {
  const Eigen::Matrix<double, Eigen::Dynamic, 3> v =
      panel_corners(wetted, source_name, e, 1e-9 * size, 1e-6 * size);
  PanelGeometry p;
  try {
    p = make_panel(v);
  } catch (const InputError&) {
    throw InputError(label(wetted, source_name, e), "degenerate panel: zero area",
                     "remove the panel or fix its corners");
  }
  if (p.area <= 1e-12 * size * size)
    throw InputError(label(wetted, source_name, e),
                     "degenerate panel: zero area (" + std::to_string(p.area) + " m^2)",
                     "remove the panel or fix its corners");
  if (p.warp > kMaxPanelWarp * p.diameter) {
    std::ostringstream s;
    s << "strongly warped quadrilateral: its corners are " << p.warp << " m from its mean plane, "
      << p.warp / p.diameter << " of its diameter (limit " << kMaxPanelWarp << ")";
    throw InputError(label(wetted, source_name, e), s.str(),
                     "split the panel into two triangles or refine the mesh");
  }
  return p;
}

// One use of an edge by a panel: the edge from corner k to corner k + 1, forward when it runs
// from the smaller to the larger merged node index.
struct EdgeUse {
  int panel, k;
  bool forward;
};

// The edges of the wetted surface on merged nodes (within same_tol), each as the list of its
// uses, in a deterministic order: by the first use's panel and corner.
std::vector<std::vector<EdgeUse>> panel_edges(const SurfaceMesh& wetted, double same_tol) {
  const std::vector<int> canon = merge_coincident_nodes(wetted.nodes, same_tol);
  const int n_el = wetted.element_count();
  std::unordered_map<std::uint64_t, std::vector<EdgeUse>> edges;  // key (min, max)
  edges.reserve(static_cast<std::size_t>(4 * n_el));
  for (int e = 0; e < n_el; ++e) {
    const MeshElement& el = wetted.elements[e];
    const int nv = el.node_count();
    for (int k = 0; k < nv; ++k) {
      const int a = canon[el.nodes[k]], b = canon[el.nodes[(k + 1) % nv]];
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
                                static_cast<std::uint32_t>(std::max(a, b));
      edges[key].push_back({e, k, a < b});
    }
  }
  std::vector<std::vector<EdgeUse>> lists;
  lists.reserve(edges.size());
  for (auto& kv : edges) lists.push_back(std::move(kv.second));
  std::sort(lists.begin(), lists.end(), [](const auto& a, const auto& b) {
    return std::make_pair(a[0].panel, a[0].k) < std::make_pair(b[0].panel, b[0].k);
  });
  return lists;
}

// Checks the edge topology (each edge used by at most two panels, in opposite directions; an
// edge of one panel only lies on z = 0, within z_tol) and returns the waterline: the edges of
// one panel, in the order of `edges`.
std::vector<PanelMesh::WaterlineEdge> check_edges(const SurfaceMesh& wetted,
                                                  const std::string& source_name,
                                                  const std::vector<std::vector<EdgeUse>>& edges,
                                                  double z_tol) {
  std::vector<PanelMesh::WaterlineEdge> waterline;
  for (const std::vector<EdgeUse>& uses : edges) {
    const EdgeUse& u0 = uses[0];
    const MeshElement& el0 = wetted.elements[u0.panel];
    const int na = el0.nodes[u0.k], nb = el0.nodes[(u0.k + 1) % el0.node_count()];
    const std::string edge_str = "the edge from " + point_string(wetted.nodes.row(na)) + " to " +
                                 point_string(wetted.nodes.row(nb));
    if (uses.size() > 2)
      throw InputError(label(wetted, source_name, u0.panel),
                       edge_str + " is shared by " + std::to_string(uses.size()) +
                           " panels (non-manifold surface)",
                       "give a single closed wetted surface; remove internal or duplicate panels");
    if (uses.size() == 2) {
      const EdgeUse& u1 = uses[1];
      if (u0.forward == u1.forward)
        throw InputError(label(wetted, source_name, u1.panel),
                         "inconsistent normals: " + edge_str +
                             " is used in the same direction by " +
                             label(wetted, source_name, u0.panel) +
                             " and by this panel, so one of them has its normal flipped",
                         "reverse the corner order of the flipped panel so that all normals point "
                         "out of the body, into the fluid");
      continue;
    }
    if (std::abs(wetted.nodes(na, 2)) > z_tol || std::abs(wetted.nodes(nb, 2)) > z_tol)
      throw InputError(label(wetted, source_name, u0.panel),
                       "open mesh below the waterline: " + edge_str +
                           " belongs to this panel only and is not on z = 0",
                       "close the wetted surface (missing or unconnected panels; merge "
                       "coincident nodes)");
    waterline.push_back({na, nb, u0.panel});
  }
  return waterline;
}

}  // namespace

PanelMesh make_panel_mesh(const SurfaceMesh& wetted, const std::string& source_name) {
  PanelMesh mesh;
  mesh.surface = wetted;
  mesh.source_name = source_name;
  const int n_el = wetted.element_count();
  if (n_el == 0)
    throw InputError(source_name, "the wetted surface has no panels",
                     "give the mesh of the wetted surface (z <= 0)");
  const Eigen::Vector3d lo = wetted.nodes.colwise().minCoeff().transpose();
  const Eigen::Vector3d hi = wetted.nodes.colwise().maxCoeff().transpose();
  mesh.body_size = (hi - lo).maxCoeff();
  const double size = mesh.body_size;
  const double z_tol = 1e-6 * size, same_tol = 1e-9 * size;

  mesh.panels.reserve(n_el);
  for (int e = 0; e < n_el; ++e) mesh.panels.push_back(checked_panel(wetted, source_name, e, size));
  mesh.waterline = check_edges(wetted, source_name, panel_edges(wetted, same_tol), z_tol);

  // Enclosed volume by the divergence theorem, V = int z n_z dS over the wetted surface closed
  // by the waterplane (z = 0 there): V = sum z_c n_z A, exact for flat panels.
  for (const PanelGeometry& p : mesh.panels) mesh.volume += p.centroid.z() * p.normal.z() * p.area;
  if (mesh.volume < -1e-12 * size * size * size) {
    std::ostringstream s;
    s << "inverted normals: the enclosed volume sum z n_z A is " << mesh.volume
      << " m^3 < 0, so the normals point into the body";
    throw InputError(source_name, s.str(),
                     "reverse the corner order of every panel (normals out of the body, into the "
                     "fluid)");
  }
  return mesh;
}

std::vector<int> mirror_panel_map(const PanelMesh& mesh, int axis, double tol) {
  return mirror_panel_map(mesh.panels, axis, tol);
}

std::vector<int> mirror_panel_map(const std::vector<PanelGeometry>& panels, int axis, double tol) {
  const int n = static_cast<int>(panels.size());
  const int c = axis == 0 ? 1 : 0;  // mirrored coordinate: y for axis 0, x for axis 1
  const auto mirror = [c](Eigen::Vector3d p) {
    p(c) = -p(c);
    return p;
  };
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const auto key = [&](int i) { return panels[i].centroid.x(); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  std::vector<double> keys(n);
  for (int i = 0; i < n; ++i) keys[i] = key(order[i]);

  std::vector<int> map(n, -1);
  for (int i = 0; i < n; ++i) {
    const PanelGeometry& p = panels[i];
    const Eigen::Vector3d mc = mirror(p.centroid);
    auto it = std::lower_bound(keys.begin(), keys.end(), mc.x() - tol);
    for (; it != keys.end() && *it <= mc.x() + tol; ++it) {
      const int j = order[it - keys.begin()];
      const PanelGeometry& q = panels[j];
      if (q.n_vertices != p.n_vertices || (q.centroid - mc).norm() > tol) continue;
      bool all = true;
      for (int a = 0; a < p.n_vertices && all; ++a) {
        const Eigen::Vector3d mv = mirror(p.vertices[a]);
        bool found = false;
        for (int b = 0; b < q.n_vertices && !found; ++b) found = (q.vertices[b] - mv).norm() <= tol;
        all = found;
      }
      if (all) {
        map[i] = j;
        break;
      }
    }
    if (map[i] < 0) return {};
  }
  return map;
}

bool has_symmetry_plane(const PanelMesh& mesh, int axis, double tol) {
  return !mirror_panel_map(mesh, axis, tol).empty();
}

}  // namespace flexwave
