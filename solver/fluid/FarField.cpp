#include "solver/fluid/FarField.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "core/Error.hpp"

// Derivation of the far-field formulas of FarField.hpp (time e^{-i omega t}), written for deep
// water (K = omega^2 / g, Z = e^{Kz}); in general k, Z(z) and c_B are the Green function's
// (FrequencyGreenFunction.hpp), and the same steps with its far field give the same forms.
//
// 1. Far field of the Green function. G = 1/r + 1/r1 + 2K PV int_0^inf e^{k(z+zeta)} J0(kR)/(k-K)
// dk
//    + 2 pi i K e^{K(z+zeta)} J0(KR) (FORMULATION.md section 0). As R -> inf the Rankine parts fall
//    like 1/R and the principal-value integral tends to -2 pi K e^{K(z+zeta)} Y0(KR), so
//    G ~ 2 pi K e^{K(z+zeta)} (i J0 - Y0) = 2 pi i K e^{K(z+zeta)} H0^(1)(KR): outgoing waves with
//    e^{-i omega t}. With x = R (cos b, sin b, z) and R -> inf, |x_h - xi_h| = R - (xi cos b + eta
//    sin b) + O(1/R) and H0^(1)(KR) ~ sqrt(2 / (pi K R)) e^{i(KR - pi/4)}, hence
//    G ~ 2 pi i K sqrt(2 / (pi K R)) e^{i(KR - pi/4)} e^{Kz} E(xi; b),
//    E(xi; b) = e^{K zeta} e^{-i K (xi cos b + eta sin b)}.
// 2. Far field of phi. Green's representation 4 pi phi(x) = int_S (phi dG/dn_xi - G dphi/dn) dS
//    (PanelSolver.hpp; n into the fluid) with the far form of G gives
//    phi ~ (1/(4 pi)) 2 pi i K sqrt(2/(pi K R)) e^{i(KR - pi/4)} e^{Kz} int_S (phi dE/dn - E V) dS
//        = -(i K / 2) sqrt(2/(pi K R)) e^{i(KR - pi/4)} e^{Kz} H(b),  H = int_S (V E - phi dE/dn)
//        dS.
//    The lid of the extended integral equation lies inside the body and does not enter: the
//    representation holds with the body surface alone once phi on it is known.
// 3. Energy flux. p = i omega rho phi and u_R = dphi/dR ~ i K phi, so the mean flux density
//    <p u_R> = (1/2) Re(i omega rho phi conj(i K phi)) = (1/2) rho omega K |phi|^2, with
//    |phi|^2 = (K / (2 pi R)) e^{2Kz} |H|^2. Over the cylinder (R db dz, z from -inf to 0,
//    int e^{2Kz} dz = 1/(2K)): P = (rho omega K / (8 pi)) int_0^{2 pi} |H|^2 db per unit velocity
//    squared. The body moving with velocity U e^{-i omega t} in mode j feels the damping force
//    -B_jj U and does the mean work (1/2) B_jj |U|^2 = P |U|^2, so
//    B_jj = (rho omega K / (4 pi)) int |H_j|^2 db. For two modes the flux of the combined field is
//    a Hermitian form in (U_i, U_j) whose off-diagonal part gives
//    B_ij = (rho omega K / (4 pi)) Re int H_i conj(H_j) db (B symmetric).
// 4. Haskind. X_j = -i omega rho int_S (phi_I V_j - phi_j dphi_I/dn) dS (PanelSolver.hpp) with
//    phi_I = -i (g/omega) E(x; b + pi) (e^{i K (x cos b + y sin b)} = e^{-i K (x cos(b + pi) +
//    ...)}) is X_j = -rho g int_S (E V_j - phi_j dE/dn) dS = -rho g H_j(b + pi).

