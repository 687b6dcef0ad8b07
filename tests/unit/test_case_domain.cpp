// The parametric domain of a case's wetted surface (pipeline/CaseDomain.hpp): the flexible
// cylinder's segment ends (transfer/SegmentEndPatch.hpp), every case directory's domain, and the
// checks of [[patches]] against the generator, each bad entry an InputError naming the case
// file, the entry and the fix.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/Error.hpp"
#include "core/generators/CylinderGenerator.hpp"
#include "io/CaseReader.hpp"
#include "pipeline/CaseDomain.hpp"
#include "support/TestSupport.hpp"
#include "transfer/CylinderPatch.hpp"
#include "transfer/SegmentEndPatch.hpp"

namespace flexwave {
namespace {

using testing::HasSubstr;

constexpr double kR = 3.6576, kDraft = 1.9507, kLength = 30.48;

CaseSpec read_case_dir(const std::string& name) {
  return read_case(test::source_dir() / "cases" / name / "case.toml");
}

// The message of the InputError that building c's domain throws ("" if none).
std::string domain_error(const CaseSpec& c) {
  try {
    build_parametric_domain(c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SegmentEndPatch, MapInverseJacobianAndCorners) {
  const double zc = kR - kDraft;
  const SegmentEndPatch p("end+x", {0, 0, zc}, kLength / 2, kR, 0.0, 1);
  const double phi_w = std::acos(zc / kR);
  EXPECT_NEAR(p.half_angle(), phi_w, 1e-15);
  EXPECT_NEAR(p.depth(), kDraft, 1e-15);
  EXPECT_NEAR(p.upper().x(), kR * phi_w, 1e-14);
  EXPECT_EQ(p.lower().y(), 0.0);
  const CylinderPatch shell("shell", {0, 0, zc}, kR, {-kLength / 2, -kR * phi_w},
                            {kLength / 2, kR * phi_w});
  double inv = 0, jac = 0, rim = 0, depth = 0;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j) {
      const Eigen::Vector2d st =
          p.lower() + Eigen::Vector2d(i / 8.0, j / 8.0).cwiseProduct(p.upper() - p.lower());
      const Eigen::Vector3d x = p.point(st);
      // On the end plane, inside the circle, below the water.
      EXPECT_NEAR(x.x(), kLength / 2, 1e-15);
      EXPECT_LE(std::hypot(x.y(), x.z() - zc), kR * (1 + 1e-14));
      EXPECT_LE(x.z(), 1e-15);
      if (i > 0 && i < 8) inv = std::max(inv, (p.inverse(x) - st).norm());
      const double e = 1e-6;
      Eigen::Matrix<double, 3, 2> fd;
      fd.col(0) =
          (p.point(st + Eigen::Vector2d(e, 0)) - p.point(st - Eigen::Vector2d(e, 0))) / (2 * e);
      fd.col(1) =
          (p.point(st + Eigen::Vector2d(0, e)) - p.point(st - Eigen::Vector2d(0, e))) / (2 * e);
      jac = std::max(jac, (fd - p.jacobian(st)).norm());
      // The rim t = D is the shell's edge x = L/2 point for point; the centre line's t is the
      // depth below the water.
      if (j == 8) rim = std::max(rim, (x - shell.point({kLength / 2, st.x()})).norm());
      if (i == 4) depth = std::max(depth, std::abs(x.z() + st.y()));
    }
  EXPECT_LT(inv, 1e-12 * kR);
  EXPECT_LT(jac, 1e-8);
  EXPECT_LT(rim, 1e-14 * kR);
  EXPECT_LT(depth, 1e-14 * kR);
  // The sides s = +-R phi_w collapse onto the waterline corners (y = +-y_w, z = 0): dX/dt = 0.
  const double yw = std::sqrt(kR * kR - zc * zc);
  for (double side : {-1.0, 1.0})
    for (double t : {0.0, 0.7, kDraft}) {
      const Eigen::Vector2d st(side * kR * phi_w, t);
      EXPECT_LT((p.point(st) - Eigen::Vector3d(kLength / 2, side * yw, 0)).norm(), 1e-14 * kR);
      EXPECT_LT(p.jacobian(st).col(1).norm(), 1e-14);
      EXPECT_TRUE(p.inverse(p.point(st)).allFinite());
    }
  EXPECT_EQ(p.normal({0, 1}), Eigen::Vector3d(1, 0, 0));
  // A point of the dry part of the end (above the water) is outside the patch.
  EXPECT_FALSE(p.project_clamped({kLength / 2, 0, 0.5}).inside);
  // The axis below the water, or the cut beyond the circle: no segment end.
  EXPECT_THROW(SegmentEndPatch("e", {0, 0, -0.1}, 0, kR, 0.0, 1), InputError);
  EXPECT_THROW(SegmentEndPatch("e", {0, 0, kR}, 0, kR, 0.0, 1), InputError);
  EXPECT_THROW(SegmentEndPatch("e", {0, 0, zc}, 0, kR, 0.0, 2), InputError);
  EXPECT_THROW(cylinder_segment_domain(kLength, kR, kR * 1.01), InputError);
}

// The cylinder's domain covers its meshes: the wetted structural nodes and every fluid panel's
// vertices lie on the patches, the centroids within the facets' sag.
TEST(CaseDomain, FlexibleCylinderDomainCoversItsMeshes) {
  const CaseSpec c = read_case_dir("cylinder");
  const ParametricDomain dom = build_parametric_domain(c);
  ASSERT_EQ(dom.patch_count(), 3);
  EXPECT_EQ(dom.patch(0).kind(), "cylinder");
  EXPECT_EQ(dom.patch(1).kind(), "segment_end");
  EXPECT_EQ(dom.patch(2).kind(), "segment_end");
  CylinderGeometry g;
  const SurfaceMesh fluid = generate_cylinder_fluid(g, 0.6096);
  const ParametricPoints v = dom.locate(fluid.nodes, 1e-9, "fluid node");
  EXPECT_LT(v.max_distance(), 1e-12);
  int on_ends = 0;
  for (int q = 0; q < v.size(); ++q) on_ends += v.patch[static_cast<std::size_t>(q)] > 0;
  EXPECT_GT(on_ends, 0);
  Eigen::MatrixX3d centroids(fluid.element_count(), 3);
  for (int e = 0; e < fluid.element_count(); ++e)
    centroids.row(e) = fluid.element_centroid(e).transpose();
  const double sag = 0.6096 * 0.6096 / (8 * kR);
  EXPECT_LT(dom.locate(centroids, 1.01 * sag, "fluid centroid").max_distance(), 1.01 * sag);
  // The end patches stop at the water: a point of the dry end is far from every patch.
  Eigen::MatrixX3d dry(1, 3);
  dry << kLength / 2, 0, 0.8;
  EXPECT_THROW(dom.locate(dry, 0.1, "dry point"), InputError);
}

TEST(CaseDomain, EveryCaseDirectoryBuilds) {
  const std::vector<std::pair<std::string, int>> cases{
      {"barge", 5}, {"box", 5}, {"cylinder", 3}, {"halfcylinder", 3}, {"hemisphere", 1}};
  for (const auto& [name, patches] : cases) {
    const CaseSpec c = read_case_dir(name);
    EXPECT_FALSE(c.patches.empty()) << name;
    EXPECT_EQ(build_parametric_domain(c).patch_count(), patches) << name;
    // No [[patches]]: the generator's default, the same domain.
    CaseSpec d = c;
    d.patches.clear();
    EXPECT_EQ(build_parametric_domain(d).patch_count(), patches) << name;
  }
}

TEST(CaseDomain, PatchesThatDisagreeWithTheGenerator) {
  const CaseSpec barge = read_case_dir("barge");
  const CaseSpec cyl = read_case_dir("cylinder");
  {  // A type the barge does not have.
    CaseSpec c = barge;
    c.patches[0].type = "cylinder";
    const std::string m = domain_error(c);
    EXPECT_THAT(m, HasSubstr("barge/case.toml, [[patches]] entry 1"));
    EXPECT_THAT(m, HasSubstr("type 'cylinder'"));
    EXPECT_THAT(
        m, HasSubstr("[[patches]] type = \"plane\", groups = [\"bottom\", \"side\", \"end\"]"));
    EXPECT_THAT(m, HasSubstr("remove the [[patches]] tables"));
  }
  {  // A group missing.
    CaseSpec c = barge;
    c.patches[0].groups = {"bottom", "side"};
    const std::string m = domain_error(c);
    EXPECT_THAT(m, HasSubstr("no entry covers the 'barge' structure's wetted group 'end'"));
  }
  {  // A group that is not wetted, and one given twice.
    CaseSpec c = barge;
    c.patches[0].groups.push_back("deck");
    EXPECT_THAT(domain_error(c), HasSubstr("group 'deck' is not a wetted group"));
    c = barge;
    c.patches.push_back(c.patches[0]);
    c.patches[1].groups = {"end"};
    EXPECT_THAT(domain_error(c), HasSubstr("entry 2: repeats group 'end'"));
  }
  {  // Groups split over two plane entries are fine.
    CaseSpec c = barge;
    c.patches.push_back(c.patches[0]);
    c.patches[0].groups = {"bottom"};
    c.patches[1].groups = {"side", "end"};
    EXPECT_EQ(domain_error(c), "");
  }
  {  // Cylinder: the shell on the polar patch.
    CaseSpec c = cyl;
    std::swap(c.patches[0].groups, c.patches[1].groups);
    const std::string m = domain_error(c);
    EXPECT_THAT(m, HasSubstr("puts group 'end' on a 'cylinder' patch"));
    EXPECT_THAT(m, HasSubstr("origin = [0, 0, 1.7069], axis = [1, 0, 0], radius = 3.6576"));
  }
  {  // Cylinder: the axis on the waterline (the half-cylinder's), a wrong radius, a vertical axis.
    CaseSpec c = cyl;
    c.patches[1].origin.z() = 0;
    EXPECT_THAT(domain_error(c), HasSubstr("entry 2: origin [0, 0, 0] is not on the 'cylinder' "
                                           "structure's axis through [0, 0, 1.7069]"));
    c = cyl;
    c.patches[0].radius = 3.5;
    EXPECT_THAT(domain_error(c), HasSubstr("radius 3.5 m differs from the 'cylinder' structure's "
                                           "3.6576 m"));
    c = cyl;
    c.patches[0].axis = Eigen::Vector3d::UnitZ();
    EXPECT_THAT(domain_error(c),
                HasSubstr("axis [0, 0, 1] is not the 'cylinder' structure's axis"));
    // Any point of the axis, either direction, is the axis.
    c = cyl;
    c.patches[0].origin.x() = 7;
    c.patches[1].axis = -Eigen::Vector3d::UnitX();
    EXPECT_EQ(domain_error(c), "");
  }
  {  // The polar patch missing.
    CaseSpec c = cyl;
    c.patches.pop_back();
    EXPECT_THAT(domain_error(c), HasSubstr("wetted group 'end' (a 'polar' patch)"));
  }
}

// A structure read from a mesh file: [[patches]] alone.
TEST(CaseDomain, MeshFileStructureFromPatchesAlone) {
  CaseSpec c;
  c.file = "ship/case.toml";
  c.structure.file = "/data/ship.inp";
  EXPECT_THAT(domain_error(c), HasSubstr("has no [[patches]]"));
  PatchSpec sphere{"sphere", {"hull"}, {0, 0, 5}, Eigen::Vector3d::UnitZ(), 20};
  c.patches = {sphere};
  const ParametricDomain d = build_parametric_domain(c);
  ASSERT_EQ(d.patch_count(), 1);
  // The cap below the water: its rim on z = 0, its pole at the bottom.
  const double phi_w = std::acos(5.0 / 20);
  EXPECT_NEAR(d.patch(0).upper().y(), 20 * phi_w, 1e-12);
  EXPECT_NEAR(d.patch(0).point({3.0, 20 * phi_w}).z(), 0, 1e-12);
  EXPECT_NEAR(d.patch(0).point({3.0, 0}).z(), -15, 1e-12);
  // A sphere that does not reach the water, a tilted axis, two spheres.
  c.patches[0].origin.z() = -25;
  EXPECT_THAT(domain_error(c), HasSubstr("does not cross the waterline"));
  c.patches = {sphere};
  c.patches[0].axis = Eigen::Vector3d::UnitX();
  EXPECT_THAT(domain_error(c), HasSubstr("is not vertical"));
  c.patches = {sphere, sphere};
  EXPECT_THAT(domain_error(c), HasSubstr("has 2 sphere entries"));
  // One kind of body per case: a plane entry beside a sphere entry is an error.
  c.patches = {sphere, {"plane", {"hull"}, {}, Eigen::Vector3d::UnitZ(), 0}};
  EXPECT_THAT(domain_error(c), HasSubstr("ship/case.toml, [[patches]] entry 2"));
  EXPECT_THAT(domain_error(c), HasSubstr("is a 'plane' patch, entry 1 a 'sphere' patch"));
  // Plane, cylinder and Wigley patches without their extents: named.
  const std::vector<std::pair<std::string, std::string>> missing{
      {"plane", "a box of the structure's mesh file /data/ship.inp needs its length"},
      {"cylinder", "a cylinder of the structure's mesh file /data/ship.inp needs its length"},
      {"wigley", "a Wigley hull of the structure's mesh file /data/ship.inp needs its length"}};
  for (const auto& [type, what] : missing) {
    c.patches = {{type, {"hull"}, {}, Eigen::Vector3d::UnitX(), 3}};
    const std::string m = domain_error(c);
    EXPECT_THAT(m, HasSubstr("ship/case.toml, [[patches]]")) << type;
    EXPECT_THAT(m, HasSubstr(what)) << type;
    EXPECT_THAT(m, HasSubstr("give length (m) in a [[patches]] entry")) << type;
  }
}

// A structure from a file described by [[patches]] with extents: the box, the cylinder segment
// and the half-cylinder, the same domains as the generators'; bad extents named.
TEST(CaseDomain, MeshFileStructureWithExtents) {
  CaseSpec c;
  c.file = "ship/case.toml";
  c.structure.file = "/data/ship.inp";
  PatchSpec plane{"plane", {"bottom", "side"}, {}, Eigen::Vector3d::UnitZ(), 0};
  plane.length = 90;
  plane.beam = 60;
  plane.draft = 40;
  c.patches = {plane};
  const ParametricDomain box = build_parametric_domain(c);
  const ParametricDomain ref = box_domain(90, 60, 40);
  ASSERT_EQ(box.patch_count(), ref.patch_count());
  EXPECT_DOUBLE_EQ(box.size(), ref.size());
  Eigen::MatrixX3d x(3, 3);
  x << 0, 0, -40, 45, 10, -20, -10, -30, -5;
  const ParametricPoints pb = box.locate(x, 1e-6, "point"), pr = ref.locate(x, 1e-6, "point");
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(pb.patch[static_cast<std::size_t>(i)], pr.patch[static_cast<std::size_t>(i)]);
    EXPECT_LT((pb.uv[static_cast<std::size_t>(i)] - pr.uv[static_cast<std::size_t>(i)]).norm(),
              1e-12);
  }
  // Two plane entries may split the groups; their extents must agree.
  PatchSpec second = plane;
  second.groups = {"end"};
  second.length = second.beam = second.draft = 0;
  c.patches = {plane, second};
  EXPECT_EQ(build_parametric_domain(c).patch_count(), 5);
  second.beam = 61;
  c.patches = {plane, second};
  EXPECT_THAT(domain_error(c), HasSubstr("gives beam = 61 m, another entry 60 m"));
  // Off the z axis.
  plane.origin = {1, 0, 0};
  c.patches = {plane};
  EXPECT_THAT(domain_error(c), HasSubstr("must be centred on the origin"));
  // The seed's flexible cylinder: axis at z = R - draft.
  PatchSpec cyl{"cylinder", {"shell"}, {0, 0, kR - kDraft}, Eigen::Vector3d::UnitX(), kR};
  cyl.length = kLength;
  cyl.draft = kDraft;
  PatchSpec end{"polar", {"end"}, {0, 0, kR - kDraft}, Eigen::Vector3d::UnitX(), kR};
  c.patches = {cyl, end};
  const ParametricDomain seg = build_parametric_domain(c);
  EXPECT_EQ(seg.patch_count(), cylinder_segment_domain(kLength, kR, kDraft).patch_count());
  EXPECT_DOUBLE_EQ(seg.size(), cylinder_segment_domain(kLength, kR, kDraft).size());
  // The half-cylinder: draft = radius by default.
  PatchSpec half{"cylinder", {"body"}, {}, Eigen::Vector3d::UnitX(), 10};
  half.length = 90;
  c.patches = {half};
  EXPECT_DOUBLE_EQ(build_parametric_domain(c).size(), cylinder_segment_domain(90, 10, 10).size());
  // Axis point off the axis, axis not along x.
  cyl.origin = {0, 0, 0};
  c.patches = {cyl, end};
  EXPECT_THAT(domain_error(c), HasSubstr("is not on the axis y = 0, z = radius - draft"));
  cyl.origin = {0, 0, kR - kDraft};
  cyl.axis = Eigen::Vector3d::UnitY();
  c.patches = {cyl};
  EXPECT_THAT(domain_error(c), HasSubstr("is not along x"));
}

// Extents on a generator's patches are errors: the generator fixes them.
TEST(CaseDomain, ExtentsOnGeneratorPatchesAreErrors) {
  CaseSpec c = read_case_dir("box");
  c.patches[0].length = 90;
  EXPECT_THAT(domain_error(c), HasSubstr("gives length, beam or draft"));
}

}  // namespace
}  // namespace flexwave
