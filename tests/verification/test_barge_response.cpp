// The flexible barge end to end (issue 6): dry modes, hydrostatic stiffness, modes to the fluid
// mesh, panel solution for every mode and heading, LF-S pressures back to the structure and the
// equations of motion on the fluid and the structural path, at four periods and three headings of
// the seed's range (the full 33 x 4 run is `flexwave run`; docs/VERIFICATION.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "io/CaseReader.hpp"
#include "pipeline/DefaultCase.hpp"
#include "pipeline/HydrostaticsStage.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/ResponseStage.hpp"
#include "support/TempDir.hpp"
#include "support/TestSupport.hpp"

namespace {

struct BargeRun {
  flexwave::CaseSpec c;
  flexwave::ModesOutcome modes;
  flexwave::ResponseOutcome response;
};

const BargeRun& barge_run() {
  static const BargeRun run = [] {
    BargeRun r;
    r.c = flexwave::parse_case(flexwave::default_case_toml(), "barge/case.toml",
                               flexwave::test::source_dir());
    r.c.periods = {3.0, 5.5, 8.0, 18.0};
    r.c.headings_deg = {0.0, 30.0, 90.0};
    const flexwave::test::TempDir out_tmp("barge-response");
    const std::filesystem::path& out = out_tmp.path();
    flexwave::Log log(true);
    flexwave::ModesStageOptions mo;
    mo.write_mode_shapes = false;
    r.modes = flexwave::run_modes_stage(r.c, out, log, mo);
    const flexwave::HydrostaticsOutcome h =
        flexwave::run_hydrostatics_stage(r.c, r.modes, out, log);
    flexwave::ResponseInput in;
    in.mass = r.modes.modes.modal_mass;
    in.stiffness = r.modes.modes.modal_stiffness;
    in.restoring = h.stiffness;
    in.structural_damping = Eigen::MatrixXd::Zero(in.mass.rows(), in.mass.cols());
    r.response = flexwave::run_response_stage(r.c, r.modes, in, out, log);
    return r;
  }();
  return run;
}

}  // namespace

TEST(BargeResponse, EveryPeriodSolvedAndThePathsAgree) {
  const BargeRun& r = barge_run();
  EXPECT_EQ(r.response.failed, 0);
  const flexwave::ResponsePathDifferences& d = r.response.summary.path_difference;
  std::printf(
      "fluid vs structural path: normal coordinates %.3f %%, excitation %.3f %%, A %.3f %%\n",
      100 * d.normal_coordinates.worst_relative, 100 * d.excitation.worst_relative,
      100 * d.added_mass_over_diagonal);
  // Issue 6: within 3 % wherever the response is above 5 % of its peak.
  EXPECT_LT(d.normal_coordinates.worst_relative, 0.03);
  EXPECT_LT(d.added_mass_over_diagonal, 0.01);
  // The mode transfer carries the rigid modes exactly (linear fields on plane patches); the
  // pipeline then uses their exact values.
  for (double e : r.response.summary.transfer.rigid_mode_normal_error) EXPECT_LT(e, 1e-6);
}

// Recovery at the seed's output points and the wet natural frequencies (fluid-path A(omega)).
TEST(BargeResponse, OutputPointsAndWetFrequencies) {
  const BargeRun& r = barge_run();
  const flexwave::ResponsePathDifferences& d = r.response.summary.path_difference;
  EXPECT_LT(d.displacements.worst_relative, 0.03);
  EXPECT_LT(d.stresses.worst_relative, 0.03);
  ASSERT_EQ(r.response.summary.output_points.size(), 3u);
  for (const flexwave::OutputPointRecord& p : r.response.summary.output_points) {
    EXPECT_DOUBLE_EQ(p.distance_m, 0.0);  // the points are mesh nodes
  }
  // Long head waves: the bottom at midship follows the wave (uz -> 1 m/m).
  const auto& f = r.response.frequencies.back();
  EXPECT_NEAR(std::abs(f.fluid.displacement(3 * 1 + 2, 0)), 1.0, 0.02);
  int flexible = 0;
  for (const flexwave::WetFrequencyRecord& w : r.response.summary.wet_frequencies) {
    EXPECT_TRUE(w.converged) << "mode " << w.mode << " (" << w.type << "), wet " << w.wet_hz
                             << " Hz";
    if (w.dry_hz > 0) ++flexible;
  }
  EXPECT_EQ(flexible, 4);
}

// Head seas on a barge symmetric about y = 0: no sway, roll, yaw, twist or horizontal bending.
TEST(BargeResponse, HeadSeasExciteOnlyTheSymmetricModes) {
  const BargeRun& r = barge_run();
  const nlohmann::json types = r.modes.summary.mode_types;
  for (const auto& f : r.response.frequencies) {
    ASSERT_TRUE(f.solved);
    for (const auto* p : {&f.fluid, &f.structure}) {
      const double scale = p->response.col(0).cwiseAbs().maxCoeff();
      for (int j = 0; j < p->response.rows(); ++j) {
        const std::string t = types[static_cast<std::size_t>(j)].get<std::string>();
        const bool antisymmetric =
            j == 1 || j == 3 || j == 5 || t.rfind("twist", 0) == 0 || t.rfind("horizontal", 0) == 0;
        if (antisymmetric) {
          EXPECT_LT(std::abs(p->response(j, 0)), 1e-8 * scale) << t << " T " << f.period;
        }
      }
    }
  }
}

// At the longest period the barge follows the wave: heave -> 1 m/m, pitch -> the wave slope k.
TEST(BargeResponse, LongWavesHeaveOneAndPitchTheWaveSlope) {
  const BargeRun& r = barge_run();
  const auto& f = r.response.frequencies.back();
  ASSERT_DOUBLE_EQ(f.period, 18.0);
  const double k = f.omega * f.omega / r.c.gravity;
  for (const auto* p : {&f.fluid, &f.structure}) {
    const double heave = std::abs(p->response(2, 0)), pitch = std::abs(p->response(4, 0));
    std::printf("T = 18 s head seas: heave %.4f m/m, pitch / k %.4f\n", heave, pitch / k);
    EXPECT_NEAR(heave, 1.0, 0.01);
    EXPECT_NEAR(pitch / k, 1.0, 0.03);
    // Beam seas: heave 1, roll the wave slope too (B = 7.3 m against a 505 m wave).
    EXPECT_NEAR(std::abs(p->response(2, 2)), 1.0, 0.01);
    EXPECT_NEAR(std::abs(p->response(3, 2)) / k, 1.0, 0.05);
  }
}
