// `flexwave hydro CASE`: rigid-body hydrodynamics on the fluid mesh alone (issue 3, item 8).
// The fluid (wetted) mesh and its interior lid, the mass properties (rigid cases: [rigid_body],
// mass absent = rho V; flexible cases: the shell model's mass, six rigid modes only), the classical
// restoring matrix from the waterplane and the displaced volume, then for every period the panel
// solution (added mass, damping, exciting forces by pressure integration and by Haskind) and the
// rigid-body RAOs. Modes 1..6 = surge, sway, heave, roll, pitch, yaw about the origin.
//
// Writes out_dir/hydro/: coefficients.csv, excitation.csv, rao.csv, restoring.csv, mass.csv and
// summary.json. Complex values are phasors of e^{-i omega t} (value(t) = Re{(re + i im)
// e^{-i omega t}}, per m of wave amplitude); phase_deg in rao.csv is the phase lead over the
// incident wave elevation at the origin: value(t) = abs cos(omega t + phase_deg) (the WAMIT
// definition, docs FORMATS.md).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "core/CaseSpec.hpp"
#include "core/Log.hpp"
#include "hydrostatics/ClassicalRestoring.hpp"
#include "pipeline/Pipeline.hpp"
#include "solver/fluid/PanelMesh.hpp"
#include "solver/fluid/PanelSolver.hpp"

namespace flexwave {

struct HydroOutcome {
  int panels = 0, lid_panels = 0;
  Matrix6d mass = Matrix6d::Zero();       // about the origin
  Matrix6d restoring = Matrix6d::Zero();  // about the origin
  bool equilibrium_passed = false;        // weight = buoyancy within 0.1 %, G above B
  nlohmann::json summary;                 // hydro/summary.json
};

// One period's fluid solution and rigid-body motions, for callers that need the fields and not
// only the tables (`flexwave render`: pressure on the panels).
struct HydroFrequency {
  double period = 0.0, omega = 0.0;          // s, rad/s
  const PanelMesh* mesh = nullptr;           // the wetted panels; mesh->surface is the fluid mesh
  const FrequencyResult* fluid = nullptr;    // potentials per unit wave amplitude / mode velocity
  const Eigen::MatrixXcd* motion = nullptr;  // 6 x n_headings rigid-body motions per m of wave
                                             // amplitude (m/m, rad/m); empty without headings
};

struct HydroStageOptions {
  bool write_tables = true;                                 // out_dir/hydro/*.csv and summary.json
  std::function<void(const HydroFrequency&)> on_frequency;  // called after every period
};

// Runs the stage and writes out_dir/hydro/. Throws InputError for a case without [fluid] or
// without periods, NumericalError when a frequency fails.
HydroOutcome run_hydro_stage(const CaseSpec& c, const std::filesystem::path& out_dir, Log& log,
                             const HydroStageOptions& opt = {});

// The `flexwave hydro` command: the stage, case_used.toml, and a short printed summary. Returns
// the exit code (0 ok, 1 the weight/buoyancy check failed).
int run_hydro(const CaseSpec& c, const RunOptions& opt);

}  // namespace flexwave
