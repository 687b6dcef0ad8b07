// The hydroelastic response (issue 6; seed ch. 5): for every period, the fluid solution for every
// mode and heading, the transfer of every pressure field to the structure, and the equations of
// motion in generalized coordinates
//
//     [ -omega^2 (m + A) - i omega (B + B_s) + k + C ] q = F
//
// solved on two paths that share m, k, C and B_s:
//  - fluid path: A, B, F integrated on the fluid panels with the transferred modes;
//  - structural path: A, B, F integrated on the structural mesh from the transferred pressures
//    (the generalized forces of transfer/PressureTransfer).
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
// Writes out_dir/response/: normal_coordinates.csv, displacements.csv, stresses.csv,
// coefficients.csv, excitation.csv, wet_frequencies.csv and summary.json (dry and wet
// frequencies, the peaks, the path differences, the transfer checks, timings).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/CaseSpec.hpp"
#include "core/Log.hpp"
#include "pipeline/ModesStage.hpp"

namespace flexwave {

// One path's result at one period.
struct PathResult {
  Eigen::MatrixXd added_mass, damping;  // n_modes x n_modes
  Eigen::MatrixXcd excitation;          // n_modes x n_headings, per m of wave amplitude
  Eigen::MatrixXcd response;            // n_modes x n_headings, q per m of wave amplitude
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

struct ResponseOutcome {
  std::vector<ResponseFrequency> frequencies;  // one per period of the case, in its order
  int failed = 0;
  nlohmann::json summary;
};

ResponseOutcome run_response_stage(const CaseSpec& c, const ModesOutcome& modes,
                                   const ResponseInput& input, const std::filesystem::path& out_dir,
                                   Log& log);

}  // namespace flexwave
