// The gravity (weight) part of the hydrostatic stiffness, in the two forms the seed gives
// (docs/HYDROSTATICS.md):
//
// 1. Riggs's weight term (Huang 2004 eq. (6.8)): W_ij = -int_Os b_3 psi^i_k psi^j_3,k dO =
//    g int_Os rho_s psi^i . grad psi^j_3 dO (b = (0, 0, -rho_s g)). Newman's pressure term (6.7)
//    plus W is the complete rigid-body stiffness; for flexible modes it is still incomplete (it is
//    not the geometric stiffness of the equilibrium stresses).
//
// 2. The geometric stiffness K^g (6.16) of the rigid modes, which depends on the equilibrium
//    stresses only through their volume integral S = int_Os sigma dO, and S follows from
//    equilibrium alone (div sigma + b = 0, traction rho g x3 N on the wetted surface, zero on the
//    dry one; the seed's (6.21)-(6.25)):
//        S_lm = rho g int_S0 x_l x3 N_m dS + int_Os x_l b_m dO
//        K^g_ij = A^i_kl A^j_km S_lm = trace(A^i S A^j^T),  A^i = grad psi^i = [theta^i]x
//    K^p (6.14) + this K^g is the complete rigid-body stiffness of (6.17). For flexible modes K^g
//    needs the equilibrium stress field itself (a static solve; not here).
//
// Shell discretisation: per flat triangle of the model, mass rho_s t per unit area on the
// reference surface; psi = linear interpolation of the nodal translations; grad psi_3 = the
// surface gradient of the interpolated u_3 plus N (theta . (N x e3)) (the normal derivative of a
// Mindlin shell, theta interpolated linearly). Exact for rigid modes.
#pragma once

#include <Eigen/Core>

#include "hydrostatics/ClassicalRestoring.hpp"
#include "hydrostatics/PressureStiffness.hpp"
#include "solver/structure/ShellModel.hpp"

namespace flexwave {

// Riggs's weight term W (every element set; a massless set adds nothing; unsymmetric, row = test
// dof, N/m and N/rad) projected on the shapes (n_dof x n_modes): n_modes x n_modes, row = test
// mode. on the shapes (n_dof x n_modes): n_modes x n_modes, row = test mode.
Eigen::MatrixXd modal_weight_stiffness(const ShellModel& model, const Eigen::MatrixXd& shapes,
                                       double gravity);

// S = int sigma dO of any stress field in equilibrium with the hydrostatic pressure on the wetted
// surface and the weight of the model's sections: 3 x 3, N m (symmetric when the body floats in
// equilibrium: m = rho V and G on the vertical through B).
Eigen::Matrix3d equilibrium_stress_resultant(const ShellModel& model, const WettedSurface& wetted,
                                             const PressureStiffnessOptions& options);

// K^g of the six rigid modes (surge .. yaw about the origin) from S: 6 x 6, row = test mode.
Matrix6d rigid_geometric_stiffness(const Eigen::Matrix3d& stress_resultant);

}  // namespace flexwave
