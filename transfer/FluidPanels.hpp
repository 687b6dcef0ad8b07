// The fluid side of a pressure mapping (transfer/PressureMapping.hpp): the constant panels, one row
// each, with the modes' normal displacements at their centroids.
#pragma once

#include <Eigen/Core>

#include "core/SurfaceMesh.hpp"

namespace flexwave {

struct FluidPanels {
  Eigen::MatrixX3d centroids;    // m
  Eigen::VectorXd areas;         // m^2
  Eigen::MatrixX3d normals;      // unit, out of the structure
  Eigen::MatrixXd normal_modes;  // n_panels x n_modes: phi_i . n at the centroid (n into the body)
  // Corners, n_panels x 12 (x y z of up to four corners; a triangle repeats its third). Empty:
  // each panel is taken whole at its centroid by the LF-S structural-element patches.
  Eigen::MatrixXd corners;
};

// From a panel mesh and the transferred modes at its centroids, (3 n_panels) x n_modes with row
// 3 c + k = component k at centroid c (the first rows of transfer_mode_shapes' result).
FluidPanels fluid_panels(const SurfaceMesh& fluid, const Eigen::MatrixXd& centroid_modes);

// InputError unless the panels are consistent (one row per centroid in every array, positive
// areas, finite centroids and modal normal displacements) and there is at least one.
void check_fluid_panels(const FluidPanels& fluid);

}  // namespace flexwave
