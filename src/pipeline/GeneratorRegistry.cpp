#include "pipeline/GeneratorRegistry.hpp"

#include <algorithm>
#include <cmath>

#include "core/Error.hpp"
#include "core/generators/BargeGenerator.hpp"
#include "core/generators/BoxGenerator.hpp"
#include "core/generators/CylinderGenerator.hpp"
#include "core/generators/HalfCylinderGenerator.hpp"
#include "core/generators/HemisphereGenerator.hpp"

namespace flexwave {
namespace {

double param(const MeshSource& m, const char* key) { return m.parameters.at(key); }

NeededPatch plane(std::vector<std::string> groups) {
  NeededPatch n;
  n.type = "plane";
  n.groups = std::move(groups);
  return n;
}

NeededPatch curved(std::string type, std::vector<std::string> groups, const Eigen::Vector3d& origin,
                   std::optional<Eigen::Vector3d> axis, double radius) {
  return {std::move(type), std::move(groups), true, origin, std::move(axis), radius};
}

const Eigen::Vector3d kAlongX = Eigen::Vector3d::UnitX();

BargeGeometry barge(const MeshSource& m) {
  BargeGeometry b;
  b.length = param(m, "length");
  b.beam = param(m, "beam");
  b.depth = param(m, "depth");
  b.draft = param(m, "draft");
  b.longitudinal_bulkhead_spacing = param(m, "longitudinal_bulkhead_spacing");
  b.transverse_bulkhead_spacing = param(m, "transverse_bulkhead_spacing");
  return b;
}

CylinderGeometry cylinder(const MeshSource& m) {
  CylinderGeometry c;
  c.length = param(m, "length");
  c.radius = param(m, "radius");
  c.draft = param(m, "draft");
  c.longitudinal_bulkhead_spacing = param(m, "longitudinal_bulkhead_spacing");
  c.transverse_bulkhead_spacing = param(m, "transverse_bulkhead_spacing");
  return c;
}

SurfaceMesh box(const MeshSource& m, double size) {
  BoxGeometry b;
  b.length = param(m, "length");
  b.beam = param(m, "beam");
  b.draft = param(m, "draft");
  return generate_box_surface(b, size);
}

SurfaceMesh half_cylinder(const MeshSource& m, double size) {
  HalfCylinderGeometry h;
  h.length = param(m, "length");
  h.radius = param(m, "radius");
  return generate_half_cylinder_surface(h, size);
}

// A panel count of the hemisphere: the case's whole number, or 0 = from the size.
int hemisphere_count(const MeshSource& m, const char* key, double automatic, int minimum) {
  const double v = param(m, key);
  if (v != std::floor(v))
    throw InputError(
        "case",
        std::string("hemisphere ") + key + " " + std::to_string(v) + " is not a whole number",
        "give a panel count such as 24, or 0 for automatic");
  return v > 0 ? static_cast<int>(v) : std::max(minimum, static_cast<int>(std::ceil(automatic)));
}

SurfaceMesh hemisphere(const MeshSource& m, double size) {
  HemisphereGeometry h;
  h.radius = param(m, "radius");
  const double pi = 3.14159265358979323846;
  h.waterline_grading = param(m, "waterline_grading");
  h.volume_preserving = param(m, "volume_preserving") == 1.0;
  h.area_preserving = param(m, "area_preserving") == 1.0;
  const int n_lon = hemisphere_count(m, "n_longitude", 2.0 * pi * h.radius / size, 8);
  const int n_lat = hemisphere_count(m, "n_latitude", 0.5 * pi * h.radius / size, 2);
  return generate_hemisphere_surface(h, n_lon, n_lat);
}

GeneratorSurface barge_surface(const MeshSource& s) {
  return {{plane({"bottom", "side", "end"})},
          box_domain(param(s, "length"), param(s, "beam"), param(s, "draft"))};
}

GeneratorSurface box_surface(const MeshSource& s) {
  return {{plane({"bottom", "side_xpos", "side_xneg", "side_ypos", "side_yneg"})},
          box_domain(param(s, "length"), param(s, "beam"), param(s, "draft"))};
}

GeneratorSurface half_cylinder_surface(const MeshSource& s) {
  const double r = param(s, "radius");
  return {{curved("cylinder", {"body"}, Eigen::Vector3d::Zero(), kAlongX, r),
           curved("polar", {"end"}, Eigen::Vector3d::Zero(), kAlongX, r)},
          half_cylinder_domain(param(s, "length"), r)};
}

GeneratorSurface cylinder_surface(const MeshSource& s) {
  const double r = param(s, "radius"), d = param(s, "draft");
  const Eigen::Vector3d axis_point(0, 0, r - d);
  return {{curved("cylinder", {"shell"}, axis_point, kAlongX, r),
           curved("polar", {"end"}, axis_point, kAlongX, r)},
          cylinder_segment_domain(param(s, "length"), r, d)};
}

GeneratorSurface hemisphere_surface(const MeshSource& s) {
  const double r = param(s, "radius");
  return {{curved("sphere", {"hemisphere"}, Eigen::Vector3d::Zero(), std::nullopt, r)},
          hemisphere_domain(r)};
}

std::vector<GeneratorEntry> build() {
  return {
      {"barge",
       [](const MeshSource& m, double h) { return generate_barge_structure(barge(m), h); },
       [](const MeshSource& m, double h) { return generate_barge_fluid(barge(m), h); },
       barge_surface,
       {"bottom", "side", "end"}},
      {"cylinder",
       [](const MeshSource& m, double h) { return generate_cylinder_structure(cylinder(m), h); },
       [](const MeshSource& m, double h) { return generate_cylinder_fluid(cylinder(m), h); },
       cylinder_surface,
       {"shell", "end"}},
      {"box", box, box, box_surface, {}},
      {"halfcylinder", half_cylinder, half_cylinder, half_cylinder_surface, {}},
      {"hemisphere", hemisphere, hemisphere, hemisphere_surface, {}},
  };
}

}  // namespace

const std::vector<GeneratorEntry>& generator_registry() {
  static const std::vector<GeneratorEntry> r = build();
  return r;
}

const GeneratorEntry& generator_entry(const std::string& name, const std::string& where) {
  for (const GeneratorEntry& e : generator_registry())
    if (e.name == name) return e;
  throw InputError(where, "unknown generator '" + name + "'",
                   "use one of the generators `flexwave generators` lists");
}

}  // namespace flexwave
