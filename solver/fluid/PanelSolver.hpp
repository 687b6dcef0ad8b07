// Linear potential flow around a floating body (docs/ARCHITECTURE.md step 3): constant-strength
// flat panels, the free-surface Green function G = 1/r + sum_m s_m / r_m + G_w of
// PanelOptions::green_function (GreenFunction.hpp; deep water by default), and the potential
// (Green's second identity) formulation, collocated at the panel centroids:
//
//     (D - 2 pi I) phi = S V,   D_ij = int_Sj dG(x_i, xi)/dn_xi dS,   S_ij = int_Sj G(x_i, xi) dS,
//
// n the unit normal out of the body (into the fluid), V = dphi/dn on the panels. Derivation: the
// exterior Green representation 4 pi phi(x) = int (phi dG/dn - G dphi/dn) dS taken to the body
// from the fluid side (the dipole integral's limit is its principal value + 2 pi phi).
// The Rankine parts (1/r and the Green function's images s_m / r_m) are integrated exactly once
// per mesh (frequency independent); the wave part G_w by Gauss quadrature per frequency. One LU
// per frequency serves every radiation mode and every heading.
//
// Time dependence e^{-i omega t}; p = i omega rho phi; incident wave of unit amplitude
// phi_I = -i (g/omega) Z(z) e^{ik(x cos beta + y sin beta)}, k and Z(z) of the Green function
// (deep water: k = K = omega^2/g, Z = e^{Kz}; FORMULATION.md section 0).
// Radiation potentials are per unit velocity of the mode (dphi_j/dn = psi_j . n); the generalized
// radiation force is omega^2 A q + i omega B q with f_ij = -rho int phi_j (psi_i . n) dS =
// A_ij + i B_ij / omega. Exciting force X_i = -i omega rho int (phi_I + phi_S)(psi_i . n) dS
// (pressure integration) and by the Haskind relation
// X_i = -i omega rho int (phi_I dphi_i/dn - phi_i dphi_I/dn) dS (Newman 1977).
#pragma once

#include <Eigen/Core>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "solver/fluid/DeepWaterGreenFunction.hpp"
#include "solver/fluid/PanelMesh.hpp"

