// Damping from the far-field energy flux (solver/fluid/FarField.hpp: Kochin functions,
// B_ij = rho omega K / (4 pi) Re int H_i conj(H_j) dbeta) against the pressure-integrated
// (near-field) damping of PanelSolver, within 1 %:
// - the floating hemisphere of radius 1 (48 x 24 = 1152 panels graded towards the waterline, nodes
//   on the volume-preserving sphere, as in test_hemisphere_hulme.cpp), with the 8-ring interior lid
//   and without it, heave and surge at K a = 0.2 .. 3;
// - a sheared box (no plane of symmetry), all six modes, the coupled pairs surge-pitch (1-5) and
//   sway-roll (2-4) included.
// Also: the Kochin function of a point source against its exact value; the Haskind exciting force
// read off the Kochin function, X_j(b) = -rho g H_j(b + pi), equals PanelSolver's Haskind sum to
// round-off (it checks the sign conventions of H); the incident wave's Kochin function vanishes.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "core/generators/BoxGenerator.hpp"
#include "core/generators/HemisphereGenerator.hpp"
#include "solver/fluid/DeepWaterGreenFunction.hpp"
#include "solver/fluid/DeepWaterKernel.hpp"
#include "solver/fluid/FarField.hpp"
#include "solver/fluid/InteriorLid.hpp"
#include "solver/fluid/PanelSolver.hpp"
#include "support/TestSupport.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1000.0, kG = 9.81;
constexpr int kDirections = 72;

// dphi_I/dn = K phi_I (n_z + i (n_x cos beta + n_y sin beta)) at the centroids: the deep-water
// incident wave's normal derivative from its panel values, written independently of PanelSolver.
Eigen::MatrixXcd deep_water_incident_normal_derivative(const flexwave::PanelMesh& mesh,
                                                       const Eigen::MatrixXcd& incident_potential,
                                                       double k,
                                                       const std::vector<double>& headings) {
  const std::complex<double> i1(0.0, 1.0);
  Eigen::MatrixXcd d(mesh.panel_count(), incident_potential.cols());
  for (Eigen::Index h = 0; h < d.cols(); ++h)
    for (int p = 0; p < mesh.panel_count(); ++p) {
      const Eigen::Vector3d& nv = mesh.panels[static_cast<std::size_t>(p)].normal;
      const double cb = std::cos(headings[static_cast<std::size_t>(h)]),
                   sb = std::sin(headings[static_cast<std::size_t>(h)]);
      d(p, h) = incident_potential(p, h) * k * (nv.z() + i1 * (nv.x() * cb + nv.y() * sb));
    }
  return d;
}

flexwave::PanelOptions options() {
  flexwave::PanelOptions o;
  o.water_density = kRho;
  o.gravity = kG;
  return o;
}

// A 2 x 1.6 x 1 m box (panels of 0.08 m: 1670) sheared by x += 0.3 z + 0.15 y, y -= 0.2 z: a
// parallelepiped with no plane of symmetry (the affine map keeps the panels flat and the waterline
// on z = 0). No lid: its first irregular frequency (the interior Dirichlet eigenvalue of the
// unsheared box, K = k coth(k T) with k = pi sqrt(1/L^2 + 1/B^2)) is at K = 2.53 1/m, above the
// frequencies used here.
flexwave::PanelSolver sheared_box_solver() {
  flexwave::SurfaceMesh s =
      flexwave::generate_box_surface(flexwave::BoxGeometry{2.0, 1.6, 1.0}, 0.08);
  for (int i = 0; i < s.node_count(); ++i) {
    const double y = s.nodes(i, 1), z = s.nodes(i, 2);
    s.nodes(i, 0) += 0.3 * z + 0.15 * y;
    s.nodes(i, 1) -= 0.2 * z;
  }
  return flexwave::PanelSolver(flexwave::make_panel_mesh(s, "sheared box"), options());
}

// Hemisphere of radius 1, 2 n x n panels (rows graded towards the waterline, waterline_grading
// 0.5), nodes on the sphere that keeps the displaced volume.
flexwave::PanelMesh hemisphere_mesh(int n) {
  flexwave::HemisphereGeometry h;
  h.radius = 1.0;
  h.waterline_grading = 0.5;
  h.volume_preserving = true;
  const flexwave::SurfaceMesh s = flexwave::generate_hemisphere_surface(h, 2 * n, n);
  return flexwave::make_panel_mesh(s, "hemisphere");
}

