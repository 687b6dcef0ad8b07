// Stage 1 of the pipeline: dry modal analysis of the case's structure, with its mass properties
// and the equilibrium check against buoyancy; writes out_dir/modes/ and the "modes" part of
// out_dir/summary.json.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/CaseSpec.hpp"
#include "core/DisplacedVolume.hpp"
#include "core/Log.hpp"
#include "solver/structure/ModalAnalysis.hpp"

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

struct ModesOutcome {
  ShellModel model;  // empty for a rigid case
  ModalResult modes;
  MassProperties mass;
  DisplacedVolume displaced;  // of the fluid mesh, when the case has one
  EquilibriumCheck equilibrium;
  nlohmann::json summary;  // the "modes" part of summary.json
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

ModesOutcome run_modes_stage(const CaseSpec& c, const std::filesystem::path& out_dir, Log& log,
                             const ModesStageOptions& opt = {});

}  // namespace flexwave
