// The shared part of the GF methods (Huang 2004, 3.9-3.10 and 3.16; docs/FORMULATION.md 4): the
// work equality H d = F_f, one row per mode, imposed on the SEA minimum by Lagrange multipliers
// through the Schur complement of the KKT system [K H^T; H 0] {d; lambda'} = {F; F_f}:
//   Y = K^-1 H^T,  S = H Y,  d = d_0 - Y S^+ (H d_0 - F_f),  d_0 = K^-1 (1/N) S^T p,
// with F_f = Z p (Z: the fluid weights z_ic A_c). Modes whose row of H is below
// constraint_tolerance of the largest (no wetted normal displacement) are dropped, and S^+ is the
// pseudo-inverse of S with the same relative rank threshold. GfsMapping takes H on the structure,
// GffMapping on the fluid panels.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "transfer/SmoothedPressureMapping.hpp"

namespace flexwave {

class WorkConstrainedMapping : public SmoothedPressureMapping {
 protected:
  using SmoothedPressureMapping::SmoothedPressureMapping;
  // After factorise(): the constraint rows h (n_modes x n_dofs); sets the summary's
  // constrained_modes and constraint_rank. Without modes there is no constraint.
  void constrain(const Eigen::MatrixXd& h);

 private:
  Eigen::MatrixXd dofs(const Eigen::MatrixXd& pressures) const final;

  std::vector<int> kept_;
  Eigen::MatrixXd h_, weights_, y_, schur_pinv_;  // kept rows of H and Z; Y; S^+
};

}  // namespace flexwave