flexwave::PanelSolver hemisphere_solver(bool lid) {
  flexwave::PanelMesh mesh = hemisphere_mesh(24);
  std::vector<flexwave::PanelGeometry> l =
      lid ? flexwave::make_interior_lid(mesh, 8) : std::vector<flexwave::PanelGeometry>{};
  return flexwave::PanelSolver(std::move(mesh), options(), std::move(l));
}

// Far-field vs near-field heave and surge damping of the hemisphere at K a = 0.2 .. 3; returns the
// worst relative difference over K a <= max_asserted_ka (the others are printed only).
double hemisphere_far_vs_near(bool lid, double max_asserted_ka) {
  const flexwave::PanelSolver solver = hemisphere_solver(lid);
  const Eigen::MatrixXd normals = solver.rigid_mode_normals(Eigen::Vector3d::Zero());
  const double mass = kRho * 2.0 / 3.0 * kPi;
  double worst = 0;
  std::printf(
      "  lid %s; B / (rho 2/3 pi a^3 omega)\n"
      "  Ka    B11 near  B11 far   diff %%   B33 near  B33 far   diff %%\n",
      lid ? "on" : "off");
  for (double ka : {0.2, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 6.0, 10.0}) {
    const double omega = std::sqrt(ka * kG);
    const auto r = solver.solve(omega, normals, {});
    const flexwave::LidSources lid_sources{solver.lid_panels(), r.lid_radiation_potential,
                                           solver.options().lid_coupling};
    const Eigen::MatrixXd bf = flexwave::far_field_damping(
        solver.mesh(), r.radiation_potential, normals, lid_sources, *r.green, kRho, kDirections);
    const Eigen::MatrixXd bf_body = flexwave::far_field_damping(
        solver.mesh(), r.radiation_potential, normals, *r.green, kRho, kDirections);
    const double s = 1.0 / (mass * omega);
    const double e1 = flexwave::test::relative_error(bf(0, 0), r.damping(0, 0));
    const double e3 = flexwave::test::relative_error(bf(2, 2), r.damping(2, 2));
    const bool asserted = ka <= max_asserted_ka;
    std::printf("  %4.2f  %.5f  %.5f  %6.3f   %.5f  %.5f  %6.3f%s\n", ka, s * r.damping(0, 0),
                s * bf(0, 0), 100 * e1, s * r.damping(2, 2), s * bf(2, 2), 100 * e3,
                asserted ? "" : "  (not asserted)");
    if (lid)
      std::printf("        (body surface alone: B11 %.3f %%, B33 %.3f %%)\n",
                  100 * flexwave::test::relative_error(bf_body(0, 0), r.damping(0, 0)),
                  100 * flexwave::test::relative_error(bf_body(2, 2), r.damping(2, 2)));
    if (asserted) worst = std::max({worst, e1, e3});
  }
  return worst;
}

}  // namespace

TEST(FarFieldDamping, HemisphereHeaveAndSurgeWithLid) {
  // With the lid, PanelSolver's body potential also carries the sources lid_coupling K phi_lid on
  // the lid panels (phi_lid is zero in theory, not on the panels), which radiate too: the Kochin
  // function includes them (the body surface alone is printed: its difference grows with K a).
  // Asserted up to K a = 6 (0.76 %); at K a = 10 heave differs by 1.5 % (2e-5 of rho V omega).
  const double worst = hemisphere_far_vs_near(true, 6.0);
  std::printf("  worst far/near difference %.3f %%\n", 100 * worst);
  EXPECT_LT(worst, 0.01);
}

TEST(FarFieldDamping, HemisphereHeaveAndSurgeWithoutLid) {
  // Asserted up to K a = 2: at 2.5 (the first irregular frequency, heave) the near-field B33 is
  // spoiled and far and near differ by 4.5 %, 1.0 % at 3.0; with the lid 0.23 and 0.43 %.
  const double worst = hemisphere_far_vs_near(false, 2.0);
  std::printf("  worst far/near difference (K a <= 2) %.3f %%\n", 100 * worst);
  EXPECT_LT(worst, 0.01);
}

