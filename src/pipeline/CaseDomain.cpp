#include "pipeline/CaseDomain.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <set>

#include "core/Error.hpp"
#include "pipeline/Format.hpp"
#include "pipeline/GeneratorRegistry.hpp"
#include "transfer/SpherePatch.hpp"

namespace flexwave {
namespace {

using detail::fmt;

std::string vec(const Eigen::Vector3d& v) {
  std::string s("[");  // appended, not "[" + ...: GCC 12's -Wrestrict false positive
  s += fmt("%.10g", v.x());
  s += ", ";
  s += fmt("%.10g", v.y());
  s += ", ";
  s += fmt("%.10g", v.z());
  s += "]";
  return s;
}

std::string quoted_list(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "\"" : ", \"") + x + "\"";
  return "[" + s + "]";
}

// The [[patches]] tables that describe the generator's surface, as TOML on one line each.
std::string needed_toml(const std::vector<NeededPatch>& needed) {
  std::string s;
  for (const NeededPatch& n : needed) {
    s += "[[patches]] type = \"" + n.type + "\", groups = " + quoted_list(n.groups);
    if (n.curved) {
      s += ", origin = " + vec(n.origin);
      if (n.axis) s += ", axis = " + vec(*n.axis);
      s += ", radius = " + fmt("%.10g", n.radius);
    }
    s += "; ";
  }
  return s;
}

GeneratorSurface generator_surface(const CaseSpec& c) {
  return generator_entry(c.structure.generator, c.file.string()).surface(c.structure);
}

// The case's [[patches]] against what the generator needs: the same types, each wetted group
// under the right type exactly once, curved patches on the generator's axis and radius.
void check_patches(const CaseSpec& c, const std::vector<NeededPatch>& needed) {
  const std::string& g = c.structure.generator;
  const std::string fix = "describe the '" + g + "' structure's wetted surface by " +
                          needed_toml(needed) +
                          "or remove the [[patches]] tables to use the generator's default";
  std::set<std::string> seen;
  for (std::size_t i = 0; i < c.patches.size(); ++i) {
    const PatchSpec& p = c.patches[i];
    const std::string where = c.file.string() + ", [[patches]] entry " + std::to_string(i + 1);
    if (p.length != 0 || p.beam != 0 || p.draft != 0)
      throw InputError(
          where,
          "gives length, beam or draft, which the '" + g + "' generator's dimensions already fix",
          "remove them (extents are for a structure read from a file)");
    std::vector<const NeededPatch*> same;
    for (const NeededPatch& n : needed)
      if (n.type == p.type) same.push_back(&n);
    if (same.empty())
      throw InputError(
          where, "has type '" + p.type + "', which the '" + g + "' structure does not have", fix);
    for (const std::string& grp : p.groups) {
      const NeededPatch* owner = nullptr;
      for (const NeededPatch& n : needed)
        if (std::find(n.groups.begin(), n.groups.end(), grp) != n.groups.end()) owner = &n;
      if (!owner)
        throw InputError(
            where, "group '" + grp + "' is not a wetted group of the '" + g + "' structure", fix);
      if (owner->type != p.type)
        throw InputError(where,
                         "puts group '" + grp + "' on a '" + p.type + "' patch; on the '" + g +
                             "' structure it is a '" + owner->type + "' patch",
                         fix);
      if (!seen.insert(grp).second)
        throw InputError(where, "repeats group '" + grp + "', already covered by another entry",
                         fix);
    }
    const NeededPatch& n = *same.front();
    if (!n.curved) continue;
    const double tol = 1e-6 * n.radius;
    if (std::abs(p.radius - n.radius) > tol)
      throw InputError(where,
                       "radius " + fmt("%.10g", p.radius) + " m differs from the '" + g +
                           "' structure's " + fmt("%.10g", n.radius) + " m",
                       fix);
    // The axis point may be any point of the axis: compare the offset across the axis.
    Eigen::Vector3d off = p.origin - n.origin;
    if (n.axis) off -= off.dot(*n.axis) * *n.axis;
    if (off.norm() > tol)
      throw InputError(where,
                       "origin " + vec(p.origin) + " is not on the '" + g + "' structure's " +
                           (n.axis ? "axis through " : "centre ") + vec(n.origin),
                       fix);
    if (n.axis && std::abs(std::abs(p.axis.dot(*n.axis)) - 1) > 1e-9)
      throw InputError(
          where, "axis " + vec(p.axis) + " is not the '" + g + "' structure's axis " + vec(*n.axis),
          fix);
  }
  for (const NeededPatch& n : needed)
    for (const std::string& grp : n.groups)
      if (!seen.count(grp))
        throw InputError(c.file.string() + ", [[patches]]",
                         "no entry covers the '" + g + "' structure's wetted group '" + grp +
                             "' (a '" + n.type + "' patch)",
                         fix);
}

// The extents the [[patches]] of a structure read from a mesh file give: one kind of body,
// "plane" (the box), "wigley", "cylinder" (cylinder + polar entries) or "sphere".
struct PatchExtents {
  std::string kind;
  double length = 0, beam = 0, draft = 0, radius = 0;  // m; 0 = not given
  Eigen::Vector3d origin, axis;  // of the (last) cylinder entry, else of entry 1
};

// have = v for a given v (!= 0); throws InputError when an earlier entry gave another value.
void agree(double& have, double v, const std::string& key, const std::string& where) {
  if (v == 0) return;
  if (have != 0 && std::abs(have - v) > 1e-9 * std::max(have, v))
    throw InputError(
        where,
        "gives " + key + " = " + fmt("%.10g", v) + " m, another entry " + fmt("%.10g", have) + " m",
        "one body: give the same " + key + " in every entry (or only in one)");
  have = v;
}

// The kind of body and its extents: every entry of the kind that gives one must agree.
PatchExtents patch_extents(const CaseSpec& c) {
  const PatchSpec& first = c.patches.front();
  PatchExtents e;
  e.kind = first.type == "polar" ? std::string("cylinder") : first.type;
  e.origin = first.origin;
  e.axis = first.axis;
  for (std::size_t i = 0; i < c.patches.size(); ++i) {
    const PatchSpec& p = c.patches[i];
    const std::string where = c.file.string() + ", [[patches]] entry " + std::to_string(i + 1);
    const std::string k = p.type == "polar" ? std::string("cylinder") : p.type;
    if (k != e.kind)
      throw InputError(where,
                       "is a '" + p.type + "' patch, entry 1 a '" + first.type +
                           "' patch: a structure from a file is one kind of body",
                       "describe the body by plane entries (a box), cylinder + polar entries, "
                       "one sphere entry or wigley entries");
    agree(e.length, p.length, "length", where);
    agree(e.beam, p.beam, "beam", where);
    agree(e.draft, p.draft, "draft", where);
    if (p.type == "cylinder" || p.type == "polar" || p.type == "sphere") {
      agree(e.radius, p.radius, "radius", where);
      if (p.type == "cylinder") {
        e.origin = p.origin;
        e.axis = p.axis;
      }
    }
  }
  return e;
}

// The checks of the extents of a body of patches: `where` names the [[patches]], `what` the
// mesh file.
struct ExtentCheck {
  std::string where, what;
  void need(double v, const std::string& key, const std::string& body) const {
    if (!(v > 0))
      throw InputError(where, "a " + body + " of " + what + " needs its " + key,
                       "give " + key + " (m) in a [[patches]] entry (docs/CASE_FORMAT.md)");
  }
  // A box and a Wigley hull are centred on the z axis with the waterline at z = 0.
  void centred(const Eigen::Vector3d& o, double length, const std::string& body) const {
    if (o.norm() > 1e-9 * std::max(1.0, length))
      throw InputError(where, "the " + body + " must be centred on the origin; origin is " + vec(o),
                       "move the mesh so that the body is centred on the z axis with the "
                       "waterline at z = 0, and leave origin out");
  }
};

// The cylinder along x: length, radius, draft (default: the radius) with the axis at
// z = radius - draft.
ParametricDomain cylinder_from_patches(PatchExtents e, const ExtentCheck& check) {
  check.need(e.length, "length", "cylinder");
  if (e.draft == 0) e.draft = e.radius;
  if (std::abs(std::abs(e.axis.x()) - 1) > 1e-9)
    throw InputError(check.where, "a cylinder patch's axis " + vec(e.axis) + " is not along x",
                     "give axis = [1, 0, 0] (turn the mesh with [structure] up, or mesh the "
                     "body along x)");
  const Eigen::Vector3d axis_point(0, 0, e.radius - e.draft);
  if (std::hypot(e.origin.y(), e.origin.z() - axis_point.z()) > 1e-6 * e.radius)
    throw InputError(
        check.where,
        "a cylinder patch's origin " + vec(e.origin) +
            " is not on the axis y = 0, z = radius - draft = " + fmt("%.10g", axis_point.z()),
        "give origin = " + vec(axis_point));
  return cylinder_segment_domain(e.length, e.radius, e.draft);
}

// One sphere entry (centre and radius): the wetted cap below z = 0, from the pole to the
// waterline.
ParametricDomain sphere_from_patches(const CaseSpec& c, const std::string& where) {
  if (c.patches.size() != 1)
    throw InputError(where,
                     "has " + std::to_string(c.patches.size()) +
                         " sphere entries; one sphere patch describes the whole wetted cap",
                     "give one [[patches]] entry of type \"sphere\" listing every wetted group");
  const PatchSpec& p = c.patches.front();
  if (std::abs(std::abs(p.axis.z()) - 1) > 1e-9)
    throw InputError(where + " entry 1",
                     "a sphere patch's axis " + vec(p.axis) + " is not vertical",
                     "give axis = [0, 0, 1] (the pole at the bottom) or leave it out");
  if (!(std::abs(p.origin.z()) < p.radius))
    throw InputError(where + " entry 1",
                     "the sphere of centre " + vec(p.origin) + " and radius " +
                         fmt("%.10g", p.radius) + " m does not cross the waterline z = 0",
                     "give the sphere's centre and radius");
  const double pi = std::numbers::pi;
  const double wet = std::acos(p.origin.z() / p.radius);  // the waterline's angle from the pole
  std::vector<std::shared_ptr<const ParametricPatch>> patches;
  patches.push_back(std::make_shared<SpherePatch>(
      p.groups.empty() ? std::string("sphere") : p.groups.front(), p.origin, p.radius,
      Eigen::Vector2d(0, 0), Eigen::Vector2d(2 * pi * p.radius, wet * p.radius)));
  return ParametricDomain(std::move(patches));
}

// A structure read from a mesh file: the domain from [[patches]] alone, with the extents the
// entries carry. One kind of body per case: plane entries (the unfolded box: length, beam, draft;
// centred on the z axis), cylinder + polar entries (the cylinder along x: length, radius, draft
// with the axis at z = radius - draft), one sphere entry (centre and radius: the wetted cap below
// z = 0), or wigley entries (length, beam, draft).
ParametricDomain domain_from_patches(const CaseSpec& c) {
  const std::string what = "the structure's mesh file " + c.structure.file.string();
  if (c.patches.empty())
    throw InputError(c.file.string(),
                     "has no [[patches]], and " + what +
                         " comes with no parametric description of its wetted surface",
                     "add [[patches]] describing the wetted surface (docs/CASE_FORMAT.md)");
  const PatchExtents e = patch_extents(c);
  const ExtentCheck check{c.file.string() + ", [[patches]]", what};
  const Eigen::Vector3d& origin = c.patches.front().origin;
  if (e.kind == "plane") {
    check.need(e.length, "length", "box");
    check.need(e.beam, "beam", "box");
    check.need(e.draft, "draft", "box");
    check.centred(origin, e.length, "box");
    return box_domain(e.length, e.beam, e.draft);
  }
  if (e.kind == "wigley") {
    check.need(e.length, "length", "Wigley hull");
    check.need(e.beam, "beam", "Wigley hull");
    check.need(e.draft, "draft", "Wigley hull");
    check.centred(origin, e.length, "Wigley hull");
    return wigley_domain(e.length, e.beam, e.draft);
  }
  if (e.kind == "cylinder") return cylinder_from_patches(e, check);
  return sphere_from_patches(c, check.where);
}

}  // namespace

ParametricDomain build_parametric_domain(const CaseSpec& c) {
  if (c.structure.generator.empty()) return domain_from_patches(c);
  GeneratorSurface s = generator_surface(c);
  if (!c.patches.empty()) check_patches(c, s.patches);
  return std::move(s.domain);
}

}  // namespace flexwave
