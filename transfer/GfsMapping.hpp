// GF-S, global fluid-structure (Huang 2004, 3.9, 3.16-3.18; docs/FORMULATION.md 4): the SEA
// minimum under the exact equality of each mode's structural virtual work and its fluid
// generalized force, H_s d = F_f with H_s = Psi^T L E_g the structural generalized forces per dof
// (the loads actually applied; transfer/SmoothedPressureMapping.hpp), by Lagrange multipliers
// (transfer/WorkConstrainedMapping.hpp).
#pragma once

#include "transfer/WorkConstrainedMapping.hpp"

namespace flexwave {

class GfsMapping final : public WorkConstrainedMapping {
 public:
  GfsMapping(SmoothingMesh mesh, FluidPanels fluid, StructuralSurface structure,
             const PressureMappingOptions& options = {});
};

}  // namespace flexwave