TEST(FarFieldDamping, ShearedBoxAllModesAndCoupledPairs) {
  // All 36 entries, the difference of B_ij measured relative to sqrt(B_ii B_jj) (the scale of the
  // coupling; B_ij itself may be small); the coupled pairs also relative to themselves.
  const flexwave::PanelSolver solver = sheared_box_solver();
  const Eigen::MatrixXd normals = solver.rigid_mode_normals(Eigen::Vector3d(0.25, -0.15, -0.2));
  double worst = 0, worst_15 = 0, worst_24 = 0;
  std::printf(
      "  %d panels; B in N s/m, N s, N m s\n"
      "  K      B11 near/far        B55 near/far        B15 near/far        B24 near/far"
      "        diff %%: B15, B24, worst ij\n",
      solver.mesh().panel_count());
  const std::vector<double> headings{0.0, 0.9, 2.5};
  double worst_incident = 0;
  for (double k : {0.5, 1.0, 2.0}) {
    const double omega = std::sqrt(k * kG);
    const auto r = solver.solve(omega, normals, headings);
    // The incident wave's Kochin function over the body vanishes (phi_I and e^{Kz - iK(...)} are
    // both regular inside and satisfy the same free-surface condition on the waterplane): to the
    // panel rule's error, measured against the scattered wave's.
    const Eigen::MatrixXcd& dphi_i = r.incident_normal_derivative;
    const std::vector<double> dirs = flexwave::kochin_directions(36);
    const double h_i =
        flexwave::kochin_functions(solver.mesh(), r.incident_potential, dphi_i, *r.green, dirs)
            .cwiseAbs()
            .maxCoeff();
    const double h_s =
        flexwave::kochin_functions(solver.mesh(), r.scattered_potential, -dphi_i, *r.green, dirs)
            .cwiseAbs()
            .maxCoeff();
    worst_incident = std::max(worst_incident, h_i / h_s);
    const Eigen::MatrixXd bf = flexwave::far_field_damping(solver.mesh(), r.radiation_potential,
                                                           normals, *r.green, kRho, kDirections);
    const Eigen::MatrixXd& b = r.damping;
    double w = 0;
    int wi = 0, wj = 0;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const double e = std::abs(bf(i, j) - b(i, j)) / std::sqrt(b(i, i) * b(j, j));
        if (e > w) {
          w = e;
          wi = i;
          wj = j;
        }
      }
    const double e15 = std::abs(bf(0, 4) - b(0, 4)) / std::abs(b(0, 4));
    const double e24 = std::abs(bf(1, 3) - b(1, 3)) / std::abs(b(1, 3));
    std::printf(
        "  %.1f  %9.2f %9.2f  %9.2f %9.2f  %9.2f %9.2f  %9.2f %9.2f  %.3f, %.3f, %.3f (%d%d)\n", k,
        b(0, 0), bf(0, 0), b(4, 4), bf(4, 4), b(0, 4), bf(0, 4), b(1, 3), bf(1, 3), 100 * e15,
        100 * e24, 100 * w, wi + 1, wj + 1);
    worst = std::max(worst, w);
    worst_15 = std::max(worst_15, e15);
    worst_24 = std::max(worst_24, e24);
  }
  std::printf("  max |H_incident| / max |H_scattered| = %.2e\n", worst_incident);
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(worst_15, 0.01);
  EXPECT_LT(worst_24, 0.01);
  EXPECT_LT(worst_incident, 5e-3);
}

