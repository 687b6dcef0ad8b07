// Pressure mapping from the fluid panels to the structural mesh (Huang 2004, section 3.4;
// docs/FORMULATION.md 4): an object that builds its operator once per mesh pair and applies it to
// any number of panel pressure fields (every real and imaginary part of every radiation and
// diffraction field of every frequency is one more right-hand side). One class per method, all on
// the shared SEA smoothing system of SmoothedPressureMapping:
//   pure : Phi_SEA only (section 3.3)                                       PureSmoothingMapping
//   GF-S : Phi_SEA + one Lagrange multiplier per mode, structural virtual work = fluid generalized
//          force exactly (3.9, 3.16-3.18), by the Schur complement of the KKT system  GfsMapping
//   GF-F : the same constraint integrated over the fluid panels (3.10, 3.13, 3.19)     GffMapping
//   LF-S : Phi_SEA + lambda sum_e sum_i gamma_i (W^e_si - F^e_fi)^2 over the energy patches
//          (3.11-3.15, 3.21-3.23; the patches and gamma: EnergyPatchKind, GammaScale), K stays
//          sparse and SPD                                                           LfsMapping
// The smoothed field is evaluated at the structural nodes and at the structural Gauss points; the
// consistent nodal forces and the structural generalized forces use the Gauss-point values, the
// same ones the constraint H uses (FORMULATION.md 4, [R] item 4), so for GF-S the energy equality
// holds for the loads actually applied. The maps are conservative in preCICE's sense: they move
// loads, and GF-S keeps every mode's work exactly, LF-S within its penalty.
//
// Sign conventions: element normals of both meshes point out of the structure into the fluid
// (SurfaceMesh's generators); n = -normal is the normal into the structure of FORMULATION.md 4. The
// nodal forces are the force of the fluid on the structure, f = int N p n dGamma; the generalized
// forces are F_i = int psi_i . n p dGamma on either mesh.
//
// To add a method: its enumerator and its names (case file, reports) in
// src/core/PressureMethod.{hpp,cpp}, from which the case schema's allowed values of
// `[smoothing] method` (io/CaseSchema.cpp: the reader, `print-defaults`, the effective settings)
// and the methods that `flexwave transfer` compares come; its class in
// transfer/<Name>Mapping.{hpp,cpp}, derived from SmoothedPressureMapping (which locates the points,
// builds the loads, solves and applies: the class adds its terms to K or to the right-hand side,
// factorises and gives dofs()) or, for a map that does not smooth, from PressureMapping itself
// (complete_result finishes its result); its case in make_pressure_mapping
// (transfer/PressureMapping.cpp); a test in tests/unit/test_pressure_transfer.cpp; the key tables
// of docs/CASE_FORMAT.md regenerated (`flexwave print-defaults --markdown`). Options of its own go
// into PressureMappingOptions (with validate()) and, if a case sets them, into io/CaseSchema.cpp,
// src/core/CaseSpec.hpp, io/CaseReader.cpp and src/pipeline/TransferSetup.cpp; summary fields into
// PressureMappingSummary (and text()). Nothing else in src/pipeline changes.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/PressureMethod.hpp"
#include "transfer/FluidPanels.hpp"
#include "transfer/SmoothingMesh.hpp"
#include "transfer/SmoothingSystem.hpp"
#include "transfer/StructuralSurface.hpp"

