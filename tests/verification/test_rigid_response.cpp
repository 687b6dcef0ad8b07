// The rigid box of the seed's chapter 4 through `flexwave run`'s stages: six rigid modes, the
// classical restoring matrix, the structural path through the LF-S pressures on the 48-quad
// structural mesh (seed figure 4.5: structural-path RAOs within 2 % of the fluid path); the
// hemisphere and the half-cylinder the same way (seed figures 4.15 and 4.11), on their faceted
// structural meshes with LF-S energy patches of whole structural elements.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hydrostatics/ClassicalRestoring.hpp"
#include "io/CaseReader.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/ResponseStage.hpp"
#include "support/TestSupport.hpp"

namespace {

// Runs the case's modes and response stages; returns the response summary.
nlohmann::json rigid_response(const std::string& name) {
  const flexwave::CaseSpec c = flexwave::read_case(flexwave::test::source_dir() / "cases" / name);
  const auto out = flexwave::test::fresh_temp_dir(name + "-response");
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
  return r.summary;
}

}  // namespace

TEST(RigidResponse, BoxStructuralPathWithinTwoPercentOfTheFluidPath) {
  const nlohmann::json summary = rigid_response("box");
  const auto& d = summary["path_difference"];
  const double q = d["normal_coordinates"]["worst_relative"].get<double>();
  const double a = d["added_mass_over_diagonal"].get<double>();
  std::printf("box: fluid vs structural path, RAOs %.3f %%, A %.3f %%\n", 100 * q, 100 * a);
  EXPECT_LT(q, 0.02);
  EXPECT_LT(a, 0.02);
}

// Curved bodies: the RAOs (every mode above 5 % of its peak) within 2 %. A, B and the exciting
// forces are not asserted here: their worst entries are quantities that vanish on the exact body
// (roll and pitch about the sphere's centre, the half-cylinder's roll about its axis), whose
// fluid-mesh values are discretisation residues (docs/VERIFICATION.md, "LF-S on curved bodies").
TEST(RigidResponse, HemisphereStructuralPathRaosWithinTwoPercent) {
  const double q =
      rigid_response("hemisphere")["path_difference"]["normal_coordinates"]["worst_relative"]
          .get<double>();
  std::printf("hemisphere: fluid vs structural path, RAOs %.3f %%\n", 100 * q);
  EXPECT_LT(q, 0.02);
}

TEST(RigidResponse, HalfCylinderStructuralPathRaosWithinTwoPercent) {
  const double q =
      rigid_response("halfcylinder")["path_difference"]["normal_coordinates"]["worst_relative"]
          .get<double>();
  std::printf("half-cylinder: fluid vs structural path, RAOs %.3f %%\n", 100 * q);
  EXPECT_LT(q, 0.02);
}