TEST(FarFieldDamping, KochinFunctionOfAPointSource) {
  // phi = G(x, xi0), the full free-surface Green function of a source at xi0 inside the body, is a
  // regular outgoing field outside; its far field is G ~ 2 pi i K sqrt(2/(pi K R)) e^{i(KR - pi/4)}
  // e^{Kz} E(xi0; b) (FarField.cpp, step 1), so by the definition of H (step 2)
  // H(b) = -4 pi e^{K zeta0} e^{-i K (xi0 cos b + eta0 sin b)} exactly. Panel values at the
  // centroids, V = grad G . n; the error is that of the panel rule: second order in the panel size
  // (asserted: the error falls by more than 3 from 24 x 12 to 48 x 24 panels).
  const Eigen::Vector3d xi0(0.15, -0.1, -0.4);
  const std::vector<double> dirs = flexwave::kochin_directions(24);
  auto error = [&](const flexwave::PanelMesh& mesh, double ka, flexwave::KochinRule rule) {
    const auto green = flexwave::DeepWaterGreenFunction().at_frequency(std::sqrt(ka * kG), kG);
    const double k = green->wavenumber();
    const int n = mesh.panel_count();
    Eigen::MatrixXcd phi(n, 1), v(n, 1);
    for (int p = 0; p < n; ++p) {
      const flexwave::PanelGeometry& pg = mesh.panels[static_cast<std::size_t>(p)];
      const Eigen::Vector3d x = pg.centroid, image(xi0.x(), xi0.y(), -xi0.z());
      const Eigen::Vector3d d = x - xi0, d1 = x - image;
      const flexwave::GreenValue w = flexwave::wave_green(x, xi0, k);
      phi(p, 0) = 1.0 / d.norm() + 1.0 / d1.norm() + w.value;
      const Eigen::Vector3cd grad =
          (-d / std::pow(d.norm(), 3) - d1 / std::pow(d1.norm(), 3)).cast<std::complex<double>>() +
          w.gradient;
      v(p, 0) = pg.normal.cast<std::complex<double>>().dot(grad);  // dot conjugates its left side
    }
    const Eigen::MatrixXcd h = flexwave::kochin_functions(mesh, phi, v, *green, dirs, rule);
    double e = 0;
    for (std::size_t m = 0; m < dirs.size(); ++m) {
      const std::complex<double> exact =
          -4.0 * kPi *
          std::exp(std::complex<double>(
              k * xi0.z(), -k * (xi0.x() * std::cos(dirs[m]) + xi0.y() * std::sin(dirs[m]))));
      e = std::max(e, std::abs(h(static_cast<Eigen::Index>(m), 0) - exact) / std::abs(exact));
    }
    return e;
  };
  const flexwave::PanelMesh coarse = hemisphere_mesh(12), fine = hemisphere_mesh(24);
  std::printf("  K a   max |H - H_exact| / |H_exact|: 288 panels, 1152 (centroid), 1152 (gauss)\n");
  for (double k : {0.5, 1.0, 2.0, 3.0}) {
    const double ec = error(coarse, k, flexwave::KochinRule::centroid),
                 ef = error(fine, k, flexwave::KochinRule::centroid),
                 eg = error(fine, k, flexwave::KochinRule::gauss);
    std::printf("  %.1f   %.2e  %.2e  %.2e\n", k, ec, ef, eg);
    EXPECT_LT(ef, 0.01);
    EXPECT_LT(eg, 0.01);
    EXPECT_GT(ec / ef, 3.0);
  }
}

TEST(FarFieldDamping, HaskindFromKochinIsTheHaskindSum) {
  // X_j(b) = -rho g H_j(b + pi) is PanelSolver's Haskind sum term by term (a check of the sign
  // conventions of H); and PanelSolver's Haskind sum rebuilt with the deep-water dphi_I/dn.
  const flexwave::PanelSolver solver = hemisphere_solver(true);
  const flexwave::PanelMesh& mesh = solver.mesh();
  const Eigen::MatrixXd normals = solver.rigid_mode_normals(Eigen::Vector3d(0.1, -0.2, 0.0));
  const std::vector<double> headings{0.0, 0.7, 2.0};
  const double omega = std::sqrt(1.0 * kG);
  const auto r = solver.solve(omega, normals, headings);
  const Eigen::MatrixXcd x =
      flexwave::haskind_from_kochin(mesh, r.radiation_potential, normals, *r.green, kRho, headings);
  const double scale = r.excitation_haskind.cwiseAbs().maxCoeff();
  const double diff = (x - r.excitation_haskind).cwiseAbs().maxCoeff() / scale;
  const Eigen::MatrixXcd dphi_i =
      deep_water_incident_normal_derivative(mesh, r.incident_potential, r.k, headings);
  const Eigen::VectorXd area = mesh.areas();
  const std::complex<double> i1(0.0, 1.0);
  const Eigen::MatrixXcd x_rebuilt =
      -i1 * omega * kRho *
      ((area.asDiagonal() * normals).transpose().cast<std::complex<double>>() *
           r.incident_potential -
       r.radiation_potential.transpose() * (area.asDiagonal() * dphi_i));
  const double diff_rebuilt = (x_rebuilt - r.excitation_haskind).cwiseAbs().maxCoeff() / scale;
  std::printf("  max |X_kochin - X_haskind| / max |X| = %.2e, rebuilt Haskind sum %.2e\n", diff,
              diff_rebuilt);
  EXPECT_LT(diff, 1e-12);
  EXPECT_LT(diff_rebuilt, 1e-12);
}
