// LF-S, local fluid-structure (Huang 2004, 3.11-3.15, 3.21-3.23; docs/FORMULATION.md 4): the SEA
// functional plus a penalty on each energy patch's mismatch of structural and fluid work,
//   Phi = Phi_SEA + lambda sum_e sum_i gamma_i (W^e_si - F^e_fi)^2,
//   K = K_SEA + lambda P_e^T P_e,  F = (1/N) S^T p + lambda P_e^T Q p,
// where P_e = P E_g holds the rows sqrt(gamma_i) w_g z_i(g) N(x_g) of each patch's Gauss points
// (W^e = P_e d) and Q the rows sqrt(gamma_i) z_ic A_c of its panel shares (F^e_f = Q p), both
// rotated per patch onto the eigenvectors of the patch's Gram matrix with the nearly dependent
// directions dropped (PressureMappingOptions::patch_rank_tolerance). The patches: EnergyPatchKind
// (transfer/EnergyPatches.hpp); gamma: GammaScale. K stays sparse and SPD; no extra unknowns.
#pragma once

#include <Eigen/SparseCore>

#include "transfer/SmoothedPressureMapping.hpp"

namespace flexwave {

class LfsMapping final : public SmoothedPressureMapping {
 public:
  LfsMapping(SmoothingMesh mesh, FluidPanels fluid, StructuralSurface structure,
             const PressureMappingOptions& options = {});

 private:
  Eigen::MatrixXd dofs(const Eigen::MatrixXd& pressures) const override;
  // The penalty's stiffness lambda P_e^T P_e; sets rhs_ and the summary's LF-S fields.
  Eigen::SparseMatrix<double> penalty();

  Eigen::SparseMatrix<double> rhs_;  // lambda P_e^T Q (n_dofs x n_panels)
};

}  // namespace flexwave
