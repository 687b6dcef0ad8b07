// The infinite-frequency Green function (solver/fluid/InfiniteFrequencyGreenFunction.hpp,
// phi = 0 on z = 0: G = 1/r - 1/r1) through the panel solver, on the floating hemisphere of
// radius a. Its heave potential is that of a whole sphere in translation (the odd extension above
// z = 0), phi_3 = -(a^3 / 2) cos(theta) / r^2, so A33(inf) = rho pi a^3 / 3 = 0.5 rho V exactly
// (M. A. Storti & J. D'Elia 2004, J. Fluids Eng. 126:1048; the value Hulme 1982's Table 1, J.
// Fluid Mech. 121:443, tends to: A33 / (rho V) = 0.4771 at K a = 10) and phi_3 = -(a / 2) n_z on
// the body.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/generators/HemisphereGenerator.hpp"
#include "solver/fluid/InfiniteFrequencyGreenFunction.hpp"
#include "solver/fluid/InteriorLid.hpp"
#include "solver/fluid/PanelSolver.hpp"
#include "support/TestSupport.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1000.0, kG = 9.81;

flexwave::PanelMesh hemisphere(int n_lat) {
  flexwave::HemisphereGeometry h;
  h.radius = 1.0;
  h.area_preserving = true;
  return flexwave::make_panel_mesh(flexwave::generate_hemisphere_surface(h, 2 * n_lat, n_lat),
                                   "hemisphere");
}

flexwave::PanelOptions infinite_frequency() {
  flexwave::PanelOptions o;
  o.water_density = kRho;
  o.gravity = kG;
  o.green_function = std::make_shared<const flexwave::InfiniteFrequencyGreenFunction>();
  return o;
}

}  // namespace

TEST(InfiniteFrequencyGreenFunction, HemisphereHeaveAddedMassIsHalfTheDisplacedMass) {
  const double mass = kRho * 2.0 / 3.0 * kPi;  // displaced mass, a = 1 m
  double error[2] = {0, 0}, potential_error[2] = {0, 0};
  const int rows[2] = {8, 16};
  for (int m = 0; m < 2; ++m) {
    const flexwave::PanelSolver solver(hemisphere(rows[m]), infinite_frequency());
    const Eigen::MatrixXd normals = solver.rigid_mode_normals(Eigen::Vector3d::Zero());
    const flexwave::FrequencyResult r = solver.solve(2.0, normals, {0.0});
    const flexwave::FrequencyResult r_fast = solver.solve(50.0, normals, {});
    const double a33 = r.added_mass(2, 2) / mass;
    error[m] = std::abs(a33 - 0.5) / 0.5;
    // phi_3 = -(1/2) n_z of the sphere at the centroid's direction.
    const flexwave::PanelMesh& mesh = solver.mesh();
    for (int p = 0; p < mesh.panel_count(); ++p) {
      const Eigen::Vector3d c = mesh.panels[static_cast<std::size_t>(p)].centroid;
      const double exact = -0.5 * c.z() / c.norm();
      potential_error[m] =
          std::max(potential_error[m], std::abs(r.radiation_potential(p, 2).real() - exact) / 0.5);
    }
    std::printf(
        "  %4d panels: A33(inf) / (rho V) = %.5f (error %.3f %%), max |phi_3 + n_z / 2| "
        "/ (a / 2) = %.4f; A11(inf) / (rho V) = %.4f\n",
        mesh.panel_count(), a33, 100 * error[m], potential_error[m], r.added_mass(0, 0) / mass);
    // No waves: real potentials, no damping, no incident wave, no exciting force, and nothing
    // depends on the frequency.
    EXPECT_EQ(r.damping.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(r.radiation_potential.imag().cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(r.incident_potential.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(r.excitation_pressure.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((r.added_mass - r_fast.added_mass).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_TRUE(std::isinf(r.k));
  }
  // Measured 0.053 % and 0.017 % (A33), 0.0019 and 0.0007 (phi_3); the deep-water A33 at
  // K a = 10 is 4.6 % below the limit (Hulme 1982), a wrong image sign far off.
  EXPECT_LT(error[0], 0.002);
  EXPECT_LT(error[1], 0.001);
  EXPECT_LT(potential_error[0], 0.005);
  EXPECT_LT(potential_error[1], 0.002);
}

TEST(InfiniteFrequencyGreenFunction, RefusesAnInteriorLid) {
  flexwave::PanelMesh mesh = hemisphere(4);
  std::vector<flexwave::PanelGeometry> lid = flexwave::make_interior_lid(mesh, 2);
  const flexwave::PanelSolver solver(std::move(mesh), infinite_frequency(), std::move(lid));
  const std::string msg = flexwave::test::input_error_of(
      [&] { solver.solve(1.0, solver.rigid_mode_normals(Eigen::Vector3d::Zero()), {}); });
  EXPECT_NE(msg.find("lid"), std::string::npos) << msg;
}