namespace flexwave {

class ComplexLu;

struct PanelOptions {
  double water_density = 1025.0;  // kg/m^3
  double gravity = 9.80665;       // m/s^2
  // The water the body is in (GreenFunction.hpp): depth, free-surface condition, wave part.
  std::shared_ptr<const GreenFunction> green_function =
      std::make_shared<const DeepWaterGreenFunction>();
  // Wave-part quadrature of panel j seen from collocation point i: a subdivided Gauss rule
  // (near_subdivision^2 sub-panels with 2 x 2 points) within near_factor panel diameters,
  // the panel's 4- or 6-point rule within far_factor, the centroid beyond, but only for panels
  // short against the wave: k x diameter <= one_point_max_kd (k the Green function's wavenumber;
  // the one-point rule's error on an oscillating kernel grows like (k d)^2 / 24; on the free
  // surface, where G_w does not decay, it spoiled the hemisphere's damping by 2 % at K a = 6 with
  // 0.13 m panels, K d = 0.8).
  double near_factor = 1.5;
  int near_subdivision = 3;
  double far_factor = 4.0;
  double one_point_max_kd = 0.25;
  double rankine_far_factor =
      kDefaultFarFactor;  // exact Rankine integrals within this many diameters
  // Extended integral equation with an interior free-surface lid (irregular frequencies; Kleinman
  // 1982, Lee, Newman & Zhu 1996): unknowns phi_l on the lid panels, whose exact value is zero.
  // Lid rows: the body's Green representation at the lid point (which vanishes there, outside the
  // fluid) plus lid_self * phi_l; lid columns: lid_coupling * nu S (the lid's dipole layer,
  // dG/dzeta = nu G on zeta = 0, nu the Green function's free-surface parameter, omega^2/g; a
  // Green function with phi = 0 on z = 0 has none and takes no lid). Any lid_self of the right
  // sign makes the extended system
  // uniquely solvable; the discrete phi_l is not zero (the constant-panel representation is
  // inexact at lid points near the waterline) and feeds back into the body rows in proportion to
  // K / lid_self. Measured on the hemisphere (48 x 24 panels, K a = 0.05 .. 10): -4 pi does not
  // remove the irregular frequency at K a = 2.5; +4 pi (Lee, Newman & Zhu's value) does, and
  // every other one up to K a = 10 (Haskind and pressure forces within 1 %), but adds 1-2 % to
  // the small B33 at K a = 5-9 (1e-4 of rho V omega); +8 pi halves that but creates a resonance
  // of its own at K a = 5.1 (condition 2e-5); +16 pi removes K a = 2.5 only partly.
  double lid_self = 4.0 * 3.14159265358979323846;
  double lid_coupling = 1.0;
  // Planes of symmetry y = 0 and x = 0, used when the panels (and the lid) are mirror images
  // across them (within 1e-6 x body size, no panel its own image): the unknowns split into 2 or 4
  // independent classes (symmetric / antisymmetric about each plane), each with its own system
  // of N/2 or N/4 unknowns; any right-hand side is split into the classes and the solution put
  // back together, so results are those of the full mesh.
  bool use_symmetry = true;
  // Factorise the influence matrix in single precision and refine every solution to double
  // precision (ComplexLu, LuPrecision::mixed: about half the LU time, the double backward error;
  // it falls back to the double factorisation by itself where refinement does not converge).
  // false: zgetrf throughout.
  bool mixed_precision_lu = true;
  void validate() const;  // throws InputError
};

struct FrequencyResult {
  double omega = 0.0;  // rad/s
  double k = 0.0;      // wavenumber of the Green function's dispersion relation, 1/m
  // The Green function at this frequency (wavenumber, incident wave, far-field factors).
  std::shared_ptr<const FrequencyGreenFunction> green;
  // Radiation potentials per unit mode velocity: n_panels x n_modes (m^2/s per m/s).
  Eigen::MatrixXcd radiation_potential;
  // Diffraction (scattered) and incident potentials for unit wave amplitude: n_panels x n_headings.
  Eigen::MatrixXcd scattered_potential, incident_potential;
  // dphi_I/dn at the centroids (the scattered field's normal velocity is its negative), same size.
  Eigen::MatrixXcd incident_normal_derivative;
  // The lid unknowns (zero in theory, the discretisation's residue in practice) of the same
  // fields: n_lid x n_modes and n_lid x n_headings; the lid radiates as sources of strength
  // lid_coupling nu phi_lid (per unit area) in the body's equations, which a far-field (Kochin)
  // evaluation consistent with the discrete solution must include. Empty without a lid.
  Eigen::MatrixXcd lid_radiation_potential, lid_scattered_potential;
  Eigen::MatrixXd added_mass, damping;   // n_modes x n_modes (kg, N s/m and the like)
  Eigen::MatrixXcd excitation_pressure;  // n_modes x n_headings, per m of wave amplitude
  Eigen::MatrixXcd excitation_haskind;   // same, by the Haskind relation
  double reciprocal_condition = 0.0;     // of the influence matrix
  // Mixed-precision LU: the most refinement sweeps a class's solve took, and the number of classes
  // that fell back to the double factorisation (0 and 0 with mixed_precision_lu off).
  int refinement_sweeps = 0;
  int double_factorisations = 0;
  double seconds_assembly = 0.0, seconds_factorisation = 0.0, seconds_solution = 0.0;
  // The incident-wave (Froude-Krylov) part of excitation_pressure.
  Eigen::MatrixXcd excitation_froude_krylov;
};

class PanelSolver {
 public:
  // Precomputes the Rankine influence matrices of the mesh (N^2 memory, frequency independent).
  // lid: flat panels on z = 0 inside the waterline (normal +z), empty for none.
  PanelSolver(PanelMesh mesh, PanelOptions options, std::vector<PanelGeometry> lid = {});

  const PanelMesh& mesh() const { return mesh_; }
  int lid_panel_count() const { return n_lid_; }
  // The lid panels, in the order of FrequencyResult's lid potentials.
  std::vector<PanelGeometry> lid_panels() const {
    return {all_panels_.begin() + mesh_.panel_count(), all_panels_.end()};
  }
  const PanelOptions& options() const { return options_; }
  // Planes of symmetry in use: 0, 1 or 2, and which ("y = 0", "x = 0", "y = 0 and x = 0", "none").
  int symmetry_plane_count() const { return static_cast<int>(planes_.size()); }
  std::string symmetry_description() const;
  // n_panels x 6: psi . n of the rigid modes (surge .. yaw) about `origin` at the panel centroids.
  Eigen::MatrixXd rigid_mode_normals(const Eigen::Vector3d& origin) const;

  // mode_normals: n_panels x n_modes, psi_j . n at the centroids (m per unit mode amplitude).
  // headings in radians. Throws InputError for omega <= 0, a wrong mode_normals size, or a lid
  // with a Green function of no finite free-surface parameter.
  FrequencyResult solve(double omega, const Eigen::MatrixXd& mode_normals,
                        const std::vector<double>& headings) const;