namespace flexwave {

// LF-S energy patches.
enum class EnergyPatchKind {
  // Groups of whole structural elements: each wetted structural element joins the smoothing
  // macroelement that holds its centroid (so a structural mesh coarser than the smoothing mesh
  // gives one patch per element); every fluid panel is split among the structural elements it
  // covers (sub-panel points, each to the nearest element), so both sides of a patch integrate
  // over the same surface and the patch targets add up to the fluid's generalized forces.
  structural_elements,
  // The smoothing macroelements themselves (Huang 2004, 3.4.1.4 read literally): panels by their
  // centroid, structural Gauss points by their location. Exact only where the panels, the
  // structural elements and the macroelements share their edges (the box).
  smoothing_elements,
};
// The LF-S scaling gamma_i = 1 / Fbar_i^2 (3.12) with Fbar_i the RMS over the patches of
enum class GammaScale {
  // the work a unit modal displacement magnitude |psi_i| does under a unit pressure (structural
  // side): modes that are nearly tangential to the wetted surface (roll and pitch of a sphere
  // about its centre, roll of a cylinder about its axis) keep the weight of the others.
  displacement,
  // the fluid-side work of a unit pressure, sum_c |psi_i . n| A_c: nearly tangential modes get up
  // to gamma_max times the weight of the others (their geometric discretisation error then
  // dominates the penalty).
  normal_work,
};

// The options of every method (each reads those that concern it).
struct PressureMappingOptions {
  SmoothingOptions smoothing{1.0, 0.0, PenaltyWeights::area_fraction};  // seed: beta = 0, 4-to-1
  // LF-S penalty (dimensionless), > 0. The case's default ([smoothing] lambda, io/CaseSchema.cpp):
  // before the case schema, this default was 1e4 while the case reader's was 1e3; every case ran
  // with 1e3, so 1e3 was kept (tests/unit/test_case_schema.cpp holds the two equal).
  double lambda = 1e3;
  // Cap of the LF-S mode scaling (3.12b), relative to the gamma of the mode with the largest
  // generalized force: gamma_i <= gamma_max / Fbar_max^2. > 0.
  double gamma_max = 1e4;
  EnergyPatchKind energy_patches = EnergyPatchKind::structural_elements;
  GammaScale gamma_scale = GammaScale::displacement;
  // Sub-panel points per panel edge for splitting panels among structural elements (1..64).
  int panel_subdivision = 6;
  // structural_elements: about this many structural elements per energy patch at least (sets how
  // much coarser than the smoothing mesh the patch grid is; a structural mesh finer than the
  // smoothing mesh by this factor keeps one patch per macroelement). >= 1. 16: on the seed's
  // 96-facet hemisphere, 9 (14 patches) or 4 (30) leave each patch's six work equalities
  // incompatible (the worst generalized force stays 3.6 % / 3.3 % off at any lambda), 16 (4
  // patches) 0.12 % (docs/VERIFICATION.md, "LF-S on curved bodies").
  int patch_elements = 16;
  // LF-S: per energy patch, combinations of the modes whose normal displacement over the patch
  // has an RMS below this fraction of the strongest combination's (after the gamma scaling) get
  // no equality (see LfsMapping.cpp). 0 keeps every one (the seed's LF-S). [0, 1). On the
  // barge, 3e-2 with 200-element patches keeps the structural field within 4-7 % RMS of the
  // smooth one (0 and the case's patches: 97 %) at a fluid-vs-structural path difference of
  // 0.78 % (0.20 %) at T = 5 and 8 s, but 3.3 % (0.99 %) over the full run (mode 10 in beam seas):
  // docs/VERIFICATION.md, "The LF-S pressure field on the barge".
  double patch_rank_tolerance = 0.0;
  // GF-S/GF-F: modes whose constraint row is below this fraction of the largest are dropped (no
  // wetted normal displacement), and the Schur complement is solved in the least-squares sense
  // with this relative rank threshold.
  double constraint_tolerance = 1e-10;
  // A point farther than this from every patch is an InputError; 0 = 2 % of the domain size (m).
  double projection_tolerance = 0;
  void validate() const;
};

struct PressureMappingSummary {
  PressureMethod method = PressureMethod::lf_s;
  SmoothingSummary smoothing;
  int panels = 0, structural_nodes = 0, gauss_points = 0, modes = 0;
  int constrained_modes = 0;  // GF: modes kept in the KKT system, and the rank used
  int constraint_rank = 0;
  std::vector<double> gamma;          // LF-S scaling per mode
  int energy_patches = 0;             // LF-S
  int energy_directions_dropped = 0;  // LF-S: of energy_patches x modes (patch_rank_tolerance)
  int factorisations = 0;             // of K (always 1 per transfer)
  double max_distance = 0;            // m, of any located point off its patch
  double seconds = 0;                 // set-up
  std::string text() const;
};

struct PressureMappingResult {
  Eigen::MatrixXcd node_pressure;       // n_nodes x n_fields (0 at nodes of no wetted element)
  Eigen::MatrixXcd nodal_forces;        // (3 n_nodes) x n_fields, row 3 m + k, N
  Eigen::MatrixXcd structure_forces;    // n_modes x n_fields, psi_i^T nodal_forces
  Eigen::MatrixXcd fluid_forces;        // n_modes x n_fields, sum_c z_ic A_c p_c
  Eigen::MatrixX3cd total_force;        // n_fields x 3, sum of the nodal forces (N)
  Eigen::MatrixX3cd fluid_total_force;  // n_fields x 3, -sum_c p_c A_c normal_c (N)
  // max_i |structure_forces - fluid_forces| / max_i |fluid_forces| per field.
  Eigen::VectorXd work_mismatch;
};

class PressureMapping {
 public:
  virtual ~PressureMapping() = default;
  PressureMapping(const PressureMapping&) = delete;
  PressureMapping& operator=(const PressureMapping&) = delete;

  // pressures: n_panels x n_fields (Pa, complex amplitudes). InputError for the wrong number of
  // rows or a value that is not finite.
  virtual PressureMappingResult apply(const Eigen::MatrixXcd& pressures) const = 0;
  virtual const PressureMappingSummary& summary() const = 0;
  PressureMethod method() const { return summary().method; }
  const char* name() const { return to_string(method()); }

 protected:
  PressureMapping() = default;
};

// The mapping of `method` for these meshes (the one place that maps a method to its class).
// InputError for bad options or inconsistent sides, for a point off the parametric domain and for
// a smoothing system that the data leave singular; NumericalError if a factorisation fails.
std::unique_ptr<PressureMapping> make_pressure_mapping(PressureMethod method, SmoothingMesh mesh,
                                                       FluidPanels fluid,
                                                       StructuralSurface structure,
                                                       const PressureMappingOptions& options = {});

// The part of a result that follows from the nodal forces, the generalized forces and the panel
// pressures (pressures: n_panels x n_fields): total_force, fluid_total_force and work_mismatch.
void complete_result(PressureMappingResult& r, const Eigen::MatrixXcd& pressures,
                     const FluidPanels& fluid);

}  // namespace flexwave
