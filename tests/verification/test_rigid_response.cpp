// The rigid box of the seed's chapter 4 through `flexwave run`'s stages: six rigid modes, the
// classical restoring matrix, the structural path through the LF-S pressures on the 48-quad
// structural mesh (seed figure 4.5: structural-path RAOs within 2 % of the fluid path); the
// hemisphere and the half-cylinder the same way (seed figures 4.15 and 4.11), on their faceted
// structural meshes with LF-S energy patches of whole structural elements. And the seed's section
// 4.4: the rigid modes transferred from the structural nodes to the fluid panels (the mode
// transfer of the flexible cases) give the fluid path's RAOs of the exact rigid modes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "hydrostatics/ClassicalRestoring.hpp"
#include "io/CaseReader.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/ResponseStage.hpp"
#include "support/TempDir.hpp"
#include "support/TestSupport.hpp"

namespace {

// Runs the case's modes and response stages.
flexwave::ResponseOutcome rigid_outcome(const std::string& name, bool transfer_rigid_modes = false,
                                        bool mixed_precision_lu = true) {
  flexwave::CaseSpec c = flexwave::read_case(flexwave::test::source_dir() / "cases" / name);
  c.smoothing.transfer_rigid_modes = transfer_rigid_modes;
  c.fluid_mixed_precision_lu = mixed_precision_lu;
  const flexwave::test::TempDir out_tmp(name +
                                        (transfer_rigid_modes ? "-transferred" : "-response"));
  const std::filesystem::path& out = out_tmp.path();
  flexwave::Log log(true);
  flexwave::ModesStageOptions mo;
  mo.write_mode_shapes = false;
  const flexwave::ModesOutcome m = flexwave::run_modes_stage(c, out, log, mo);
  flexwave::ClassicalRestoringInput ri;
  ri.displaced = m.displaced;
  ri.mass = m.mass.mass;
  ri.centre_of_gravity = m.mass.centre_of_gravity;
  ri.water_density = c.water_density;
  ri.gravity = c.gravity;
  flexwave::ResponseInput in;
  in.mass = m.modes.modal_mass;
  in.stiffness = m.modes.modal_stiffness;
  in.restoring = flexwave::classical_restoring(ri);
  in.structural_damping = Eigen::MatrixXd::Zero(6, 6);
  flexwave::ResponseOutcome r = flexwave::run_response_stage(c, m, in, out, log);
  EXPECT_EQ(r.failed, 0);
  return r;
}

// Returns the response summary.
flexwave::ResponseSummary rigid_response(const std::string& name) {
  return rigid_outcome(name).summary;
}

// The seed's comparison of the coefficients (its table of chapter 4: LF-S within 2.1 %, 2.1 %
// and 3.3 % of the fluid mesh): structural against fluid path, every entry of A and B and every
// exciting force, with the rotations (modes 4-6, about the origin) taken per unit displacement at
// `half_extent` so that every entry has the unit of a translation's, relative to the largest
// diagonal entry of the period (A, B) or the largest force of the period and heading (F). This
// counts the moments that vanish on the exact body (about the sphere's centre, the cylinder's
// axis) at their size instead of against their own discretisation residue.
struct CoefficientDifference {
  double added_mass = 0, damping = 0, excitation = 0;
};

CoefficientDifference coefficient_difference(const flexwave::ResponseOutcome& r,
                                             double half_extent) {
  CoefficientDifference d;
  for (const auto& f : r.frequencies) {
    const int n = static_cast<int>(f.fluid.added_mass.rows());
    Eigen::VectorXd s = Eigen::VectorXd::Ones(n);
    for (int i = 3; i < std::min(n, 6); ++i) s(i) = 1.0 / half_extent;
    const auto scaled = [&](const Eigen::MatrixXd& m) {
      return Eigen::MatrixXd(s.asDiagonal() * m * s.asDiagonal());
    };
    const auto worst = [&](const Eigen::MatrixXd& fl, const Eigen::MatrixXd& st) {
      const Eigen::MatrixXd a = scaled(fl), b = scaled(st);
      return (b - a).cwiseAbs().maxCoeff() / a.diagonal().cwiseAbs().maxCoeff();
    };
    d.added_mass = std::max(d.added_mass, worst(f.fluid.added_mass, f.structure.added_mass));
    d.damping = std::max(d.damping, worst(f.fluid.damping, f.structure.damping));
    const Eigen::MatrixXcd a = s.asDiagonal() * f.fluid.excitation,
                           b = s.asDiagonal() * f.structure.excitation;
    for (int h = 0; h < a.cols(); ++h)
      d.excitation = std::max(d.excitation, (b.col(h) - a.col(h)).cwiseAbs().maxCoeff() /
                                                a.col(h).cwiseAbs().maxCoeff());
  }
  return d;
}

// The summary's `path_difference.at_unit_displacement` (rotations at the fluid mesh's half-extent,
// 45 m on all three bodies) must be this computation's, done here again independently.
void expect_coefficients_within_two_percent(const std::string& name) {
  const flexwave::ResponseOutcome r = rigid_outcome(name);
  const flexwave::UnitDisplacementDifference& u = r.summary.path_difference.at_unit_displacement;
  const double arm = u.rotation_arm_m;
  EXPECT_NEAR(arm, 45.0, 0.5);
  const CoefficientDifference d = coefficient_difference(r, arm);
  std::printf("%s: structural vs fluid path, A %.3f %%, B %.3f %%, F %.3f %% (rotations at %g m)\n",
              name.c_str(), 100 * d.added_mass, 100 * d.damping, 100 * d.excitation, arm);
  EXPECT_NEAR(u.added_mass, d.added_mass, 1e-12);
  EXPECT_NEAR(u.damping, d.damping, 1e-12);
  EXPECT_NEAR(u.excitation, d.excitation, 1e-12);
  EXPECT_LT(d.added_mass, 0.02);
  EXPECT_LT(d.damping, 0.02);
  EXPECT_LT(d.excitation, 0.02);
}

// Seed section 4.4: the fluid path's RAOs with the rigid modes transferred to the panels against
// those with the exact rigid modes, per mode and heading over the periods: where the exact RAO is
// above 5 % of its peak, max |q_transferred - q_exact| / |q_exact| (the summary's path-difference
// rule); series zero by symmetry (peak below 1e-6 of the largest) skipped. The two runs share
// the mass and the classical restoring matrix, so the difference is the transfer's alone, through
// A, B and the exciting forces. Returns the worst; prints every series' worst.
double transferred_mode_difference(const std::string& name, bool mixed_precision_lu = true) {
  const flexwave::ResponseOutcome e = rigid_outcome(name, false, mixed_precision_lu);
  const flexwave::ResponseOutcome t = rigid_outcome(name, true, mixed_precision_lu);
  EXPECT_TRUE(t.summary.transfer.rigid_modes_transferred);
  // psi . n of the transferred modes on the panels: the translations (constants) reproduced to
  // round-off, the rotations within 1 % (per unit displacement at the half-extent).
  const Eigen::VectorXd& err = t.summary.transfer.rigid_mode_normal_error;
  EXPECT_EQ(err.size(), 6);
  for (Eigen::Index j = 0; j < err.size(); ++j)
    EXPECT_LT(err(j), j < 3 ? 1e-6 : 1e-2) << name << " mode " << j + 1;
  EXPECT_EQ(e.frequencies.size(), t.frequencies.size());
  const auto& f0 = e.frequencies.front().fluid.response;
  const int nm = static_cast<int>(f0.rows()), nh = static_cast<int>(f0.cols());
  double largest = 0;
  for (const auto& f : e.frequencies)
    largest = std::max(largest, f.fluid.response.cwiseAbs().maxCoeff());
  double worst = 0;
  const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int h = 0; h < nh; ++h)
    for (int j = 0; j < nm; ++j) {
      double peak = 0;
      for (const auto& f : e.frequencies) peak = std::max(peak, std::abs(f.fluid.response(j, h)));
      if (peak <= 1e-6 * largest) continue;
      double series = 0, at = 0;
      for (std::size_t k = 0; k < e.frequencies.size(); ++k) {
        const std::complex<double> a = e.frequencies[k].fluid.response(j, h);
        const std::complex<double> b = t.frequencies[k].fluid.response(j, h);
        if (std::abs(a) < 0.05 * peak) continue;
        const double d = std::abs(b - a) / std::abs(a);
        if (d > series) {
          series = d;
          at = e.frequencies[k].period;
        }
      }
      std::printf("%s, heading %d, %s: transferred vs exact rigid modes %.2e (T = %.0f s)\n",
                  name.c_str(), h, names[j], series, at);
      worst = std::max(worst, series);
    }
  return worst;
}

}  // namespace

