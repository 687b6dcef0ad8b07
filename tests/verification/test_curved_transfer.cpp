// Pressure transfer on the seed's curved rigid bodies (Huang 2004 ch. 4; issue 5): the
// hemisphere (432 panels -> the seed's 96 faceted structural elements) and the half-cylinder, as
// the transfer stage builds them (cases/hemisphere, cases/halfcylinder: modes, mode transfer, the
// case's [smoothing] settings). For every radiation field (one per rigid mode) and the diffraction
// field of every heading at a short and a long period, the structural generalized forces against
// the fluid-mesh ones, per method:
//   error = max_i |F_s,i - F_f,i| / max_i |F_f,i|,
// the rotations (modes 4-6, about the origin) taken per unit displacement at L, the body's
// largest half-extent, so that forces and moments are compared in the same unit. Fields that do
// no work on the fluid mesh (max |F_f| < 1e-6 of the largest: yaw of the hemisphere, roll of the
// half-cylinder, zero by symmetry) are skipped. LF-S must stay within 2 % and beat pure smoothing
// and GF-F (which integrate the smooth field over the faceted structure: its waterline polygon
// and its facet normals differ from the panels'). GF-S matches every generalized force exactly,
// by forcing the whole field to cancel the faceted mesh's spurious roll/pitch moments about the
// centre and the axis (seed 4.3.2.4 and 4.3.3.6): its pressures depart from the smooth field by
// 37 % and 99 % RMS. Numbers in docs/VERIFICATION.md ("LF-S on curved bodies"). Label
// verification; 4 s and 8 s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "io/CaseReader.hpp"
#include "pipeline/CaseModels.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/TransferSetup.hpp"
#include "support/TempDir.hpp"
#include "support/TestSupport.hpp"

namespace flexwave {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct MethodErrors {
  double worst = 0;  // over fields and periods
  // RMS over the structural nodes of p - p_pure, relative to the RMS of p_pure, worst field.
  double pressure_departure = 0;
};

struct CurvedResult {
  MethodErrors pure, gf_s, gf_f, lf_s;
};

CurvedResult check_case(const std::string& name, const std::vector<double>& periods) {
  const CaseSpec c = read_case(test::source_dir() / "cases" / name);
  const test::TempDir out_tmp("curved-" + name);
  const std::filesystem::path& out = out_tmp.path();
  Log log(true);
  ModesStageOptions mo;
  mo.write_mode_shapes = false;
  const ModesOutcome m = run_modes_stage(c, out, log, mo);
  TransferSetup base = build_mode_transfer(c, m, log);
  const SurfaceMesh& s = m.model.mesh;
  const double half =
      0.5 * (s.nodes.colwise().maxCoeff() - s.nodes.colwise().minCoeff()).maxCoeff();
  const PanelSolver solver = build_panel_solver(c, base.fluid);
  std::vector<double> headings;
  for (double h : c.headings_deg) headings.push_back(h * kPi / 180.0);
  const int nm = static_cast<int>(base.mode_normals.cols());
  const int nh = static_cast<int>(headings.size());

  CurvedResult res;
  std::unique_ptr<PressureMapping> transfers[4];
  MethodErrors* errors[4] = {&res.pure, &res.gf_s, &res.gf_f, &res.lf_s};
  const PressureMethod methods[4] = {PressureMethod::pure, PressureMethod::gf_s,
                                     PressureMethod::gf_f, PressureMethod::lf_s};
  for (int k = 0; k < 4; ++k) {
    CaseSpec cm = c;
    cm.smoothing.method = methods[k];
    add_pressure_transfer(cm, m, base, log);
    transfers[k] = std::move(base.pressure);
  }
  for (double period : periods) {
    const double omega = 2 * kPi / period;
    const FrequencyResult f = solver.solve(omega, base.mode_normals, headings);
    Eigen::MatrixXcd p(base.fluid.element_count(), nm + nh);
    const std::complex<double> iwr(0.0, omega * c.water_density);
    p.leftCols(nm) = iwr * f.radiation_potential;
    p.rightCols(nh) = iwr * (f.incident_potential + f.scattered_potential);
    Eigen::MatrixXcd p_pure;
    for (int k = 0; k < 4; ++k) {
      const PressureMappingResult r = transfers[k]->apply(p);
      Eigen::MatrixXcd ff = r.fluid_forces, fs = r.structure_forces;
      for (int i = 3; i < nm && i < 6; ++i) {
        ff.row(i) /= half;
        fs.row(i) /= half;
      }
      const double largest = ff.cwiseAbs().maxCoeff();
      for (int fld = 0; fld < nm + nh; ++fld) {
        const double ref = ff.col(fld).cwiseAbs().maxCoeff();
        if (ref < 1e-6 * largest) continue;
        const double e = (fs.col(fld) - ff.col(fld)).cwiseAbs().maxCoeff() / ref;
        errors[k]->worst = std::max(errors[k]->worst, e);
      }
      if (k == 0) p_pure = r.node_pressure;
      for (int fld = 0; fld < nm + nh; ++fld) {
        const double ref = p_pure.col(fld).norm();
        if (ref <= 0 || ff.col(fld).cwiseAbs().maxCoeff() < 1e-6 * largest) continue;
        const double dep = (r.node_pressure.col(fld) - p_pure.col(fld)).norm() / ref;
        errors[k]->pressure_departure = std::max(errors[k]->pressure_departure, dep);
      }
    }
  }
  for (int k = 0; k < 4; ++k)
    std::printf(
        "%s, %s: generalized forces worst %.3f %%, nodal pressures off pure smoothing by "
        "up to %.1f %%\n",
        name.c_str(), case_name(methods[k]), 100 * errors[k]->worst,
        100 * errors[k]->pressure_departure);
  return res;
}

void expect_lfs_best(const CurvedResult& r) {
  EXPECT_LT(r.lf_s.worst, 0.02);
  EXPECT_GT(r.pure.worst, 2 * r.lf_s.worst);
  EXPECT_GT(r.gf_f.worst, 2 * r.lf_s.worst);
  EXPECT_LT(r.gf_s.worst, 1e-8);  // exact by construction...
  // ...by a field far from the smooth one (GF-F, which ties the energy on the fluid mesh only,
  // stays within 5 % RMS of it). LF-S departs as far: it cancels the same spurious moments,
  // patch by patch (docs/VERIFICATION.md); printed, not bounded.
  EXPECT_LT(r.gf_f.pressure_departure, 0.05);
  EXPECT_GT(r.gf_s.pressure_departure, 0.2);
}

}  // namespace

TEST(CurvedTransfer, HemisphereLfsWithinTwoPercent) {
  expect_lfs_best(check_case("hemisphere", {6.0, 10.0, 18.0}));
}

TEST(CurvedTransfer, HalfCylinderLfsWithinTwoPercent) {
  expect_lfs_best(check_case("halfcylinder", {6.0, 10.0, 18.0}));
}

}  // namespace flexwave
