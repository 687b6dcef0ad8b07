#include "io/ModesWriter.hpp"

#include <cstdio>

#include "io/JsonWriter.hpp"
#include "io/TableWriter.hpp"
#include "io/VtuWriter.hpp"

namespace flexwave {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A 3 x 3 matrix as a JSON array of rows.
nlohmann::json json_matrix3(const Eigen::Matrix3d& m) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) a.push_back(json_array(m.row(i).transpose()));
  return a;
}

// "mode_07" for mode 7.
std::string mode_name(int mode) {
  char name[32];
  std::snprintf(name, sizeof name, "mode_%02d", mode);
  return name;
}

// modal_stresses.csv, and each mode's top-fibre stresses as a VTU cell field.
void write_modal_stresses(const std::filesystem::path& dir,
                          const std::vector<ModalStressRecord>& stresses,
                          std::vector<VtuField>& cell_fields) {
  CsvTable st(
      {"mode", "element", "fibre", "s11", "s22", "s12", "sxx", "syy", "szz", "sxy", "syz", "sxz"});
  for (const ModalStressRecord& m : stresses) {
    const int ne = static_cast<int>(m.elements.size());
    Eigen::MatrixXd top(ne, 3);
    for (int e = 0; e < ne; ++e) {
      const FibreStressRecord& es = m.elements[static_cast<std::size_t>(e)];
      for (int f = 0; f < 2; ++f) {
        const Eigen::Vector3d& l = f == 0 ? es.top : es.bottom;
        const Eigen::Matrix3d& g = f == 0 ? es.top_global : es.bottom_global;
        st.add_row({static_cast<long long>(m.mode), static_cast<long long>(e + 1),
                    std::string(f == 0 ? "top" : "bottom"), l(0), l(1), l(2), g(0, 0), g(1, 1),
                    g(2, 2), g(0, 1), g(1, 2), g(0, 2)});
      }
      top.row(e) = es.top.transpose();
    }
    cell_fields.push_back({mode_name(m.mode) + "_stress_top", top});
  }
  st.write(dir / "modal_stresses.csv");
}

}  // namespace

void write_mode_tables(const std::filesystem::path& dir, const ModeTableRecord& r) {
  const int n = static_cast<int>(r.omega.size());
  CsvTable freq({"mode", "kind", "type", "frequency_hz", "omega_rad_s", "period_s", "modal_mass",
                 "modal_stiffness", "normalisation"});
  for (int j = 0; j < n; ++j) {
    const double w = r.omega(j);
    const auto k = static_cast<std::size_t>(j);
    freq.add_row({static_cast<long long>(j + 1),
                  j < r.rigid_modes ? std::string("rigid") : std::string("flexible"), r.types[k],
                  w / (2 * kPi), w, w > 0 ? 2 * kPi / w : 0.0, r.modal_mass(j, j),
                  r.modal_stiffness(j, j), r.normalisation[k]});
  }
  freq.write(dir / "frequencies.csv");
  // Modal mass and stiffness matrices (rigid block not diagonal).
  CsvTable mm({"i", "j", "modal_mass", "modal_stiffness"});
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      mm.add_row({static_cast<long long>(i + 1), static_cast<long long>(j + 1), r.modal_mass(i, j),
                  r.modal_stiffness(i, j)});
  mm.write(dir / "modal_matrices.csv");
}

void write_mode_shapes(const std::filesystem::path& dir, const SurfaceMesh& mesh,
                       const Eigen::MatrixXd& shapes,
                       const std::vector<ModalStressRecord>* stresses) {
  const int n_mesh = mesh.node_count();
  CsvTable table({"mode", "node", "x", "y", "z", "ux", "uy", "uz", "rx", "ry", "rz"});
  std::vector<VtuField> fields;
  for (int j = 0; j < shapes.cols(); ++j) {
    Eigen::MatrixXd u(n_mesh, 3), r(n_mesh, 3);
    for (int i = 0; i < n_mesh; ++i) {
      const Eigen::Matrix<double, 6, 1> d = shapes.col(j).segment<6>(6 * i);
      u.row(i) = d.head<3>().transpose();
      r.row(i) = d.tail<3>().transpose();
      const Eigen::RowVector3d x = mesh.nodes.row(i);
      table.add_row({static_cast<long long>(j + 1), static_cast<long long>(i + 1), x(0), x(1), x(2),
                     d(0), d(1), d(2), d(3), d(4), d(5)});
    }
    fields.push_back({mode_name(j + 1) + "_displacement", u});
    fields.push_back({mode_name(j + 1) + "_rotation", r});
  }
  table.write(dir / "mode_shapes.csv");
  std::vector<VtuField> cell_fields;
  if (stresses) write_modal_stresses(dir, *stresses, cell_fields);
  write_vtu(dir / "modes.vtu", mesh, fields, cell_fields);
}

nlohmann::json modes_summary_json(const ModesSummaryRecord& r) {
  nlohmann::json s;
  s["frequencies_hz"] = json_array(r.frequencies_hz);
  nlohmann::json types = nlohmann::json::array();
  for (const auto& t : r.mode_types) types.push_back(t);
  s["mode_types"] = types;
  s["mass_kg"] = r.mass;
  s["cg_m"] = json_array(r.centre_of_gravity);
  s["inertia_cog_kg_m2"] = json_matrix3(r.inertia_cog);
  if (r.equilibrium) {
    const ModesEquilibriumRecord& e = *r.equilibrium;
    s["displaced_mass_kg"] = e.displaced_mass;
    s["displaced_volume_m3"] = e.displaced_volume;
    s["centre_of_buoyancy_m"] = json_array(e.centre_of_buoyancy);
    s["equilibrium"] = {{"mass_error", e.mass_error},
                        {"horizontal_offset_m", json_array(e.horizontal_offset)},
                        {"gm_transverse_m", e.gm_transverse},
                        {"gm_longitudinal_m", e.gm_longitudinal},
                        {"passed", e.passed}};
  }
  s["dofs"] = r.dofs;
  s["elements"] = r.elements;
  if (r.solver) {
    const ModalSolverRecord& v = *r.solver;
    s["solver"] = {{"converged", v.converged},
                   {"iterations", v.iterations},
                   {"max_residual", v.max_residual},
                   {"max_orthogonality_error", v.max_orthogonality_error},
                   {"rigid_to_flexible_ratio", v.rigid_to_flexible_ratio},
                   {"shift", v.shift},
                   {"seconds", v.seconds}};
  }
  s["seconds"] = r.seconds;
  return s;
}

}  // namespace flexwave
