#include "pipeline/CaseModels.hpp"

#include <cmath>

#include "core/Error.hpp"
#include "core/generators/BargeGenerator.hpp"
#include "core/generators/BoxGenerator.hpp"
#include "core/generators/CylinderGenerator.hpp"
#include "core/generators/HalfCylinderGenerator.hpp"
#include "core/generators/HemisphereGenerator.hpp"
#include "io/MeshReader.hpp"
#include "solver/fluid/InteriorLid.hpp"
#include "solver/fluid/PanelMesh.hpp"

namespace flexwave {
namespace {

double param(const MeshSource& m, const char* key) { return m.parameters.at(key); }

SurfaceMesh generate(const MeshSource& m, double size, bool fluid) {
  const std::string& g = m.generator;
  if (g == "barge") {
    BargeGeometry b;
    b.length = param(m, "length");
    b.beam = param(m, "beam");
    b.depth = param(m, "depth");
    b.draft = param(m, "draft");
    b.longitudinal_bulkhead_spacing = param(m, "longitudinal_bulkhead_spacing");
    b.transverse_bulkhead_spacing = param(m, "transverse_bulkhead_spacing");
    return fluid ? generate_barge_fluid(b, size) : generate_barge_structure(b, size);
  }
  if (g == "cylinder") {
    CylinderGeometry c;
    c.length = param(m, "length");
    c.radius = param(m, "radius");
    c.draft = param(m, "draft");
    c.longitudinal_bulkhead_spacing = param(m, "longitudinal_bulkhead_spacing");
    c.transverse_bulkhead_spacing = param(m, "transverse_bulkhead_spacing");
    return fluid ? generate_cylinder_fluid(c, size) : generate_cylinder_structure(c, size);
  }
  if (g == "box") {
    BoxGeometry b;
    b.length = param(m, "length");
    b.beam = param(m, "beam");
    b.draft = param(m, "draft");
    return generate_box_surface(b, size);
  }
  if (g == "halfcylinder") {
    HalfCylinderGeometry h;
    h.length = param(m, "length");
    h.radius = param(m, "radius");
    return generate_half_cylinder_surface(h, size);
  }
  if (g == "hemisphere") {
    HemisphereGeometry h;
    h.radius = param(m, "radius");
    const double pi = 3.14159265358979323846;
    h.waterline_grading = param(m, "waterline_grading");
    h.volume_preserving = param(m, "volume_preserving") == 1.0;
    h.area_preserving = param(m, "area_preserving") == 1.0;
    const auto count = [&](const char* key, double automatic, int minimum) {
      const double v = param(m, key);
      if (v != std::floor(v))
        throw InputError(
            "case",
            std::string("hemisphere ") + key + " " + std::to_string(v) + " is not a whole number",
            "give a panel count such as 24, or 0 for automatic");
      return v > 0 ? static_cast<int>(v)
                   : std::max(minimum, static_cast<int>(std::ceil(automatic)));
    };
    const int n_lon = count("n_longitude", 2.0 * pi * h.radius / size, 8);
    const int n_lat = count("n_latitude", 0.5 * pi * h.radius / size, 2);
    return generate_hemisphere_surface(h, n_lon, n_lat);
  }
  throw InputError("case", "unknown generator '" + g + "'");
}

}  // namespace

SurfaceMesh build_structural_mesh(const CaseSpec& c) {
  if (!c.structure.file.empty()) return read_mesh_file(c.structure.file);
  return generate(c.structure, c.structure_element_size, false);
}

SurfaceMesh build_fluid_mesh(const CaseSpec& c) {
  if (!c.fluid.file.empty()) return read_mesh_file(c.fluid.file);
  if (c.fluid.generator.empty())
    throw InputError(c.file.string(), "has no [fluid] table", "add [fluid] with generator or mesh");
  return generate(c.fluid, c.fluid_panel_size, true);
}

std::vector<ShellSection> build_sections(const CaseSpec& c, const SurfaceMesh& mesh) {
  std::vector<ShellSection> sections(mesh.group_names.size());
  std::vector<bool> found(mesh.group_names.size(), false);
  for (const ElementSetSpec& s : c.sets) {
    const int g = mesh.group_index(s.name);
    if (g < 0) {
      std::string names;
      for (const auto& n : mesh.group_names) names += (names.empty() ? "" : ", ") + n;
      throw InputError(c.file.string(),
                       "[[structure.sets]] '" + s.name + "' is not an element set of the mesh",
                       "the mesh has: " + names);
    }
    const MaterialSpec& m = c.materials.at(s.material);
    ShellSection& sec = sections[static_cast<std::size_t>(g)];
    sec.thickness = s.thickness;
    sec.youngs_modulus = m.youngs_modulus;
    sec.poisson_ratio = m.poisson_ratio;
    sec.density = s.massless ? 0.0 : m.density.value_or(0.0);
    found[static_cast<std::size_t>(g)] = true;
  }
  for (std::size_t g = 0; g < found.size(); ++g)
    if (!found[g])
      throw InputError(
          c.file.string(),
          "element set '" + mesh.group_names[g] + "' of the mesh has no [[structure.sets]] entry",
          "add [[structure.sets]] with name = \"" + mesh.group_names[g] +
              "\", thickness and material");
  return sections;
}

PanelSolver build_panel_solver(const CaseSpec& c, const SurfaceMesh& wetted) {
  const std::string source = !c.fluid.file.empty() ? c.fluid.file.filename().string()
                                                   : "generated " + c.fluid.generator + " mesh";
  PanelMesh mesh = make_panel_mesh(wetted, source);
  std::vector<PanelGeometry> lid;
  if (c.fluid_lid) lid = make_interior_lid(mesh, c.fluid_lid_rings);
  PanelOptions po;
  po.water_density = c.water_density;
  po.gravity = c.gravity;
  po.mixed_precision_lu = c.fluid_mixed_precision_lu;
  return PanelSolver(std::move(mesh), po, std::move(lid));
}

std::vector<std::string> wetted_sets(const CaseSpec& c) {
  if (!c.hydrostatics.wetted_sets.empty()) return c.hydrostatics.wetted_sets;
  if (c.structure.generator == "barge") return {"bottom", "side", "end"};
  if (c.structure.generator == "cylinder") return {"shell", "end"};
  return {};  // a mesh file or a rigid case: every set
}

}  // namespace flexwave
