// Wet natural frequencies of a floating flexible body in its generalized (modal) coordinates:
// the undamped free vibration of [-w^2 (m + A(w)) + k + C] q = 0 with the frequency-dependent
// added mass A(w), i.e. the nonlinear eigenproblem
//
//     (k + C) v = w^2 (m + A(w)) v,
//
// solved per tracked mode by fixed-point iteration on its eigenvalue branch: at the current w,
// solve the linear generalized symmetric eigenproblem with A frozen, take the eigenpair that
// resembles the dry mode e_j most (modal assurance criterion; the n unit vectors and the n wet
// modes are paired one to one greedily by largest MAC, so that two dry modes never take the same
// wet mode) and set w = sqrt(lambda).
// This is the "wet mode" of hydroelasticity (Bishop & Price 1979, Hydroelasticity of Ships, ch. 6:
// the dry modes coupled through the fluid's generalized added mass and hydrostatic restoring; the
// seed, Huang 2004 ch. 5, compares the barge's dry and wet frequencies this way). Radiation damping
// is left out (the undamped wet modes); the caller's response equation keeps it.
//
// The fixed point w = g(w) = sqrt(lambda(w)) converges when |g'(w)| < 1 at the root, for a single
// mode |w A'(w)| < 2 (m + A(w)): the slowly varying added mass of ships and barges gives a few
// iterations. Where it does not converge the result says so (converged = false); nothing throws
// for it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace flexwave {

struct WetFrequencyInput {
  Eigen::MatrixXd mass;       // n x n modal mass m (symmetric; its symmetric part is used)
  Eigen::MatrixXd stiffness;  // n x n, k + C (structural + hydrostatic), symmetric (see options)
  Eigen::VectorXd omega;      // table frequencies, rad/s, > 0, strictly increasing, >= 1 entry
  std::vector<Eigen::MatrixXd> added_mass;  // A(omega_k), n x n each (same count as omega)
  Eigen::VectorXd dry_omega;                // n, rad/s (0 for rigid modes), for the report
  // 0-based modes to track; empty = every mode with a positive stiffness, i.e.
  // stiffness(j, j) / mass(j, j) > options.min_relative_stiffness * max_i stiffness(i, i) /
  // mass(i, i) (so that a rigid surge, sway or yaw with round-off stiffness is not tracked).
  std::vector<int> modes;
  void validate() const;  // throws InputError: sizes, order of omega, non-finite entries, modes
};

struct WetFrequencyOptions {
  double tolerance = 1e-8;   // on |w_new - w_old| / w_new, > 0
  int max_iterations = 100;  // eigen solves per mode, >= 1
  // Largest accepted |K_ij - K_ji| relative to max |K|: the eigenproblem uses the symmetric part
  // of k + C. Riggs's unsymmetric hydrostatic stiffness needs a larger value (or the caller passes
  // (K + K^T) / 2 knowingly); infinity accepts anything.
  double symmetry_tolerance = 1e-6;
  double min_relative_stiffness = 1e-6;  // see WetFrequencyInput::modes
  void validate() const;                 // throws InputError
};

struct WetFrequency {
  int mode = 0;                         // 0-based, the tracked mode
  double dry_omega = 0, wet_omega = 0;  // rad/s
  bool converged = false;
  bool outside_table = false;  // wet_omega outside [omega.front(), omega.back()]: A clamped there
  int iterations = 0;          // eigen solves
  // Mass-weighted modal assurance criterion of the wet eigenvector v with the unit vector e_mode,
  // weighted with B = m + A(wet_omega): (v^T B e)^2 / ((v^T B v)(e^T B e)), in [0, 1]. Over all
  // wet modes at one frequency these sum to 1 (the wet modes are B-orthogonal): the fraction of
  // the dry mode in this wet mode. Plain v_j^2 / |v|^2 would depend on the units of the modal
  // coordinates (m, rad, unit-displacement flexible modes).
  double mac = 0;
  Eigen::VectorXd shape;  // modal coordinates of the wet mode, v^T B v = 1, v(mode) >= 0
  std::string message;    // why it did not converge (empty when converged)
};

// One entry per tracked mode, in the order of in.modes (or of the modes when empty). Throws
// InputError for bad input (validate) and an asymmetric stiffness (options.symmetry_tolerance).
std::vector<WetFrequency> wet_natural_frequencies(const WetFrequencyInput& in,
                                                  const WetFrequencyOptions& o = {});

// A(w) from the table: linear in omega between the table frequencies, the end value outside
// (clamped). One table entry: that matrix for every w. Throws InputError when the sizes do not
// match or w is not finite.
Eigen::MatrixXd interpolate_added_mass(const Eigen::VectorXd& omega,
                                       const std::vector<Eigen::MatrixXd>& a, double w);

}  // namespace flexwave
