#include "pipeline/CaseModels.hpp"

#include <cmath>
#include <fstream>

#include "core/Error.hpp"
#include "io/MeshReader.hpp"
#include "io/StructuralModelReader.hpp"
#include "pipeline/GeneratorRegistry.hpp"
#include "solver/fluid/DeepWaterGreenFunction.hpp"
#include "solver/fluid/InteriorLid.hpp"
#include "solver/fluid/PanelMesh.hpp"

namespace flexwave {
namespace {

SurfaceMesh generate(const MeshSource& m, double size, bool fluid) {
  const GeneratorEntry& g = generator_entry(m.generator, "case");
  return fluid ? g.fluid(m, size) : g.structure(m, size);
}

}  // namespace

MeshReadOptions mesh_read_options(const CaseSpec& c, const MeshSource& m) {
  MeshReadOptions o;
  const std::string where = c.file.string() + ": mesh " + m.file.string();
  o.scale = m.scale;
  o.up = parse_up_axis(m.up, where);
  if (!m.format.empty()) o.format = parse_mesh_format(m.format, where);
  o.mirror_x = m.mirror_x;
  o.mirror_y = m.mirror_y;
  o.merge_triangles = m.merge_triangles;
  return o;
}

StructuralModel read_case_model(const CaseSpec& c) {
  if (!c.structure.is_model)
    throw InputError(c.file.string(), "[structure] names no model file",
                     "give [structure] model = \"FILE.inp\" or \"FILE.bdf\"");
  const std::filesystem::path& f = c.structure.file;
  if (c.structure.format.empty()) return read_structural_model(f);
  std::ifstream in(f);
  if (!in)
    throw InputError(f.string(), "cannot be opened (missing file or no permission)",
                     "check [structure] model (relative paths start at the case directory)");
  if (c.structure.format == "abaqus") return read_abaqus_model(in, f.string(), f.parent_path());
  return read_nastran_model(in, f.string());
}

SurfaceMesh build_structural_mesh(const CaseSpec& c) {
  if (c.structure.is_model) return read_case_model(c).mesh;
  if (!c.structure.file.empty())
    return read_surface_mesh(c.structure.file, mesh_read_options(c, c.structure));
  return generate(c.structure, c.structure_element_size, false);
}

SurfaceMesh build_fluid_mesh(const CaseSpec& c) {
  if (!c.fluid.file.empty()) return read_surface_mesh(c.fluid.file, mesh_read_options(c, c.fluid));
  if (c.fluid.generator.empty())
    throw InputError(c.file.string(), "has no [fluid] table", "add [fluid] with generator or mesh");
  return generate(c.fluid, c.fluid_panel_size, true);
}

namespace {

std::string group_list(const SurfaceMesh& mesh) {
  std::string names;
  for (const auto& n : mesh.group_names) names += (names.empty() ? "" : ", ") + n;
  return names;
}

ShellSection section_of(const CaseSpec& c, const ElementSetSpec& s) {
  const MaterialSpec& m = c.materials.at(s.material);
  ShellSection sec;
  sec.thickness = s.thickness;
  sec.youngs_modulus = m.youngs_modulus;
  sec.poisson_ratio = m.poisson_ratio;
  sec.density = s.massless ? 0.0 : m.density.value_or(0.0);
  return sec;
}

// A structural model file: the file's sections, each [[structure.sets]] entry overriding the set
// of its name.
std::vector<ShellSection> model_sections(const CaseSpec& c, const StructuralModel& model,
                                         const SurfaceMesh& mesh) {
  std::vector<ShellSection> sections(mesh.group_names.size());
  const std::vector<ShellSection> file_sections = model.sections();
  for (std::size_t g = 0; g < mesh.group_names.size(); ++g) {
    const int fg = model.mesh.group_index(mesh.group_names[g]);
    if (fg < 0)
      throw InputError(c.structure.file.string(),
                       "element set '" + mesh.group_names[g] + "' has no section in the file",
                       "give it a *SHELL SECTION / PSHELL");
    sections[g] = file_sections[static_cast<std::size_t>(fg)];
  }
  for (const ElementSetSpec& s : c.sets) {
    const int g = mesh.group_index(s.name);
    if (g < 0)
      throw InputError(c.file.string(),
                       "[[structure.sets]] '" + s.name + "' is not an element set of the model " +
                           c.structure.file.filename().string(),
                       "the model has: " + group_list(mesh));
    sections[static_cast<std::size_t>(g)] = section_of(c, s);
  }
  return sections;
}

}  // namespace

std::vector<ShellSection> build_sections(const CaseSpec& c, const SurfaceMesh& mesh) {
  if (c.structure.is_model) return model_sections(c, read_case_model(c), mesh);
  std::vector<ShellSection> sections(mesh.group_names.size());
  std::vector<bool> found(mesh.group_names.size(), false);
  for (const ElementSetSpec& s : c.sets) {
    const int g = mesh.group_index(s.name);
    if (g < 0)
      throw InputError(c.file.string(),
                       "[[structure.sets]] '" + s.name + "' is not an element set of the mesh",
                       "the mesh has: " + group_list(mesh));
    sections[static_cast<std::size_t>(g)] = section_of(c, s);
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

void add_point_masses(ShellModel& model, const std::vector<PointMass>& masses) {
  if (masses.empty()) return;
  std::vector<Eigen::Triplet<double>> t;
  for (const PointMass& p : masses) {
    if (p.node < 0 || p.node >= model.mesh.node_count())
      throw InputError("point mass " + std::to_string(p.id),
                       "is on node index " + std::to_string(p.node) + ", not a mesh node",
                       "attach it to a node of the shell mesh");
    // Mass centre displacement u + theta x d = u - [d]x theta: M = [m I, -m D; m D, J - m D D].
    Eigen::Matrix3d d;
    d << 0, -p.offset.z(), p.offset.y(), p.offset.z(), 0, -p.offset.x(), -p.offset.y(),
        p.offset.x(), 0;
    Eigen::Matrix<double, 6, 6> m6;
    m6.topLeftCorner<3, 3>() = p.mass * Eigen::Matrix3d::Identity();
    m6.topRightCorner<3, 3>() = -p.mass * d;
    m6.bottomLeftCorner<3, 3>() = p.mass * d;
    m6.bottomRightCorner<3, 3>() = 0.5 * (p.inertia + p.inertia.transpose()) - p.mass * d * d;
    const int base = 6 * p.node;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        if (m6(i, j) != 0.0) t.emplace_back(base + i, base + j, m6(i, j));
  }
  SparseMatrix add(model.mass.rows(), model.mass.cols());
  add.setFromTriplets(t.begin(), t.end());
  model.mass += add;
}

ShellModel build_shell_model(const CaseSpec& c) {
  if (c.structure.is_model) {
    StructuralModel file = read_case_model(c);
    std::vector<ShellSection> sections = model_sections(c, file, file.mesh);
    const std::vector<PointMass> masses = file.point_masses;
    ShellModel model = assemble_shell_model(std::move(file.mesh), std::move(sections));
    add_point_masses(model, masses);
    return model;
  }
  SurfaceMesh mesh = build_structural_mesh(c);
  std::vector<ShellSection> sections = build_sections(c, mesh);
  return assemble_shell_model(std::move(mesh), std::move(sections));
}

PanelSolver build_panel_solver(const CaseSpec& c, const SurfaceMesh& wetted) {
  const std::string source = !c.fluid.file.empty() ? c.fluid.file.filename().string()
                                                   : "generated " + c.fluid.generator + " mesh";
  PanelMesh mesh = make_panel_mesh(wetted, source);
  std::vector<PanelGeometry> lid;
  if (c.fluid_lid) lid = make_interior_lid(mesh, c.fluid_lid_rings);
  return PanelSolver(std::move(mesh), panel_options(c), std::move(lid));
}

PanelOptions panel_options(const CaseSpec& c) {
  PanelOptions po;
  po.water_density = c.water_density;
  po.gravity = c.gravity;
  po.mixed_precision_lu = c.fluid_mixed_precision_lu;
  po.green_function = case_green_function(c);
  return po;
}

std::shared_ptr<const GreenFunction> case_green_function(const CaseSpec&) {
  return std::make_shared<const DeepWaterGreenFunction>();
}

std::vector<std::string> wetted_sets(const CaseSpec& c) {
  if (!c.hydrostatics.wetted_sets.empty()) return c.hydrostatics.wetted_sets;
  if (c.structure.generator.empty()) return {};  // a mesh or model file: every set
  return generator_entry(c.structure.generator, c.file.string()).wetted_sets;
}

}  // namespace flexwave
