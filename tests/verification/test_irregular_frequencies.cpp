// Irregular frequencies of the box of docs/CASES.md (90 x 90 m, draft 40 m, 192 panels): a scan
// of heave (and surge) added mass, damping and exciting force through the first irregular
// frequency, without and with the interior lid (solver/fluid/InteriorLid.hpp), written as a
// table (stdout, docs/VERIFICATION.md "Irregular frequencies: box 90 x 90 x 40 m") and as plot
// data (CSV in the test's temp dir).
//
// Prediction. The source/potential formulation fails where the interior Dirichlet problem has a
// non-trivial solution (John 1950, Comm. Pure Appl. Math. 3:45; Lee, Newman & Zhu 1996, Int. J.
// Numer. Meth. Fluids 23:637): inside the body, phi = 0 on the wetted walls and bottom and
// phi_z = K phi on the interior free surface z = 0 (K = omega^2 / g). For a box
// x in [-L/2, L/2], y in [-B/2, B/2], z in [-d, 0], separation of variables gives
//   phi = cos(m pi x / L) cos(n pi y / B) sinh(k (z + d)),   k = pi sqrt(m^2/L^2 + n^2/B^2)
// (m, n odd for cosines, even >= 2 for the sines sin(m pi x / L) etc.), zero on the walls and the
// bottom, and the lid condition k cosh(k d) = K sinh(k d), i.e. K = k coth(k d). The lowest,
// m = n = 1, is symmetric in x and y and so seen by heave (and by the symmetric part of the
// diffraction problem): L = B = 90, d = 40: k = pi sqrt(2) / 90 = 0.049365 1/m,
// K = k coth(k d) = 0.051305 1/m, omega = sqrt(g K) = 0.70944 rad/s (g = 9.81), T = 8.857 s.
// Surge (antisymmetric in x) first meets m = 2, n = 1: k = pi sqrt(5) / 90, omega = 0.878 rad/s,
// beyond this scan (+24 %).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "core/generators/BoxGenerator.hpp"
#include "solver/fluid/InteriorLid.hpp"
#include "solver/fluid/PanelSolver.hpp"
#include "support/TestSupport.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

double predicted_irregular_omega(double length, double beam, double draft) {
  const double k = kPi * std::sqrt(1.0 / (length * length) + 1.0 / (beam * beam));
  return std::sqrt(kG * k / std::tanh(k * draft));
}

flexwave::PanelSolver box_solver(double element_size, bool lid, int rings) {
  flexwave::PanelOptions o;
  o.water_density = 1025.0;
  o.gravity = kG;
  flexwave::PanelMesh mesh = flexwave::make_panel_mesh(
      flexwave::generate_box_surface(flexwave::BoxGeometry{}, element_size), "box");
  std::vector<flexwave::PanelGeometry> l =
      lid ? flexwave::make_interior_lid(mesh, rings) : std::vector<flexwave::PanelGeometry>{};
  return flexwave::PanelSolver(std::move(mesh), o, std::move(l));
}

struct Point {
  double omega, a33, b33, haskind3, haskind1, rcond;
};

Point solve_point(const flexwave::PanelSolver& s, double omega) {
  const auto r = s.solve(omega, s.rigid_mode_normals(Eigen::Vector3d::Zero()), {0.0});
  auto rel = [&](int i) {
    return std::abs(r.excitation_haskind(i, 0) - r.excitation_pressure(i, 0)) /
           std::abs(r.excitation_pressure(i, 0));
  };
  return {omega, r.added_mass(2, 2), r.damping(2, 2), rel(2), rel(0), r.reciprocal_condition};
}

// Local roughness of a curve y(omega): at each inner point, |y_i - (line through i-1, i+1)| /
// scale, the largest over the scan (a discrete second difference, valid on uneven spacing).
double roughness(const std::vector<Point>& p, double Point::*y, double scale, int* where) {
  double worst = 0.0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const double t = (p[i].omega - p[i - 1].omega) / (p[i + 1].omega - p[i - 1].omega);
    const double line = (1 - t) * (p[i - 1].*y) + t * (p[i + 1].*y);
    const double d = std::abs(p[i].*y - line) / scale;
    if (d > worst) {
      worst = d;
      if (where) *where = static_cast<int>(i);
    }
  }
  return worst;
}

}  // namespace

