// Floating hemisphere in infinite depth: surge added mass and damping against Hulme (1982),
// J. Fluid Mech. 121:443, Table 2 (tests/reference_data/hulme_hemisphere_surge.csv, transcribed
// from MarineHydro.jl; see its header), K a = 0.1 .. 10, on the mesh of test_hemisphere_hulme.cpp:
// 48 x 24 = 1152 panels on the full hemisphere (no symmetry), rows graded towards the waterline
// (0.85), area-preserving nodes, interior lid of 8 rings. A = a11 / (rho 2/3 pi a^3), B = b11 /
// (rho 2/3 pi a^3 omega).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/generators/HemisphereGenerator.hpp"
#include "solver/fluid/InteriorLid.hpp"
#include "solver/fluid/PanelSolver.hpp"
#include "support/TestSupport.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// 2 n x n panels graded towards the waterline, area-preserving nodes, a lid of `rings` rings.
flexwave::PanelSolver hemisphere_solver(int n, int rings) {
  flexwave::HemisphereGeometry h;
  h.radius = 1.0;
  h.waterline_grading = 0.85;
  h.area_preserving = true;
  const flexwave::SurfaceMesh s = flexwave::generate_hemisphere_surface(h, 2 * n, n);
  flexwave::PanelOptions o;
  o.water_density = 1000.0;
  o.gravity = 9.81;
  flexwave::PanelMesh mesh = flexwave::make_panel_mesh(s, "hemisphere");
  std::vector<flexwave::PanelGeometry> lid = flexwave::make_interior_lid(mesh, rings);
  return flexwave::PanelSolver(std::move(mesh), o, std::move(lid));
}

struct Coefficients {
  double a = 0, b = 0;  // A11 / (rho 2/3 pi a^3), B11 / (rho 2/3 pi a^3 omega)
};

Coefficients surge_coefficients(const flexwave::PanelSolver& solver, const Eigen::MatrixXd& surge,
                                double ka) {
  const double g = 9.81, mass = 1000.0 * 2.0 / 3.0 * kPi, omega = std::sqrt(ka * g);
  const auto r = solver.solve(omega, surge, {});
  return {r.added_mass(0, 0) / mass, r.damping(0, 0) / (mass * omega)};
}

}  // namespace

TEST(HemisphereHulme, SurgeAddedMassAndDampingWithinHalfAPercent) {
  // Asserted over the whole table, rows the reference file flags as doubtful (flag != ok) printed
  // only. As for heave, the table has four decimals, so the error counted is what is left of
  // |ours - Hulme| after half a unit of the last digit (B11 = 0.0317 at K a = 10 has three
  // significant digits), relative to Hulme; the plain relative error is printed.
  const auto ref = flexwave::test::read_reference_csv(flexwave::test::reference_data_dir() /
                                                      "hulme_hemisphere_surge.csv");
  ASSERT_EQ(ref.rows.size(), 26u);
  const int flag_column = ref.column("flag");
  ASSERT_GE(flag_column, 0);
  const flexwave::PanelSolver solver = hemisphere_solver(24, 8);
  const Eigen::MatrixXd surge = solver.rigid_mode_normals(Eigen::Vector3d::Zero()).leftCols(1);
  double worst_a = 0, worst_b = 0;
  std::printf("  Ka     A11 Hulme  ours    err %%    B11 Hulme  ours    err %%   flag\n");
  auto row_out = [&](double ka, double a_ref, double b_ref, const std::string& flag) {
    const Coefficients c = surge_coefficients(solver, surge, ka);
    const double ea = flexwave::test::relative_error(c.a, a_ref),
                 eb = flexwave::test::relative_error(c.b, b_ref);
    const double half_digit = 0.5e-4;
    const double ea_digit = std::max(0.0, std::abs(c.a - a_ref) - half_digit) / a_ref,
                 eb_digit = std::max(0.0, std::abs(c.b - b_ref) - half_digit) / b_ref;
    const bool assert_a = flag == "ok", assert_b = flag == "ok";
    std::printf("  %5.2f  %.4f  %.4f  %6.3f%s   %.4f  %.4f  %6.3f%s  %s\n", ka, a_ref, c.a,
                100 * ea, assert_a ? " " : "*", b_ref, c.b, 100 * eb, assert_b ? " " : "*",
                flag.c_str());
    if (assert_a) worst_a = std::max(worst_a, ea_digit);
    if (assert_b) worst_b = std::max(worst_b, eb_digit);
  };
  for (const auto& row : ref.rows) {
    const double ka = std::stod(row[0]);
    const std::string& flag = row[static_cast<std::size_t>(flag_column)];
    row_out(ka, std::stod(row[1]), std::stod(row[2]), flag);
    if (flag == "suspect_K")
      row_out(3.5, std::stod(row[1]), std::stod(row[2]), "(the same at 3.5)");
  }
  std::printf("  (* not asserted)  worst beyond the table's last digit: A11 %.3f %%, B11 %.3f %%\n",
              100 * worst_a, 100 * worst_b);
  EXPECT_LT(worst_a, 0.005);
  EXPECT_LT(worst_b, 0.005);
}

