// The files of the response stage (src/pipeline/ResponseStage.hpp) in out_dir/response/, from
// plain-data records: the CSV tables (normal_coordinates, coefficients, excitation, displacements,
// stresses, wet_frequencies) and summary.json (ResponseSummary: its keys are the members' names).
// SI units, phasors of e^{-i omega t} per m of wave amplitude; the tables give |value| and the
// phase as the lead over the incident wave elevation at the origin, phase_deg = -arg(value).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/TransferWriter.hpp"

namespace flexwave {

// One wet natural frequency (a row of wet_frequencies.csv and of the summary).
struct WetFrequencyRecord {
  int mode = 0;      // 1-based
  std::string type;  // the mode's name
  double dry_hz = 0, wet_hz = 0;
  std::optional<double> wet_hz_pressure_part_only;  // with C's pressure part alone; none = n/a
  bool converged = false, outside_table = false;
  double mac = 0;  // of the wet and the dry mode shape
};

// The largest fluid-vs-structural difference of one kind of quantity (ResponseStage.cpp's rule):
// the worst relative difference, where it is and how many series were compared or skipped.
struct PathDifferenceRecord {
  double worst_relative = 0;
  int index = 0;  // 1-based quantity (mode, or row of displacements / stresses)
  double period_s = 0, heading_deg = 0;
  int series = 0, series_below_floor = 0;
};

// A, B and F of both paths compared in the unit of a translation (rotations per unit
// displacement at rotation_arm_m), relative to the fluid path's largest diagonal entry or force.
struct UnitDisplacementDifference {
  double rotation_arm_m = 0, added_mass = 0, damping = 0, excitation = 0;
};

// summary.json "path_difference".
struct ResponsePathDifferences {
  PathDifferenceRecord normal_coordinates, excitation;  // keyed by "mode"
  PathDifferenceRecord displacements, stresses;         // keyed by "row"
  double added_mass_over_diagonal = 0, damping_over_diagonal = 0;
  double energy_mismatch_of_the_transfer = 0;
  UnitDisplacementDifference at_unit_displacement;
};

// One recovery point of [[output.points]]: the mesh node it was snapped to (1-based).
struct OutputPointRecord {
  std::string name;
  int node = 0;
  double distance_m = 0;
  long long elements_averaged = 0;
};

// The largest fluid-path normal coordinate of one mode over the periods and headings.
struct ResponsePeakRecord {
  int mode = 0;      // 1-based
  double abs = 0;    // in `unit`
  std::string unit;  // "m/m" or "deg/m"
  double period_s = 0, heading_deg = 0;
};

// summary.json "timing_s", s ("transfer_setup" is the transfer's "seconds").
struct ResponseTimings {
  double rankine_influence = 0, fluid = 0, pressure_transfer = 0, motions_and_recovery = 0;
  double pressure_fields = 0, wet_frequencies = 0, write = 0, total = 0;
};

// The response part of summary.json (also out_dir/response/summary.json).
struct ResponseSummary {
  int periods = 0;
  std::vector<double> headings_deg;
  std::vector<std::string> modes;  // the mode names: surge .. yaw, then the flexible modes' types
  int panels = 0, lid_panels = 0;
  std::string symmetry;
  TransferSummary transfer;  // "transfer" (io/TransferWriter.hpp)
  std::vector<WetFrequencyRecord> wet_frequencies;
  std::vector<OutputPointRecord> output_points;
  std::vector<ResponsePeakRecord> peaks;  // one per mode
  std::vector<FailedPeriodRecord> failed_periods;
  ResponsePathDifferences path_difference;
  ResponseTimings timing_s;
  std::vector<std::string> pressure_field_files;  // the PVD files
};

// One path's values at one period, per m of wave amplitude.
struct ResponsePathTables {
  Eigen::MatrixXd added_mass, damping;    // n_modes x n_modes
  Eigen::MatrixXcd excitation, response;  // n_modes x n_headings
  // At the output points: (3 n_points) x n_headings (ux uy uz, m/m) and
  // (n_stress_components n_points) x n_headings (Pa/m); empty without output points.
  Eigen::MatrixXcd displacement, stress;
};

struct ResponsePeriodTables {
  double period_s = 0;
  ResponsePathTables fluid, structure;
};

// What the CSV tables hold.
struct ResponseTablesRecord {
  std::vector<double> headings_deg;
  // Per mode: the factor on |q| and its unit in normal_coordinates.csv (rotations in deg/m).
  std::vector<double> mode_scales;
  std::vector<std::string> mode_units;
  // displacements.csv and stresses.csv are written when `output_points` is set.
  bool output_points = false;
  std::vector<std::string> point_names;
  std::vector<std::string> stress_components;  // the names of each point's stress rows
  std::vector<ResponsePeriodTables> periods;   // the solved periods, in the case's order
  std::vector<WetFrequencyRecord> wet_frequencies;
};

// Writes dir/normal_coordinates.csv, coefficients.csv, excitation.csv, wet_frequencies.csv and,
// with output points, displacements.csv and stresses.csv.
void write_response_tables(const std::filesystem::path& dir, const ResponseTablesRecord& t);
// The response part of summary.json.
nlohmann::json response_summary_json(const ResponseSummary& s);
// Writes dir/summary.json: response_summary_json(s).
void write_response_summary(const std::filesystem::path& dir, const ResponseSummary& s);

}  // namespace flexwave