TEST(RigidResponse, BoxStructuralPathWithinTwoPercentOfTheFluidPath) {
  const flexwave::ResponseSummary summary = rigid_response("box");
  const flexwave::ResponsePathDifferences& d = summary.path_difference;
  const double q = d.normal_coordinates.worst_relative;
  const double a = d.added_mass_over_diagonal;
  std::printf("box: fluid vs structural path, RAOs %.3f %%, A %.3f %%\n", 100 * q, 100 * a);
  EXPECT_LT(q, 0.02);
  EXPECT_LT(a, 0.02);
}

// Curved bodies: the RAOs (every mode above 5 % of its peak) within 2 %. A, B and the exciting
// forces are not asserted here: their worst entries are quantities that vanish on the exact body
// (roll and pitch about the sphere's centre, the half-cylinder's roll about its axis), whose
// fluid-mesh values are discretisation residues (docs/VERIFICATION.md, "LF-S on curved bodies").
TEST(RigidResponse, HemisphereStructuralPathRaosWithinTwoPercent) {
  const double q = rigid_response("hemisphere").path_difference.normal_coordinates.worst_relative;
  std::printf("hemisphere: fluid vs structural path, RAOs %.3f %%\n", 100 * q);
  EXPECT_LT(q, 0.02);
}

TEST(RigidResponse, HalfCylinderStructuralPathRaosWithinTwoPercent) {
  const double q = rigid_response("halfcylinder").path_difference.normal_coordinates.worst_relative;
  std::printf("half-cylinder: fluid vs structural path, RAOs %.3f %%\n", 100 * q);
  EXPECT_LT(q, 0.02);
}

