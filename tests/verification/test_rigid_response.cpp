// The rigid box of the seed's chapter 4 through `flexwave run`'s stages: six rigid modes, the
// classical restoring matrix, the structural path through the LF-S pressures on the 48-quad
// structural mesh (seed figure 4.5: structural-path RAOs within 2 % of the fluid path).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hydrostatics/ClassicalRestoring.hpp"
#include "io/CaseReader.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/ResponseStage.hpp"
#include "support/TestSupport.hpp"

TEST(RigidResponse, BoxStructuralPathWithinTwoPercentOfTheFluidPath) {
  const flexwave::CaseSpec c = flexwave::read_case(flexwave::test::source_dir() / "cases" / "box");
  const auto out = flexwave::test::fresh_temp_dir("box-response");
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
  const flexwave::ResponseOutcome r = flexwave::run_response_stage(c, m, in, out, log);
  EXPECT_EQ(r.failed, 0);
  const auto& d = r.summary["path_difference"];
  const double q = d["normal_coordinates"]["worst_relative"].get<double>();
  const double a = d["added_mass_over_diagonal"].get<double>();
  std::printf("box: fluid vs structural path, RAOs %.3f %%, A %.3f %%\n", 100 * q, 100 * a);
  EXPECT_LT(q, 0.02);
  EXPECT_LT(a, 0.02);
}
