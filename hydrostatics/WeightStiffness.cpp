#include "hydrostatics/WeightStiffness.hpp"

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "core/CrossMatrix.hpp"
#include "core/Error.hpp"

namespace flexwave {
namespace {

// Calls f(nodes, xyz, section) for every flat triangle of the model (quadrilaterals as their four
// triangles about the centre node, as ShellModel builds them).
template <class F>
void for_each_triangle(const ShellModel& model, F&& f) {
  const SurfaceMesh& m = model.mesh;
  auto run = [&](const std::array<int, 3>& nodes, int e) {
    Eigen::Matrix3d xyz;
    for (int a = 0; a < 3; ++a) xyz.row(a) = model.fe_nodes.row(nodes[static_cast<std::size_t>(a)]);
    const int g = m.elements[static_cast<std::size_t>(e)].group;
    f(nodes, xyz, model.sections[static_cast<std::size_t>(g)]);
  };
  for (int e = 0; e < m.element_count(); ++e) {
    const MeshElement& el = m.elements[static_cast<std::size_t>(e)];
    if (el.is_triangle()) {
      run({el.nodes[0], el.nodes[1], el.nodes[2]}, e);
      continue;
    }
    const int c = model.quad_centre[static_cast<std::size_t>(e)];
    for (int k = 0; k < 4; ++k)
      run({el.nodes[static_cast<std::size_t>(k)], el.nodes[static_cast<std::size_t>((k + 1) % 4)],
           c},
          e);
  }
}

// 18 x 18 weight-term matrix of one triangle (see the header), row = test dof.
Mat18 weight_element(const Eigen::Matrix3d& xyz, const ShellSection& s, double gravity) {
  Mat18 w = Mat18::Zero();
  const double rho_t = s.density * s.thickness;
  if (rho_t == 0.0) return w;
  const Eigen::Vector3d x0 = xyz.row(0).transpose(), x1 = xyz.row(1).transpose(),
                        x2 = xyz.row(2).transpose();
  const Eigen::Vector3d an = (x1 - x0).cross(x2 - x0);
  const double twice_area = an.norm(), area = 0.5 * twice_area;
  const Eigen::Vector3d n = an / twice_area;
  const Eigen::Vector3d grad[3] = {n.cross(x2 - x1) / twice_area, n.cross(x0 - x2) / twice_area,
                                   n.cross(x1 - x0) / twice_area};
  const Eigen::Vector3d n_x_e3 = n.cross(Eigen::Vector3d::UnitZ());
  const double c = gravity * rho_t;
  for (int tb = 0; tb < 3; ++tb)
    for (int da = 0; da < 3; ++da) {
      // int lambda_b dA = A/3, int lambda_a lambda_b dA = A (1 + delta_ab) / 12.
      w.block<3, 3>(6 * tb, 6 * da) =
          c * area / 3.0 * grad[da] * Eigen::Vector3d::UnitZ().transpose();
      w.block<3, 3>(6 * tb, 6 * da + 3) =
          c * area * (tb == da ? 2.0 : 1.0) / 12.0 * n * n_x_e3.transpose();
    }
  return w;
}

}  // namespace


Eigen::MatrixXd modal_weight_stiffness(const ShellModel& model, const Eigen::MatrixXd& shapes,
                                       double gravity) {
  if (!(gravity > 0.0)) throw InputError("weight stiffness", "gravity must be > 0 (m/s^2)");
  if (shapes.rows() != model.dof_count())
    throw InputError("weight stiffness", "the mode shapes have " + std::to_string(shapes.rows()) +
                                             " rows, the model " +
                                             std::to_string(model.dof_count()) + " dofs");
  const Eigen::Index n = shapes.cols();
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd local(18, n);
  for_each_triangle(model, [&](const std::array<int, 3>& nodes, const Eigen::Matrix3d& xyz,
                               const ShellSection& s) {
    if (s.density * s.thickness == 0.0) return;
    const Mat18 w = weight_element(xyz, s, gravity);
    for (int a = 0; a < 3; ++a)
      local.middleRows<6>(6 * a) = shapes.middleRows<6>(6 * nodes[static_cast<std::size_t>(a)]);
    c.noalias() += local.transpose() * (w * local);
  });
  return c;
}

Eigen::Matrix3d equilibrium_stress_resultant(const ShellModel& model, const WettedSurface& wetted,
                                             const PressureStiffnessOptions& options) {
  options.validate();
  const double rg = options.water_density * options.gravity;
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  // Traction rho g x3 N on the wetted faces: int x_l x3 N_m dS (quadratic, edge-midpoint rule).
  for (int e = 0; e < wetted.mesh.element_count(); ++e) {
    const MeshElement& el = wetted.mesh.elements[static_cast<std::size_t>(e)];
    const Eigen::Vector3d a = wetted.mesh.nodes.row(el.nodes[0]).transpose(),
                          b = wetted.mesh.nodes.row(el.nodes[1]).transpose(),
                          c = wetted.mesh.nodes.row(el.nodes[2]).transpose();
    const Eigen::Vector3d an = 0.5 * (b - a).cross(c - a);  // area times N
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.5 * (a + b)), Eigen::Vector3d(0.5 * (b + c)),
                                     Eigen::Vector3d(0.5 * (c + a))})
      s += rg / 3.0 * p.z() * p * an.transpose();
  }
  // Weight: int x_l b_m dO = -g delta_m3 int rho_s x_l dO.
  for_each_triangle(
      model, [&](const std::array<int, 3>&, const Eigen::Matrix3d& xyz, const ShellSection& sec) {
        const double rho_t = sec.density * sec.thickness;
        if (rho_t == 0.0) return;
        const Eigen::Vector3d an =
            (xyz.row(1) - xyz.row(0)).transpose().cross((xyz.row(2) - xyz.row(0)).transpose());
        const Eigen::Vector3d centroid = xyz.colwise().mean().transpose();
        s.col(2) -= options.gravity * rho_t * 0.5 * an.norm() * centroid;
      });
  return s;
}

Matrix6d rigid_geometric_stiffness(const Eigen::Matrix3d& stress_resultant) {
  Eigen::Matrix3d a[6];
  for (int i = 0; i < 3; ++i) {
    a[i].setZero();                                     // translations: no gradient
    a[3 + i] = cross_matrix(Eigen::Vector3d::Unit(i));  // grad (e_i x x) = [e_i]x
  }
  Matrix6d k;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) k(i, j) = (a[i] * stress_resultant * a[j].transpose()).trace();
  return k;
}

}  // namespace flexwave
