#include "transfer/PressureMapping.hpp"

#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "transfer/GffMapping.hpp"
#include "transfer/GfsMapping.hpp"
#include "transfer/LfsMapping.hpp"
#include "transfer/PureSmoothingMapping.hpp"

namespace flexwave {

void PressureMappingOptions::validate() const {
  smoothing.validate();
  if (!(lambda > 0) || !std::isfinite(lambda))
    throw InputError("pressure transfer options", "lambda must be positive and finite",
                     "give the LF-S penalty lambda > 0 (e.g. 1e4)");
  if (!(gamma_max > 0) || !std::isfinite(gamma_max))
    throw InputError("pressure transfer options", "gamma_max must be positive and finite");
  if (!(constraint_tolerance > 0 && constraint_tolerance < 1))
    throw InputError("pressure transfer options", "constraint_tolerance must lie in (0, 1)");
  if (panel_subdivision < 1 || panel_subdivision > 64)
    throw InputError("pressure transfer options", "panel_subdivision must lie in 1..64");
  if (patch_elements < 1)
    throw InputError("pressure transfer options", "patch_elements must be >= 1");
  if (!(patch_rank_tolerance >= 0 && patch_rank_tolerance < 1))
    throw InputError("pressure transfer options", "patch_rank_tolerance must lie in [0, 1)");
  if (!(projection_tolerance >= 0))
    throw InputError("pressure transfer options", "projection_tolerance must be >= 0");
}

std::string PressureMappingSummary::text() const {
  std::ostringstream s;
  s << to_string(method) << ": " << panels << " panels -> " << structural_nodes
    << " structural nodes (" << gauss_points << " Gauss points), " << modes << " modes";
  if (method == PressureMethod::gf_s || method == PressureMethod::gf_f)
    s << ", " << constrained_modes << " constrained (rank " << constraint_rank << ")";
  if (method == PressureMethod::lf_s)
    s << ", " << energy_patches << " energy patches (" << energy_directions_dropped
      << " nearly dependent work directions dropped)";
  s << ", " << factorisations << " factorisation, max distance off the patches " << max_distance
    << " m, set up in " << seconds << " s; " << smoothing.text();
  return s.str();
}

void complete_result(PressureMappingResult& r, const Eigen::MatrixXcd& pressures,
                     const FluidPanels& fluid) {
  const Eigen::Index nf = pressures.cols();
  const Eigen::Index nn = r.nodal_forces.rows() / 3;
  r.total_force = Eigen::MatrixX3cd::Zero(nf, 3);
  for (Eigen::Index m = 0; m < nn; ++m)
    for (int k = 0; k < 3; ++k) r.total_force.col(k) += r.nodal_forces.row(3 * m + k).transpose();
  r.fluid_total_force = Eigen::MatrixX3cd::Zero(nf, 3);
  for (int k = 0; k < 3; ++k)
    r.fluid_total_force.col(k) =
        -(pressures.transpose() * (fluid.areas.array() * fluid.normals.col(k).array()).matrix());
  r.work_mismatch.resize(nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const double ref = r.fluid_forces.rows() ? r.fluid_forces.col(f).cwiseAbs().maxCoeff() : 0.0;
    r.work_mismatch(f) =
        ref > 0 ? (r.structure_forces.col(f) - r.fluid_forces.col(f)).cwiseAbs().maxCoeff() / ref
                : 0.0;
  }
}

std::unique_ptr<PressureMapping> make_pressure_mapping(PressureMethod method, SmoothingMesh mesh,
                                                       FluidPanels fluid,
                                                       StructuralSurface structure,
                                                       const PressureMappingOptions& options) {
  switch (method) {
    case PressureMethod::pure:
      return std::make_unique<PureSmoothingMapping>(std::move(mesh), std::move(fluid),
                                                    std::move(structure), options);
    case PressureMethod::gf_s:
      return std::make_unique<GfsMapping>(std::move(mesh), std::move(fluid), std::move(structure),
                                          options);
    case PressureMethod::gf_f:
      return std::make_unique<GffMapping>(std::move(mesh), std::move(fluid), std::move(structure),
                                          options);
    case PressureMethod::lf_s:
      return std::make_unique<LfsMapping>(std::move(mesh), std::move(fluid), std::move(structure),
                                          options);
  }
  throw InternalError(__FILE__, __LINE__, "make_pressure_mapping(method)",
                      "a PressureMethod without a class");
}

}  // namespace flexwave
