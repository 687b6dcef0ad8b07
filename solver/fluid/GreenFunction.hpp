// The free-surface Green function of the panel solver, as an interface: the water (depth, the
// free-surface condition) that the body is in. PanelSolver, the far field (FarField.hpp) and the
// writers take it; nothing outside its implementations assumes a dispersion relation, an image or
// a vertical profile.
//
//   G(x, xi) = 1/r + sum_m s_m / r_m + G_w(x, xi),
//
// r = |x - xi|, r_m = |x - xi_m| with xi_m = (xi, eta, z_offset_m + z_sign_m zeta) the m-th image
// of the source (RankineImage), G_w the wave part (FrequencyGreenFunction.hpp, with the
// conventions). The solver integrates the Rankine parts 1/r and s_m / r_m over the panels in
// closed form once per mesh (RankineIntegrals.hpp), at the field point's image
// x_m = (x, y, z_sign_m (z - z_offset_m)), since |x - xi_m| = |x_m - xi|; the wave part per
// frequency by quadrature.
//
// Implementations:
//   DeepWaterGreenFunction           infinite depth, g dphi/dz = omega^2 phi on z = 0: image
//                                    +1/r1 in z = 0, k = omega^2 / g, Z = e^{k z} (Wehausen &
//                                    Laitone 1960; Newman 1985)
//   InfiniteFrequencyGreenFunction   the limit omega -> infinity of that condition (divided by
//                                    omega^2), phi = 0 on z = 0: image -1/r1, no wave part, no
//                                    damping: the added mass A(inf)
// The zero-frequency limit (dphi/dz = 0: image +1/r1, no wave part) and finite depth (F. John
// 1950, Comm. Pure Appl. Math. 3:45: images in z = 0 and z = -h, the eigenfunction series with
// the imaginary roots of the dispersion relation, Z = cosh k(z + h) / cosh k h, c_B from the group
// velocity) fit the same interface. PanelSolver's interior lid needs a finite free-surface
// parameter nu (its columns are nu S, from dG/dzeta = nu G on zeta = 0); neither limit needs a
// lid (no irregular frequencies: the interior problem has phi = 0 on the body and phi = 0 or
// dphi/dz = 0 on the waterplane, uniquely solvable).
//
// Adding a Green function changes these files only:
//   solver/fluid/<Name>GreenFunction.hpp, .cpp
//       the class: name, depth, images, dispersion relation, and its FrequencyGreenFunction
//       (FrequencyParameters; wave part for one pair, a batch and a panel rule; vertical profile)
//   tests/unit/test_<name>_green_function.cpp
//       its tests
//   solver/fluid/GreenFunction.hpp
//       a line in the list of implementations above
//   src/pipeline/CaseModels.cpp
//       case_green_function, where a case selects it (and the case schema, for a new key)
// PanelSolver, FarField, the writers (through HydroDatabase::water_depth and wavenumbers) and the
// mesh check (CheckCommand) take it as it is. InfiniteFrequencyGreenFunction was added so: its
// commit changes the first three rows only (no case selects it yet).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "solver/fluid/FrequencyGreenFunction.hpp"

namespace flexwave {

// One image term s / |x - xi_m| of the Rankine part, xi_m = (xi, eta, z_offset + z_sign zeta):
// z_sign = -1 is the reflection in the plane z = z_offset / 2, +1 a vertical translation.
struct RankineImage {
  double strength = 1.0;  // s: +1 (dphi/dz = 0 or deep water on z = 0), -1 (phi = 0)
  double z_sign = -1.0;
  double z_offset = 0.0;  // m
};

class GreenFunction {
 public:
  virtual ~GreenFunction() = default;
  // For logs and the mesh check, e.g. "deep water".
  virtual std::string name() const = 0;
  // Water depth h (m), +infinity for infinite depth (what the WAMIT and NetCDF files write).
  virtual double water_depth() const = 0;
  // The images of the Rankine part (frequency independent).
  virtual std::vector<RankineImage> rankine_images() const = 0;
  // Dispersion relation: the wavenumber k (1/m) of the propagating waves at omega (rad/s) and
  // gravity g (m/s^2). Throws InputError for omega <= 0 or g <= 0.
  virtual double wavenumber(double omega, double gravity) const = 0;
  // Everything else at one frequency. Throws InputError for omega <= 0 or g <= 0.
  virtual std::shared_ptr<const FrequencyGreenFunction> at_frequency(double omega,
                                                                     double gravity) const = 0;
};

}  // namespace flexwave
