// The free-surface Green function at one frequency omega: what the panel solver, the far field
// and the writers ask of it once the frequency is known (GreenFunction::at_frequency makes it;
// GreenFunction.hpp has the whole interface and how to add an implementation).
//
// Conventions (FORMULATION.md section 0): time dependence e^{-i omega t}, z up, mean free surface
// z = 0, fluid z < 0, field point x = (x, y, z), source point xi = (xi, eta, zeta). The Green
// function is G = 1/r + sum_m s_m / r_m + G_w: the Rankine source, its images (GreenFunction::
// rankine_images, integrated over the panels in closed form by the solver) and the wave part G_w,
// which this class evaluates. Every Green function here is horizontally homogeneous: G_w depends
// on the horizontal positions only through the horizontal distance R = |x_h - xi_h|, so
//
//   grad_x G_w  = (radial (x - xi), radial (y - eta), dG_w/dz),
//   grad_xi G_w = (-radial (x - xi), -radial (y - eta), dG_w/dzeta),   radial = (1/R) dG_w/dR,
//
// and reciprocal, G_w(x, xi) = G_w(xi, x) (Green's theorem; Wehausen & Laitone 1960).
//
// The propagating waves: wavenumber k (1/m) from the dispersion relation of the free-surface
// condition dphi/dz = nu phi on z = 0, nu = omega^2 / g; vertical profile Z(z), Z(0) = 1 (deep
// water e^{k z}; in depth h cosh k(z + h) / cosh k h). Incident wave of unit amplitude, heading
// beta (J. N. Newman 1977, Marine Hydrodynamics, MIT Press, chapter 6; here with e^{-i omega t}):
//
//   phi_I = -i (g / omega) Z(z) e^{i k (x cos beta + y sin beta)}.
//
// Far field (FarField.hpp): the Kochin function H(beta) = int (V - phi d/dn) E dS with
// E = Z(z) e^{-i k (x cos beta + y sin beta)}; exciting force X(beta) = -rho g H(beta + pi);
// radiation damping B = (rho omega c_B / (4 pi)) Re int H_i conj(H_j) dbeta with
//
//   c_B = k g / (2 omega C_g),   C_g the group velocity
//
// (Newman 1977, chapter 6: B_jj = k / (8 pi rho g C_g) int |X_j|^2 dbeta); in deep water
// C_g = g / (2 omega) and c_B = k.
//
// Thread-safe: every method is const and may be called from many threads at once.
#pragma once

#include <complex>
#include <span>

#include <Eigen/Core>

namespace flexwave {

// The frequency and what follows from it (SI units).
struct FrequencyParameters {
  double omega = 0.0;    // rad/s
  double gravity = 0.0;  // m/s^2
  // nu in the free-surface condition dphi/dz = nu phi on z = 0 (1/m): omega^2 / g, +infinity for
  // phi = 0 (the infinite-frequency limit), 0 for dphi/dz = 0 (the zero-frequency limit).
  double free_surface_parameter = 0.0;
  double wavenumber = 0.0;             // k of the propagating waves (1/m)
  double kochin_damping_factor = 0.0;  // c_B above (1/m); 0 where nothing radiates
  bool has_wave_part = true;           // false: G_w = 0, no incident wave, no far field
};

// Wave part at one (field, source) pair: G_w (1/m) and its gradients with respect to the field
// point x and to the source point xi (1/m^2).
struct WavePartValue {
  std::complex<double> value;
  Eigen::Vector3cd gradient, source_gradient;
};

// Vertical profile of the propagating waves at depth z <= 0: ln Z(z) and d ln Z / dz (1/m).
struct VerticalProfile {
  double log_value = 0.0, log_derivative = 0.0;
};

class FrequencyGreenFunction {
 public:
  virtual ~FrequencyGreenFunction() = default;

  double omega() const { return p_.omega; }
  double gravity() const { return p_.gravity; }
  double free_surface_parameter() const { return p_.free_surface_parameter; }
  double wavenumber() const { return p_.wavenumber; }
  double kochin_damping_factor() const { return p_.kochin_damping_factor; }
  bool has_wave_part() const { return p_.has_wave_part; }

  // Wave part at field point x from source point xi (m, both z <= 0). Throws std::domain_error
  // where it is singular (deep water: x = xi' on z = 0).
  virtual WavePartValue wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const = 0;
  // The same at one field point of depth z from sources at horizontal distances r(b) (m) and
  // depths zeta(b), b < r.size(), in the cylindrical form above: value G_w, radial =
  // (1/R) dG_w/dR (1/m^3; 0 at R = 0), dz = dG_w/dz and dzeta = dG_w/dzeta. One call per batch
  // (the panel solver's one-point pairs of a row). value, radial, dz and dzeta must have the size
  // of r (InternalError otherwise: a broken contract of the caller).
  virtual void wave_part(double z, const Eigen::Ref<const Eigen::ArrayXd>& r,
                         const Eigen::Ref<const Eigen::ArrayXd>& zeta,
                         Eigen::Ref<Eigen::ArrayXcd> value, Eigen::Ref<Eigen::ArrayXcd> radial,
                         Eigen::Ref<Eigen::ArrayXcd> dz,
                         Eigen::Ref<Eigen::ArrayXcd> dzeta) const = 0;
  // Panel integrals by a quadrature rule (points xi_q in m, weights w_q in m^2, the panel's unit
  // normal n): source = sum_q w_q G_w(x, xi_q) (m), dipole = sum_q w_q n . grad_xi G_w(x, xi_q)
  // (dimensionless). One call per panel.
  virtual void wave_part_integrals(const Eigen::Vector3d& x,
                                   std::span<const Eigen::Vector3d> points,
                                   std::span<const double> weights, const Eigen::Vector3d& normal,
                                   std::complex<double>& source,
                                   std::complex<double>& dipole) const = 0;

  // Z(z) of the propagating waves (only called where has_wave_part()).
  virtual VerticalProfile vertical_profile(double z) const = 0;

  // Incident wave of unit amplitude from heading beta (rad) at the points (3 x n, m) with unit
  // normals (3 x n): phi_I (m^2/s per m of amplitude) and dphi_I/dn =
  // phi_I (i k (n_x cos beta + n_y sin beta) + n_z d ln Z/dz) (m/s per m); both zero without a
  // wave part. A gradient component: pass that axis as the normal. potential and
  // normal_derivative must have n rows (InternalError otherwise).
  void incident_wave(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                     const Eigen::Ref<const Eigen::Matrix3Xd>& normals, double heading,
                     Eigen::Ref<Eigen::VectorXcd> potential,
                     Eigen::Ref<Eigen::VectorXcd> normal_derivative) const;

 protected:
  explicit FrequencyGreenFunction(const FrequencyParameters& p) : p_(p) {}

 private:
  FrequencyParameters p_;
};

}  // namespace flexwave
