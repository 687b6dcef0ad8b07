// Structural damping of the dry modes as modal viscous damping ratios: the generalized damping
// matrix Bs of the equation of motion [-w^2 (m + A) - i w (B + Bs) + k + C] q = F is diagonal in
// the dry modes, Bs_jj = 2 zeta_j omega_j m_jj (a single-dof oscillator m q'' + b q' + k q with
// b = 2 zeta sqrt(k m) = 2 zeta omega m; e.g. Clough & Penzien, Dynamics of Structures, ch. 12).
// Rigid modes (omega 0) get no structural damping.
#pragma once

#include <Eigen/Core>

namespace flexwave {

// modal_mass: n x n (only the diagonal is used); dry_omega: n, rad/s, >= 0; ratios: n, zeta in
// [0, 1). Returns the n x n diagonal Bs (N s/m and the like). Throws InputError for sizes that do
// not match, a negative or non-finite omega, or a ratio that is negative, >= 1 or not finite.
Eigen::MatrixXd modal_structural_damping(const Eigen::MatrixXd& modal_mass,
                                         const Eigen::VectorXd& dry_omega,
                                         const Eigen::VectorXd& ratios);

}  // namespace flexwave
