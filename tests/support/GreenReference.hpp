// Slow, independent evaluation of the wave part F(X, Y) of the infinite-depth free-surface Green
// function (definition in solver/fluid/DeepWaterKernel.hpp), for the tests only. Shares no code
// with the fast evaluation: long double throughout, adaptive Gauss-Kronrod (7, 15) quadrature, and
// the closed form at X = 0. Accurate to ~1e-13 relative (F) on X in [0, 1e3], Y in [-1e3, 0].
#pragma once

#include <complex>

namespace flexwave::test {

struct ReferenceWaveGreen {
  std::complex<double> f, f_x, f_y;  // F, dF/dX, dF/dY
};

// x = K R >= 0, y = K (z + zeta) <= 0, not both zero. Milliseconds per call.
ReferenceWaveGreen reference_wave_green(double x, double y);

}  // namespace flexwave::test
