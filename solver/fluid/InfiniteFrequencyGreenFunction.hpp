// The infinite-frequency limit of the deep-water Green function: the free-surface condition
// g dphi/dz = omega^2 phi, divided by omega^2, becomes phi = 0 on z = 0 as omega -> infinity, and
//
//   G = 1/r - 1/r1,   r1 = |x - (xi, eta, -zeta)|   (the negative image; no wave part).
//
// The radiation potentials are then real and frequency independent: PanelSolver gives the
// added mass A(inf) = -rho int phi_j (psi_i . n) dS at any omega > 0, zero damping, and neither an
// incident wave nor exciting forces (FrequencyParameters::has_wave_part = false; wavenumber and
// free-surface parameter +infinity, so no interior lid). Check: the floating hemisphere's heave
// A33(inf) = rho pi a^3 / 3, half the displaced mass (the odd extension of phi above z = 0 is a
// whole sphere in translation; M. A. Storti & J. D'Elia 2004, J. Fluids Eng. 126:1048; the
// large-K a end of Hulme 1982, J. Fluid Mech. 121:443, Table 1),
// tests/unit/test_infinite_frequency_green_function.cpp.
#pragma once

#include "solver/fluid/GreenFunction.hpp"

namespace flexwave {

class InfiniteFrequencyGreenFunction final : public GreenFunction {
 public:
  std::string name() const override { return "infinite frequency (phi = 0 on z = 0)"; }
  double water_depth() const override;  // +infinity
  std::vector<RankineImage> rankine_images() const override;
  double wavenumber(double omega, double gravity) const override;  // +infinity
  std::shared_ptr<const FrequencyGreenFunction> at_frequency(double omega,
                                                             double gravity) const override;
};

}  // namespace flexwave