TEST(IrregularFrequencies, Box90x90x40ScanWithAndWithoutLid) {
  const double w0 = predicted_irregular_omega(90, 90, 40);
  EXPECT_NEAR(w0, 0.70944, 1e-5);
  const flexwave::PanelSolver open = box_solver(11.25, false, 0);
  const flexwave::PanelSolver lid = box_solver(11.25, true, 4);
  ASSERT_EQ(open.mesh().panel_count(), 192);
  ASSERT_EQ(open.symmetry_plane_count(), 2);
  ASSERT_EQ(lid.symmetry_plane_count(), 2);
  // The automatic ring count builds the same lid as 4 rings here (128 panels).
  EXPECT_EQ(flexwave::make_interior_lid(lid.mesh(), 0).size(),
            static_cast<std::size_t>(lid.lid_panel_count()));
  // omega / omega_irr - 1: dense (0.5 %) within 1 %, +-10 % in all.
  const std::vector<double> offsets = {-0.10, -0.08,  -0.06, -0.04, -0.03, -0.02,
                                       -0.01, -0.005, 0.0,   0.005, 0.01,  0.015,
                                       0.02,  0.03,   0.04,  0.06,  0.08,  0.10};
  std::vector<Point> po, pl;
  for (double f : offsets) {
    po.push_back(solve_point(open, w0 * (1 + f)));
    pl.push_back(solve_point(lid, w0 * (1 + f)));
  }
  const auto nearest =
      static_cast<std::size_t>(std::find(offsets.begin(), offsets.end(), 0.0) - offsets.begin());

  // Kept for plotting: under the build tree, not a temporary directory.
  const std::filesystem::path dir = flexwave::test::build_output_dir("irregular_frequencies");
  std::ofstream csv(dir / "box192_scan.csv");
  csv << "period_s,omega_rad_s,K_1_m,A33_nolid_kg,A33_lid_kg,B33_nolid_Ns_m,B33_lid_Ns_m,"
         "haskind_dX3_nolid,haskind_dX3_lid,haskind_dX1_nolid,haskind_dX1_lid,rcond_nolid,"
         "rcond_lid\n";
  std::printf("  predicted first irregular frequency: omega %.5f rad/s, T %.4f s, K %.6f 1/m\n", w0,
              2 * kPi / w0, w0 * w0 / kG);
  std::printf("  CSV: %s\n", (dir / "box192_scan.csv").string().c_str());
  std::printf(
      "| T s | omega rad/s | K 1/m | A33 no lid 1e8 kg | A33 lid | B33 no lid 1e6 N s/m | B33 lid "
      "| dX3 no lid %% | dX3 lid %% | dX1 no lid %% | dX1 lid %% | rcond no lid | rcond lid |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < po.size(); ++i) {
    const Point &o = po[i], &l = pl[i];
    const double T = 2 * kPi / o.omega, K = o.omega * o.omega / kG;
    std::printf(
        "| %.3f | %.4f | %.5f | %.4f | %.4f | %.4f | %.4f | %.1f | %.2f | %.2f | %.2f | %.1e | "
        "%.1e |\n",
        T, o.omega, K, o.a33 / 1e8, l.a33 / 1e8, o.b33 / 1e6, l.b33 / 1e6, 100 * o.haskind3,
        100 * l.haskind3, 100 * o.haskind1, 100 * l.haskind1, o.rcond, l.rcond);
    char line[512];
    std::snprintf(line, sizeof line,
                  "%.6f,%.6f,%.8f,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.4e,%.4e\n", T, o.omega,
                  K, o.a33, l.a33, o.b33, l.b33, o.haskind3, l.haskind3, o.haskind1, l.haskind1,
                  o.rcond, l.rcond);
    csv << line;
  }

  double open_h3_max = 0, lid_h3_max = 0, lid_h3_min = 1e9, h1_max = 0;
  for (std::size_t i = 0; i < po.size(); ++i) {
    open_h3_max = std::max(open_h3_max, po[i].haskind3);
    lid_h3_max = std::max(lid_h3_max, pl[i].haskind3);
    lid_h3_min = std::min(lid_h3_min, pl[i].haskind3);
    h1_max = std::max({h1_max, po[i].haskind1, pl[i].haskind1});
  }
  // Roughness scaled by the lid's value at the predicted frequency.
  int wa_o = -1, wb_o = -1, wa_l = -1, wb_l = -1;
  const double ra_o = roughness(po, &Point::a33, pl[nearest].a33, &wa_o);
  const double rb_o = roughness(po, &Point::b33, pl[nearest].b33, &wb_o);
  const double ra_l = roughness(pl, &Point::a33, pl[nearest].a33, &wa_l);
  const double rb_l = roughness(pl, &Point::b33, pl[nearest].b33, &wb_l);
  std::printf(
      "  no lid: dX3 %.1f %% at the predicted frequency, %.1f %% at most; roughness A33 %.3f %% "
      "(at %+.3f), B33 %.1f %% (at %+.3f)\n",
      100 * po[nearest].haskind3, 100 * open_h3_max, 100 * ra_o, offsets[wa_o], 100 * rb_o,
      offsets[wb_o]);
  std::printf(
      "  lid:    dX3 %.2f .. %.2f %%; roughness A33 %.4f %% (at %+.3f), B33 %.3f %% (at %+.3f); "
      "surge dX1 <= %.2f %% (both)\n",
      100 * lid_h3_min, 100 * lid_h3_max, 100 * ra_l, offsets[wa_l], 100 * rb_l, offsets[wb_l],
      100 * h1_max);

  // Measured (192 panels, 18 points; docs/VERIFICATION.md): no lid, dX3 = |X3 Haskind - X3
  // pressure| / |X3 pressure| 152 % at the predicted frequency (264 % at +1 %, where the discrete
  // irregular frequency sits), B33 negative over 0 .. +2 %, A33 roughness 2.5 %, B33 roughness
  // 370 %. Lid: dX3 4.8-6.9 % over the whole scan, smooth (no peak), A33 roughness 0.011 %, B33
  // 1.9 % (the convexity of B33 ~ e^{-2Kd} over 2 % steps, not a spike).
  // Thresholds: a factor 3-5 below the no-lid measurement, 1.2-9 x above the lid's.
  EXPECT_GT(po[nearest].haskind3, 0.5);
  EXPECT_GT(ra_o, 0.005);
  EXPECT_GT(rb_o, 0.5);
  EXPECT_LT(ra_l, 0.001);
  EXPECT_LT(rb_l, 0.04);
  // The lid does not reach 1 % on 192 panels: the heave exciting force of this deep box is small
  // (e^{-Kd} = 0.13) and the coarse mesh's Haskind-pressure residual stays 5-7 % everywhere,
  // without a peak (max / min 1.45); the 768-panel check below shows it falling with the mesh.
  EXPECT_LT(lid_h3_max, 0.08);
  EXPECT_LT(lid_h3_max / lid_h3_min, 2.0);
  // Surge is antisymmetric in x: its first irregular frequency is 0.878 rad/s, outside the scan.
  EXPECT_LT(h1_max, 0.015);
}

