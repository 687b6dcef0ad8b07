// Floating hemisphere in infinite depth: heave added mass and damping against Hulme (1982),
// J. Fluid Mech. 121:443, Table 1 (tests/reference_data/hulme_hemisphere_heave.csv), over the whole
// tabulated range K a = 0.05 .. 10, on a full (no symmetry) mesh of 48 x 24 = 1152 panels with
// latitude rows graded towards the waterline (waterline_grading 0.85: the top row 0.15 of the
// uniform spacing), where the short waves of K a > 3 live (e^{Kz} decays within 1/K = 0.1 a at
// K a = 10). The nodes are moved out so that every facet has the area of the spherical patch it
// subtends (area_preserving; the inscribed mesh's facets are 0.1-0.5 % too small and too close to
// the centre, which shows up one to one in the added mass). The same mesh with uniform rows is
// reported alongside. Also: Haskind = pressure-integrated exciting force.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/generators/HemisphereGenerator.hpp"
#include "solver/fluid/InteriorLid.hpp"
#include "solver/fluid/PanelSolver.hpp"
#include "support/TestSupport.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

flexwave::PanelSolver hemisphere_solver(int n_lon, int n_lat, bool area_preserving, bool lid = true,
                                        double grading = 0.85) {
  flexwave::HemisphereGeometry h;
  h.radius = 1.0;
  h.waterline_grading = grading;
  h.area_preserving = area_preserving;
  const flexwave::SurfaceMesh s = flexwave::generate_hemisphere_surface(h, n_lon, n_lat);
  flexwave::PanelOptions o;
  o.water_density = 1000.0;
  o.gravity = 9.81;
  flexwave::PanelMesh mesh = flexwave::make_panel_mesh(s, "hemisphere");
  std::vector<flexwave::PanelGeometry> l =
      lid ? flexwave::make_interior_lid(mesh, 8) : std::vector<flexwave::PanelGeometry>{};
  return flexwave::PanelSolver(std::move(mesh), o, std::move(l));
}

}  // namespace

TEST(HemisphereHulme, HeaveAddedMassAndDampingWithinHalfAPercent) {
  const auto ref = flexwave::test::read_reference_csv(flexwave::test::reference_data_dir() /
                                                      "hulme_hemisphere_heave.csv");
  const flexwave::PanelSolver solver = hemisphere_solver(48, 24, true);
  const flexwave::PanelSolver inscribed =
      hemisphere_solver(48, 24, true, true, 0.0);  // uniform rows, shown
  const Eigen::MatrixXd normals = solver.rigid_mode_normals(Eigen::Vector3d::Zero());
  const Eigen::MatrixXd normals_i = inscribed.rigid_mode_normals(Eigen::Vector3d::Zero());
  const double rho = 1000.0, g = 9.81, mass = rho * 2.0 / 3.0 * kPi;
  double worst_a = 0, worst_b = 0, worst_haskind = 0;
  std::printf(
      "  Ka     A33 Hulme  ours    err %%  (uniform)    B33 Hulme  ours     err %%   (uniform)\n");
  for (const auto& row : ref.rows) {
    const double ka = std::stod(row[0]), a_ref = std::stod(row[1]), b_ref = std::stod(row[2]);
    const double omega = std::sqrt(ka * g);
    const auto r = solver.solve(omega, normals, {0.0});
    const auto ri = inscribed.solve(omega, normals_i, {0.0});
    const double a = r.added_mass(2, 2) / mass, b = r.damping(2, 2) / (mass * omega);
    const double ai = ri.added_mass(2, 2) / mass, bi = ri.damping(2, 2) / (mass * omega);
    // The table has four decimals: above K a = 4 its damping has two or three significant digits
    // (0.0012 at K a = 10 stands for 0.00115 .. 0.00125), so the error counted is what is left
    // of |ours - Hulme| after half a unit of the last tabulated digit, relative to Hulme.
    const double half_digit = 0.5e-4;
    const double ea = std::max(0.0, std::abs(a - a_ref) - half_digit) / a_ref,
                 eb = std::max(0.0, std::abs(b - b_ref) - half_digit) / b_ref;
    std::printf("  %5.2f  %.4f  %.4f  %6.3f  (%6.3f)     %.4f  %.5f  %6.3f  (%6.3f)\n", ka, a_ref,
                a, 100 * (a / a_ref - 1), 100 * (ai / a_ref - 1), b_ref, b, 100 * (b / b_ref - 1),
                100 * (bi / b_ref - 1));
    worst_a = std::max(worst_a, ea);
    worst_b = std::max(worst_b, eb);
    const double xp = std::abs(r.excitation_pressure(2, 0)),
                 xh = std::abs(r.excitation_haskind(2, 0));
    worst_haskind = std::max(worst_haskind, std::abs(xp - xh) / xp);
  }
  std::printf(
      "  worst (beyond the table's last digit): A33 %.3f %%, B33 %.3f %%; Haskind vs "
      "pressure %.3f %%\n",
      100 * worst_a, 100 * worst_b, 100 * worst_haskind);
  EXPECT_LT(worst_a, 0.005);
  EXPECT_LT(worst_b, 0.005);
  EXPECT_LT(worst_haskind, 0.01);
}

TEST(HemisphereHulme, ConvergenceWithPanelCount) {
  // Heave added mass at K a = 1 (Hulme 0.4284) on inscribed meshes: the error falls like 1/N.
  const double omega = std::sqrt(1.0 * 9.81), mass = 1000.0 * 2.0 / 3.0 * kPi;
  double last = 1.0;
  std::printf("  panels   A33(Ka=1)  err %%\n");
  for (int n : {12, 24, 48}) {
    const flexwave::PanelSolver s = hemisphere_solver(2 * n, n, false, false, 0.0);
    const auto r = s.solve(omega, s.rigid_mode_normals(Eigen::Vector3d::Zero()), {});
    const double e = flexwave::test::relative_error(r.added_mass(2, 2) / mass, 0.4284);
    std::printf("  %6d   %.4f    %.3f\n", s.mesh().panel_count(), r.added_mass(2, 2) / mass,
                100 * e);
    EXPECT_LT(e, last);
    last = e;
  }
}
