// Element stresses of the shell model for a displacement field (a mode shape or a response):
// membrane and fibre stresses at the element centre, in element axes and in global axes. A
// quadrilateral's value is the area-weighted mean of its four triangles. The "top" fibre is the
// face the element normal points to (for the generated hulls: the outer, wetted face).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "solver/structure/ShellModel.hpp"

namespace flexwave {

struct ElementStress {
  Eigen::Matrix3d axes;           // rows e1, e2, e3 (e3 = element normal)
  Eigen::Vector3d membrane;       // (s11, s22, s12) Pa, element axes, mid-surface
  Eigen::Vector3d top;            // (s11, s22, s12) Pa, element axes, fibre z = +t/2
  Eigen::Vector3d bottom;         // (s11, s22, s12) Pa, element axes, fibre z = -t/2
  Eigen::Matrix3d top_global;     // Pa, global stress tensor at the top fibre
  Eigen::Matrix3d bottom_global;  // Pa, global stress tensor at the bottom fibre
};

// Rows e1, e2 = n x e1, e3 = n of the right-handed axes with normal n (unit) and first axis
// along e1 projected on the plane normal to n.
Eigen::Matrix3d axes_with_normal(const Eigen::Vector3d& e1, const Eigen::Vector3d& n);

// Axes of a mesh element: e3 its normal, e1 along its first edge (triangle) or the mean of its
// two edges 0-1 and 3-2 (quadrilateral), projected on the element plane.
Eigen::Matrix3d element_axes(const SurfaceMesh& mesh, int element);

// displacement: n_dof (6 per fe node). One entry per mesh element.
std::vector<ElementStress> element_stresses(const ShellModel& model,
                                            const Eigen::VectorXd& displacement);

}  // namespace flexwave
