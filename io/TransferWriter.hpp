// The transfers' reports from plain data: the mode transfer's summary (the "transfer" part of
// response/summary.json and of transfer/summary.json), and the files of `flexwave transfer`:
// out/<case>/transfer/ generalized_forces.csv, fluid_modes.vtu and summary.json. Formats and
// writes only; the numbers come from pipeline/TransferSetup and pipeline/TransferStage.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/SurfaceMesh.hpp"

namespace flexwave {

// The pressure transfer's set-up (fluid panels -> structure).
struct PressureTransferSummary {
  double smoothing_element_size = 0.0;  // m
  std::string method;                   // the case file's spelling
  double lambda = 0.0;
  double seconds = 0.0;  // its set-up
};

// The mode transfer's set-up (structure -> fluid panels), and the pressure transfer's when built.
struct TransferSummary {
  int structural_source_nodes = 0;
  long long wetted_structural_elements = 0;
  int fluid_panels = 0;
  double mode_smoothing_element_size = 0.0;  // m; 0 when no mode was transferred
  Eigen::VectorXd rigid_mode_normal_error;   // per rigid mode (see TransferSetup)
  bool rigid_modes_transferred = false;      // false: the exact rigid modes set on the panels
  double max_fluid_point_distance = 0.0;     // m
  double seconds_modes = 0.0;
  std::optional<PressureTransferSummary> pressure;
};

// One pressure-transfer method of `flexwave transfer`.
struct TransferMethodRecord {
  std::string name;     // the case file's spelling
  bool set_up = false;  // false: failure says why
  std::string setup, failure;
  double worst =
      0.0;  // max over periods and fields of max_i |F_struct - F_fluid| / max_i |F_fluid|
  // Per period: the generalized forces, mode (row) by field (column: the radiation field of each
  // mode, then the diffraction field of each heading), on the fluid panels and on the structure;
  // empty for a period that failed.
  std::vector<Eigen::MatrixXcd> fluid_forces, structure_forces;
};

// A period whose solve failed.
struct FailedPeriodRecord {
  double period = 0.0;  // s
  std::string message;
};

// Everything transfer/summary.json and generalized_forces.csv hold.
struct TransferComparisonRecord {
  std::string case_name;
  int panels = 0, modes = 0;
  std::vector<double> periods, headings_deg;  // s, degrees
  std::vector<FailedPeriodRecord> failed_periods;
  std::vector<TransferMethodRecord> methods;
  TransferSummary transfer;  // the mode transfer (without a pressure transfer)
  double seconds = 0.0;
};

// The mode transfer's summary as JSON.
nlohmann::json transfer_summary_json(const TransferSummary& s);
// The "seconds" object of transfer_summary_json(s).
nlohmann::json transfer_seconds_json(const TransferSummary& s);

// Writes path (fluid_modes.vtu): the transferred modes at the fluid mesh's nodes (node_modes:
// 3 rows per node, one column per mode) and psi . n per panel (mode_normals: panel by mode).
void write_fluid_modes_vtu(const std::filesystem::path& path, const SurfaceMesh& fluid,
                           const Eigen::MatrixXd& node_modes, const Eigen::MatrixXd& mode_normals);
// Writes path (generalized_forces.csv): method, field, period_s, heading_deg, mode, fluid_re,
// fluid_im, structure_re, structure_im, by period, method, field and mode.
void write_transfer_forces(const std::filesystem::path& path, const TransferComparisonRecord& r);
// transfer/summary.json as JSON.
nlohmann::json transfer_comparison_json(const TransferComparisonRecord& r);

}  // namespace flexwave
