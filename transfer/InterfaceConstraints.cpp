#include "transfer/InterfaceConstraints.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/Error.hpp"

namespace flexwave {

namespace {

struct BoundaryNode {
  int node;
  Eigen::Vector3d x, normal;
  Eigen::Matrix<double, 3, 2> j;
  int degenerate = -1;                 // the collapsed parameter (0 or 1), or -1
  std::vector<Eigen::Vector3d> edges;  // unit 3-D tangents of the patch sides through the node
};

// w with w . theta = dp/dtau for unit tangent tau (theta = J^T g, g in the tangent plane).
Eigen::Vector2d tangential_row(const Eigen::Matrix<double, 3, 2>& j, const Eigen::Vector3d& tau) {
  const Eigen::Matrix2d g = j.transpose() * j;
  return g.ldlt().solve(j.transpose() * tau);
}

// The boundary nodes of the mesh with their point, normal, Jacobian, collapsed parameter and
// the unit tangents of the patch sides through them.
std::vector<BoundaryNode> boundary_nodes(const SmoothingMesh& mesh) {
  const ParametricDomain& dom = mesh.domain();
  std::vector<BoundaryNode> b;
  for (int n = 0; n < mesh.node_count(); ++n) {
    const auto& nd = mesh.node(n);
    if (!nd.boundary) continue;
    const ParametricPatch& p = dom.patch(nd.patch);
    BoundaryNode bn;
    bn.node = n;
    bn.x = p.point(nd.uv);
    bn.normal = p.normal(nd.uv);
    bn.j = p.jacobian(nd.uv);
    for (int c = 0; c < 2; ++c)
      if (bn.j.col(c).norm() < 1e-9) bn.degenerate = c;
    const double eps = 1e-12 * p.size();
    // Sides u = const run along v (column 1), sides v = const along u (column 0).
    const bool on_u_side = nd.uv.x() <= p.lower().x() + eps || nd.uv.x() >= p.upper().x() - eps;
    const bool on_v_side = nd.uv.y() <= p.lower().y() + eps || nd.uv.y() >= p.upper().y() - eps;
    if (on_u_side && bn.j.col(1).norm() >= 1e-9) bn.edges.push_back(bn.j.col(1).normalized());
    if (on_v_side && bn.j.col(0).norm() >= 1e-9) bn.edges.push_back(bn.j.col(0).normalized());
    b.push_back(bn);
  }
  return b;
}

// Clusters of coincident points (within tol_x), found by a sweep along x and a union-find:
// clusters[r] lists the nodes whose root is r (empty for the other r).
std::vector<std::vector<int>> coincident_clusters(const std::vector<BoundaryNode>& b,
                                                  double tol_x) {
  std::vector<int> order(b.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int l, int r) {
    return b[static_cast<std::size_t>(l)].x.x() < b[static_cast<std::size_t>(r)].x.x();
  });
  std::vector<int> parent(b.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)];
    return i;
  };
  for (std::size_t a = 0; a < order.size(); ++a)
    for (std::size_t c = a + 1; c < order.size(); ++c) {
      const auto& pa = b[static_cast<std::size_t>(order[a])];
      const auto& pc = b[static_cast<std::size_t>(order[c])];
      if (pc.x.x() - pa.x.x() > tol_x) break;
      if ((pc.x - pa.x).norm() <= tol_x) {
        const int ra = root(order[a]), rc = root(order[c]);
        if (ra != rc) parent[static_cast<std::size_t>(std::max(ra, rc))] = std::min(ra, rc);
      }
    }
  std::vector<std::vector<int>> clusters(b.size());
  for (std::size_t i = 0; i < b.size(); ++i)
    clusters[static_cast<std::size_t>(root(static_cast<int>(i)))].push_back(static_cast<int>(i));
  return clusters;
}

// Throws InputError where a boundary node alone at its point lies on another patch's boundary
// (the grids of the two patches do not match along their shared edge).
void check_lone_nodes(const SmoothingMesh& mesh, const std::vector<BoundaryNode>& b,
                      const std::vector<std::vector<int>>& clusters, double tol_x) {
  const ParametricDomain& dom = mesh.domain();
  for (const auto& cl : clusters) {
    if (cl.size() != 1) continue;
    const BoundaryNode& bn = b[static_cast<std::size_t>(cl[0])];
    const int own = mesh.node(bn.node).patch;
    for (int k = 0; k < dom.patch_count(); ++k) {
      if (k == own) continue;
      const PatchProjection pr = dom.patch(k).project_clamped(bn.x);  // cheap: no Ipopt
      if (pr.distance > tol_x) continue;
      const ParametricPatch& p = dom.patch(k);
      const double eps = 1e-9 * p.size();
      const bool on_boundary = pr.uv.x() <= p.lower().x() + eps ||
                               pr.uv.x() >= p.upper().x() - eps ||
                               pr.uv.y() <= p.lower().y() + eps || pr.uv.y() >= p.upper().y() - eps;
      if (on_boundary) {
        std::ostringstream w;
        w << "smoothing mesh, patches '" << dom.patch(own).name() << "' and '" << p.name() << "'";
        throw InputError(w.str(), "their grids do not match along the shared edge",
                         "mesh all patches with one element size, or give equal counts along "
                         "shared edges");
      }
    }
  }
}

// The degree of freedom k (0: value, 1-2: parametric gradient) of a boundary node.
int dof(const BoundaryNode& n, int k) { return 3 * n.node + k; }

