// Displacements and stresses at named output points of the shell model, per mode, so that the
// response at a point is the modal superposition sum_j q_j (row of the mode j column) by the
// caller (seed Huang 2004 ch. 5: the barge's vertical displacement and longitudinal stress
// sigma_11 at the bow, midship and quarter points, figures 5.7 and 5.14).
//
// A point is the mesh node nearest to its position. Its displacement is the node's translation
// (ux, uy, uz, global axes). Its stress is the area-weighted mean over the mesh elements at that
// node (of the point's element sets) of the element-centre stresses (the values of
// element_stresses, solver/structure/StressRecovery.hpp, computed here for those elements only),
// each rotated into recovery axes (recovery_axes): e3 the
// element normal, e1 global x projected onto the element plane (global y where the element is
// nearly normal to x, e.g. a transverse bulkhead), e2 = e3 x e1. So s11 is the longitudinal stress
// of a hull bottom, deck or side. "top" is the fibre on the side the element normal points to
// (the outer, wetted face of the generated hulls); the mean mixes the fibres of elements with
// opposite normals (e.g. at a plate junction): name the sets to keep one plate.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "solver/structure/ShellModel.hpp"

namespace flexwave {

struct RecoveryPointSpec {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m
  std::vector<std::string> sets;  // mesh groups used for the stress (empty = all at the node)
};

struct RecoveryPoint {
  std::string name;
  int node = -1;              // mesh node (also the fe node: mesh nodes come first)
  double distance = 0;        // m, from the given position to the node
  std::vector<int> elements;  // mesh elements averaged for the stress
};

// Component names, in row order, for the stress rows of one point.
inline constexpr int kStressComponents = 9;  // s11_top, s22_top, s12_top, s11_bottom,
                                             // s22_bottom, s12_bottom, s11_membrane,
                                             // s22_membrane, s12_membrane
// "s11_top" ... "s12_membrane" for k in [0, kStressComponents); nullptr otherwise.
const char* stress_component_name(int k);

struct ModalRecovery {
  std::vector<RecoveryPoint> points;
  Eigen::MatrixXd displacement;  // (3 n_points) x n_modes: ux, uy, uz at the point's mesh node
  Eigen::MatrixXd stress;        // (kStressComponents n_points) x n_modes, Pa per unit modal
                                 // coordinate, recovery axes
};

// Rows e1, e2, e3 of the recovery axes of an element with unit normal n (see above). Global y
// replaces global x when |x - (x . n) n| < 0.1 (the normal within 5.7 degrees of +-x).
Eigen::Matrix3d recovery_axes(const Eigen::Vector3d& normal);

// shapes: n_dof x n_modes (6 dofs per fe node, ModalResult::shapes). tolerance: m, the largest
// accepted distance from a point to its node. Throws InputError for a point farther than that
// (naming the point, its distance and the fix), a set that is not a mesh group, a node with no
// element of the point's sets, or shapes of the wrong size.
ModalRecovery modal_recovery(const ShellModel& model, const Eigen::MatrixXd& shapes,
                             const std::vector<RecoveryPointSpec>& points, double tolerance);

}  // namespace flexwave
