#include "solver/fluid/FrequencyGreenFunction.hpp"

#include <cmath>
#include <stdexcept>

#include "core/Error.hpp"

namespace flexwave {

void FrequencyGreenFunction::incident_wave(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                                           const Eigen::Ref<const Eigen::Matrix3Xd>& normals,
                                           double heading, Eigen::Ref<Eigen::VectorXcd> potential,
                                           Eigen::Ref<Eigen::VectorXcd> normal_derivative) const {
  const Eigen::Index n = points.cols();
  FLEXWAVE_CHECK(normals.cols() == n && potential.size() == n && normal_derivative.size() == n,
                 "incident_wave: points, normals and results differ in size");
  if (!has_wave_part()) {
    potential.setZero();
    normal_derivative.setZero();
    return;
  }
  using cd = std::complex<double>;
  const cd i1(0.0, 1.0);
  const double g = gravity(), omega = this->omega(), k = wavenumber();
  const double cb = std::cos(heading), sb = std::sin(heading);
  for (Eigen::Index p = 0; p < n; ++p) {
    const auto c = points.col(p);
    const auto nv = normals.col(p);
    const VerticalProfile z = vertical_profile(c.z());
    const cd phi =
        -i1 * (g / omega) * std::exp(z.log_value) * std::exp(i1 * k * (c.x() * cb + c.y() * sb));
    potential(p) = phi;
    normal_derivative(p) =
        phi * (i1 * k * cb * nv.x() + i1 * k * sb * nv.y() + z.log_derivative * nv.z());
  }
}

}  // namespace flexwave
