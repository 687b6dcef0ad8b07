#include "io/HydrostaticsWriter.hpp"

#include "io/JsonWriter.hpp"
#include "io/TableWriter.hpp"

namespace flexwave {
namespace {

// (i, j, value) rows of a matrix, indices from 1.
CsvTable matrix_table(const Eigen::MatrixXd& m) {
  CsvTable t({"i", "j", "value"});
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j)
      t.add_row({static_cast<long long>(i + 1), static_cast<long long>(j + 1), m(i, j)});
  return t;
}

// The "equilibrium" object of the summary.
nlohmann::json equilibrium_json(const HydrostaticEquilibriumRecord& e) {
  return {{"weight_N", e.weight},
          {"buoyancy_N", e.buoyancy},
          {"mass_error", e.mass_error},
          {"balanced", e.balanced},
          {"imbalance_accepted", e.imbalance_accepted},
          {"load_resultant", json_array(e.load_resultant)},
          {"force_resultant_over_weight", e.force_over_weight},
          {"moment_resultant_over_weight_length", e.moment_over_weight_length},
          {"inertia_relief_acceleration", json_array(e.relief_acceleration)},
          {"support_dofs", e.support_dofs},
          {"reactions_N", json_array(e.reactions)},
          {"reactions_over_weight", e.reactions_over_weight},
          {"stress_resultant_vs_load", e.stress_resultant_vs_load},
          {"stress_resultant_vs_weight_and_pressure", e.stress_resultant_vs_weight_and_pressure},
          {"definition",
           "static solve under weight and still-water pressure on a 3-2-1 support after inertia "
           "relief; reactions_over_weight = max |reaction| / (m g); stress_resultant_vs_load = max "
           "|sum A S - S_f| / max |S_f|, S_f from the carried load (weight, pressure, relief); "
           "stress_resultant_vs_weight_and_pressure: the same against int sigma dO of weight and "
           "pressure alone (differs by the relief of an imbalance)"}};
}

// The "checks" object of the summary.
nlohmann::json checks_json(const HydrostaticChecksRecord& k) {
  return {{"asymmetry", k.asymmetry},
          {"flexible_block_asymmetry", k.flexible_block_asymmetry},
          {"rigid_block_vs_classical", k.rigid_block_vs_classical},
          {"rigid_block_vs_classical_relieved", k.rigid_block_vs_classical_relieved},
          {"definition",
           "asymmetry = max |C - C^T| / max |C|; rigid_block_vs_classical = max |C_rigid - "
           "classical^T| / max |classical| (classical.csv is in WAMIT order, row = force); "
           "_relieved: against the classical matrix with m = rho V (the weight the structure "
           "carries after inertia relief; the two agree when weight balances buoyancy)"}};
}

}  // namespace

void write_hydrostatics_tables(const std::filesystem::path& dir,
                               const HydrostaticsTablesRecord& t) {
  CsvTable parts({"i", "j", "pressure", "geometric"});
  for (int i = 0; i < t.pressure_part.rows(); ++i)
    for (int j = 0; j < t.pressure_part.cols(); ++j)
      parts.add_row({static_cast<long long>(i + 1), static_cast<long long>(j + 1),
                     t.pressure_part(i, j), t.second_part(i, j)});
  CsvTable stresses({"element", "set", "n11", "n22", "n12"});
  for (std::size_t e = 0; e < t.membrane_forces.size(); ++e) {
    const Eigen::Vector3d& v = t.membrane_forces[e];
    stresses.add_row({static_cast<long long>(e + 1), t.element_sets[e], v(0), v(1), v(2)});
  }
  matrix_table(t.stiffness).write(dir / "stiffness.csv");
  parts.write(dir / "stiffness_parts.csv");
  matrix_table(t.classical).write(dir / "classical.csv");
  stresses.write(dir / "equilibrium_stresses.csv");
}

nlohmann::json hydrostatics_summary_json(const HydrostaticsSummaryRecord& r) {
  nlohmann::json s;
  s["case"] = r.case_name;
  s["command"] = "hydrostatics";
  s["formulation"] = r.formulation;
  s["second_part"] = r.second_part;
  s["wetted_sets"] = r.wetted_sets;
  s["face_offset"] = r.face_offset;
  s["wetted_triangles"] = r.wetted_triangles;
  s["wetted_area_m2"] = r.wetted_area;
  s["modes"] = r.modes;
  s["rigid_modes"] = r.rigid_modes;
  s["displaced_volume_m3"] = r.displaced_volume;
  s["centre_of_buoyancy_m"] = json_array(r.centre_of_buoyancy);
  s["waterplane_area_m2"] = r.waterplane_area;
  s["mass_kg"] = r.mass;
  s["cg_m"] = json_array(r.centre_of_gravity);
  s["equilibrium"] = equilibrium_json(r.equilibrium);
  s["checks"] = checks_json(r.checks);
  s["frequencies_dry_mass_hz"] = {
      {"with_hydrostatic_stiffness", json_array(r.frequencies_with_stiffness)},
      {"without_geometric_part", json_array(r.frequencies_without_geometric_part)},
      {"note",
       "eigenvalues of Psi^T M Psi with Psi^T K_structure Psi + C: the dry modal mass, no added "
       "mass (the wet frequencies need the generalized added mass of the flexible modes)"}};
  s["timing_s"] = {{"static_equilibrium", r.timing.static_equilibrium},
                   {"stiffness", r.timing.stiffness},
                   {"write", r.timing.write},
                   {"total", r.timing.total}};
  return s;
}

}  // namespace flexwave
