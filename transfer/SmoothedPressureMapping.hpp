// The shared part of the four pressure mappings of transfer/PressureMapping.hpp: the panel
// pressures (data at the panel centroids, located on the parametric domain) are smoothed by one
// SEA system (transfer/SmoothingSystem.hpp), and the smoothed field p = N d is evaluated at the
// structural nodes and at the structural Gauss points, whose consistent nodal loads and
// generalized forces are fixed operators on the dofs d:
//   node_pressure = E_n d,  nodal_forces = L E_g d,  structure_forces = H_s d = Psi^T L E_g d,
//   fluid_forces = Z p, Z_ic = z_ic A_c (z_ic = phi_i . n at panel c, n into the structure).
// A method derives from this class: its constructor adds its terms (LF-S: a penalty on K and on
// the right-hand side) to the system that factorise() assembles, and dofs() turns checked real
// pressures into the dofs (pure: K^-1 (1/N) S^T p; GF: that minimum corrected onto the work
// constraint).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "core/Log.hpp"
#include "transfer/PressureMapping.hpp"

namespace flexwave {

// What a method's constructor may use before K is factorised: the smoothing mesh and where the
// panels and the structure's Gauss points lie on it.
struct MappingSetup {
  SmoothingMesh mesh;
  ParametricPoints panels, gauss;   // located panel centroids and structural Gauss points
  std::vector<GaussPoint> points;   // the structural Gauss points (gauss_points)
  Eigen::SparseMatrix<double> l;    // (3 n_nodes) x n_gauss: f = L p(gauss), n into the structure
  Eigen::SparseMatrix<double> e_g;  // n_gauss x n_dofs: p(gauss) = E_g d
  double tolerance = 0;             // m, of the location on the domain
};

class SmoothedPressureMapping : public PressureMapping {
 public:
  PressureMappingResult apply(const Eigen::MatrixXcd& pressures) const final;
  const PressureMappingSummary& summary() const final { return summary_; }

  // The smoothed field's full dofs for real data (n_panels x m).
  Eigen::MatrixXd smooth(const Eigen::MatrixXd& pressures) const;
  const SmoothingSystem& system() const;
  // Structural generalized forces per unit dof: W = constraint_matrix() d (n_modes x n_dofs).
  const Eigen::MatrixXd& constraint_matrix() const { return h_struct_; }

 protected:
  // Validates the options and the sides, locates the panels, the wetted structural nodes and the
  // Gauss points on mesh's domain and builds E_n, L E_g, H_s and Z.
  SmoothedPressureMapping(PressureMethod method, SmoothingMesh mesh, FluidPanels fluid,
                          StructuralSurface structure, const PressureMappingOptions& options);

  // Valid until factorise().
  const MappingSetup& setup() const;
  // Assembles K (+ extra, symmetric positive semidefinite on the full dofs) on the set-up's mesh
  // and factorises it, once; the set-up is released.
  void factorise(const Eigen::SparseMatrix<double>& extra = {});
  // Ends the set-up: the smoothing summary and the set-up time (after factorise()).
  void finish_setup();

  // (1/N) S^T p on the full dofs (p: n_panels x m, real).
  Eigen::MatrixXd data_rhs(const Eigen::MatrixXd& pressures) const;

  const FluidPanels& fluid() const { return fluid_; }
  const StructuralSurface& structure() const { return structure_; }
  const PressureMappingOptions& options() const { return options_; }
  // Z, n_modes x n_panels: z_ic A_c.
  const Eigen::MatrixXd& fluid_weights() const { return fluid_weights_; }
  int mode_count() const { return static_cast<int>(fluid_.normal_modes.cols()); }
  PressureMappingSummary& mutable_summary() { return summary_; }

 private:
  // The dofs (n_dofs x m) for checked real pressures (n_panels x m).
  virtual Eigen::MatrixXd dofs(const Eigen::MatrixXd& pressures) const = 0;
  void locate_and_assemble(SmoothingMesh mesh);

  Stopwatch clock_;
  FluidPanels fluid_;
  StructuralSurface structure_;
  PressureMappingOptions options_;
  std::unique_ptr<MappingSetup> setup_;
  std::unique_ptr<SmoothingSystem> system_;
  Eigen::SparseMatrix<double> node_eval_;  // n_nodes x n_dofs
  Eigen::SparseMatrix<double> load_;       // (3 n_nodes) x n_dofs: consistent loads per dof
  Eigen::MatrixXd h_struct_;               // n_modes x n_dofs
  Eigen::MatrixXd fluid_weights_;          // n_modes x n_panels: z_ic A_c
  PressureMappingSummary summary_;
};

}  // namespace flexwave
