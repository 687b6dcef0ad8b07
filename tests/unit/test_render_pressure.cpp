// The pressure fields of `flexwave render` (cli/commands/RenderCommand) on the hemisphere case at
// one period and heading: the incident part is the closed form
// rho g e^{Kz} e^{iK(x cos b + y sin b)} at the panel centroids, and the total pressure integrated
// over the wetted surface balances the body's equation of motion,
// -integral p n_i dS = (-omega^2 M + C) xi (rigid-body modes about the origin), which holds only
// if the incident, diffraction and radiation parts carry the right signs and factors. About 1 s
// (432 panels, one frequency).
#include "cli/commands/RenderCommand.hpp"
#include "core/Log.hpp"
#include "pipeline/Pipeline.hpp"
#include "support/TestSupport.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <complex>
#include <numbers>

namespace flexwave {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Matrix<std::complex<double>, 6, 1> pressure_force(const PressureField& f) {
  Eigen::Matrix<std::complex<double>, 6, 1> force =
      Eigen::Matrix<std::complex<double>, 6, 1>::Zero();
  for (int i = 0; i < f.mesh.panel_count(); ++i) {
    const PanelGeometry& p = f.mesh.panels[static_cast<std::size_t>(i)];
    Eigen::Matrix<double, 6, 1> n;
    n << p.normal, p.centroid.cross(p.normal);
    force -= f.pressure[i] * p.area * n.cast<std::complex<double>>();  // n points into the fluid
  }
  return force;
}

TEST(RenderPressure, IncidentPressureIsTheClosedFormAtTheCentroids) {
  const CaseSpec c = load_case(test::source_dir() / "cases/hemisphere");
  RenderRequest r;
  r.field = "incident";
  r.period = 9.0;
  r.heading_deg = 30.0;
  Log log(true);
  const PressureField f = compute_pressure_field(c, r, log);
  ASSERT_EQ(f.pressure.size(), f.mesh.panel_count());
  const double w = 2 * kPi / 9.0, k = w * w / c.gravity, b = 30.0 * kPi / 180.0;
  EXPECT_NEAR(f.omega, w, 1e-14);
  double worst = 0.0;
  for (int i = 0; i < f.mesh.panel_count(); ++i) {
    const Eigen::Vector3d x = f.mesh.panels[static_cast<std::size_t>(i)].centroid;
    const std::complex<double> want =
        c.water_density * c.gravity * std::exp(k * x.z()) *
        std::exp(std::complex<double>(0.0, k * (x.x() * std::cos(b) + x.y() * std::sin(b))));
    worst = std::max(worst, std::abs(f.pressure[i] - want) / (c.water_density * c.gravity));
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(RenderPressure, TotalPressureBalancesTheEquationOfMotion) {
  const CaseSpec c = load_case(test::source_dir() / "cases/hemisphere");
  Log log(true);
  for (double heading : {30.0}) {
    RenderRequest r;
    r.field = "total";
    r.period = 11.0;
    r.heading_deg = heading;
    const PressureField f = compute_pressure_field(c, r, log);
    const Eigen::Matrix<std::complex<double>, 6, 1> force = pressure_force(f);
    const Eigen::Matrix<std::complex<double>, 6, 1> motion = f.motion;
    const Eigen::Matrix<std::complex<double>, 6, 1> inertia_restoring =
        (-f.omega * f.omega * f.mass + f.restoring).cast<std::complex<double>>() * motion;
    // Scale: the heave restoring force of a 1 m motion.
    const double scale = f.restoring(2, 2);
    for (int i = 0; i < 6; ++i)
      EXPECT_LT(std::abs(force[i] - inertia_restoring[i]) / (i < 3 ? scale : scale * 45.0), 1e-8)
          << "mode " << i + 1 << ", heading " << heading << ": " << force[i] << " vs "
          << inertia_restoring[i];
    // Heave moves, and the radiation part matters: incident + diffraction alone do not balance.
    EXPECT_GT(std::abs(motion[2]), 0.1);
    r.field = "incident";
    const Eigen::Matrix<std::complex<double>, 6, 1> fi =
        pressure_force(compute_pressure_field(c, r, log));
    r.field = "diffraction";
    const Eigen::Matrix<std::complex<double>, 6, 1> fd =
        pressure_force(compute_pressure_field(c, r, log));
    EXPECT_GT(std::abs(fi[2] + fd[2] - inertia_restoring[2]) / scale, 0.05);
  }
}

}  // namespace
}  // namespace flexwave
