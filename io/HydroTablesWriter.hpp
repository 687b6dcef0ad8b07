// The files of `flexwave hydro` (out/<case>/hydro/): coefficients.csv, excitation.csv, rao.csv,
// restoring.csv, mass.csv and summary.json, from plain-data records (six rigid modes about the
// origin, SI units). The writer only formats: the pipeline's HydroStage computes every number.
// Complex values are phasors of e^{-i omega t} per m of wave amplitude; rao.csv gives abs (m/m,
// deg/m) and phase_deg = -arg (the lead over the incident wave elevation at the origin).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace flexwave {

// One solved period: 6 x 6 A and B, 6 x n_headings exciting forces and motions.
struct HydroPeriodRecord {
  double period = 0.0, omega = 0.0;                          // s, rad/s
  Eigen::MatrixXd added_mass, damping;                       // kg.., N s/m..
  Eigen::MatrixXcd excitation_pressure, excitation_haskind;  // N/m, N m/m
  Eigen::MatrixXcd motion;                                   // m/m, rad/m; empty without headings
};

// The CSV tables: the solved periods in the case's order, the mass and restoring matrices.
struct HydroTablesRecord {
  std::vector<double> headings_deg;
  std::vector<HydroPeriodRecord> periods;
  Eigen::MatrixXd mass, restoring;  // 6 x 6 about the origin
};

// Writes dir/coefficients.csv, excitation.csv, rao.csv, restoring.csv and mass.csv.
void write_hydro_tables(const HydroTablesRecord& r, const std::filesystem::path& dir);

// The worst value of a check, with where it occurred (modes 1-based; j = 0 for a single mode).
struct HydroCheckRecord {
  double worst_relative = 0.0;
  int i = 0, j = 0;
  double period = 0.0, heading_deg = 0.0;  // s, deg
};

struct HydroFailedPeriodRecord {
  double period = 0.0;  // s
  std::string message;
};

// Seconds of the parts of the stage.
struct HydroTimingRecord {
  double mesh_and_lid = 0, rankine_influence = 0, assembly = 0, factorisation = 0, solution = 0,
         motions = 0, write = 0, total = 0;
};

// summary.json of `flexwave hydro`.
struct HydroSummaryRecord {
  std::string case_name, description;
  int panels = 0, lid_panels = 0, periods = 0;
  bool lid = false;
  std::vector<double> periods_s, headings_deg;
  std::vector<std::string> modes;
  Eigen::Vector3d reference_point = Eigen::Vector3d::Zero();
  double water_density = 0, gravity = 0, mass = 0;  // kg/m^3, m/s^2, kg
  std::string mass_source;
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();
  double displaced_volume = 0, waterplane_area = 0;  // m^3, m^2
  Eigen::Vector3d centre_of_buoyancy = Eigen::Vector3d::Zero();
  double mass_error = 0;                                        // (m - rho V) / (rho V)
  Eigen::Vector2d horizontal_offset = Eigen::Vector2d::Zero();  // G - B, m
  bool equilibrium_passed = false;
  Eigen::VectorXd restoring_diagonal;
  HydroCheckRecord haskind, added_mass_asymmetry, damping_asymmetry;
  std::vector<HydroCheckRecord> haskind_by_period;                          // one per solved period
  double long_period = 0;                                                   // s
  std::vector<double> long_period_heave_rao, long_period_heave_excitation;  // per heading
  double min_rcond_influence = 1, min_rcond_motion = 1;
  bool mixed_precision_lu = false;
  int max_refinement_sweeps = 0, double_fallbacks = 0;
  HydroTimingRecord timing;
  std::vector<HydroFailedPeriodRecord> failed_periods;  // "failed_periods" only when not empty
};

// Writes the summary as JSON to path (atomically).
void write_hydro_summary(const HydroSummaryRecord& s, const std::filesystem::path& path);

}  // namespace flexwave
