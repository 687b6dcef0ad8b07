// Pure smoothing of the panel pressures (Huang 2004, section 3.3; docs/FORMULATION.md 1): the SEA
// minimum d = K^-1 (1/N) S^T p with no energy constraint (transfer/PressureMapping.hpp). It
// reproduces fields that the smoothing elements represent, but the structural virtual work of
// the modes differs from the fluid's generalized forces by the discretisation error.
#pragma once

#include "transfer/SmoothedPressureMapping.hpp"

namespace flexwave {

class PureSmoothingMapping final : public SmoothedPressureMapping {
 public:
  PureSmoothingMapping(SmoothingMesh mesh, FluidPanels fluid, StructuralSurface structure,
                       const PressureMappingOptions& options = {});

 private:
  Eigen::MatrixXd dofs(const Eigen::MatrixXd& pressures) const override;
};

}  // namespace flexwave
