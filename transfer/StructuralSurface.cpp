#include "transfer/StructuralSurface.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "core/Error.hpp"
#include "transfer/MappingChecks.hpp"

namespace flexwave {

Eigen::MatrixXd translations_of(const Eigen::MatrixXd& s) {
  if (s.rows() % 6 != 0) throw InputError("mode shapes", "need 6 rows per node");
  const Eigen::Index nn = s.rows() / 6;
  Eigen::MatrixXd t(3 * nn, s.cols());
  for (Eigen::Index m = 0; m < nn; ++m) t.middleRows(3 * m, 3) = s.middleRows(6 * m, 3);
  return t;
}

void check_structural_surface(StructuralSurface& structure, Eigen::Index modes) {
  const SurfaceMesh& sm = structure.mesh;
  if (structure.modes.rows() != 3 * sm.node_count() || structure.modes.cols() != modes)
    throw InputError("pressure transfer",
                     "the structural modes need 3 rows per structural node and as many columns as "
                     "the fluid modes",
                     "give the nodal translations (translations_of) of the same modes");
  check_finite(structure.modes, "the structural modes");
  if (structure.wetted_elements.empty())
    for (int e = 0; e < sm.element_count(); ++e) structure.wetted_elements.push_back(e);
  for (int e : structure.wetted_elements)
    if (e < 0 || e >= sm.element_count())
      throw InputError("pressure transfer", "a wetted element index is not an element of the mesh");
}

std::vector<int> wetted_nodes(const StructuralSurface& structure) {
  const SurfaceMesh& sm = structure.mesh;
  std::vector<int> out, is_wetted(static_cast<std::size_t>(sm.node_count()), 0);
  for (int e : structure.wetted_elements)
    for (int a = 0; a < sm.elements[static_cast<std::size_t>(e)].node_count(); ++a)
      is_wetted[static_cast<std::size_t>(sm.elements[static_cast<std::size_t>(e)].nodes[a])] = 1;
  for (int m = 0; m < sm.node_count(); ++m)
    if (is_wetted[static_cast<std::size_t>(m)]) out.push_back(m);
  return out;
}

std::vector<GaussPoint> gauss_points(const SurfaceMesh& mesh, const std::vector<int>& elements) {
  std::vector<GaussPoint> out;
  const double g3[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double w3[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const double a1 = 0.445948490915965, w1 = 0.223381589678011;
  const double a2 = 0.091576213509771, w2 = 0.109951743655322;
  const std::array<std::array<double, 3>, 6> tri{{{a1, a1, 1 - 2 * a1},
                                                  {a1, 1 - 2 * a1, a1},
                                                  {1 - 2 * a1, a1, a1},
                                                  {a2, a2, 1 - 2 * a2},
                                                  {a2, 1 - 2 * a2, a2},
                                                  {1 - 2 * a2, a2, a2}}};
  for (int e : elements) {
    const MeshElement& el = mesh.elements[static_cast<std::size_t>(e)];
    const auto x = [&](int a) -> Eigen::Vector3d {
      return mesh.nodes.row(el.nodes[static_cast<std::size_t>(a)]).transpose();
    };
    if (el.is_triangle()) {
      const Eigen::Vector3d c = (x(1) - x(0)).cross(x(2) - x(0));
      const double area = 0.5 * c.norm();
      for (int q = 0; q < 6; ++q) {
        GaussPoint g;
        g.element = e;
        g.weight = (q < 3 ? w1 : w2) * area;
        g.normal = c.normalized();
        for (int a = 0; a < 3; ++a) g.n[static_cast<std::size_t>(a)] = tri[q][a];
        g.x = tri[q][0] * x(0) + tri[q][1] * x(1) + tri[q][2] * x(2);
        out.push_back(g);
      }
      continue;
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double s = g3[i], t = g3[j];
        GaussPoint g;
        g.element = e;
        g.n = {0.25 * (1 - s) * (1 - t), 0.25 * (1 + s) * (1 - t), 0.25 * (1 + s) * (1 + t),
               0.25 * (1 - s) * (1 + t)};
        const Eigen::Vector3d xs =
            0.25 * (-(1 - t) * x(0) + (1 - t) * x(1) + (1 + t) * x(2) - (1 + t) * x(3));
        const Eigen::Vector3d xt =
            0.25 * (-(1 - s) * x(0) - (1 + s) * x(1) + (1 + s) * x(2) + (1 - s) * x(3));
        const Eigen::Vector3d c = xs.cross(xt);
        g.weight = w3[i] * w3[j] * c.norm();
        g.normal = c.normalized();
        g.x = g.n[0] * x(0) + g.n[1] * x(1) + g.n[2] * x(2) + g.n[3] * x(3);
        out.push_back(g);
      }
  }
  return out;
}

}  // namespace flexwave
