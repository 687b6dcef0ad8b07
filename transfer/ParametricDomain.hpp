// The interface as a set of parametric patches (Huang 2004, sections 3.2.2 and 4.3): the box
// unfolded into five planes, the half-cylinder as a cylinder and two polar ends, the hemisphere as
// one sphere patch. Points of either mesh are located on the patch nearest to them.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "transfer/ParametricPatch.hpp"

namespace flexwave {

// Points in parametric space: patch index and (u, v) per point, and how far each lay off its patch.
struct ParametricPoints {
  std::vector<int> patch;
  std::vector<Eigen::Vector2d> uv;  // m
  Eigen::VectorXd distance;         // m
  int size() const { return static_cast<int>(patch.size()); }
  double max_distance() const { return distance.size() ? distance.maxCoeff() : 0.0; }
};

class ParametricDomain {
 public:
  ParametricDomain() = default;
  explicit ParametricDomain(std::vector<std::shared_ptr<const ParametricPatch>> patches);

  int patch_count() const { return static_cast<int>(patches_.size()); }
  const ParametricPatch& patch(int i) const { return *patches_[static_cast<std::size_t>(i)]; }
  double size() const;  // m, the largest patch diagonal

  // Each row of points (n x 3, m) mapped to a patch: the nearest patch whose closed-form inverse
  // puts the point inside its bounds, else the nearest bounded projection (Ipopt) among the
  // patches within the tolerance (ties: the first patch). what names the points in messages
  // ("structural node", "fluid panel centroid"). A point farther than tolerance (m) from every
  // patch is an InputError naming it (the fix: a patch description that covers the mesh, or a
  // larger tolerance).
  ParametricPoints locate(const Eigen::MatrixX3d& points, double tolerance,
                          const std::string& what) const;

 private:
  std::vector<std::shared_ptr<const ParametricPatch>> patches_;
};

// Box of plan length_x x length_y centred on the z axis, bottom at z = -draft, sides up to the
// waterline z = 0: the bottom and the four sides, unfolded about the bottom into one parametric
// plane (bottom (u, v) = (x, -y); each side hinged at its bottom edge, v or u growing away from
// the bottom as z rises). Normals out of the box. Patch names "bottom", "side+x", "side-x",
// "side+y", "side-y".
ParametricDomain box_domain(double length_x, double length_y, double draft);
// Half-cylinder of docs/CASES.md: axis on the waterline along x, x in [-L/2, L/2], radius R, the
// wetted half z <= 0: "body" (x, R phi), phi in [-pi/2, pi/2], and the ends "end-x", "end+x"
// (s = R phi, t = r), s in [-pi R/2, pi R/2], t in [0, R].
ParametricDomain half_cylinder_domain(double length, double radius);
// The seed's flexible half-cylinder (docs/CASES.md "cylinder"): a circular cylinder of radius R
// along x, x in [-L/2, L/2], its axis z_c = R - draft above the waterline (0 < draft <= R); the
// wetted part z <= 0 is the shell "shell" (x, R phi) over the wetted arc |phi| <= phi_w,
// cos phi_w = z_c / R, and the two flat circular-segment ends "end-x", "end+x" (SegmentEndPatch:
// s = R phi over the same arc, t in [0, draft] from the waterline down to the rim; the rim
// t = draft is the shell's edge x = -+L/2, a fold; the sides s = +-R phi_w collapse onto the
// waterline corners). draft = R gives the half-cylinder with vertical-line ends.
ParametricDomain cylinder_segment_domain(double length, double radius, double draft);
// Hemisphere z <= 0 of radius R centred at the origin: one patch "hemisphere", (R psi, R phi),
// psi in [0, 2 pi], phi in [0, pi/2] (the pole at phi = 0, the waterline at phi = pi/2).
ParametricDomain hemisphere_domain(double radius);
// Wigley hull of length L, beam B, draft D: the two sides "side+y", "side-y" (WigleyPatch),
// meeting at the keel z = -D and the stems x = +-L/2.
ParametricDomain wigley_domain(double length, double beam, double draft);

}  // namespace flexwave
