// The two transfers of the hydroelastic pipeline (Huang 2004 ch. 3; docs/ARCHITECTURE.md steps 2
// and 4), built once per case: the dry modes from the structure's wetted nodes to the fluid panels
// (pure smoothing, displacement settings of [smoothing]) and the pressure fields from the fluid
// panels back to the structure's wetted elements (the [smoothing] method, LF-S by default).
// Everything here depends on the meshes and the modes only; every pressure field of every
// frequency is one more right-hand side of the same factorised systems.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/CaseSpec.hpp"
#include "core/Log.hpp"
#include "core/SurfaceMesh.hpp"
#include "io/TransferWriter.hpp"
#include "pipeline/ModesStage.hpp"
#include "transfer/PressureMapping.hpp"

namespace flexwave {

struct TransferSetup {
  SurfaceMesh fluid;  // the wetted fluid mesh
  // Structural elements that carry the transferred pressure (wetted sets, below z = 0) and the
  // mesh nodes that feed the mode transfer (the nodes of those elements).
  std::vector<int> wetted_elements, source_nodes;
  // Modes at the fluid panels: (3 n_panels) x n_modes, row 3 c + k = component k at centroid c.
  Eigen::MatrixXd centroid_modes;
  // The same at the fluid mesh's nodes: (3 n_nodes) x n_modes (for the VTU of the modes).
  Eigen::MatrixXd node_modes;
  // psi_j . n at the centroids, n out of the body (PanelSolver's mode_normals): n_panels x n_modes.
  Eigen::MatrixXd mode_normals;
  // The rigid modes' transfer error: max |transferred - exact| psi . n over the panels, per rigid
  // mode (6 entries; empty for no rigid modes), rotations per unit displacement at the fluid
  // mesh's half-extent, relative to the largest exact value of all six so scaled; zero when the
  // modes were not transferred (a rigid case with [smoothing] rigid_modes = "exact").
  Eigen::VectorXd rigid_normal_error;
  // The arm at which rotations are compared with translations (per unit displacement there): the
  // fluid mesh's largest half-extent, m.
  double rotation_arm = 1.0;
  std::unique_ptr<PressureMapping> pressure;
  TransferSummary summary;  // the set-up's report (io/TransferWriter's transfer_summary_json)
};

// Builds both transfers for the case. Throws InputError when a mesh does not lie on the case's
// parametric patches, when no structural element is wetted, or for bad [smoothing] settings.
// The structural mesh is modes.model.mesh (rigid cases too: their surface mesh and rigid modes).
TransferSetup build_transfers(const CaseSpec& c, const ModesOutcome& modes, Log& log);
// The two halves: everything but `pressure`, then the pressure transfer of c's [smoothing] method
// on that set-up (one mode transfer can serve several methods).
TransferSetup build_mode_transfer(const CaseSpec& c, const ModesOutcome& modes, Log& log);
void add_pressure_transfer(const CaseSpec& c, const ModesOutcome& modes, TransferSetup& setup,
                           Log& log);

}  // namespace flexwave
