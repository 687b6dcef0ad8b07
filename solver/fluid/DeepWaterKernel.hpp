// The deep-water kernel: the wave part of the infinite-depth free-surface Green function
// (pulsating source), which DeepWaterGreenFunction (the GreenFunction interface, GreenFunction.hpp)
// evaluates through these functions. Time dependence exp(-i omega t), z up, free surface z = 0,
// K = omega^2 / g (FORMULATION.md section 0):
//
//   G(x, xi) = 1/r + 1/r1 + G_w,
//   G_w = 2K PV int_0^inf e^{k v} J0(k R) / (k - K) dk + 2 pi i K e^{K v} J0(K R) = K F(K R, K v),
//
// R = horizontal distance of field point x and source point xi, v = z + zeta <= 0 (Wehausen &
// Laitone 1960; Newman 1985, J. Eng. Math. 19:57). Only the wave part is here; the Rankine parts
// 1/r + 1/r1 are integrated over panels in closed form elsewhere (RankineIntegrals.hpp).
//
// Accuracy: relative error <= 1e-7 of F and of the gradient (F_X, F_Y) (see the error record in
// DeepWaterKernel.cpp and tests/unit/test_green_function.cpp). Cost: a few tens of nanoseconds per
// call (bench/bench_green.cpp). Thread-safe; the tables are built once, on first use (~0.1 s).
#pragma once

#include <complex>

#include <Eigen/Core>

namespace flexwave {

// Wave part in nondimensional variables: F(X, Y) with X = K R >= 0, Y = K (z + zeta) <= 0, and
// its partial derivatives dF/dX, dF/dY. G_w = K F;  dG_w/dR = K^2 F_X;  dG_w/dz = dG_w/dzeta =
// K^2 F_Y. Exactly: Im F = 2 pi e^Y J0(X) and F_Y = F + 2 / sqrt(X^2 + Y^2).
struct WaveGreenTerms {
  std::complex<double> f, f_x, f_y;
};

// Throws InternalError for X < 0, Y > 0, NaN, and at the singular point X = Y = 0 (where
// F ~ -2 log sqrt(X^2 + Y^2)). Any other point of the closed quarter plane is valid, including
// X = 0 (then f_x = 0) and Y = 0.
WaveGreenTerms wave_green_nondimensional(double x, double y);

// The same at the points (x[l], y[l]), l < x.size(), for the panel solver's one-point pairs:
// eight points at a time through the tables (the steps that do not depend on the table square
// run across the points, so the compiler vectorises them), the other regions by the function
// above. Results agree with it to rounding (about 1e-15 relative); F_Y = F + 2 / sqrt(X^2 + Y^2).
// f and f_x must have the size of x (InternalError otherwise). Throws as the function
// above for any invalid point.
void wave_green_nondimensional(const Eigen::Ref<const Eigen::ArrayXd>& x,
                               const Eigen::Ref<const Eigen::ArrayXd>& y,
                               Eigen::Ref<Eigen::ArrayXcd> f, Eigen::Ref<Eigen::ArrayXcd> f_x);

// Dimensional wave part at field point p from source point q (both z <= 0, metres), wavenumber
// k = omega^2 / g > 0 (1/m): value (1/m) and gradient with respect to the FIELD point p (1/m^2).
// Throws InternalError for k <= 0, a point above the free surface, or p = q' on z = 0.
struct GreenValue {
  std::complex<double> value;
  Eigen::Vector3cd gradient;
};
GreenValue wave_green(const Eigen::Vector3d& p, const Eigen::Vector3d& q, double k);

}  // namespace flexwave
