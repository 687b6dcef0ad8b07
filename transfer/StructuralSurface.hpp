// The structural side of a pressure mapping (transfer/PressureMapping.hpp): the wetted elements of
// the structural mesh, the modes' nodal translations, and the Gauss points on which the mapped
// pressure becomes consistent nodal loads.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/SurfaceMesh.hpp"

namespace flexwave {

// The wetted elements of mesh (empty = all) and the nodal translations of the modes,
// (3 n_nodes) x n_modes with row 3 m + k (translations_of(ModalResult::shapes)).
struct StructuralSurface {
  SurfaceMesh mesh;
  std::vector<int> wetted_elements;
  Eigen::MatrixXd modes;
};

// Rows 6 m + k, k < 3, of a 6-dof-per-node mode matrix.
Eigen::MatrixXd translations_of(const Eigen::MatrixXd& shapes_6dof);

// InputError unless structure.modes has 3 rows per node, `modes` columns and finite entries and
// every wetted element is an element of the mesh; an empty wetted_elements becomes all elements.
void check_structural_surface(StructuralSurface& structure, Eigen::Index modes);

// The nodes of the wetted elements, ascending.
std::vector<int> wetted_nodes(const StructuralSurface& structure);

// One integration point of a structural element: weight * |Jacobian| (m^2), unit normal out of
// the structure, position (m) and the element's shape-function values there.
struct GaussPoint {
  int element = 0;
  double weight = 0;
  Eigen::Vector3d x, normal;
  std::array<double, 4> n{};
};

// The Gauss points of the listed elements, element by element. Quadrilaterals: bilinear map,
// 3 x 3 Gauss-Legendre. Triangles: linear map, the 6-point degree-4 rule (Dunavant 1985, table for
// p = 4).
std::vector<GaussPoint> gauss_points(const SurfaceMesh& mesh, const std::vector<int>& elements);

}  // namespace flexwave
