// The files of `flexwave hydrostatics` (and of the hydrostatics stage of `flexwave run`) from
// plain data: out/<case>/hydrostatics/ stiffness.csv, stiffness_parts.csv, classical.csv,
// equilibrium_stresses.csv and summary.json (also the "hydrostatics" part of the case's
// summary.json). Formats and writes only; the numbers come from the hydrostatics stage.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace flexwave {

// The static equilibrium under weight and still-water pressure (3-2-1 support, inertia relief).
struct HydrostaticEquilibriumRecord {
  double weight = 0.0, buoyancy = 0.0;  // N
  double mass_error = 0.0;              // (m - rho V) / (rho V)
  bool balanced = false;                // |mass_error| <= 0.1 %
  bool imbalance_accepted = false;      // not balanced, [hydrostatics] accept_imbalance
  Eigen::Matrix<double, 6, 1> load_resultant = Eigen::Matrix<double, 6, 1>::Zero();  // N, N m
  double force_over_weight = 0.0, moment_over_weight_length = 0.0;
  Eigen::Matrix<double, 6, 1> relief_acceleration = Eigen::Matrix<double, 6, 1>::Zero();
  std::array<int, 6> support_dofs{};
  Eigen::Matrix<double, 6, 1> reactions = Eigen::Matrix<double, 6, 1>::Zero();  // N
  double reactions_over_weight = 0.0;
  double stress_resultant_vs_load = 0.0, stress_resultant_vs_weight_and_pressure = 0.0;
};

// The checks of C.
struct HydrostaticChecksRecord {
  double asymmetry = 0.0, flexible_block_asymmetry = 0.0;
  double rigid_block_vs_classical = 0.0, rigid_block_vs_classical_relieved = 0.0;
};

// Seconds of the stage's parts.
struct HydrostaticsTimingRecord {
  double static_equilibrium = 0.0, stiffness = 0.0, write = 0.0, total = 0.0;
};

// hydrostatics/summary.json.
struct HydrostaticsSummaryRecord {
  std::string case_name, formulation, second_part;
  std::vector<std::string> wetted_sets;
  double face_offset = 0.0;
  long long wetted_triangles = 0;
  double wetted_area = 0.0;  // m^2
  int modes = 0, rigid_modes = 0;
  double displaced_volume = 0.0;  // m^3
  Eigen::Vector3d centre_of_buoyancy = Eigen::Vector3d::Zero();
  double waterplane_area = 0.0, mass = 0.0;  // m^2, kg
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();
  HydrostaticEquilibriumRecord equilibrium;
  HydrostaticChecksRecord checks;
  // Natural frequencies with the dry modal mass (Hz): with C, and with its pressure part only.
  Eigen::VectorXd frequencies_with_stiffness, frequencies_without_geometric_part;
  HydrostaticsTimingRecord timing;
};

// The tables: C and its parts (n_modes x n_modes, row = test mode), the classical 6 x 6 matrix
// (WAMIT order, row = force), the equilibrium membrane forces (n11, n22, n12) per element with the
// element's set.
struct HydrostaticsTablesRecord {
  Eigen::MatrixXd stiffness, pressure_part, second_part;
  Eigen::Matrix<double, 6, 6> classical = Eigen::Matrix<double, 6, 6>::Zero();
  std::vector<Eigen::Vector3d> membrane_forces;
  std::vector<std::string> element_sets;
};

// Writes dir/stiffness.csv, stiffness_parts.csv, classical.csv and equilibrium_stresses.csv.
void write_hydrostatics_tables(const std::filesystem::path& dir, const HydrostaticsTablesRecord& t);
// hydrostatics/summary.json as JSON.
nlohmann::json hydrostatics_summary_json(const HydrostaticsSummaryRecord& s);

}  // namespace flexwave
