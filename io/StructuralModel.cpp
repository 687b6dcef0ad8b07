#include <sstream>

#include "core/Error.hpp"
#include "io/MeshReader.hpp"
#include "io/StructuralModelReader.hpp"

namespace flexwave {

// Defined in io/AbaqusReader.cpp and io/NastranReader.cpp.
StructuralModel read_abaqus_structural_model(const std::filesystem::path& path);
StructuralModel read_nastran_structural_model(const std::filesystem::path& path);

std::vector<ShellSection> StructuralModel::sections() const {
  std::vector<ShellSection> out(mesh.group_names.size());
  for (const ElementSetSpec& s : sets) {
    const int g = mesh.group_index(s.name);
    if (g < 0) continue;
    const MaterialSpec& m = materials.at(s.material);
    ShellSection& sec = out[static_cast<std::size_t>(g)];
    sec.thickness = s.thickness;
    sec.youngs_modulus = m.youngs_modulus;
    sec.poisson_ratio = m.poisson_ratio;
    sec.density = s.massless ? 0.0 : m.density.value_or(0.0);
  }
  return out;
}

std::string StructuralModel::summary() const {
  int triangles = 0;
  for (const MeshElement& e : mesh.elements) triangles += e.is_triangle() ? 1 : 0;
  double total = 0.0;
  for (const PointMass& p : point_masses) total += p.mass;
  std::ostringstream s;
  s << mesh.node_count() << " nodes, " << mesh.element_count() << " elements (" << triangles
    << " triangles), " << sets.size() << " sets, " << point_masses.size() << " point masses ("
    << total << " kg)";
  return s.str();
}

StructuralModel read_structural_model(const std::filesystem::path& path) {
  const MeshFormat f = detect_mesh_format(path);
  if (f == MeshFormat::abaqus) return read_abaqus_structural_model(path);
  if (f == MeshFormat::nastran) return read_nastran_structural_model(path);
  throw InputError(path.string(),
                   std::string("is a ") + mesh_format_name(f) + " file, not a structural model",
                   "give an Abaqus/CalculiX .inp or Nastran bulk data file");
}

}  // namespace flexwave