TEST(IrregularFrequencies, BoxLidHaskindConvergesWithTheMesh) {
  // The lid's residual is discretisation: at the predicted frequency and +-10 %, the complex
  // difference of the Haskind and pressure-integrated heave forces with the lid falls with the
  // panel size, 11.25 / 5.625 / 3.75 / 2.8125 m (192 / 768 / 1632 / 2944 panels, automatic lids),
  // to within 1 % on the finest; without the lid the spike stays (the interior eigenvalue is a
  // property of the geometry, not of the mesh: shown on 768 panels). The heave force of this deep
  // box is small (e^{-K d} = 0.13, 1.6-5.4 % of rho g A_wp), so its relative error is sensitive.
  const double w0 = predicted_irregular_omega(90, 90, 40);
  const flexwave::PanelSolver open = box_solver(5.625, false, 0);
  ASSERT_EQ(open.mesh().panel_count(), 768);
  const Point spike = solve_point(open, w0);
  std::printf("  768 panels, no lid: dX3 %.1f %% at omega_irr\n", 100 * spike.haskind3);
  EXPECT_GT(spike.haskind3, 0.5);  // measured 149 %
  std::printf("  panels  lid panels  dX3 lid %% at omega/omega_irr - 1 = -0.10, 0, +0.10\n");
  double last_worst = 1.0;
  for (double size : {11.25, 5.625, 3.75, 2.8125}) {
    const flexwave::PanelSolver lid = box_solver(size, true, 0);
    double worst = 0.0;
    std::printf("  %6d  %10d ", lid.mesh().panel_count(), lid.lid_panel_count());
    for (double f : {-0.10, 0.0, 0.10}) {
      const Point l = solve_point(lid, w0 * (1 + f));
      std::printf("  %5.2f", 100 * l.haskind3);
      worst = std::max(worst, l.haskind3);
    }
    std::printf("\n");
    EXPECT_LT(worst, last_worst) << size;  // measured 6.7, 2.3, 1.24, 0.90 %
    last_worst = worst;
  }
  EXPECT_LT(last_worst, 0.01);
}
