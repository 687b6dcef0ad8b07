// The seed's hemisphere case (cases/hemisphere: R = 45 m, 432 panels, the automatic lid) at every
// period of docs/CASES.md (6 .. 18 s, K R = 0.56 .. 5.03, through the irregular frequencies near
// K R = 2.5 and 5): heave added mass and damping within 1 % of Hulme (1982), Table 1
// (tests/reference_data/hulme_hemisphere_heave.csv), interpolated to the case's K R by a cubic
// through the four nearest tabulated points (in log B for the damping, which falls by a factor 10
// over the range); Haskind and pressure-integrated heave forces within 1 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pipeline/CaseModels.hpp"
#include "pipeline/Pipeline.hpp"
#include "solver/fluid/InteriorLid.hpp"
#include "solver/fluid/PanelSolver.hpp"
#include "support/TestSupport.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// Cubic Lagrange interpolation through the 4 tabulated points nearest to x (skip: an index left
// out, for the leave-one-out check of the interpolation itself).
double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x,
                   int skip = -1) {
  std::vector<int> idx;
  for (int i = 0; i < static_cast<int>(xs.size()); ++i)
    if (i != skip) idx.push_back(i);
  std::sort(idx.begin(), idx.end(),
            [&](int a, int b) { return std::abs(xs[a] - x) < std::abs(xs[b] - x); });
  idx.resize(4);
  double y = 0.0;
  for (int a : idx) {
    double l = 1.0;
    for (int b : idx)
      if (b != a) l *= (x - xs[b]) / (xs[a] - xs[b]);
    y += l * ys[a];
  }
  return y;
}

}  // namespace

TEST(HemisphereCase, SeedMeshWithinOnePercentOfHulmeAtEveryPeriod) {
  const auto ref = flexwave::test::read_reference_csv(flexwave::test::reference_data_dir() /
                                                      "hulme_hemisphere_heave.csv");
  std::vector<double> ka, a_ref, log_b_ref;
  for (const auto& row : ref.rows) {
    ka.push_back(std::stod(row[0]));
    a_ref.push_back(std::stod(row[1]));
    log_b_ref.push_back(std::log(std::stod(row[2])));
  }
  // The interpolation's own error, each point left out in turn over K R = 0.5 .. 5 (which doubles
  // the spacing there, so it bounds the error of the interpolation with all points): 0.44 %.
  double worst_interp = 0.0;
  for (int i = 0; i < static_cast<int>(ka.size()); ++i) {
    if (ka[i] < 0.5 || ka[i] > 5.0) continue;
    const double b = std::exp(interpolate(ka, log_b_ref, ka[i], i));
    worst_interp = std::max(worst_interp, std::abs(b / std::exp(log_b_ref[i]) - 1.0));
    worst_interp =
        std::max(worst_interp, std::abs(interpolate(ka, a_ref, ka[i], i) / a_ref[i] - 1.0));
  }
  std::printf("  interpolation, leave one out, K R = 0.5 .. 5: worst %.3f %%\n",
              100 * worst_interp);
  EXPECT_LT(worst_interp, 0.005);

  const flexwave::CaseSpec c =
      flexwave::load_case(flexwave::test::source_dir() / "cases" / "hemisphere");
  flexwave::PanelMesh mesh = flexwave::make_panel_mesh(flexwave::build_fluid_mesh(c), "hemisphere");
  ASSERT_EQ(mesh.panel_count(), 432);
  const double radius = c.structure.parameters.at("radius");
  std::vector<flexwave::PanelGeometry> lid = flexwave::make_interior_lid(mesh);
  flexwave::PanelOptions o;
  o.water_density = c.water_density;
  o.gravity = c.gravity;
  const flexwave::PanelSolver solver(std::move(mesh), o, std::move(lid));
  const Eigen::MatrixXd normals = solver.rigid_mode_normals(Eigen::Vector3d::Zero());
  const double mass = c.water_density * 2.0 / 3.0 * kPi * radius * radius * radius;
  double worst_a = 0, worst_b = 0, worst_h = 0;
  std::printf(
      "  T s    K R    A33 Hulme  ours    err %%   B33 Hulme  ours     err %%  Haskind %%\n");
  for (double t : c.periods) {
    const double omega = 2.0 * kPi / t, kr = omega * omega / c.gravity * radius;
    const auto r = solver.solve(omega, normals.col(2), {0.0});
    const double a = r.added_mass(0, 0) / mass, b = r.damping(0, 0) / (mass * omega);
    const double ah = interpolate(ka, a_ref, kr), bh = std::exp(interpolate(ka, log_b_ref, kr));
    const double xp = std::abs(r.excitation_pressure(0, 0)),
                 xh = std::abs(r.excitation_haskind(0, 0));
    const double ea = std::abs(a / ah - 1), eb = std::abs(b / bh - 1), eh = std::abs(xh / xp - 1);
    std::printf("  %4.1f  %5.3f   %.4f  %.4f  %6.3f    %.5f  %.5f  %6.3f   %6.3f\n", t, kr, ah, a,
                100 * (a / ah - 1), bh, b, 100 * (b / bh - 1), 100 * eh);
    worst_a = std::max(worst_a, ea);
    worst_b = std::max(worst_b, eb);
    worst_h = std::max(worst_h, eh);
  }
  std::printf("  worst: A33 %.3f %%, B33 %.3f %%, Haskind vs pressure %.3f %%\n", 100 * worst_a,
              100 * worst_b, 100 * worst_h);
  EXPECT_LT(worst_a, 0.01);
  EXPECT_LT(worst_b, 0.01);
  EXPECT_LT(worst_h, 0.01);
}
