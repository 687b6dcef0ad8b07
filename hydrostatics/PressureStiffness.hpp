// The external-pressure part K^p of the hydrostatic stiffness of a flexible floating shell
// structure (docs/ARCHITECTURE.md step 5; Huang 2004 eq. (6.14); Huang & Riggs 2000, Marine Structures
// 13:91; docs/HYDROSTATICS.md), per wetted triangle of the shell model and assembled over its
// structural dofs, and its projection C^p = Psi^T K^p Psi onto a set of modes.
//
//   K^p_ij = -rho g int_S0 [ psi^j_3 (psi^i . N)
//                            + x3 ( (psi^i . N) div_S psi^j - psi^i_k N_l (grad_S psi^j_l)_k ) ] dS
//
// i = test (force) mode = row, j = displacement mode = column; N = unit normal into the fluid; x3
// up from the still-water plane; the pressure is p = -rho g x3. The first term is the pressure
// gradient times the vertical displacement; the bracket is the change of the normal and of the
// area (Nanson, (6.11b)). It needs only surface derivatives: the normal derivatives in
// psi_l,l N_k - psi_l,k N_l cancel. Element matrices are unsymmetric; on a consistently oriented
// wetted surface closed by the waterline (x3 = 0 there) the assembled matrix is symmetric: the
// antisymmetric part of each triangle is an edge integral x3 (psi^i x psi^j) . tau that cancels
// between neighbours (docs/HYDROSTATICS.md).
//
// Discretisation: on each flat triangle of the shell model (a quadrilateral is its four triangles
// about the centre node, as in ShellModel) the displacement of the wetted face is the linear
// interpolation of the nodal u + z_f theta x N (Mindlin kinematics; z_f the offset of the wetted
// face from the meshed reference surface). Integrals are exact (quadratic integrands, edge-midpoint
// rule) on the submerged part of the triangle (clipped at x3 = 0). Rigid modes are reproduced
// exactly, so their 6 x 6 block is exact for the faceted surface.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <string>
#include <vector>

#include "core/SurfaceMesh.hpp"
#include "solver/structure/ShellModel.hpp"
#include "solver/structure/ShellTriangle.hpp"

namespace flexwave {

// Which terms of the pressure stiffness (seed section 6.3; docs FORMULATION.md 3.3).
enum class PressureFormulation {
  complete,  // Huang (6.14): all three terms (symmetric when assembled)
  newman,    // Newman 1994 (6.7): -rho g int (psi^j_3 + x3 div psi^j) psi^i . N, with the
             // through-thickness strain of the shell taken as 0 (div psi = div_S psi)
  price_wu,  // Price & Wu (6.6): -rho g int psi^j_3 psi^i . N
};

struct PressureStiffnessOptions {
  double water_density = 1025.0;  // kg/m^3, > 0
  double gravity = 9.80665;       // m/s^2, > 0
  PressureFormulation formulation = PressureFormulation::complete;
  // Element sets of the model whose elements face the water (the outer hull); empty = every set.
  // Internal plates (bulkheads, decks) must be left out: only the wetted surface carries pressure.
  std::vector<std::string> wetted_sets;
  // Where the wetted face lies, as a fraction of the section thickness t along N from the meshed
  // reference surface: 0 (default) = the meshed surface is the wetted surface (the generators mesh
  // the hull surface); 0.5 = the mesh is the mid-surface and the water touches the face t/2 out.
  // Geometry and displacements are both taken on that face (seed section 6.6.3). With a non-zero
  // offset the faces of non-coplanar neighbours do not meet, so the assembled matrix is symmetric
  // only where the wetted surface is flat; in [-0.5, 0.5].
  double face_offset = 0.0;
  // The element normals point into the body (the default expects them out of it, into the fluid).
  bool normals_into_body = false;
  void validate() const;  // throws InputError
};

// One flat triangle of the shell model that is at least partly below the still-water plane.
struct WettedTriangle {
  std::array<int, 3> fe_nodes{};  // nodes of ShellModel::fe_nodes, counter-clockwise about the
                                  // meshed element normal
  int element = -1;               // mesh element it belongs to
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // N, unit, into the fluid
  double offset = 0.0;  // z_f, m: the wetted face is the triangle moved by z_f N
  // The submerged part as sub-triangles: row r of each matrix = the barycentric coordinates of
  // corner r in the triangle (the whole triangle is the identity).
  std::vector<Eigen::Matrix3d> pieces;
};

struct WettedSurface {
  std::vector<WettedTriangle> triangles;
  // The submerged faces as flat triangles (normals into the fluid), for displaced_volume and the
  // classical coefficients of the same faceted surface. Group "wetted".
  SurfaceMesh mesh;
  double area = 0.0;  // m^2
};

// The wetted surface of the model: the triangles of the wetted sets, clipped at x3 = 0 (a triangle
// lying in the plane x3 = 0 is dry). Throws InputError for an unknown set name, when nothing is
// below the water, for two wetted elements oriented against each other (naming them) and for
// normals that point into the body (negative displaced volume).
WettedSurface wetted_surface(const ShellModel& model, const PressureStiffnessOptions& options);

// 18 x 18 element matrix of one wetted triangle over its three nodes' global dofs (node-major:
// ux, uy, uz, rx, ry, rz); row = test dof, column = displacement dof. xyz.row(a) = position of
// fe_nodes[a] (m). N/m, N/rad, N m/rad.
Mat18 pressure_stiffness_element(const WettedTriangle& triangle, const Eigen::Matrix3d& xyz,
                                 const PressureStiffnessOptions& options);

// Consistent nodal load of the still-water pressure on one wetted triangle (18: node-major
// forces and moments on its three nodes' global dofs): int lambda_a B^T (rho g x3 N) dS over the
// submerged part of the face (the fluid's force on the body; x3 < 0 there, so it pushes inwards).
Vec18 pressure_load_element(const WettedTriangle& triangle, const Eigen::Matrix3d& xyz,
                            const PressureStiffnessOptions& options);

// The assembled pressure load over the model's dofs (n_dof), N and N m.
Eigen::VectorXd assemble_pressure_load(const ShellModel& model, const WettedSurface& wetted,
                                       const PressureStiffnessOptions& options);

// The assembled K^p, n_dof x n_dof (dof = 6 fe_node + component, as ShellModel).
SparseMatrix assemble_pressure_stiffness(const ShellModel& model, const WettedSurface& wetted,
                                         const PressureStiffnessOptions& options);

// C^p = Psi^T K^p Psi for shapes Psi (n_dof x n_modes, e.g. ModalResult::shapes or
// rigid_body_modes): n_modes x n_modes, row = test mode. Element by element, no global matrix.
Eigen::MatrixXd modal_pressure_stiffness(const ShellModel& model, const WettedSurface& wetted,
                                         const Eigen::MatrixXd& shapes,
                                         const PressureStiffnessOptions& options);

// max |A - A^T| / max |A|: 0 for a symmetric matrix.
double asymmetry(const SparseMatrix& a);
double asymmetry(const Eigen::MatrixXd& a);

}  // namespace flexwave
