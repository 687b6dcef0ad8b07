// The flat end x = x_end of a circular cylinder (axis parallel to x through (y_c, z_c)) cut by the
// waterplane z = z_cut below its axis (z_c >= z_cut): the circular segment under z_cut, mapped to
// a rectangle by vertical lines. s = R phi with phi measured as on CylinderPatch (0 at the bottom,
// towards +y), so that the rim t = D matches the cylinder's edge point for point;
// t in [0, D] from the waterline down to the rim, D = R - (z_c - z_cut) the depth of the segment:
//   X(s, t) = (x_end, y_c + R sin phi, z_cut - (t / D) h(phi)),  h(phi) = R cos phi - (z_c - z_cut)
// (the height of the segment at y, h(0) = D). The rectangle is s in [-R phi_w, R phi_w],
// cos phi_w = (z_c - z_cut) / R: its sides s = +-R phi_w collapse onto the two waterline corners
// (degenerate edges, dX/dt = 0 there), handled like the polar end's centre by
// InterfaceConstraints (Huang 2004, eqs. 4.2-4.5). This covers exactly the wetted end of the
// seed's flexible half-cylinder (docs/CASES.md "cylinder": the axis 1.7069 m above the water),
// where a polar map about the axis would put its pole out of the water.
#pragma once

#include "transfer/ParametricPatch.hpp"

namespace flexwave {

class SegmentEndPatch final : public ParametricPatch {
 public:
  // axis_point: a point of the cylinder's axis (its x is ignored), m; x_end: the plane of the end,
  // m; radius > 0, m; z_cut: the waterplane, m, with 0 <= z_c - z_cut < radius; outward_x = +-1:
  // the normal out of the body is outward_x * (1, 0, 0). InputError otherwise.
  SegmentEndPatch(std::string name, const Eigen::Vector3d& axis_point, double x_end, double radius,
                  double z_cut, int outward_x);

  std::string_view kind() const override { return "segment_end"; }
  double depth() const { return depth_; }            // D, m
  double half_angle() const { return half_angle_; }  // phi_w, rad
  Eigen::Vector3d point(const Eigen::Vector2d& st) const override;
  Eigen::Matrix<double, 3, 2> jacobian(const Eigen::Vector2d& st) const override;
  Eigen::Vector3d normal(const Eigen::Vector2d& st) const override;
  // phi = asin((y - y_c) / R) on [-pi/2, pi/2], t from z on that vertical line; exact for points
  // of the plane with |y - y_c| < R (the point's in-plane foot), t = 0 where h(phi) vanishes.
  Eigen::Vector2d inverse(const Eigen::Vector3d& x) const override;

 private:
  double x_end_, yc_, zc_, radius_, z_cut_, depth_, half_angle_;
  int outward_x_;
};

}  // namespace flexwave
