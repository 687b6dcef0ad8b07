// The files of the dry modal analysis (stage 1) from plain data: out/<case>/modes/
// frequencies.csv, modal_matrices.csv, mode_shapes.csv, modal_stresses.csv, modes.vtu, and the
// "modes" part of summary.json. Formats and writes only; the numbers come from the modes stage.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/SurfaceMesh.hpp"

namespace flexwave {

// The modes' table rows: frequencies.csv and modal_matrices.csv.
struct ModeTableRecord {
  Eigen::VectorXd omega;                        // rad/s, per mode
  int rigid_modes = 0;                          // the first rigid_modes modes are rigid
  std::vector<std::string> types;               // per mode: rigid kind or flexible mode type
  std::vector<std::string> normalisation;       // per mode
  Eigen::MatrixXd modal_mass, modal_stiffness;  // n_modes x n_modes
};

// One shell element's stresses in one mode: (s11, s22, s12) in the element axes and the global
// tensor, at the top and the bottom fibre, Pa.
struct FibreStressRecord {
  Eigen::Vector3d top, bottom;
  Eigen::Matrix3d top_global, bottom_global;
};

// The element stresses of one mode (mode numbered from 1), one entry per element.
struct ModalStressRecord {
  int mode = 0;
  std::vector<FibreStressRecord> elements;
};

// The equilibrium check's part of the "modes" summary (a case with a wetted surface).
struct ModesEquilibriumRecord {
  double displaced_mass = 0.0, displaced_volume = 0.0;  // kg, m^3
  Eigen::Vector3d centre_of_buoyancy = Eigen::Vector3d::Zero();
  double mass_error = 0.0;
  Eigen::Vector2d horizontal_offset = Eigen::Vector2d::Zero();
  double gm_transverse = 0.0, gm_longitudinal = 0.0;
  bool passed = false;
};

// The eigensolver's report (flexible cases).
struct ModalSolverRecord {
  bool converged = false;
  int iterations = 0;
  double max_residual = 0.0, max_orthogonality_error = 0.0, rigid_to_flexible_ratio = 0.0;
  double shift = 0.0, seconds = 0.0;
};

// The "modes" part of summary.json.
struct ModesSummaryRecord {
  Eigen::VectorXd frequencies_hz;
  std::vector<std::string> mode_types;
  double mass = 0.0;  // kg
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_cog = Eigen::Matrix3d::Zero();  // kg m^2
  std::optional<ModesEquilibriumRecord> equilibrium;
  int dofs = 0, elements = 0;
  std::optional<ModalSolverRecord> solver;
  double seconds = 0.0;
};

// Writes dir/frequencies.csv and dir/modal_matrices.csv.
void write_mode_tables(const std::filesystem::path& dir, const ModeTableRecord& r);

// Writes dir/mode_shapes.csv and dir/modes.vtu: the modes' displacements and rotations at the
// mesh's nodes (shapes: 6 dofs per node, the mesh's nodes first, one column per mode); with
// stresses also dir/modal_stresses.csv and the top-fibre stresses as cell fields of the VTU.
void write_mode_shapes(const std::filesystem::path& dir, const SurfaceMesh& mesh,
                       const Eigen::MatrixXd& shapes,
                       const std::vector<ModalStressRecord>* stresses);

// The "modes" part of summary.json.
nlohmann::json modes_summary_json(const ModesSummaryRecord& r);

}  // namespace flexwave
