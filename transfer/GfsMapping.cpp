#include "transfer/GfsMapping.hpp"

namespace flexwave {

GfsMapping::GfsMapping(SmoothingMesh mesh, FluidPanels fluid, StructuralSurface structure,
                       const PressureMappingOptions& options)
    : WorkConstrainedMapping(PressureMethod::gf_s, std::move(mesh), std::move(fluid),
                             std::move(structure), options) {
  factorise();
  if (mode_count() > 0) constrain(constraint_matrix());
  finish_setup();
}

}  // namespace flexwave
