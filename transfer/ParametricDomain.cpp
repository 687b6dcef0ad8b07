#include "transfer/ParametricDomain.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/Error.hpp"
#include "transfer/CylinderPatch.hpp"
#include "transfer/PlanePatch.hpp"
#include "transfer/PolarEndPatch.hpp"
#include "transfer/SegmentEndPatch.hpp"
#include "transfer/SpherePatch.hpp"
#include "transfer/WigleyPatch.hpp"

namespace flexwave {

ParametricDomain::ParametricDomain(std::vector<std::shared_ptr<const ParametricPatch>> patches)
    : patches_(std::move(patches)) {
  if (patches_.empty())
    throw InputError("parametric domain", "has no patches", "describe the interface by patches");
}

double ParametricDomain::size() const {
  double s = 0;
  for (const auto& p : patches_) s = std::max(s, p->size());
  return s;
}

ParametricPoints ParametricDomain::locate(const Eigen::MatrixX3d& points, double tolerance,
                                          const std::string& what) const {
  ParametricPoints out;
  const int n = static_cast<int>(points.rows());
  out.patch.resize(static_cast<std::size_t>(n));
  out.uv.resize(static_cast<std::size_t>(n));
  out.distance.resize(n);
  for (int q = 0; q < n; ++q) {
    const Eigen::Vector3d x = points.row(q).transpose();
    // Cheap closed-form projections first; a point that lies inside a patch with an exact
    // inverse takes the nearest such patch. Otherwise the patches within the tolerance (and the
    // nearest) are refined by the bounded projection.
    double best = std::numeric_limits<double>::infinity();
    std::vector<PatchProjection> cheap;
    for (int k = 0; k < patch_count(); ++k) {
      cheap.push_back(patch(k).project_clamped(x));
      const PatchProjection& pr = cheap.back();
      if (pr.inside && patch(k).exact_inverse() && pr.distance < best) {
        best = pr.distance;
        out.patch[static_cast<std::size_t>(q)] = k;
        out.uv[static_cast<std::size_t>(q)] = pr.uv;
      }
    }
    if (!(best <= tolerance)) {
      int nearest = 0;
      for (int k = 1; k < patch_count(); ++k)
        if (cheap[static_cast<std::size_t>(k)].distance <
            cheap[static_cast<std::size_t>(nearest)].distance)
          nearest = k;
      best = std::numeric_limits<double>::infinity();
      for (int k = 0; k < patch_count(); ++k) {
        if (k != nearest && !(cheap[static_cast<std::size_t>(k)].distance <= tolerance)) continue;
        const PatchProjection pr = patch(k).project(x);
        if (pr.distance < best) {
          best = pr.distance;
          out.patch[static_cast<std::size_t>(q)] = k;
          out.uv[static_cast<std::size_t>(q)] = pr.uv;
        }
      }
    }
    out.distance(q) = best;
    if (!(best <= tolerance)) {
      std::ostringstream where, msg;
      where << what << " " << q << " at (" << x.x() << ", " << x.y() << ", " << x.z() << ") m";
      msg << "lies " << best << " m from the nearest parametric patch ('"
          << patch(out.patch[static_cast<std::size_t>(q)]).name() << "'), more than the tolerance "
          << tolerance << " m";
      throw InputError(where.str(), msg.str(),
                       "describe the interface by patches that cover this mesh, or raise the "
                       "projection tolerance if the mesh is a coarse faceting of the surface");
    }
  }
  return out;
}

ParametricDomain box_domain(double lx, double ly, double draft) {
  if (!(lx > 0 && ly > 0 && draft > 0))
    throw InputError("box parametric domain", "needs positive length, beam and draft");
  const double a = lx / 2, b = ly / 2, d = draft;
  const Eigen::Vector3d ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);
  using V2 = Eigen::Vector2d;
  std::vector<std::shared_ptr<const ParametricPatch>> p;
  // Bottom: (u, v) = (x, -y), normal ex x (-ey) = -ez.
  p.push_back(std::make_shared<PlanePatch>("bottom", Eigen::Vector3d(0, 0, -d), ex, -ey, V2(0, 0),
                                           V2(-a, -b), V2(a, b)));
  // Sides hinged at the bottom's edges; the parameter leaving the bottom is the height z + d.
  p.push_back(std::make_shared<PlanePatch>("side+x", Eigen::Vector3d(a, 0, -d), ez, -ey, V2(a, 0),
                                           V2(a, -b), V2(a + d, b)));
  p.push_back(std::make_shared<PlanePatch>("side-x", Eigen::Vector3d(-a, 0, -d), -ez, -ey,
                                           V2(-a, 0), V2(-a - d, -b), V2(-a, b)));
  p.push_back(std::make_shared<PlanePatch>("side+y", Eigen::Vector3d(0, b, -d), ex, -ez, V2(0, -b),
                                           V2(-a, -b - d), V2(a, -b)));
  p.push_back(std::make_shared<PlanePatch>("side-y", Eigen::Vector3d(0, -b, -d), ex, ez, V2(0, b),
                                           V2(-a, b), V2(a, b + d)));
  return ParametricDomain(std::move(p));
}

