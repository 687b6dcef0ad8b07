#include "transfer/SegmentEndPatch.hpp"

#include <algorithm>
#include <cmath>

#include "core/Error.hpp"

namespace flexwave {

namespace {

// The rectangle's s range, checked before the base class sees it.
double checked_half_angle(const std::string& name, double zc, double radius, double z_cut,
                          int outward_x) {
  const double e = zc - z_cut;
  if (!(radius > 0) || !(e >= 0) || !(e < radius) || (outward_x != 1 && outward_x != -1))
    throw InputError("segment end patch '" + name + "'",
                     "needs radius > 0, the axis at or above the waterplane by less than the "
                     "radius (0 <= z_c - z_cut < R) and outward_x = +-1",
                     "fix the patch definition (a cylinder whose axis lies below the water has "
                     "no segment end; mesh its ends with a polar patch)");
  return std::acos(e / radius);
}

}  // namespace

SegmentEndPatch::SegmentEndPatch(std::string name, const Eigen::Vector3d& axis_point, double x_end,
                                 double radius, double z_cut, int outward_x)
    : ParametricPatch(
          name,
          Eigen::Vector2d(
              -radius * checked_half_angle(name, axis_point.z(), radius, z_cut, outward_x), 0.0),
          Eigen::Vector2d(
              radius * checked_half_angle(name, axis_point.z(), radius, z_cut, outward_x),
              radius - (axis_point.z() - z_cut))),
      x_end_(x_end),
      yc_(axis_point.y()),
      zc_(axis_point.z()),
      radius_(radius),
      z_cut_(z_cut),
      depth_(radius - (axis_point.z() - z_cut)),
      half_angle_(checked_half_angle(name, axis_point.z(), radius, z_cut, outward_x)),
      outward_x_(outward_x) {}

Eigen::Vector3d SegmentEndPatch::point(const Eigen::Vector2d& st) const {
  const double phi = st.x() / radius_;
  const double h = radius_ * std::cos(phi) - (zc_ - z_cut_);
  return {x_end_, yc_ + radius_ * std::sin(phi), z_cut_ - st.y() / depth_ * h};
}

Eigen::Matrix<double, 3, 2> SegmentEndPatch::jacobian(const Eigen::Vector2d& st) const {
  const double phi = st.x() / radius_;
  const double h = radius_ * std::cos(phi) - (zc_ - z_cut_);
  Eigen::Matrix<double, 3, 2> j;
  // d/ds: dy = cos phi, dz = (t / D) sin phi; d/dt: dz = -h / D.
  j << 0, 0, std::cos(phi), 0, st.y() / depth_ * std::sin(phi), -h / depth_;
  return j;
}

Eigen::Vector3d SegmentEndPatch::normal(const Eigen::Vector2d&) const {
  return {static_cast<double>(outward_x_), 0, 0};
}

Eigen::Vector2d SegmentEndPatch::inverse(const Eigen::Vector3d& x) const {
  const double phi = std::asin(std::clamp((x.y() - yc_) / radius_, -1.0, 1.0));
  const double h = radius_ * std::cos(phi) - (zc_ - z_cut_);
  // At the waterline corners (h = 0) every t is the same point: take the waterline's t = 0.
  const double t = h > 1e-14 * radius_ ? depth_ * (z_cut_ - x.z()) / h : 0.0;
  return {radius_ * phi, t};
}

}  // namespace flexwave
