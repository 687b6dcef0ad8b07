// The hydroelastic response (issue 6; seed ch. 5): for every period, the fluid solution for every
// mode and heading, the transfer of every pressure field to the structure, and the equations of
// motion in generalized coordinates
//
//     [ -omega^2 (m + A) - i omega (B + B_s) + k + C ] q = F
//
// solved on two paths that share m, k, C and B_s:
//  - fluid path: A, B, F integrated on the fluid panels with the transferred modes;
//  - structural path: A, B, F integrated on the structural mesh from the transferred pressures
//    (the generalized forces of transfer/PressureMapping).
// m, k: the dry modal mass and stiffness; C: the hydrostatic stiffness of stage 5 (flexible) or
// the classical restoring matrix (rigid cases); B_s: modal structural damping ([response]
// structural_damping). Time dependence e^{-i omega t}, per unit wave amplitude; output phases are
// leads over the incident wave elevation at the origin (value(t) = abs cos(omega t + phase)).
//
// Recovery by modal superposition at the case's [[output.points]] (flexible cases): displacements
// and stresses (ModalRecovery.hpp: s11/s22/s12 at the top and bottom fibres and the mid-surface,
// s11 along the projection of global x). Wet natural frequencies from the fluid path's A(omega)
// (WetFrequencies.hpp), with C and, when given, with C's pressure part alone.
//
// Computes all of that first (ResponseOutcome, its summary a ResponseSummary), then writes
// out_dir/response/ through io/ResponseTablesWriter: normal_coordinates.csv, displacements.csv,
// stresses.csv, coefficients.csv, excitation.csv, wet_frequencies.csv and summary.json (dry and
// wet frequencies, the peaks, the path differences, the transfer checks, timings), and the total
// pressure on both meshes for ParaView: pressure_fluid_h<heading>.pvd (cell data p_re, p_im,
// p_abs on the fluid panels, Pa per m) and pressure_structure_h<heading>.pvd (the same as point
// data at the structural nodes), one .vtu per period (written as the period is solved), for the
// periods and headings of ResponseStageOptions.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <utility>
#include <vector>

#include "core/CaseSpec.hpp"
#include "core/Log.hpp"
#include "core/SurfaceMesh.hpp"
#include "io/ResponseTablesWriter.hpp"
#include "pipeline/ModesStage.hpp"

namespace flexwave {

// One path's result at one period.
struct PathResult {
  Eigen::MatrixXd added_mass, damping;  // n_modes x n_modes
  Eigen::MatrixXcd excitation;          // n_modes x n_headings, per m of wave amplitude
  // Fluid path only (empty on the structural path): the Haskind exciting forces and the
  // incident-wave (Froude-Krylov) part of `excitation`, for the WAMIT and NetCDF files.
  Eigen::MatrixXcd excitation_haskind, excitation_froude_krylov;
  Eigen::MatrixXcd response;  // n_modes x n_headings, q per m of wave amplitude
  // At the case's output points (flexible cases), per m of wave amplitude:
  Eigen::MatrixXcd displacement;  // (3 n_points) x n_headings, ux uy uz (m/m)
  Eigen::MatrixXcd stress;        // (9 n_points) x n_headings, Pa/m (ModalRecovery.hpp rows)
};

struct ResponseFrequency {
  bool solved = false;
  double period = 0, omega = 0;
  PathResult fluid, structure;
  // max over fields of |structural - fluid generalized force| / max |fluid| (the transfer's
  // energy error for this period's radiation and diffraction fields).
  double work_mismatch = 0;
  double fluid_rcond = 0;
};

struct ResponseInput {
  Eigen::MatrixXd mass, stiffness;     // m and k (dry, modal), n_modes x n_modes
  Eigen::MatrixXd restoring;           // C (row = generalized force), n_modes x n_modes
  Eigen::MatrixXd structural_damping;  // B_s, n_modes x n_modes (zero when none)
  // C without the geometric (or weight) part, for the wet frequencies without it; empty = none.
  Eigen::MatrixXd restoring_pressure_only;
};

// The pressure per unit wave amplitude at one period and heading on both meshes (Pa per m,
// phasors of e^{-i omega t}), columns kPressureTotal .. kPressureRadiation:
//   incident p_I = i omega rho phi_I, diffraction p_S = i omega rho phi_S (scattered part),
//   radiation p_R = i omega rho sum_j phi_j (-i omega q_j), total = p_I + p_S + p_R,
// with q the normal coordinates of the path: on the fluid panels the fluid path's q and the panel
// pressures; at the structural nodes the structural path's q and the transferred fields, as the
// pressure that each node's consistent load applies (PressureMappingResult::nodal_forces f_i,
// p_i = -f_i . a_i / |a_i|^2 with a_i = sum_e A_e n_e / nodes(e) over the wetted elements at the
// node; exact for a constant field; zero at nodes of no wetted element). Not the smoothed field
// evaluated at the nodes (node_pressure): that one disagrees with the Gauss-point field that
// the loads and generalized forces use (docs/RENDER.md).
enum PressureColumn {
  kPressureTotal = 0,
  kPressureIncident,
  kPressureDiffraction,
  kPressureRadiation
};
const char* pressure_column_name(int column);  // "total", "incident", "diffraction", "radiation"

struct PressureSnapshot {
  double period = 0, heading_deg = 0;
  Eigen::MatrixXcd fluid;      // n_panels x 4
  Eigen::MatrixXcd structure;  // n_structural_nodes x 4
};

struct ResponseOutcome {
  std::vector<ResponseFrequency> frequencies;  // one per period of the case, in its order
  int failed = 0;
  ResponseSummary summary;  // the response part of summary.json
  // For the images: the wetted fluid mesh (the panels of the snapshots' fluid rows), the modes at
  // its nodes ((3 n_nodes) x n_modes, row 3 i + k), the wetted structural elements.
  SurfaceMesh fluid_mesh;
  Eigen::MatrixXd fluid_node_modes;
  std::vector<int> wetted_elements;
  std::vector<PressureSnapshot> pressures;  // those of ResponseStageOptions::keep, solved ones
  std::vector<std::filesystem::path> field_files;  // the PVD files written
};

struct ResponseStageOptions {
  // (period s, heading deg) pairs whose pressures are kept in ResponseOutcome::pressures (each must
  // be one of the case's periods and headings; others are ignored).
  std::vector<std::pair<double, double>> keep;
  // VTU/PVD files of the total pressure: for the kept pairs only, or every period and heading.
  enum class Fields { none, kept, all } fields = Fields::kept;
  bool write_tables = true;  // the CSV tables and summary.json of out_dir/response
};

ResponseOutcome run_response_stage(const CaseSpec& c, const ModesOutcome& modes,
                                   const ResponseInput& input, const std::filesystem::path& out_dir,
                                   Log& log, const ResponseStageOptions& opt = {});

}  // namespace flexwave
