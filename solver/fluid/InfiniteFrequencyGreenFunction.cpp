#include "solver/fluid/InfiniteFrequencyGreenFunction.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/Error.hpp"

namespace flexwave {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// G_w = 0: every wave-part value is zero, the vertical profile Z = 0 below z = 0.
class RankineOnlyFrequency final : public FrequencyGreenFunction {
 public:
  explicit RankineOnlyFrequency(const FrequencyParameters& p) : FrequencyGreenFunction(p) {}

  WavePartValue wave_part(const Eigen::Vector3d&, const Eigen::Vector3d&) const override {
    return {0.0, Eigen::Vector3cd::Zero(), Eigen::Vector3cd::Zero()};
  }
  void wave_part(double, const Eigen::Ref<const Eigen::ArrayXd>&,
                 const Eigen::Ref<const Eigen::ArrayXd>&, Eigen::Ref<Eigen::ArrayXcd> value,
                 Eigen::Ref<Eigen::ArrayXcd> radial, Eigen::Ref<Eigen::ArrayXcd> dz,
                 Eigen::Ref<Eigen::ArrayXcd> dzeta) const override {
    value.setZero();
    radial.setZero();
    dz.setZero();
    dzeta.setZero();
  }
  void wave_part_integrals(const Eigen::Vector3d&, std::span<const Eigen::Vector3d>,
                           std::span<const double>, const Eigen::Vector3d&,
                           std::complex<double>& source,
                           std::complex<double>& dipole) const override {
    source = 0.0;
    dipole = 0.0;
  }
  VerticalProfile vertical_profile(double z) const override {
    return {z < 0.0 ? -kInfinity : 0.0, kInfinity};
  }
};

}  // namespace

double InfiniteFrequencyGreenFunction::water_depth() const { return kInfinity; }

std::vector<RankineImage> InfiniteFrequencyGreenFunction::rankine_images() const {
  return {RankineImage{-1.0, -1.0, 0.0}};  // - 1 / |x - (xi, eta, -zeta)|
}

double InfiniteFrequencyGreenFunction::wavenumber(double omega, double gravity) const {
  if (!(omega > 0.0) || !(gravity > 0.0) || !std::isfinite(gravity))
    throw InputError("infinite-frequency Green function",
                     "omega = " + std::to_string(omega) +
                         " rad/s and g = " + std::to_string(gravity) + " m/s^2 must be positive");
  return kInfinity;
}

std::shared_ptr<const FrequencyGreenFunction> InfiniteFrequencyGreenFunction::at_frequency(
    double omega, double gravity) const {
  return std::make_shared<const RankineOnlyFrequency>(
      FrequencyParameters{.omega = omega,
                          .gravity = gravity,
                          .free_surface_parameter = kInfinity,
                          .wavenumber = wavenumber(omega, gravity),
                          .kochin_damping_factor = 0.0,
                          .has_wave_part = false});
}

}  // namespace flexwave
