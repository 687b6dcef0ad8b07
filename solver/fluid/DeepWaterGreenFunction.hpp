// The infinite-depth free-surface Green function (FORMULATION.md section 0; Wehausen & Laitone
// 1960; J. N. Newman 1985, J. Eng. Math. 19:57), time dependence e^{-i omega t}, z up:
//
//   G = 1/r + 1/r1 + G_w,   r1 = |x - xi'|, xi' = (xi, eta, -zeta)   (image +1 in z = 0),
//   G_w = K F(K R, K (z + zeta)),   K = omega^2 / g   (the dispersion relation, k = K),
//
// F the nondimensional wave part of DeepWaterKernel.hpp, which evaluates it (value and gradient,
// relative error <= 1e-7). Free-surface condition dphi/dz = K phi on z = 0; vertical profile
// Z = e^{K z}; incident wave phi_I = -i (g/omega) e^{K z} e^{i K (x cos beta + y sin beta)};
// Kochin damping factor c_B = K (GreenFunction.hpp, FrequencyGreenFunction.hpp).
// G_w depends on z + zeta only, so dG_w/dz = dG_w/dzeta = K^2 F_Y = K^2 (F + 2 / sqrt(X^2 + Y^2)).
#pragma once

#include "solver/fluid/GreenFunction.hpp"

namespace flexwave {

class DeepWaterGreenFunction final : public GreenFunction {
 public:
  std::string name() const override { return "deep water"; }
  double water_depth() const override;  // +infinity
  std::vector<RankineImage> rankine_images() const override;
  double wavenumber(double omega, double gravity) const override;  // omega^2 / g
  std::shared_ptr<const FrequencyGreenFunction> at_frequency(double omega,
                                                             double gravity) const override;
};

}  // namespace flexwave
