#include "solver/fluid/DeepWaterGreenFunction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/Error.hpp"
#include "solver/fluid/DeepWaterKernel.hpp"

namespace flexwave {
namespace {

using cd = std::complex<double>;

void check_frequency(double omega, double gravity) {
  if (!(omega > 0.0) || !std::isfinite(omega) || !(gravity > 0.0) || !std::isfinite(gravity))
    throw InputError("deep-water Green function", "omega = " + std::to_string(omega) +
                                                      " rad/s and g = " + std::to_string(gravity) +
                                                      " m/s^2 must be positive and finite");
}

// The wave part K F(K R, K (z + zeta)) through the deep-water kernel (DeepWaterKernel.hpp).
class DeepWaterFrequency final : public FrequencyGreenFunction {
 public:
  explicit DeepWaterFrequency(const FrequencyParameters& p)
      : FrequencyGreenFunction(p), k_(p.wavenumber) {}

  WavePartValue wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const override {
    const GreenValue gv = wave_green(x, xi, k_);
    // grad_xi G_w = (-dG/dx, -dG/dy, +dG/dz): G_w depends on x - xi horizontally, z + zeta
    // vertically.
    return {gv.value, gv.gradient,
            Eigen::Vector3cd(-gv.gradient.x(), -gv.gradient.y(), gv.gradient.z())};
  }

  void wave_part(double z, const Eigen::Ref<const Eigen::ArrayXd>& r,
                 const Eigen::Ref<const Eigen::ArrayXd>& zeta, Eigen::Ref<Eigen::ArrayXcd> value,
                 Eigen::Ref<Eigen::ArrayXcd> radial, Eigen::Ref<Eigen::ArrayXcd> dz,
                 Eigen::Ref<Eigen::ArrayXcd> dzeta) const override;

  void wave_part_integrals(const Eigen::Vector3d& x, std::span<const Eigen::Vector3d> points,
                           std::span<const double> weights, const Eigen::Vector3d& normal,
                           cd& source, cd& dipole) const override;

  VerticalProfile vertical_profile(double z) const override { return {k_ * z, k_}; }

