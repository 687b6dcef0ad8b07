// GF-F, global fluid-fluid (Huang 2004, 3.10, 3.13, 3.19; docs/FORMULATION.md 4): the SEA
// minimum under the work equality integrated over the fluid panels, H_f d = F_f with
// H_f = Z S = sum_c z_c A_c N(x_c) (the smoothed field at the panel centroids), by Lagrange
// multipliers (transfer/WorkConstrainedMapping.hpp). It conserves work on the fluid mesh only; the
// structural virtual work keeps the discretisation error.
#pragma once

#include "transfer/WorkConstrainedMapping.hpp"

namespace flexwave {

class GffMapping final : public WorkConstrainedMapping {
 public:
  GffMapping(SmoothingMesh mesh, FluidPanels fluid, StructuralSurface structure,
             const PressureMappingOptions& options = {});
};

}  // namespace flexwave
