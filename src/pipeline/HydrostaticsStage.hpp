// `flexwave hydrostatics CASE` (issue 4): the hydrostatic stiffness of a flexible floating
// structure projected on its modes (six rigid modes about the origin, then the dry flexible
// modes). The dry modal analysis (stage 1), the wetted surface of the shell model, the
// weight/buoyancy check (an input error beyond 0.1 % unless [hydrostatics] accept_imbalance),
// the static equilibrium under weight and still-water pressure (3-2-1 support, inertia relief,
// reactions checked), K^p (6.14) and K^g (6.16) of the equilibrium stresses (or the formulation
// the case selects), C = Psi^T K Psi, the classical 6 x 6 matrix.
//
// Writes out_dir/hydrostatics/: stiffness.csv (i, j, value: C, row i = test mode, SI units,
// modes from 1, 1-6 rigid), stiffness_parts.csv (i, j, pressure, geometric), classical.csv (i, j,
// value: WAMIT order, row = force), equilibrium_stresses.csv (membrane forces per element) and
// summary.json (the symmetry measure, the rigid block against the classical matrix, the
// equilibrium check).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "core/CaseSpec.hpp"
#include "core/Log.hpp"
#include "hydrostatics/ClassicalRestoring.hpp"
#include "io/HydrostaticsWriter.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/Pipeline.hpp"

namespace flexwave {

struct HydrostaticsOutcome {
  Eigen::MatrixXd stiffness;                   // C, n_modes x n_modes, row = test mode
  Eigen::MatrixXd pressure_part, second_part;  // C = pressure_part + second_part (K^g, weight)
  Matrix6d classical = Matrix6d::Zero();
  double asymmetry = 0.0;                        // max |C - C^T| / max |C|
  double rigid_block_error = 0.0;                // max |C_rigid - classical^T| / max |classical|
  double reaction_ratio = 0.0;                   // support reactions / weight after inertia relief
  double mass_error = 0.0;                       // (m - rho V) / (rho V)
  std::vector<Eigen::Vector3d> membrane_forces;  // (n11, n22, n12) of the equilibrium, per element
  HydrostaticsSummaryRecord summary;             // hydrostatics/summary.json
};

// The stage's computation on the modes of stage 1 (timing.write and timing.total of the summary
// are left to the caller). Throws InputError for a rigid case and for weight that does not
// balance buoyancy (unless accepted).
HydrostaticsOutcome compute_hydrostatics(const CaseSpec& c, const ModesOutcome& modes, Log& log);
// The tables of out_dir/hydrostatics/ as an io record (the elements' sets from the modes' mesh).
HydrostaticsTablesRecord hydrostatics_tables_record(const ModesOutcome& modes,
                                                    const HydrostaticsOutcome& h);
// compute_hydrostatics, then the tables and summary.json of out_dir/hydrostatics/.
HydrostaticsOutcome run_hydrostatics_stage(const CaseSpec& c, const ModesOutcome& modes,
                                           const std::filesystem::path& out_dir, Log& log);

// Throws InputError for a rigid case (the command and the stage need a shell model).
void require_shell_model(const CaseSpec& c);

}  // namespace flexwave