 private:
  struct Quadrature {  // points (m) and weights (m^2) of one panel's rules
    std::vector<Eigen::Vector3d> near_points, far_points;
    std::vector<double> near_weights, far_weights;
  };
  PanelMesh mesh_;
  PanelOptions options_;
  // Symmetry: the group of mirror images is {identity} or generated by 1 or 2 planes (element e
  // a bit mask over planes_); every panel p (body then lid) is image elem_of_[p] of the
  // representative reps_[rep_of_[p]]; body representatives come first (n_body_reps_ of them).
  // The classes c (bit masks too) have characters chi_c(e) = (-1)^popcount(c & e).
  void find_symmetry();
  // Wave part of panel j's source (sw) and dipole (dw) integrals at field point x.
  void wave_part(const Eigen::Vector3d& x, int j, const FrequencyGreenFunction& green,
                 std::complex<double>& sw, std::complex<double>& dw) const;
  // The assembly of the one class when there is no symmetry: at = A^T (nt x nt), rhs = (S V)^T
  // (nrhs x nt) from vt = V^T (nrhs x n).
  void assemble_without_symmetry(const FrequencyGreenFunction& green, const Eigen::MatrixXcd& vt,
                                 Eigen::MatrixXcd& at, Eigen::MatrixXcd& rhs) const;
  // Its pieces: one row i, with the calling thread's work space and S V sum sv; the one-point
  // test; the entries of A and S from the wave part; the evaluation of the batched pairs.
  struct RowWork;
  void assemble_row(const FrequencyGreenFunction& green, int i, const Eigen::MatrixXcd& vt,
                    Eigen::MatrixXcd& at, Eigen::MatrixXcd& sv, RowWork& work) const;
  bool one_point(const RowWork& work, double dist, const PanelGeometry& p) const;
  void entries(const RowWork& work, int i, int j, std::complex<double> sw, std::complex<double> dw,
               std::complex<double>& a_ij, std::complex<double>& s_ij) const;
  void flush_pairs(const FrequencyGreenFunction& green, int i, const Eigen::MatrixXcd& vt,
                   Eigen::MatrixXcd& at, Eigen::MatrixXcd& sv, RowWork& work) const;
  // phi_I and dphi_I/dn of every heading (rad) at the body centroids into r.
  void incident_waves(const FrequencyGreenFunction& green, const std::vector<double>& headings,
                      FrequencyResult& r) const;
  // With symmetry: the class systems at[c] (transposed, reps x reps) and (S_c V_c)^T rhs[c]
  // (nrhs x reps) from the class right-hand sides vc[c] (nrhs x body reps).
  void assemble_with_symmetry(const FrequencyGreenFunction& green,
                              const std::vector<Eigen::MatrixXcd>& vc,
                              std::vector<Eigen::MatrixXcd>& at,
                              std::vector<Eigen::MatrixXcd>& rhs) const;
  // The right-hand sides v (n x nrhs) split into the symmetry classes (nrhs x body reps each).
  std::vector<Eigen::MatrixXcd> class_right_hand_sides(const Eigen::MatrixXcd& v) const;
  // The class systems (transposed, reps x reps) by either assembly above, and (S_c V_c)^T into
  // rhs[c] (nrhs x reps).
  std::vector<Eigen::MatrixXcd> assemble(const FrequencyGreenFunction& green,
                                         const std::vector<Eigen::MatrixXcd>& vc,
                                         std::vector<Eigen::MatrixXcd>& rhs) const;
  // Solves the factorised class systems lu for rhs and puts the potentials (nm radiation columns,
  // then the diffraction ones) and the LU statistics into r.
  void solve_classes(std::vector<ComplexLu>& lu, const std::vector<Eigen::MatrixXcd>& rhs, int nm,
                     FrequencyResult& r) const;
  // Added mass, damping and excitation forces from r's potentials into r.
  void panel_integrals(double omega, const Eigen::MatrixXd& mode_normals, FrequencyResult& r) const;
  std::vector<int> planes_;  // 0: y = 0, 1: x = 0
  int group_size_ = 1;
  std::vector<int> reps_, rep_of_, elem_of_, image_;  // image_[r * group_size_ + e]
  int n_body_reps_ = 0;
  // Rankine (1/r + sum_m s_m / r_m) parts of S and D for all panels (body first, then lid) at the
  // representatives' collocation points: reps x (n + l).
  Eigen::MatrixXd rankine_source_, rankine_dipole_;
  std::vector<PanelGeometry> all_panels_;  // body then lid
  int n_lid_ = 0;
  std::vector<Quadrature> quadrature_;
};

}  // namespace flexwave
