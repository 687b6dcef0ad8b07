// `flexwave hydro CASE`: rigid-body hydrodynamics on the fluid mesh alone (issue 3, item 8).
// The fluid (wetted) mesh and its interior lid, the mass properties (rigid cases: [rigid_body],
// mass absent = rho V; flexible cases: the shell model's mass, six rigid modes only), the classical
// restoring matrix from the waterplane and the displaced volume, then for every period the panel
// solution (added mass, damping, exciting forces by pressure integration and by Haskind) and the
// rigid-body RAOs. Modes 1..6 = surge, sway, heave, roll, pitch, yaw about the origin.
//
// The periods run through the frequency scheduler (pipeline/FrequencyScheduler.hpp): a failed
// period is reported and the others are solved. compute_hydro computes (HydroOutcome, typed);
// write_hydro_outputs writes out_dir/hydro/: coefficients.csv, excitation.csv, rao.csv,
// restoring.csv, mass.csv and summary.json (io/HydroTablesWriter.hpp). Complex values are phasors
// of e^{-i omega t} (value(t) = Re{(re + i im) e^{-i omega t}}, per m of wave amplitude); phase_deg
// in rao.csv is the phase lead over the incident wave elevation at the origin: value(t) = abs
// cos(omega t + phase_deg) (the WAMIT definition, docs FORMATS.md).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/CaseSpec.hpp"
#include "core/DisplacedVolume.hpp"
#include "core/Log.hpp"
#include "hydrostatics/ClassicalRestoring.hpp"
#include "pipeline/FrequencyScheduler.hpp"
#include "pipeline/Pipeline.hpp"
#include "solver/fluid/PanelMesh.hpp"
#include "solver/fluid/PanelSolver.hpp"

namespace flexwave {

// The worst value of a check over the periods, with where it occurred.
struct HydroCheck {
  double value = 0.0;
  int i = 0, j = 0;  // 1-based modes (j: the second mode of a pair, or 0)
  double period = 0.0, heading_deg = 0.0;
  // Keeps v and its place when v is larger than the value so far.
  void update(double v, int mode_i, int mode_j, double t, double h) {
    if (v > value) *this = HydroCheck{v, mode_i, mode_j, t, h};
  }
};

// One period's coefficients and motions (six rigid modes about the origin); solved = false when
// the period failed (its message is in HydroOutcome::failures).
struct HydroPeriodResult {
  double period = 0.0, omega = 0.0;  // s, rad/s
  bool solved = false;
  Eigen::MatrixXd added_mass, damping;                                                 // 6 x 6
  Eigen::MatrixXcd excitation_pressure, excitation_haskind, excitation_froude_krylov;  // 6 x nh
  Eigen::MatrixXcd motion;  // 6 x nh (m/m, rad/m); empty without headings
  double reciprocal_condition_fluid = 1.0, reciprocal_condition_motion = 1.0;
  int refinement_sweeps = 0, double_factorisations = 0;
  double seconds_assembly = 0, seconds_factorisation = 0, seconds_solution = 0, seconds_motion = 0;
};

// What summary.json reports beyond the matrices: mass properties, checks, conditioning, timing.
struct HydroSummary {
  double mass = 0.0;  // kg
  std::string mass_source;
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();
  DisplacedVolume displaced;
  double mass_error = 0.0;                                      // (m - rho V) / (rho V)
  Eigen::Vector2d horizontal_offset = Eigen::Vector2d::Zero();  // G - B, m
  HydroCheck haskind, added_mass_asymmetry, damping_asymmetry;
  std::vector<HydroCheck> haskind_by_period;  // one per solved period
  double long_period = 0.0;                   // s, the longest solved period
  std::vector<double> long_period_heave_rao, long_period_heave_excitation;  // per heading
  double min_rcond_influence = 1.0, min_rcond_motion = 1.0;
  int max_refinement_sweeps = 0, double_fallbacks = 0;
  double seconds_mesh = 0, seconds_rankine = 0, seconds_assembly = 0, seconds_factorisation = 0,
         seconds_solution = 0, seconds_motion = 0, seconds_write = 0, seconds_total = 0;
};

struct HydroOutcome {
  int panels = 0, lid_panels = 0;
  Matrix6d mass = Matrix6d::Zero();            // about the origin
  Matrix6d restoring = Matrix6d::Zero();       // about the origin
  bool equilibrium_passed = false;             // weight = buoyancy within 0.1 %, G above B
  std::vector<HydroPeriodResult> frequencies;  // one per case period, in the case's order
  std::vector<FrequencyFailure> failures;      // the periods that failed (not solved)
  HydroSummary summary;                        // hydro/summary.json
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
  bool write_tables = true;  // out_dir/hydro/*.csv and summary.json
  // Called in every period's task after its solve; an exception from it fails that period.
  std::function<void(const HydroFrequency&)> on_frequency;
};

// Runs the stage (compute_hydro) and writes out_dir/hydro/ (write_hydro_outputs). A period that
// fails (NumericalError or any exception in its solve or in on_frequency) is logged, listed in
// failures and summary.json's failed_periods and left out of the tables; the others are solved.
// Throws InputError for a case without [fluid] or without periods, NumericalError when every
// period fails.
HydroOutcome run_hydro_stage(const CaseSpec& c, const std::filesystem::path& out_dir, Log& log,
                             const HydroStageOptions& opt = {});

// The stage's computation alone: meshes, mass, restoring, every period through the frequency
// scheduler, the checks. Writes nothing.
HydroOutcome compute_hydro(const CaseSpec& c, Log& log, const HydroStageOptions& opt = {});

// Writes out_dir/hydro/*.csv and summary.json of h (io/HydroTablesWriter) and logs the checks'
// warnings; adds the write time to h's timing.
void write_hydro_outputs(const CaseSpec& c, HydroOutcome& h, const std::filesystem::path& out_dir,
                         Log& log);

}  // namespace flexwave