namespace flexwave {
namespace {

constexpr double kPi = 3.14159265358979323846;
using cd = std::complex<double>;

void check_waves(const FrequencyGreenFunction& green) {
  if (!green.has_wave_part())
    throw InputError("far field",
                     "the Green function has no waves (a zero- or infinite-frequency "
                     "limit): no Kochin function, no radiation damping");
}

void check_fields(const PanelMesh& mesh, Eigen::Index potential_rows, Eigen::Index potential_cols,
                  Eigen::Index velocity_rows, Eigen::Index velocity_cols,
                  const FrequencyGreenFunction& green) {
  const Eigen::Index n = mesh.panel_count();
  if (potential_rows != n || velocity_rows != n)
    throw InputError("far field",
                     "potentials have " + std::to_string(potential_rows) +
                         " rows and normal velocities " + std::to_string(velocity_rows) + " for " +
                         std::to_string(n) + " panels",
                     "pass one row per body panel (no lid panels)");
  if (potential_cols != velocity_cols)
    throw InputError("far field",
                     std::to_string(potential_cols) + " potentials but " +
                         std::to_string(velocity_cols) + " normal velocities",
                     "pass one normal-velocity column per potential column");
  check_waves(green);
}

}  // namespace

std::vector<double> kochin_directions(int n_directions) {
  std::vector<double> b(static_cast<std::size_t>(std::max(n_directions, 0)));
  for (int m = 0; m < n_directions; ++m)
    b[static_cast<std::size_t>(m)] = 2.0 * kPi * m / n_directions;
  return b;
}

Eigen::MatrixXcd kochin_functions(const PanelMesh& mesh, const Eigen::MatrixXcd& potentials,
                                  const Eigen::MatrixXcd& normal_velocities,
                                  const FrequencyGreenFunction& green,
                                  const std::vector<double>& directions, KochinRule rule) {
  check_fields(mesh, potentials.rows(), potentials.cols(), normal_velocities.rows(),
               normal_velocities.cols(), green);
  const int n = mesh.panel_count();
  const int nd = static_cast<int>(directions.size());
  const double k = green.wavenumber();
  // H(b) = sum_p [ V_p e_p(b) - phi_p d_p(b) ], e_p = int_p E dS, d_p = int_p dE/dn dS, with
  // E = Z(z) e^{-i k (x cos b + y sin b)} and dE/dn = E ((ln Z)'(z) n_z - i k (n_x cos b +
  // n_y sin b)). Rows of W hold (e_p, -d_p) so H = W [V; phi].
  Eigen::MatrixXcd we(nd, n), wd(nd, n);
  for (int m = 0; m < nd; ++m) {
    const double cb = std::cos(directions[static_cast<std::size_t>(m)]),
                 sb = std::sin(directions[static_cast<std::size_t>(m)]);
    for (int p = 0; p < n; ++p) {
      const PanelGeometry& pg = mesh.panels[static_cast<std::size_t>(p)];
      const double horizontal = pg.normal.x() * cb + pg.normal.y() * sb;
      cd e = 0.0, d = 0.0;
      auto add = [&](const Eigen::Vector3d& x, double w) {
        const VerticalProfile z = green.vertical_profile(x.z());
        const cd ew = w * std::exp(cd(z.log_value, -k * (x.x() * cb + x.y() * sb)));
        e += ew;
        d += ew * cd(z.log_derivative * pg.normal.z(), -k * horizontal);
      };
      if (rule == KochinRule::centroid) {
        add(pg.centroid, pg.area);
      } else {
        for (int q = 0; q < pg.n_far; ++q)
          add(pg.far_points[static_cast<std::size_t>(q)],
              pg.far_weights[static_cast<std::size_t>(q)]);
      }
      we(m, p) = e;
      wd(m, p) = -d;
    }
  }
  return we * normal_velocities + wd * potentials;
}

Eigen::MatrixXcd kochin_lid_term(const LidSources& lid, const FrequencyGreenFunction& green,
                                 const std::vector<double>& directions) {
  if (lid.potentials.rows() != static_cast<Eigen::Index>(lid.panels.size()))
    throw InputError("far field", "lid potentials have " + std::to_string(lid.potentials.rows()) +
                                      " rows for " + std::to_string(lid.panels.size()) +
                                      " lid panels");
  check_waves(green);
  const double k = green.wavenumber();
  const cd i1(0.0, 1.0);
  Eigen::MatrixXcd e(static_cast<Eigen::Index>(directions.size()),
                     static_cast<Eigen::Index>(lid.panels.size()));
  for (std::size_t m = 0; m < directions.size(); ++m) {
    const double cb = std::cos(directions[m]), sb = std::sin(directions[m]);
    for (std::size_t l = 0; l < lid.panels.size(); ++l) {
      const PanelGeometry& p = lid.panels[l];
      e(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(l)) =
          p.area * std::exp(-i1 * k * (p.centroid.x() * cb + p.centroid.y() * sb));
    }
  }
  return -lid.coupling * green.free_surface_parameter() * (e * lid.potentials);
}

namespace {

Eigen::MatrixXd damping_from_kochin(const Eigen::MatrixXcd& h, const FrequencyGreenFunction& green,
                                    double rho, int n_directions) {
  // Trapezoidal rule on the periodic integrand: weight 2 pi / n_directions per direction.
  const Eigen::MatrixXcd gram = h.transpose() * h.conjugate();  // (i, j): sum_m H_i conj(H_j)
  return (rho * green.omega() * green.kochin_damping_factor() / (4.0 * kPi)) *
         (2.0 * kPi / n_directions) * gram.real();
}

void check_damping_arguments(double rho, int n_directions) {
  if (!(rho > 0.0)) throw InputError("far field damping", "rho must be > 0");
  if (n_directions < 8)
    throw InputError("far field damping", std::to_string(n_directions) + " directions are too few",
                     "use at least 8 (about K x body size + 16 resolves the Kochin functions)");
}

}  // namespace

Eigen::MatrixXd far_field_damping(const PanelMesh& mesh,
                                  const Eigen::MatrixXcd& radiation_potential,
                                  const Eigen::MatrixXd& mode_normals, const LidSources& lid,
                                  const FrequencyGreenFunction& green, double rho, int n_directions,
                                  KochinRule rule) {
  check_damping_arguments(rho, n_directions);
  const std::vector<double> dirs = kochin_directions(n_directions);
  Eigen::MatrixXcd h =
      kochin_functions(mesh, radiation_potential, mode_normals.cast<cd>(), green, dirs, rule);
  if (!lid.panels.empty()) h += kochin_lid_term(lid, green, dirs);
  return damping_from_kochin(h, green, rho, n_directions);
}

Eigen::MatrixXd far_field_damping(const PanelMesh& mesh,
                                  const Eigen::MatrixXcd& radiation_potential,
                                  const Eigen::MatrixXd& mode_normals,
                                  const FrequencyGreenFunction& green, double rho, int n_directions,
                                  KochinRule rule) {
  check_damping_arguments(rho, n_directions);
  const Eigen::MatrixXcd h = kochin_functions(mesh, radiation_potential, mode_normals.cast<cd>(),
                                              green, kochin_directions(n_directions), rule);
  return damping_from_kochin(h, green, rho, n_directions);
}

Eigen::MatrixXcd haskind_from_kochin(const PanelMesh& mesh,
                                     const Eigen::MatrixXcd& radiation_potential,
                                     const Eigen::MatrixXd& mode_normals,
                                     const FrequencyGreenFunction& green, double rho,
                                     const std::vector<double>& headings, KochinRule rule) {
  std::vector<double> opposite(headings);
  for (double& b : opposite) b += kPi;
  const Eigen::MatrixXcd h =
      kochin_functions(mesh, radiation_potential, mode_normals.cast<cd>(), green, opposite, rule);
  return -rho * green.gravity() * h.transpose();
}

}  // namespace flexwave