TEST(HemisphereHulme, SurgeConvergesToHulme) {
  // The error of the 1152-panel mesh falls like 1/N (second order in the panel size, as for heave):
  // Richardson extrapolation of 2 n x n meshes, n = 24 and 32 (1152 and 2048 panels, lids of n / 3
  // rings), X = (N2 X2 - N1 X1) / (N2 - N1), against Hulme: A11 and B11 within 0.05 % at K a = 2
  // and 3, where the 1152-panel A11 is 0.28 and 0.40 % high. At K a = 0.7 the extrapolation is
  // printed against the tabulated 0.6682 (flag suspect_A) and against 0.6582.
  const flexwave::PanelSolver s1 = hemisphere_solver(24, 8), s2 = hemisphere_solver(32, 11);
  const Eigen::MatrixXd m1 = s1.rigid_mode_normals(Eigen::Vector3d::Zero()).leftCols(1);
  const Eigen::MatrixXd m2 = s2.rigid_mode_normals(Eigen::Vector3d::Zero()).leftCols(1);
  const double n1 = s1.mesh().panel_count(), n2 = s2.mesh().panel_count();
  struct Case {
    double ka, a_ref, b_ref;
  };
  std::printf(
      "  Ka    A11: 1152     2048     extrap.  Hulme   err %%   B11: 1152     2048     "
      "extrap.  Hulme   err %%\n");
  for (const Case& c :
       {Case{0.7, 0.6682, 0.2092}, Case{2.0, 0.2493, 0.3424}, Case{3.0, 0.1720, 0.2237}}) {
    const Coefficients c1 = surge_coefficients(s1, m1, c.ka), c2 = surge_coefficients(s2, m2, c.ka);
    const double a = (n2 * c2.a - n1 * c1.a) / (n2 - n1), b = (n2 * c2.b - n1 * c1.b) / (n2 - n1);
    const double ea = flexwave::test::relative_error(a, c.a_ref),
                 eb = flexwave::test::relative_error(b, c.b_ref);
    std::printf(
        "  %.1f        %.5f  %.5f  %.5f  %.4f  %6.3f        %.5f  %.5f  %.5f  %.4f  %6.3f\n", c.ka,
        c1.a, c2.a, a, c.a_ref, 100 * ea, c1.b, c2.b, b, c.b_ref, 100 * eb);
    if (c.ka == 0.7) {
      std::printf("        against 0.6582: %.3f %%\n",
                  100 * flexwave::test::relative_error(a, 0.6582));
      continue;
    }
    EXPECT_LT(ea, 5e-4);
    EXPECT_LT(eb, 5e-4);
  }
}
