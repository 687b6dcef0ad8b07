#include "transfer/PureSmoothingMapping.hpp"

namespace flexwave {

PureSmoothingMapping::PureSmoothingMapping(SmoothingMesh mesh, FluidPanels fluid,
                                           StructuralSurface structure,
                                           const PressureMappingOptions& options)
    : SmoothedPressureMapping(PressureMethod::pure, std::move(mesh), std::move(fluid),
                              std::move(structure), options) {
  factorise();
  finish_setup();
}

Eigen::MatrixXd PureSmoothingMapping::dofs(const Eigen::MatrixXd& pressures) const {
  return system().solve(data_rhs(pressures));
}

}  // namespace flexwave