 private:
  double k_;  // K = omega^2 / g, 1/m
};

// X = K R, Y = K (z + zeta) in chunks through the kernel's batched form, then
// G_w = K F, dG_w/dR = K^2 F_X, dG_w/dz = dG_w/dzeta = K^2 (F + 2 / sqrt(X^2 + Y^2)).
void DeepWaterFrequency::wave_part(double z, const Eigen::Ref<const Eigen::ArrayXd>& r,
                                   const Eigen::Ref<const Eigen::ArrayXd>& zeta,
                                   Eigen::Ref<Eigen::ArrayXcd> value,
                                   Eigen::Ref<Eigen::ArrayXcd> radial,
                                   Eigen::Ref<Eigen::ArrayXcd> dz,
                                   Eigen::Ref<Eigen::ArrayXcd> dzeta) const {
  const Eigen::Index n = r.size();
  FLEXWAVE_CHECK(zeta.size() == n && value.size() == n && radial.size() == n && dz.size() == n &&
                     dzeta.size() == n,
                 "deep-water wave_part: r, zeta and the results differ in size");
  constexpr int kChunk = 256;
  Eigen::Array<double, Eigen::Dynamic, 1, 0, kChunk, 1> bx, by;
  Eigen::Array<cd, Eigen::Dynamic, 1, 0, kChunk, 1> bf, bfx;
  const double k2 = k_ * k_;
  for (Eigen::Index s = 0; s < n; s += kChunk) {
    const int m = static_cast<int>(std::min<Eigen::Index>(kChunk, n - s));
    bx.resize(m);
    by.resize(m);
    bf.resize(m);
    bfx.resize(m);
    for (int b = 0; b < m; ++b) {
      bx(b) = k_ * r(s + b);
      by(b) = k_ * (z + zeta(s + b));
    }
    wave_green_nondimensional(bx, by, bf, bfx);
    for (int b = 0; b < m; ++b) {
      const double h = r(s + b);
      value(s + b) = k_ * bf(b);
      radial(s + b) = h > 0.0 ? k2 * bfx(b) / h : cd(0.0);
      dz(s + b) = k2 * (bf(b) + 2.0 / std::sqrt(bx(b) * bx(b) + by(b) * by(b)));
      dzeta(s + b) = dz(s + b);
    }
  }
}

// All the rule's points in one batched kernel call (up to kMaxPoints, the panel solver's largest
// subdivided rule), the scalar kernel point by point beyond.
void DeepWaterFrequency::wave_part_integrals(const Eigen::Vector3d& x,
                                             std::span<const Eigen::Vector3d> points,
                                             std::span<const double> weights,
                                             const Eigen::Vector3d& normal, cd& source,
                                             cd& dipole) const {
  FLEXWAVE_CHECK(points.size() == weights.size(),
                 "deep-water wave_part_integrals: points and weights differ");
  const double k = k_;
  source = 0.0;
  dipole = 0.0;
  const int m = static_cast<int>(points.size());
  constexpr int kMaxPoints = 4 * 16 * 16;  // near_subdivision <= 16, 2 x 2 points per cell
  if (m > kMaxPoints) {
    for (int b = 0; b < m; ++b) {
      const GreenValue gv = wave_green(x, points[static_cast<std::size_t>(b)], k);
      const cd dn = -gv.gradient.x() * normal.x() - gv.gradient.y() * normal.y() +
                    gv.gradient.z() * normal.z();
      source += weights[static_cast<std::size_t>(b)] * gv.value;
      dipole += weights[static_cast<std::size_t>(b)] * dn;
    }
    return;
  }
  Eigen::Array<double, Eigen::Dynamic, 1, 0, kMaxPoints, 1> bx(m), by(m), bh(m);
  Eigen::Array<cd, Eigen::Dynamic, 1, 0, kMaxPoints, 1> bf(m), bfx(m);
  for (int b = 0; b < m; ++b) {
    const Eigen::Vector3d& xi = points[static_cast<std::size_t>(b)];
    const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
    bh(b) = std::sqrt(dx * dx + dy * dy);
    bx(b) = k * bh(b);
    by(b) = k * (x.z() + xi.z());
  }
  wave_green_nondimensional(bx, by, bf, bfx);
  const double k2 = k * k;
  for (int b = 0; b < m; ++b) {
    const Eigen::Vector3d& xi = points[static_cast<std::size_t>(b)];
    const double w = weights[static_cast<std::size_t>(b)];
    // As wave_green: G_w = K F, dG_w/dR = K^2 F_X, dG_w/dz = K^2 (F + 2 / r), then
    // grad_xi G_w = (-dG/dx, -dG/dy, +dG/dz).
    const double h = bh(b);
    const cd radial = h > 0.0 ? k2 * bfx(b) / h : cd(0.0);
    const cd gz = k2 * (bf(b) + 2.0 / std::sqrt(bx(b) * bx(b) + by(b) * by(b)));
    const cd dn = -radial * (x.x() - xi.x()) * normal.x() - radial * (x.y() - xi.y()) * normal.y() +
                  gz * normal.z();
    source += w * k * bf(b);
    dipole += w * dn;
  }
}

}  // namespace

double DeepWaterGreenFunction::water_depth() const {
  return std::numeric_limits<double>::infinity();
}

std::vector<RankineImage> DeepWaterGreenFunction::rankine_images() const {
  return {RankineImage{1.0, -1.0, 0.0}};  // + 1 / |x - (xi, eta, -zeta)|
}

double DeepWaterGreenFunction::wavenumber(double omega, double gravity) const {
  check_frequency(omega, gravity);
  return omega * omega / gravity;
}

std::shared_ptr<const FrequencyGreenFunction> DeepWaterGreenFunction::at_frequency(
    double omega, double gravity) const {
  const double k = wavenumber(omega, gravity);
  // nu = k, and c_B = k g / (2 omega C_g) = k with C_g = g / (2 omega).
  return std::make_shared<const DeepWaterFrequency>(
      FrequencyParameters{.omega = omega,
                          .gravity = gravity,
                          .free_surface_parameter = k,
                          .wavenumber = k,
                          .kochin_damping_factor = k});
}

}  // namespace flexwave