ParametricDomain half_cylinder_domain(double length, double radius) {
  if (!(length > 0 && radius > 0))
    throw InputError("half-cylinder parametric domain", "needs positive length and radius");
  const double h = 0.5 * std::numbers::pi * radius, l = length / 2;
  using V2 = Eigen::Vector2d;
  std::vector<std::shared_ptr<const ParametricPatch>> p;
  p.push_back(std::make_shared<CylinderPatch>("body", Eigen::Vector3d::Zero(), radius, V2(-l, -h),
                                              V2(l, h)));
  p.push_back(std::make_shared<PolarEndPatch>("end-x", Eigen::Vector3d(-l, 0, 0), radius, -1,
                                              V2(-h, 0), V2(h, radius)));
  p.push_back(std::make_shared<PolarEndPatch>("end+x", Eigen::Vector3d(l, 0, 0), radius, 1,
                                              V2(-h, 0), V2(h, radius)));
  return ParametricDomain(std::move(p));
}

ParametricDomain cylinder_segment_domain(double length, double radius, double draft) {
  if (!(length > 0 && radius > 0 && draft > 0 && draft <= radius))
    throw InputError("cylinder segment parametric domain",
                     "needs positive length, radius and draft, with draft <= radius",
                     "give 0 < draft <= radius (the axis at or above the waterline)");
  const double zc = radius - draft, l = length / 2;
  const double h = radius * std::acos(zc / radius);
  const Eigen::Vector3d axis(0, 0, zc);
  using V2 = Eigen::Vector2d;
  std::vector<std::shared_ptr<const ParametricPatch>> p;
  p.push_back(std::make_shared<CylinderPatch>("shell", axis, radius, V2(-l, -h), V2(l, h)));
  p.push_back(std::make_shared<SegmentEndPatch>("end-x", axis, -l, radius, 0.0, -1));
  p.push_back(std::make_shared<SegmentEndPatch>("end+x", axis, l, radius, 0.0, 1));
  return ParametricDomain(std::move(p));
}

ParametricDomain hemisphere_domain(double radius) {
  if (!(radius > 0)) throw InputError("hemisphere parametric domain", "needs a positive radius");
  const double pi = std::numbers::pi;
  std::vector<std::shared_ptr<const ParametricPatch>> p;
  p.push_back(std::make_shared<SpherePatch>("hemisphere", Eigen::Vector3d::Zero(), radius,
                                            Eigen::Vector2d(0, 0),
                                            Eigen::Vector2d(2 * pi * radius, 0.5 * pi * radius)));
  return ParametricDomain(std::move(p));
}

ParametricDomain wigley_domain(double length, double beam, double draft) {
  std::vector<std::shared_ptr<const ParametricPatch>> p;
  p.push_back(std::make_shared<WigleyPatch>("side+y", length, beam, draft, 1));
  p.push_back(std::make_shared<WigleyPatch>("side-y", length, beam, draft, -1));
  return ParametricDomain(std::move(p));
}

}  // namespace flexwave
