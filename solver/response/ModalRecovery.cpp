#include "solver/response/ModalRecovery.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/Error.hpp"
#include "solver/structure/ShellTriangle.hpp"
#include "solver/structure/StressRecovery.hpp"

namespace flexwave {
namespace {

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string point_where(const RecoveryPointSpec& p, std::size_t i) {
  std::string label = p.name;
  if (label.empty()) label.append("#").append(std::to_string(i + 1));
  std::string w = "output point '";
  w.append(label).append("'");
  return w;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// (s11, s22, s12) of a global tensor in the axes r (rows e1, e2, e3).
Eigen::Vector3d in_axes(const Eigen::Matrix3d& r, const Eigen::Matrix3d& s_global) {
  const Eigen::Matrix3d s = r * s_global * r.transpose();
  return {s(0, 0), s(1, 1), s(0, 1)};
}

// Top and bottom fibre stress tensors (global axes) at the centre of mesh element e for the
// displacement column d: the area-weighted mean over its triangles, as element_stresses
// (solver/structure/StressRecovery.cpp) computes them for every element; here only for the
// elements at the output points (a mode of the 12 000-element barge: 0.2 s for all elements).
struct FibreStress {
  Eigen::Matrix3d top = Eigen::Matrix3d::Zero(), bottom = Eigen::Matrix3d::Zero();
};
FibreStress element_fibre_stress(const ShellModel& model, int e,
                                 const Eigen::Ref<const Eigen::VectorXd>& d) {
  const MeshElement& el = model.mesh.elements[static_cast<std::size_t>(e)];
  const ShellSection& sec = model.sections[static_cast<std::size_t>(el.group)];
  std::array<std::array<int, 3>, 4> tris{};
  int nt = 0;
  if (el.is_triangle()) {
    tris[nt++] = {el.nodes[0], el.nodes[1], el.nodes[2]};
  } else {
    const int c = model.quad_centre[static_cast<std::size_t>(e)];
    for (std::size_t k = 0; k < 4; ++k) tris[nt++] = {el.nodes[k], el.nodes[(k + 1) % 4], c};
  }
  FibreStress out;
  double area = 0.0;
  for (int t = 0; t < nt; ++t) {
    Eigen::Matrix3d xyz;
    Vec18 dt;
    for (std::size_t k = 0; k < 3; ++k) {
      const int node = tris[static_cast<std::size_t>(t)][k];
      xyz.row(static_cast<Eigen::Index>(k)) = model.fe_nodes.row(node);
      dt.segment<6>(6 * static_cast<Eigen::Index>(k)) = d.segment<6>(6 * Eigen::Index{node});
    }
    const ShellTriangleStress s = shell_triangle_stress(xyz, sec, dt);
    const double a = 0.5 * (xyz.row(1) - xyz.row(0)).cross(xyz.row(2) - xyz.row(0)).norm();
    out.top += a * stress_to_global(s.rotation, s.top());
    out.bottom += a * stress_to_global(s.rotation, s.bottom());
    area += a;
  }
  out.top /= area;
  out.bottom /= area;
  return out;
}

}  // namespace

const char* stress_component_name(int k) {
  static constexpr const char* names[kStressComponents] = {
      "s11_top",    "s22_top",      "s12_top",      "s11_bottom",  "s22_bottom",
      "s12_bottom", "s11_membrane", "s22_membrane", "s12_membrane"};
  return k >= 0 && k < kStressComponents ? names[k] : nullptr;
}

Eigen::Matrix3d recovery_axes(const Eigen::Vector3d& normal) {
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX() - n.x() * n;
  return axes_with_normal(x.norm() < 0.1 ? Eigen::Vector3d(Eigen::Vector3d::UnitY()) : x, n);
}

namespace {

void check_recovery_input(const ShellModel& model, const Eigen::MatrixXd& shapes,
                          double tolerance) {
  if (shapes.rows() != model.dof_count())
    throw InputError("modal recovery",
                     "the mode shapes have " + std::to_string(shapes.rows()) + " rows, the model " +
                         std::to_string(model.dof_count()) + " dofs (6 per fe node)",
                     "pass the shapes of the modal analysis of this model");
  if (!shapes.allFinite())
    throw InputError("modal recovery", "the mode shapes have non-finite entries");
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    throw InputError("modal recovery",
                     "the point tolerance " + number(tolerance) + " m is not a distance >= 0");
  if (model.mesh.node_count() == 0)
    throw InputError("modal recovery", "the structural mesh is empty");
}

// Point i at its nearest structural node (within tolerance); `use` gets a flag per element set:
// the point's sets, or all of them when it names none.
RecoveryPoint locate_point(const SurfaceMesh& mesh, const RecoveryPointSpec& p, std::size_t i,
                           double tolerance, std::vector<char>& use) {
  const std::string where = point_where(p, i);
  if (!p.position.allFinite()) throw InputError(where, "the position is not finite");
  RecoveryPoint r;
  r.name = p.name;
  r.node = mesh.nearest_node(p.position);
  const Eigen::Vector3d x = mesh.nodes.row(r.node).transpose();
  r.distance = (x - p.position).norm();
  if (r.distance > tolerance)
    throw InputError(where,
                     "position (" + number(p.position.x()) + ", " + number(p.position.y()) + ", " +
                         number(p.position.z()) + ") m is " + number(r.distance) +
                         " m from the nearest structural node " + std::to_string(r.node + 1) +
                         " at (" + number(x.x()) + ", " + number(x.y()) + ", " + number(x.z()) +
                         "), more than the tolerance " + number(tolerance) + " m",
                     "move the point onto the structure (e.g. to that node) or raise the "
                     "point tolerance");
  use.assign(mesh.group_names.size(), p.sets.empty() ? 1 : 0);
  for (const std::string& s : p.sets) {
    const int g = mesh.group_index(s);
    if (g < 0)
      throw InputError(where, "set '" + s + "' is not an element set of the structure",
                       "use one of: " + join(mesh.group_names));
    use[static_cast<std::size_t>(g)] = 1;
  }
  return r;
}

// The elements of each point's sets that contain its node; throws InputError for a point with
// none.
void attach_elements(const SurfaceMesh& mesh, const std::vector<RecoveryPointSpec>& points,
                     const std::vector<std::vector<char>>& use_group,
                     std::vector<RecoveryPoint>& located) {
  for (int e = 0; e < mesh.element_count(); ++e) {
    const MeshElement& el = mesh.elements[static_cast<std::size_t>(e)];
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!use_group[i][static_cast<std::size_t>(el.group)]) continue;
      const int node = located[i].node;
      if (std::find(el.nodes.begin(), el.nodes.begin() + el.node_count(), node) !=
          el.nodes.begin() + el.node_count())
        located[i].elements.push_back(e);
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i)
    if (located[i].elements.empty())
      throw InputError(point_where(points[i], i),
                       "no element " +
                           (points[i].sets.empty() ? std::string("")
                                                   : "of the sets " + join(points[i].sets) + " ") +
                           "contains its node " + std::to_string(located[i].node + 1),
                       "name the sets of the plates that meet at the point, or move the point");
}

// Stresses: per mode, the element stresses, then the area-weighted mean in recovery axes;
// kStressComponents rows per point, one column per mode.
Eigen::MatrixXd point_stresses(const ShellModel& model, const Eigen::MatrixXd& shapes,
                               const std::vector<RecoveryPoint>& located) {
  const SurfaceMesh& mesh = model.mesh;
  const auto np = static_cast<Eigen::Index>(located.size());
  Eigen::MatrixXd stress = Eigen::MatrixXd::Zero(kStressComponents * np, shapes.cols());
  std::vector<std::vector<std::pair<double, Eigen::Matrix3d>>> weights(located.size());
  for (std::size_t i = 0; i < located.size(); ++i) {
    double area = 0.0;
    for (int e : located[i].elements) area += mesh.element_area(e);
    for (int e : located[i].elements)
      weights[i].emplace_back(mesh.element_area(e) / area, recovery_axes(mesh.element_normal(e)));
  }
  for (Eigen::Index j = 0; j < shapes.cols(); ++j) {
    for (std::size_t i = 0; i < located.size(); ++i) {
      Eigen::Matrix<double, kStressComponents, 1> s =
          Eigen::Matrix<double, kStressComponents, 1>::Zero();
      const std::vector<int>& els = located[i].elements;
      for (std::size_t q = 0; q < els.size(); ++q) {
        const FibreStress st = element_fibre_stress(model, els[q], shapes.col(j));
        const auto& [w, r] = weights[i][q];
        s.segment<3>(0) += w * in_axes(r, st.top);
        s.segment<3>(3) += w * in_axes(r, st.bottom);
        // Membrane = mean of the two fibres (top = membrane + bending, bottom = membrane -
        // bending).
        s.segment<3>(6) += w * in_axes(r, 0.5 * (st.top + st.bottom));
      }
      stress.block(kStressComponents * static_cast<Eigen::Index>(i), j, kStressComponents, 1) = s;
    }
  }
  return stress;
}

}  // namespace

ModalRecovery modal_recovery(const ShellModel& model, const Eigen::MatrixXd& shapes,
                             const std::vector<RecoveryPointSpec>& points, double tolerance) {
  check_recovery_input(model, shapes, tolerance);
  ModalRecovery out;
  out.points.reserve(points.size());
  std::vector<std::vector<char>> use_group(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    out.points.push_back(locate_point(model.mesh, points[i], i, tolerance, use_group[i]));
  attach_elements(model.mesh, points, use_group, out.points);

  // Displacements: the node's translations.
  const auto np = static_cast<Eigen::Index>(points.size());
  out.displacement.resize(3 * np, shapes.cols());
  for (Eigen::Index i = 0; i < np; ++i)
    out.displacement.middleRows(3 * i, 3) =
        shapes.middleRows(6 * Eigen::Index{out.points[static_cast<std::size_t>(i)].node}, 3);
  out.stress = point_stresses(model, shapes, out.points);
  return out;
}

}  // namespace flexwave