// The seed's section 4.4 (figures 4.16, 4.17): RAOs with the rigid modes transferred from the
// structure (1:1 smoothing mesh, the cases' displacement penalties) within 1 % of the exact ones.
// The box's flat patches carry rigid (linear) fields exactly (seed 4.4.1: "identical"); what is
// left is round-off through the smoothing system, whose 57 data nodes on 5 faces leave most of
// the work to beta = 1e-7 (psi . n within 1.1e-8 of exact on the panels; RAOs 6.4e-8).
TEST(RigidResponse, BoxTransferredRigidModesGiveTheExactRaos) {
  EXPECT_LT(transferred_mode_difference("box", false), 1e-6);
}

TEST(RigidResponse, HemisphereTransferredRigidModesWithinOnePercent) {
  EXPECT_LT(transferred_mode_difference("hemisphere"), 0.01);
}

TEST(RigidResponse, HalfCylinderTransferredRigidModesWithinOnePercent) {
  EXPECT_LT(transferred_mode_difference("halfcylinder"), 0.01);
}

// LF-S added mass, damping and exciting forces within 2 % of the fluid mesh's on the three rigid
// cases (seed: 2.1 %, 2.1 %, 3.3 %).
TEST(RigidResponse, BoxCoefficientsWithinTwoPercent) {
  expect_coefficients_within_two_percent("box");
}

TEST(RigidResponse, HemisphereCoefficientsWithinTwoPercent) {
  expect_coefficients_within_two_percent("hemisphere");
}

TEST(RigidResponse, HalfCylinderCoefficientsWithinTwoPercent) {
  expect_coefficients_within_two_percent("halfcylinder");
}
