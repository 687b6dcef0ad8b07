// Far field of the panel solutions (docs/ARCHITECTURE.md step 3, issue 3 "damping from the far-field
// energy flux as a check"): the Kochin function of a radiation or diffraction potential from its
// panel values, the radiation damping from the energy flux of the radiated waves, and the Haskind
// exciting force read off the Kochin function.
//
// Conventions as in PanelSolver.hpp: time e^{-i omega t}, z up, n the unit normal out of the body
// (into the fluid); the wavenumber k, the vertical profile Z(z), the free-surface parameter nu and
// the damping factor c_B are the Green function's (FrequencyGreenFunction.hpp, at the frequency
// of the solution; FrequencyResult::green). Written out below for deep water, where k = nu = c_B =
// K = omega^2 / g and Z = e^{K z}. For a potential phi with dphi/dn = V on the wetted surface S,
// the Kochin function in direction beta is
//
//     H(beta) = int_S (V - phi d/dn) Z(z) e^{-i k (x cos beta + y sin beta)} dS
//             = int_S (V - phi d/dn) e^{K z} e^{-i K (x cos beta + y sin beta)} dS   (deep water).
//
// Derivation (written out in FarField.cpp, tagged [D] in the FORMULATION.md sense: derived here and
// checked numerically by tests/verification/test_far_field_damping.cpp): the far field of the wave
// Green function of PanelSolver (FORMULATION.md section 0) is
// G ~ 2 pi i K e^{K (z + zeta)} H0^(1)(K R), so that Green's representation
// 4 pi phi = int_S (phi dG/dn - G V) dS gives at large horizontal distance R in direction beta
//
//     phi ~ -(i K / 2) sqrt(2 / (pi K R)) e^{i (K R - pi / 4)} e^{K z} H(beta),
//
// and the mean energy flux of these waves through a vertical cylinder at large R, equated to the
// work done by the damping force, gives per unit mode velocity
//
//     B_ij = (rho omega K / (4 pi)) Re int_0^{2 pi} H_i(beta) conj(H_j(beta)) dbeta,
//
// in general with c_B = k g / (2 omega C_g) in place of K (FrequencyGreenFunction.hpp).
//
// The same results, in the e^{+i omega t} convention, are in J. N. Newman (1977), Marine
// Hydrodynamics, MIT Press, chapter 6 (far field of the radiated waves, energy flux, Haskind
// relations), and J. N. Newman (1976), "The interaction of stationary vessels with regular waves",
// Proc. 11th Symp. Naval Hydrodynamics, London (damping and drift force from the Kochin function).
// Haskind relation: X_j(beta) = -rho g H_j(beta + pi) for the unit-amplitude incident wave
// phi_I = -i (g / omega) e^{K z} e^{i K (x cos beta + y sin beta)}; with it B_jj equals the
// deep-water form B_jj = (omega K / (4 pi rho g^2)) int |X_j|^2 dbeta (Newman 1977, chapter 6).
// Checks (tests/verification/test_far_field_damping.cpp): the exact Kochin function of a point
// source, -4 pi e^{K zeta0} e^{-i K (xi0 cos beta + eta0 sin beta)}, to second order in the panel
// size; B far = B near within 1 % on the hemisphere and a box with no symmetry.
//
// With PanelSolver's interior lid the body potential is also that of the sources
// lid_coupling nu phi_lid on the lid panels (phi_lid is zero in theory, not on the panels); their
// radiation adds -lid_coupling nu int_lid phi_lid e^{-i k (x cos beta + y sin beta)} dS to H
// (LidSources below; FrequencyResult carries phi_lid). Without it, H is the body surface's alone
// (0.4 % of B at K a = 3 on the 1152-panel hemisphere, a few % at K a = 10).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "solver/fluid/FrequencyGreenFunction.hpp"
#include "solver/fluid/PanelMesh.hpp"

