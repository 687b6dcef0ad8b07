// `flexwave check` (cli/commands/CheckCommand.hpp): the mesh checks on good and bad meshes (flipped
// panels, inward normals, holes, panels above the water, degenerate and stretched panels, too few
// panels per wavelength, a shell in two parts) and the case checks on the case directories. The
// effective settings and the template: test_case_schema.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "cli/commands/CheckCommand.hpp"
#include "core/generators/BoxGenerator.hpp"
#include "io/CaseReader.hpp"
#include "solver/fluid/DeepWaterGreenFunction.hpp"
#include "support/TestSupport.hpp"

namespace flexwave {
namespace {

using ::testing::HasSubstr;

// The items of one level, joined.
std::string items(const CheckReport& r, CheckLevel level) {
  std::string s;
  for (const CheckItem& i : r.items)
    if (i.level == level) s += i.topic + ": " + i.text + "\n";
  return s;
}

SurfaceMesh box_surface(double size = 11.25) {
  BoxGeometry b;
  b.length = 90;
  b.beam = 90;
  b.draft = 40;
  return generate_box_surface(b, size);
}

const std::vector<double> kPeriods{8.0, 18.0};  // lambda(8 s) = 99.9 m: 8.9 panels of 11.25 m
constexpr double kG = 9.80665;
const DeepWaterGreenFunction kDeep;

TEST(CheckFluidMesh, TheGeneratedBoxPasses) {
  CheckReport r;
  check_fluid_mesh(box_surface(), kPeriods, kG, kDeep, r);
  EXPECT_TRUE(r.passed()) << r.text();
  EXPECT_EQ(r.count(CheckLevel::warning), 0) << r.text();
  // The enclosed volume is the box's, the waterline its perimeter.
  EXPECT_THAT(items(r, CheckLevel::info), HasSubstr("enclosed volume 324000 m^3"));
  EXPECT_THAT(items(r, CheckLevel::info), HasSubstr("length 360 m"));
  EXPECT_THAT(items(r, CheckLevel::info), HasSubstr("8.9 panels per wavelength"));
  // The seed's shortest period, 6 s: lambda = 56.2 m, 5.0 panels of 11.25 m per wavelength.
  CheckReport six;
  check_fluid_mesh(box_surface(), {6.0}, kG, kDeep, six);
  EXPECT_TRUE(six.passed());
  EXPECT_THAT(items(six, CheckLevel::warning), HasSubstr("5.0 panels per wavelength"));
}

TEST(CheckFluidMesh, OneFlippedPanel) {
  SurfaceMesh m = box_surface();
  std::reverse(m.elements[7].nodes.begin(), m.elements[7].nodes.begin() + 4);
  CheckReport r;
  check_fluid_mesh(m, kPeriods, kG, kDeep, r);
  EXPECT_FALSE(r.passed());
  EXPECT_THAT(items(r, CheckLevel::error), HasSubstr("4 edges shared by panels of opposite "
                                                     "orientation, the first at element"));
}

TEST(CheckFluidMesh, AllNormalsInward) {
  SurfaceMesh m = box_surface();
  for (MeshElement& e : m.elements) std::reverse(e.nodes.begin(), e.nodes.begin() + 4);
  CheckReport r;
  check_fluid_mesh(m, kPeriods, kG, kDeep, r);
  EXPECT_THAT(items(r, CheckLevel::error), HasSubstr("the normals point into the body"));
  EXPECT_THAT(items(r, CheckLevel::error), testing::Not(HasSubstr("opposite orientation")));
}

TEST(CheckFluidMesh, AHoleBelowTheWaterline) {
  SurfaceMesh m = box_surface();
  // Drop a bottom panel (the bottom is at z = -40: every one of its edges is below the water).
  const auto it = std::find_if(m.elements.begin(), m.elements.end(), [&](const MeshElement& e) {
    return m.nodes(e.nodes[0], 2) < -39.9 && m.nodes(e.nodes[1], 2) < -39.9 &&
           m.nodes(e.nodes[2], 2) < -39.9;
  });
  ASSERT_NE(it, m.elements.end());
  m.elements.erase(it);
  CheckReport r;
  check_fluid_mesh(m, kPeriods, kG, kDeep, r);
  EXPECT_THAT(items(r, CheckLevel::error), HasSubstr("open edges below the waterline"));
}

TEST(CheckFluidMesh, PanelsAboveTheWater) {
  SurfaceMesh m = box_surface();
  m.nodes.col(2).array() += 5.0;
  CheckReport r;
  check_fluid_mesh(m, kPeriods, kG, kDeep, r);
  EXPECT_THAT(items(r, CheckLevel::error), HasSubstr("nodes above the still-water plane"));
  // The rim is now at z = 5: its edges are open edges off the waterline.
  EXPECT_THAT(items(r, CheckLevel::error), HasSubstr("open edges below the waterline"));
}

TEST(CheckFluidMesh, DegenerateAndStretchedPanels) {
  SurfaceMesh m = box_surface();
  // Collapse one quad onto a line: corner 2 onto corner 1 and corner 3 onto corner 0.
  MeshElement& e = m.elements[3];
  m.nodes.row(e.nodes[2]) = m.nodes.row(e.nodes[1]);
  m.nodes.row(e.nodes[3]) = m.nodes.row(e.nodes[0]);
  CheckReport r;
  check_fluid_mesh(m, kPeriods, kG, kDeep, r);
  EXPECT_THAT(items(r, CheckLevel::error), HasSubstr("degenerate panels (zero area)"));
  // A thin strip: a box mesh squeezed 40 times along x.
  SurfaceMesh thin = box_surface();
  thin.nodes.col(0) /= 40.0;
  CheckReport t;
  check_fluid_mesh(thin, kPeriods, kG, kDeep, t);
  EXPECT_THAT(items(t, CheckLevel::warning), HasSubstr("with aspect ratio above 10"));
}

TEST(CheckFluidMesh, TooFewPanelsPerWavelength) {
  CheckReport r;
  check_fluid_mesh(box_surface(22.5), {7.0}, kG, kDeep, r);  // lambda 76 m, panels 22.5 m
  EXPECT_TRUE(r.passed());
  EXPECT_THAT(items(r, CheckLevel::warning), HasSubstr("panels per wavelength, fewer than 6"));
  EXPECT_THAT(items(r, CheckLevel::warning),
              HasSubstr("shortest wavelength 76.4781 m (T = 7 s, deep water): 3.4 panels"));
  // Below 2 panels per wavelength the solution is meaningless: an error (the hard limit that
  // every solving command applies, pipeline/SizeEstimate.hpp).
  CheckReport hard;
  check_fluid_mesh(box_surface(22.5), {3.0}, kG, kDeep, hard);  // lambda 14 m
  EXPECT_FALSE(hard.passed());
  EXPECT_THAT(items(hard, CheckLevel::error),
              HasSubstr("shortest wavelength 14.047 m (T = 3 s, deep water): 0.6 panels per "
                        "wavelength, fewer than 2"));
}

TEST(CheckStructuralMesh, TwoUnconnectedParts) {
  SurfaceMesh m = box_surface(22.5);
  CheckReport ok;
  check_structural_mesh(m, ok);
  EXPECT_TRUE(ok.passed()) << ok.text();
  EXPECT_THAT(items(ok, CheckLevel::info), HasSubstr("one connected shell"));
  // A copy of the box beside it, sharing no node.
  SurfaceMesh two = m;
  const int n = m.node_count();
  two.nodes.conservativeResize(2 * n, 3);
  two.nodes.bottomRows(n) = m.nodes;
  two.nodes.bottomRows(n).col(0).array() += 200.0;
  for (MeshElement e : m.elements) {
    for (int k = 0; k < e.node_count(); ++k) e.nodes[static_cast<std::size_t>(k)] += n;
    two.elements.push_back(e);
  }
  CheckReport r;
  check_structural_mesh(two, r);
  EXPECT_THAT(items(r, CheckLevel::error),
              HasSubstr("the shell falls into 2 unconnected parts (elements per part: 48, 48)"));
}

// The rigid cases (the flexible barge and cylinder assemble large shell models: e2e.check_*).
TEST(CheckCase, RigidCaseDirectoriesPass) {
  for (const std::string name : {"box", "box_imported", "halfcylinder", "hemisphere"}) {
    const CaseSpec c = read_case(test::source_dir() / "cases" / name);
    const CheckReport r = check_case(c);
    EXPECT_TRUE(r.passed()) << name << "\n" << r.text();
    EXPECT_THAT(items(r, CheckLevel::info), HasSubstr("weight/buoyancy")) << name;
    EXPECT_THAT(items(r, CheckLevel::info), HasSubstr("wetted structural nodes on")) << name;
  }
}

TEST(CheckCase, AnImbalancedCaseFails) {
  CaseSpec c = read_case(test::source_dir() / "cases/box");
  c.rigid_body.mass = 1.1 * 1025.0 * 90 * 90 * 40;
  const CheckReport r = check_case(c);
  EXPECT_FALSE(r.passed());
  EXPECT_THAT(items(r, CheckLevel::error), HasSubstr("weight/buoyancy"));
  c.hydrostatics.accept_imbalance = true;
  EXPECT_TRUE(check_case(c).passed());
}

TEST(CheckCase, PatchesThatMissTheMesh) {
  CaseSpec c = read_case(test::source_dir() / "cases/box_imported");
  c.patches[0].draft = 30.0;  // the box's bottom is at -40 m
  const CheckReport r = check_case(c);
  EXPECT_FALSE(r.passed());
  EXPECT_THAT(items(r, CheckLevel::error), HasSubstr("largest projection distance"));
}

}  // namespace
}  // namespace flexwave
