#include "io/MeshBuild.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace flexwave::meshbuild {

int MeshBuilder::add_node(const Eigen::Vector3d& p) {
  xyz_.push_back(p);
  return static_cast<int>(xyz_.size()) - 1;
}

int MeshBuilder::add_welded_node(const Eigen::Vector3d& p) {
  // + 0.0 turns -0 into +0 so that both land on one key.
  const std::array<double, 3> key{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};
  const auto it = welded_.find(key);
  if (it != welded_.end()) return it->second;
  const int id = add_node(p);
  welded_.emplace(key, id);
  return id;
}

bool MeshBuilder::add_element(const std::array<int, 4>& nodes, int n, int group) {
  std::array<int, 4> kept{-1, -1, -1, -1};
  int count = 0;
  for (int k = 0; k < n; ++k) {
    const int v = nodes[static_cast<std::size_t>(k)];
    if (count > 0 && kept[static_cast<std::size_t>(count - 1)] == v) continue;
    kept[static_cast<std::size_t>(count++)] = v;
  }
  if (count > 1 && kept[0] == kept[static_cast<std::size_t>(count - 1)]) --count;
  if (count < 3) return false;
  for (int a = 0; a < count; ++a)
    for (int b = a + 1; b < count; ++b)
      if (kept[static_cast<std::size_t>(a)] == kept[static_cast<std::size_t>(b)]) return false;
  MeshElement e;
  e.group = group;
  for (int k = 0; k < count; ++k)
    e.nodes[static_cast<std::size_t>(k)] = kept[static_cast<std::size_t>(k)];
  mesh_.elements.push_back(e);
  return true;
}

int MeshBuilder::group(std::string_view name) { return mesh_.add_group(name); }

SurfaceMesh MeshBuilder::finish(std::vector<int>* new_index_out) const {
  SurfaceMesh out;
  out.group_names = mesh_.group_names;
  std::vector<int> new_index(xyz_.size(), -1);
  for (const MeshElement& e : mesh_.elements)
    for (int k = 0; k < e.node_count(); ++k)
      new_index[static_cast<std::size_t>(e.nodes[static_cast<std::size_t>(k)])] = 0;
  int n = 0;
  for (int& v : new_index)
    if (v == 0) v = n++;
  out.nodes.resize(n, 3);
  for (std::size_t i = 0; i < xyz_.size(); ++i)
    if (new_index[i] >= 0) out.nodes.row(new_index[i]) = xyz_[i].transpose();
  out.elements = mesh_.elements;
  for (MeshElement& e : out.elements)
    for (int k = 0; k < e.node_count(); ++k) {
      int& v = e.nodes[static_cast<std::size_t>(k)];
      v = new_index[static_cast<std::size_t>(v)];
    }
  if (new_index_out) *new_index_out = std::move(new_index);
  return out;
}

void mirror_append(SurfaceMesh& mesh, int axis) {
  const Eigen::Index n = mesh.nodes.rows();
  if (n == 0) return;
  const double extent =
      (mesh.nodes.colwise().maxCoeff() - mesh.nodes.colwise().minCoeff()).maxCoeff();
  const double on_plane = 1e-9 * std::max(extent, 1e-300);
  std::vector<int> image(static_cast<std::size_t>(n));
  std::vector<Eigen::RowVector3d> added;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (std::abs(mesh.nodes(i, axis)) <= on_plane) {
      mesh.nodes(i, axis) = 0.0;
      image[static_cast<std::size_t>(i)] = static_cast<int>(i);
    } else {
      Eigen::RowVector3d p = mesh.nodes.row(i);
      p(axis) = -p(axis);
      image[static_cast<std::size_t>(i)] =
          static_cast<int>(n + static_cast<Eigen::Index>(added.size()));
      added.push_back(p);
    }
  }
  mesh.nodes.conservativeResize(n + static_cast<Eigen::Index>(added.size()), 3);
  for (std::size_t k = 0; k < added.size(); ++k)
    mesh.nodes.row(n + static_cast<Eigen::Index>(k)) = added[k];
  const std::size_t ne = mesh.elements.size();
  for (std::size_t e = 0; e < ne; ++e) {
    MeshElement m = mesh.elements[e];
    const int c = m.node_count();
    MeshElement r;
    r.group = m.group;
    for (int k = 0; k < c; ++k)
      r.nodes[static_cast<std::size_t>(k)] =
          image[static_cast<std::size_t>(m.nodes[static_cast<std::size_t>(c - 1 - k)])];
    mesh.elements.push_back(r);
  }
}

int merge_triangle_pairs(SurfaceMesh& mesh) {
  const auto point = [&](int v) -> Eigen::Vector3d { return mesh.nodes.row(v).transpose(); };
  // Each triangle rotated to (r, p, q) with p -> q its longest edge.
  struct Tri {
    int r, p, q;
  };
  std::vector<Tri> tri(mesh.elements.size(), Tri{-1, -1, -1});
  std::map<std::pair<int, int>, std::vector<int>> by_edge;
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const MeshElement& el = mesh.elements[e];
    if (!el.is_triangle()) continue;
    int best = 0;
    double longest = -1;
    for (int k = 0; k < 3; ++k) {
      const double l = (point(el.nodes[static_cast<std::size_t>(k)]) -
                        point(el.nodes[static_cast<std::size_t>((k + 1) % 3)]))
                           .norm();
      if (l > longest) {
        longest = l;
        best = k;
      }
    }
    tri[e] = {el.nodes[static_cast<std::size_t>((best + 2) % 3)],
              el.nodes[static_cast<std::size_t>(best)],
              el.nodes[static_cast<std::size_t>((best + 1) % 3)]};
    by_edge[{std::min(tri[e].p, tri[e].q), std::max(tri[e].p, tri[e].q)}].push_back(
        static_cast<int>(e));
  }
  const auto normal = [&](int a, int b, int c) {
    return Eigen::Vector3d((point(b) - point(a)).cross(point(c) - point(a)));
  };
  std::vector<char> drop(mesh.elements.size(), 0);
  int made = 0;
  for (const auto& [edge, list] : by_edge) {
    if (list.size() != 2) continue;
    const std::size_t e1 = static_cast<std::size_t>(list[0]),
                      e2 = static_cast<std::size_t>(list[1]);
    const Tri a = tri[e1], b = tri[e2];
    if (mesh.elements[e1].group != mesh.elements[e2].group || a.p != b.q || a.q != b.p) continue;
    const Eigen::Vector3d n1 = normal(a.r, a.p, a.q), n2 = normal(b.r, b.p, b.q);
    if (!(n1.norm() > 0) || !(n2.norm() > 0) || n1.normalized().dot(n2.normalized()) < 1 - 5e-13)
      continue;
    // Quad r1, p, r2, q: convex when both triangles of the other diagonal face the same way.
    if (normal(a.r, a.p, b.r).dot(n1) <= 0 || normal(a.r, b.r, a.q).dot(n1) <= 0) continue;
    MeshElement& q = mesh.elements[e1];
    q.nodes = {a.r, a.p, b.r, a.q};
    drop[e2] = 1;
    ++made;
  }
  std::vector<MeshElement> kept;
  for (std::size_t e = 0; e < mesh.elements.size(); ++e)
    if (!drop[e]) kept.push_back(mesh.elements[e]);
  mesh.elements = std::move(kept);
  return made;
}

}  // namespace flexwave::meshbuild
