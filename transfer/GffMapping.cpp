#include "transfer/GffMapping.hpp"

namespace flexwave {

GffMapping::GffMapping(SmoothingMesh mesh, FluidPanels fluid, StructuralSurface structure,
                       const PressureMappingOptions& options)
    : WorkConstrainedMapping(PressureMethod::gf_f, std::move(mesh), std::move(fluid),
                             std::move(structure), options) {
  factorise();
  if (mode_count() > 0) constrain(Eigen::MatrixXd(fluid_weights() * system().data_matrix()));
  finish_setup();
}

}  // namespace flexwave
