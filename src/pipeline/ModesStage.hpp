// Stage 1 of the pipeline: dry modal analysis of the case's structure, with its mass properties
// and the equilibrium check against buoyancy; writes out_dir/modes/ (io/ModesWriter) and gives the
// "modes" part of out_dir/summary.json (modes_summary_record).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/CaseSpec.hpp"
#include "core/DisplacedVolume.hpp"
#include "core/Log.hpp"
#include "io/ModesWriter.hpp"
#include "solver/structure/ModalAnalysis.hpp"
#include "solver/structure/StressRecovery.hpp"

namespace flexwave {

struct EquilibriumCheck {
  bool available = false;                   // false when the case has no wetted surface to measure
  double mass = 0.0, displaced_mass = 0.0;  // kg
  double mass_error = 0.0;                  // (m - rho V) / (rho V)
  Eigen::Vector2d horizontal_offset = Eigen::Vector2d::Zero();  // (x_G - x_B, y_G - y_B), m
  double gm_transverse = 0.0, gm_longitudinal = 0.0;            // m
  bool passed = false;  // |mass_error| <= 0.1 %, offset <= 1e-3 L, GM > 0
  std::string text() const;
};

// What the "modes" part of summary.json adds to the outcome's own fields.
struct ModesSummary {
  std::vector<std::string> mode_types;  // per mode: the rigid kind, or the flexible mode's type
  double seconds = 0.0;                 // the stage with its files, s
};

struct ModesOutcome {
  ShellModel model;  // empty for a rigid case
  ModalResult modes;
  MassProperties mass;
  DisplacedVolume displaced;  // of the fluid mesh, when the case has one
  EquilibriumCheck equilibrium;
  bool rigid = false;  // a rigid case: the six rigid-body modes, no eigensolver
  // The flexible modes' element stresses (modes rigid_modes.., one entry per element), when the
  // mode shapes are written (modal_stresses.csv).
  std::vector<std::vector<ElementStress>> modal_stresses;
  ModesSummary summary;
};

struct ModesStageOptions {
  bool write_mode_shapes = true;  // mode_shapes.csv and modes.vtu
};

// Weight against buoyancy, G over B, positive GM (docs/CASES.md): |m - rho V| <= 0.1 % rho V,
// horizontal G - B offset <= 1e-3 length_scale.
EquilibriumCheck check_equilibrium(const MassProperties& m, const DisplacedVolume& v, double rho,
                                   double length_scale);
// The diagonal of the mesh's bounding box, m.
double mesh_length_scale(const SurfaceMesh& m);
// A rigid case's mass properties from [rigid_body] (mass absent = rho V).
MassProperties rigid_mass_properties(const CaseSpec& c, const DisplacedVolume& v);

// Stage 1's computation: the structural model, its modes and mass properties, the equilibrium
// check, the mode types (and the modal stresses when opt.write_mode_shapes); logs as it goes.
ModesOutcome compute_modes(const CaseSpec& c, Log& log, const ModesStageOptions& opt = {});
// Writes out_dir/modes/: frequencies.csv, modal_matrices.csv and, with opt.write_mode_shapes,
// mode_shapes.csv, modes.vtu and (flexible cases) modal_stresses.csv.
void write_modes_files(const ModesOutcome& m, const std::filesystem::path& out_dir,
                       const ModesStageOptions& opt = {});
// The "modes" part of summary.json (io/ModesWriter's modes_summary_json writes it).
ModesSummaryRecord modes_summary_record(const ModesOutcome& m);
// compute_modes, then write_modes_files; summary.seconds is the time of both.
ModesOutcome run_modes_stage(const CaseSpec& c, const std::filesystem::path& out_dir, Log& log,
                             const ModesStageOptions& opt = {});

}  // namespace flexwave
