#include <Eigen/Geometry>

#include "solver/structure/StressRecovery.hpp"

#include "solver/structure/ShellTriangle.hpp"

namespace flexwave {

Eigen::Matrix3d element_axes(const SurfaceMesh& mesh, int element) {
  const MeshElement& el = mesh.elements[static_cast<std::size_t>(element)];
  auto x = [&](int k) {
    return Eigen::Vector3d(mesh.nodes.row(el.nodes[static_cast<std::size_t>(k)]).transpose());
  };
  const Eigen::Vector3d n = mesh.element_normal(element);
  Eigen::Vector3d e1 = el.is_triangle() ? Eigen::Vector3d(x(1) - x(0))
                                        : Eigen::Vector3d(0.5 * ((x(1) - x(0)) + (x(2) - x(3))));
  return axes_with_normal(e1, n);
}

Eigen::Matrix3d axes_with_normal(const Eigen::Vector3d& e1_in, const Eigen::Vector3d& n) {
  const Eigen::Vector3d e1 = (e1_in - e1_in.dot(n) * n).normalized();
  Eigen::Matrix3d r;
  r.row(0) = e1.transpose();
  r.row(1) = n.cross(e1).transpose();
  r.row(2) = n.transpose();
  return r;
}

namespace {
Eigen::Vector3d in_plane(const Eigen::Matrix3d& axes, const Eigen::Matrix3d& s_global) {
  const Eigen::Matrix3d s = axes * s_global * axes.transpose();
  return {s(0, 0), s(1, 1), s(0, 1)};
}
}  // namespace

std::vector<ElementStress> element_stresses(const ShellModel& model,
                                            const Eigen::VectorXd& displacement) {
  const SurfaceMesh& mesh = model.mesh;
  std::vector<ElementStress> out(static_cast<std::size_t>(mesh.element_count()));
#pragma omp parallel for schedule(static)
  for (int e = 0; e < mesh.element_count(); ++e) {
    const MeshElement& el = mesh.elements[static_cast<std::size_t>(e)];
    const ShellSection& sec = model.sections[static_cast<std::size_t>(el.group)];
    std::vector<std::array<int, 3>> tris;
    if (el.is_triangle()) {
      tris.push_back({el.nodes[0], el.nodes[1], el.nodes[2]});
    } else {
      const int c = model.quad_centre[static_cast<std::size_t>(e)];
      for (int k = 0; k < 4; ++k)
        tris.push_back({el.nodes[static_cast<std::size_t>(k)],
                        el.nodes[static_cast<std::size_t>((k + 1) % 4)], c});
    }
    Eigen::Matrix3d top = Eigen::Matrix3d::Zero(), bot = Eigen::Matrix3d::Zero(),
                    mem = Eigen::Matrix3d::Zero();
    double area = 0.0;
    for (const auto& t : tris) {
      Eigen::Matrix3d xyz;
      Vec18 d;
      for (int k = 0; k < 3; ++k) {
        xyz.row(k) = model.fe_nodes.row(t[static_cast<std::size_t>(k)]);
        d.segment<6>(6 * k) = displacement.segment<6>(6 * t[static_cast<std::size_t>(k)]);
      }
      const ShellTriangleStress s = shell_triangle_stress(xyz, sec, d);
      const double a = 0.5 * (xyz.row(1) - xyz.row(0)).cross(xyz.row(2) - xyz.row(0)).norm();
      top += a * stress_to_global(s.rotation, s.top());
      bot += a * stress_to_global(s.rotation, s.bottom());
      mem += a * stress_to_global(s.rotation, s.membrane);
      area += a;
    }
    ElementStress& r = out[static_cast<std::size_t>(e)];
    r.axes = element_axes(mesh, e);
    r.top_global = top / area;
    r.bottom_global = bot / area;
    r.membrane = in_plane(r.axes, mem / area);
    r.top = in_plane(r.axes, r.top_global);
    r.bottom = in_plane(r.axes, r.bottom_global);
  }
  return out;
}

}  // namespace flexwave
