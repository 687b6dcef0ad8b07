// Nearest-panel pressure mapping: every wetted structural node and every structural Gauss point
// takes the pressure of the fluid panel whose centroid is nearest (a piecewise-constant field, no
// smoothing; the nearest-neighbour consistent map of preCICE), and the loads are the consistent
// nodal loads of that field at the Gauss points. Neither force nor work is conserved beyond the
// meshes' discretisation: a baseline to compare the smoothed methods with.
#pragma once

#include <Eigen/SparseCore>

#include "transfer/PressureMapping.hpp"

namespace flexwave {

class NearestPanelMapping final : public PressureMapping {
 public:
  NearestPanelMapping(FluidPanels fluid, StructuralSurface structure,
                      const PressureMappingOptions& options = {});

  PressureMappingResult apply(const Eigen::MatrixXcd& pressures) const override;
  const PressureMappingSummary& summary() const override { return summary_; }

 private:
  FluidPanels fluid_;
  Eigen::SparseMatrix<double> node_pick_;  // n_nodes x n_panels: 1 at the nearest panel
  Eigen::SparseMatrix<double> load_;       // (3 n_nodes) x n_panels: L times the Gauss-point pick
  Eigen::MatrixXd h_;                      // n_modes x n_panels: Psi^T load_
  Eigen::MatrixXd fluid_weights_;          // n_modes x n_panels: z_ic A_c
  PressureMappingSummary summary_;
};

}  // namespace flexwave