namespace flexwave {

// How the panel integral of E = Z(z) e^{-i k (x cos b + y sin b)} and of dE/dn is taken with phi
// and V constant on each panel: at the centroid (the one-point rule of PanelSolver's force
// integrals) or by the panel's 4- or 6-point far-field Gauss rule (PanelGeometry::far_points).
enum class KochinRule { centroid, gauss };

// Kochin functions: n_directions x n_fields, the direction beta_m = directions[m] (rad) down the
// rows, one field per column. potentials: n_panels x n_fields (m^2/s per unit of the field's
// amplitude); normal_velocities: n_panels x n_fields, dphi/dn of each field on the panels (m/s per
// unit). H has units m^3/s per unit. Throws InputError for wrong sizes or a Green function with no
// wave part.
Eigen::MatrixXcd kochin_functions(const PanelMesh& mesh, const Eigen::MatrixXcd& potentials,
                                  const Eigen::MatrixXcd& normal_velocities,
                                  const FrequencyGreenFunction& green,
                                  const std::vector<double>& directions,
                                  KochinRule rule = KochinRule::centroid);

// The interior lid's sources (PanelSolver::lid_panels(), FrequencyResult's lid potentials of the
// same fields as the body potentials, PanelOptions::lid_coupling).
struct LidSources {
  std::vector<PanelGeometry> panels;
  Eigen::MatrixXcd potentials;  // n_lid x n_fields
  double coupling = 1.0;
};

// The lid's part of the Kochin functions, n_directions x n_fields, to add to kochin_functions:
// -coupling nu sum_l phi_l A_l e^{-i k (x_l cos beta + y_l sin beta)} (centroids, z = 0, Z = 1).
Eigen::MatrixXcd kochin_lid_term(const LidSources& lid, const FrequencyGreenFunction& green,
                                 const std::vector<double>& directions);

// n_directions equally spaced directions 2 pi m / n on [0, 2 pi) (the trapezoidal rule on the
// periodic Kochin functions converges exponentially).
std::vector<double> kochin_directions(int n_directions);

// Radiation damping from the far-field energy flux, n_modes x n_modes (N s/m and the like, the
// units of PanelSolver's damping): B_ij = (rho omega c_B / (4 pi)) Re int H_i conj(H_j) dbeta by
// the trapezoidal rule on n_directions (>= 8) directions. radiation_potential: n_panels x n_modes
// per unit mode velocity (FrequencyResult::radiation_potential); mode_normals: n_panels x n_modes,
// psi_j . n (the radiation problems' dphi_j/dn). omega and c_B from green, rho kg/m^3. Throws
// InputError for wrong sizes, rho <= 0, n_directions < 8 or a Green function with no wave part.
Eigen::MatrixXd far_field_damping(const PanelMesh& mesh,
                                  const Eigen::MatrixXcd& radiation_potential,
                                  const Eigen::MatrixXd& mode_normals,
                                  const FrequencyGreenFunction& green, double rho, int n_directions,
                                  KochinRule rule = KochinRule::centroid);
// The same with the lid's sources included (lid.potentials: the lid radiation potentials).
Eigen::MatrixXd far_field_damping(const PanelMesh& mesh,
                                  const Eigen::MatrixXcd& radiation_potential,
                                  const Eigen::MatrixXd& mode_normals, const LidSources& lid,
                                  const FrequencyGreenFunction& green, double rho, int n_directions,
                                  KochinRule rule = KochinRule::centroid);

// Exciting force by the Haskind relation from the radiation Kochin functions,
// X_j(beta) = -rho g H_j(beta + pi): n_modes x n_headings, per m of wave amplitude (N, N m), g
// from green. With the centroid rule it is the same sum as FrequencyResult::excitation_haskind.
Eigen::MatrixXcd haskind_from_kochin(const PanelMesh& mesh,
                                     const Eigen::MatrixXcd& radiation_potential,
                                     const Eigen::MatrixXd& mode_normals,
                                     const FrequencyGreenFunction& green, double rho,
                                     const std::vector<double>& headings,
                                     KochinRule rule = KochinRule::centroid);

}  // namespace flexwave
