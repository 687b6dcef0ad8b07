// Dry modal analysis of a free-free shell structure (docs/ARCHITECTURE.md step 1):
// K phi = omega^2 M phi with Spectra (regular-inverse Lanczos on the SPD pencil K - sigma M,
// sigma < 0, CHOLMOD factorisation), robust to a singular M (massless plates, drilling dofs).
// The six near-zero pairs are replaced by the canonical rigid modes about the origin; the flexible
// modes are M-orthogonal to them and scaled to unit displacement at the reference point.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "solver/structure/ShellModel.hpp"

namespace flexwave {

struct ModalOptions {
  int flexible_modes = 4;                    // number of flexible modes wanted, >= 0
  Eigen::Vector3d reference_point{0, 0, 0};  // m; flexible modes scaled to unit displacement here
  int reference_direction = 2;               // 0 = x, 1 = y, 2 = z
  double tolerance = 1e-10;                  // relative eigenvalue tolerance of the Lanczos solver
  int max_iterations = 2000;                 // restarts of the Lanczos solver
  int subspace = 0;    // Lanczos basis size ncv; 0 = max(4 n, n + 30), n = modes solved for
  double shift = 0.0;  // sigma in rad^2/s^2, < 0; 0 = chosen from the model (see ModalAnalysis.cpp)
  bool replace_rigid_modes = true;  // false: keep the six computed near-zero modes (plates, tests)
  int rigid_modes = 6;              // how many near-zero modes the structure has (0 if supported)
  std::vector<int> fixed_dofs;      // dofs held at zero (supports); empty for a free structure
  void validate() const;            // throws InputError
};

struct ModalSummary {
  bool converged = false;
  int converged_pairs = 0;
  int iterations = 0;
  double max_residual = 0.0;             // max ||K x - lambda M x|| / ||K x|| over flexible modes
  double max_orthogonality_error = 0.0;  // max |Psi^T M Psi - diag| off-diagonal, scaled
  double rigid_to_flexible_ratio = 0.0;  // max |lambda_rigid| / lambda_first_flexible
  double shift = 0.0;
  double seconds = 0.0;
  std::string message;
};

struct ModalResult {
  // n_modes = rigid_modes + flexible_modes; the first rigid_modes are rigid (omega = 0).
  Eigen::VectorXd omega;       // rad/s, n_modes
  Eigen::MatrixXd shapes;      // n_dof x n_modes, dof = 6 * fe_node + (ux,uy,uz,rx,ry,rz)
  Eigen::MatrixXd modal_mass;  // n_modes x n_modes, Psi^T M Psi (rigid block = rigid-body mass)
  Eigen::MatrixXd modal_stiffness;  // n_modes x n_modes, Psi^T K Psi
  std::vector<std::string> kind;    // "surge".."yaw" for rigid, "flexible" otherwise
  int rigid_modes = 6;
  int reference_node = -1;  // mesh node used for the normalisation
  // Per mode: "reference" (unit displacement at the reference point in the reference direction),
  // "reference_x"/"_y"/"_z" (unit largest component there, where the mode does not move in the
  // reference direction there), "max" (unit largest translation anywhere), "rigid", "mass".
  std::vector<std::string> normalisation;
  ModalSummary summary;
};

// Computes the modes of the assembled model.
ModalResult run_modal_analysis(const ShellModel& model, const ModalOptions& options);

// The six rigid modes about the origin (surge, sway, heave, roll, pitch, yaw) on the model's dofs:
// n_dof x 6. Rotations give nodal rotations.
Eigen::MatrixXd rigid_body_modes(const ShellModel& model);

}  // namespace flexwave