// The relations of the collapsed nodes of one cluster: each collapsed parametric derivative is
// zero, and the remaining derivatives are those of one tangent-plane gradient g.
void degenerate_relations(const std::vector<const BoundaryNode*>& m,
                          std::vector<LinearRelation>& rel, InterfaceReport& rep) {
  std::vector<const BoundaryNode*> deg;
  for (const BoundaryNode* n : m)
    if (n->degenerate >= 0) deg.push_back(n);
  rep.degenerate_nodes += static_cast<int>(deg.size());
  const Eigen::Vector3d nrm = deg[0]->normal;
  Eigen::Vector3d e1 = nrm.unitOrthogonal(), e2 = nrm.cross(e1);
  Eigen::MatrixXd c(static_cast<Eigen::Index>(deg.size()), 2);
  for (std::size_t i = 0; i < deg.size(); ++i) {
    const int k = deg[i]->degenerate;
    rel.push_back({{{dof(*deg[i], 1 + k), 1.0}}});
    const Eigen::Vector3d jt = deg[i]->j.col(1 - k);
    c.row(static_cast<Eigen::Index>(i)) << jt.dot(e1), jt.dot(e2);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(c, Eigen::ComputeFullU);
  const Eigen::VectorXd s = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > 1e-9 * std::max(1.0, s(0))) ++rank;
  const Eigen::MatrixXd& u = svd.matrixU();
  for (Eigen::Index col = rank; col < u.cols(); ++col) {
    LinearRelation r;
    for (std::size_t i = 0; i < deg.size(); ++i)
      if (std::abs(u(static_cast<Eigen::Index>(i), col)) > 1e-14)
        r.terms.emplace_back(dof(*deg[i], 2 - deg[i]->degenerate),
                             u(static_cast<Eigen::Index>(i), col));
    if (!r.terms.empty()) rel.push_back(r);
  }
}

// The gradient relations of two coincident nodes a, c of different patches: at a smooth join
// the whole gradient of c follows from that of a; at a fold the tangential derivatives along
// each common edge agree.
void pair_relations(const BoundaryNode& a, const BoundaryNode& c, std::vector<LinearRelation>& rel,
                    InterfaceReport& rep) {
  // At a collapsed point the collapsed nodes share one gradient (degenerate_relations); a node
  // of another patch that meets them there (a fold ending at the corner of a collapsed edge,
  // e.g. the flexible cylinder's rim at the waterline) still has its tangential derivative
  // matched to theirs along the common edge.
  const bool collapsed = a.degenerate >= 0 || c.degenerate >= 0;
  if (a.degenerate >= 0 && c.degenerate >= 0) return;
  if (!collapsed && std::abs(a.normal.dot(c.normal)) > 1 - 1e-9) {
    // Smooth join: theta_c = J_c^T J_a (J_a^T J_a)^-1 theta_a.
    const Eigen::Matrix2d g = a.j.transpose() * a.j;
    const Eigen::Matrix2d map = c.j.transpose() * a.j * g.inverse();
    for (int r = 0; r < 2; ++r) {
      LinearRelation lr;
      lr.terms.emplace_back(dof(c, 1 + r), 1.0);
      for (int q = 0; q < 2; ++q)
        if (std::abs(map(r, q)) > 1e-14) lr.terms.emplace_back(dof(a, 1 + q), -map(r, q));
      rel.push_back(lr);
    }
    ++rep.smooth_pairs;
    return;
  }
  for (const Eigen::Vector3d& ta : a.edges)
    for (const Eigen::Vector3d& tc : c.edges) {
      if (ta.cross(tc).norm() > 1e-6) continue;
      const Eigen::Vector2d wa = tangential_row(a.j, ta), wc = tangential_row(c.j, ta);
      LinearRelation lr;
      for (int q = 0; q < 2; ++q)
        if (std::abs(wc(q)) > 1e-14) lr.terms.emplace_back(dof(c, 1 + q), wc(q));
      for (int q = 0; q < 2; ++q)
        if (std::abs(wa(q)) > 1e-14) lr.terms.emplace_back(dof(a, 1 + q), -wa(q));
      rel.push_back(lr);
      ++rep.fold_pairs;
    }
}

}  // namespace

std::vector<LinearRelation> interface_relations(const SmoothingMesh& mesh,
                                                InterfaceReport* report) {
  const double tol_x = 1e-9 * mesh.domain().size();
  const std::vector<BoundaryNode> b = boundary_nodes(mesh);
  const std::vector<std::vector<int>> clusters = coincident_clusters(b, tol_x);
  check_lone_nodes(mesh, b, clusters, tol_x);

  std::vector<LinearRelation> rel;
  InterfaceReport rep;
  for (const auto& cl : clusters) {
    std::vector<const BoundaryNode*> m;
    for (int i : cl) m.push_back(&b[static_cast<std::size_t>(i)]);
    const bool any_degenerate =
        std::any_of(m.begin(), m.end(), [](const BoundaryNode* n) { return n->degenerate >= 0; });
    if (m.size() < 2 && !any_degenerate) continue;
    if (m.size() >= 2) ++rep.clusters;
    // The values of all nodes at the point agree.
    for (std::size_t i = 1; i < m.size(); ++i)
      rel.push_back({{{dof(*m[i], 0), 1.0}, {dof(*m[0], 0), -1.0}}});
    if (any_degenerate) degenerate_relations(m, rel, rep);
    for (std::size_t i = 0; i < m.size(); ++i)
      for (std::size_t k = i + 1; k < m.size(); ++k) pair_relations(*m[i], *m[k], rel, rep);
  }
  if (report) *report = rep;
  return rel;
}

}  // namespace flexwave
