// Case files naming imported files (issue 8, item 2): [structure] model = FILE (materials,
// sections, sets and CONM2 point masses from an Abaqus/Nastran file, [[structure.sets]]
// overriding), [fluid]/[structure] mesh = FILE with format, scale, up, mirror_x/mirror_y and
// merge_triangles, and the clear errors for each misuse.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/Error.hpp"
#include "core/generators/BoxGenerator.hpp"
#include "io/CaseReader.hpp"
#include "pipeline/CaseModels.hpp"
#include "support/TempDir.hpp"
#include "support/TestSupport.hpp"

namespace flexwave {
namespace {

using ::testing::HasSubstr;

std::filesystem::path structure_data() { return test::source_dir() / "tests/data/structure"; }

CaseSpec parse_in(const std::string& text, const std::filesystem::path& dir) {
  return parse_case(text, dir / "case.toml", dir);
}

double total_area(const SurfaceMesh& m) {
  double a = 0;
  for (int e = 0; e < m.element_count(); ++e) a += m.element_area(e);
  return a;
}

TEST(CaseImports, ModelFileGivesSetsMaterialsAndPointMasses) {
  const std::string text = R"(
name = "plate"
[structure]
model = "plate_small.bdf"
)";
  const CaseSpec c = parse_in(text, structure_data());
  EXPECT_TRUE(c.structure.is_model);
  EXPECT_TRUE(c.sets.empty());
  const StructuralModel file = read_case_model(c);
  const SurfaceMesh mesh = build_structural_mesh(c);
  const std::vector<ShellSection> sec = build_sections(c, mesh);
  ASSERT_EQ(sec.size(), 2u);
  EXPECT_EQ(mesh.group_names[0], "pshell_1");
  EXPECT_DOUBLE_EQ(sec[0].thickness, 0.01);
  EXPECT_DOUBLE_EQ(sec[0].youngs_modulus, 2.1e11);
  EXPECT_DOUBLE_EQ(sec[1].density, 2700.0);
  // The CONM2 (150 kg at node 8 = (2, 1, 1), offset (0.1, 0.2, -0.3)) is in the mass matrix: the
  // shell's mass plus 150 kg, and the centre of gravity moves towards the mass centre.
  ASSERT_EQ(file.point_masses.size(), 1u);
  ShellModel bare = assemble_shell_model(mesh, sec);
  const MassProperties pb = mass_properties(bare);
  const MassProperties pm = mass_properties(build_shell_model(c));
  EXPECT_NEAR(pm.mass, pb.mass + 150.0, 1e-9 * pm.mass);
  const Eigen::Vector3d mass_centre(2.1, 1.2, 0.7);
  const Eigen::Vector3d expected_cg =
      (pb.mass * pb.centre_of_gravity + 150.0 * mass_centre) / (pb.mass + 150.0);
  EXPECT_LT((pm.centre_of_gravity - expected_cg).norm(), 1e-9);
  // The inertia about the new G: the shell's, the point mass's own and the parallel-axis terms.
  Eigen::Matrix3d j;
  j << 1.5, 0.1, -0.2, 0.1, 2.5, 0.3, -0.2, 0.3, 3.5;  // CONM2 I11 I21 I22 I31 I32 I33
  const auto shift = [](double m, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d expected_i = pb.inertia_cog +
                                     shift(pb.mass, pb.centre_of_gravity - expected_cg) + j +
                                     shift(150.0, mass_centre - expected_cg);
  // CONM2 stores I21, I31, I32 as the negated products of inertia; compare the diagonal.
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(pm.inertia_cog(k, k), expected_i(k, k), 1e-9 * expected_i.norm()) << k;
}

TEST(CaseImports, SetsOverrideTheModelFile) {
  const std::string text = R"(
name = "plate"
[materials.soft]
youngs_modulus = 1e9
density = 500.0
[structure]
model = "plate.inp"
[[structure.sets]]
name = "BOTTOM"
thickness = 0.02
material = "soft"
)";
  const std::string text_bad = R"(
name = "plate"
[materials.soft]
youngs_modulus = 1e9
density = 500.0
[structure]
model = "plate.inp"
[[structure.sets]]
name = "no_such_set"
thickness = 0.02
material = "soft"
)";
  const SurfaceMesh mesh = build_structural_mesh(parse_in(text, structure_data()));
  const int g = mesh.group_index("BOTTOM");
  ASSERT_GE(g, 0);
  const std::vector<ShellSection> sec = build_sections(parse_in(text, structure_data()), mesh);
  EXPECT_DOUBLE_EQ(sec[static_cast<std::size_t>(g)].thickness, 0.02);
  EXPECT_DOUBLE_EQ(sec[static_cast<std::size_t>(g)].youngs_modulus, 1e9);
  const std::string m = test::input_error_of([&] {
    const CaseSpec c = parse_in(text_bad, structure_data());
    build_sections(c, build_structural_mesh(c));
  });
  EXPECT_THAT(m, HasSubstr("[[structure.sets]] 'no_such_set' is not an element set of the model "
                           "plate.inp"));
  EXPECT_THAT(m, HasSubstr("the model has: BOTTOM, SIDE"));
}

TEST(CaseImports, BadKeysAreNamed) {
  const auto error = [&](const std::string& structure) {
    return test::input_error_of(
        [&] { parse_in("name = \"x\"\n[structure]\n" + structure, structure_data()); });
  };
  EXPECT_THAT(error("model = \"plate.inp\"\nmesh = \"plate.inp\"\n"),
              HasSubstr("[structure] needs exactly one of 'generator', 'mesh' and 'model'"));
  EXPECT_THAT(error("model = \"missing.inp\"\n"), HasSubstr("model file"));
  EXPECT_THAT(error("model = \"missing.inp\"\n"), HasSubstr("does not exist"));
  EXPECT_THAT(error("model = \"plate.inp\"\nscale = 2.0\n"),
              HasSubstr("case.toml:4: [structure] key 'scale' is unknown"));
  EXPECT_THAT(error("model = \"plate.inp\"\nformat = \"gdf\"\n"),
              HasSubstr("[structure] key 'format' = \"gdf\" is not allowed"));
  EXPECT_THAT(error("mesh = \"plate.inp\"\nup = \"w\"\n"), HasSubstr("key 'up' = \"w\""));
  EXPECT_THAT(error("mesh = \"plate.inp\"\nscale = -1\n"), HasSubstr("key 'scale' = -1"));
  // A model read with the wrong reader: the reader's error names the file.
  const std::string m = test::input_error_of([&] {
    build_structural_mesh(
        parse_in("name = \"x\"\n[structure]\nmodel = \"plate.inp\"\nformat = \"nastran\"\n",
                 structure_data()));
  });
  EXPECT_THAT(m, HasSubstr("plate.inp"));
}

// A fluid mesh file with its options: the half box as OBJ (quads kept) mirrored about y = 0,
// scaled from millimetres and turned from +y up, gives the generator's full box.
TEST(CaseImports, FluidMeshOptions) {
  BoxGeometry b;
  b.length = 90;
  b.beam = 90;
  b.draft = 40;
  const SurfaceMesh full = generate_box_surface(b, 11.25);
  const test::TempDir dir_tmp("case_imports_fluid");
  const std::filesystem::path& dir = dir_tmp.path();
  {
    std::ofstream obj(dir / "half.obj");
    // File frame: millimetres, y up (file (x, y, z) = (x, z, -y) of ours, a proper rotation).
    for (int i = 0; i < full.node_count(); ++i)
      obj << "v " << 1000 * full.nodes(i, 0) << " " << 1000 * full.nodes(i, 2) << " "
          << -1000 * full.nodes(i, 1) << "\n";
    for (int e = 0; e < full.element_count(); ++e) {
      if (full.element_centroid(e).y() < 0) continue;
      obj << "f";
      for (int k = 0; k < full.elements[static_cast<std::size_t>(e)].node_count(); ++k)
        obj << " "
            << full.elements[static_cast<std::size_t>(e)].nodes[static_cast<std::size_t>(k)] + 1;
      obj << "\n";
    }
  }
  const std::string text = R"(
name = "half"
[structure]
rigid = true
generator = "box"
element_size = 22.5
[rigid_body]
centre_of_gravity = [0.0, 0.0, -10.62]
radii_of_gyration = [31.03, 31.03, 36.74]
[fluid]
mesh = "half.obj"
format = "assimp"
scale = 0.001
up = "+y"
mirror_y = true
)";
  const SurfaceMesh m = build_fluid_mesh(parse_in(text, dir));
  EXPECT_EQ(m.element_count(), full.element_count());
  EXPECT_NEAR(total_area(m), total_area(full), 1e-9 * total_area(full));
  EXPECT_NEAR(m.nodes.col(1).minCoeff(), -45.0, 1e-9);
  EXPECT_NEAR(m.nodes.col(2).minCoeff(), -40.0, 1e-9);
  EXPECT_NEAR(m.nodes.col(2).maxCoeff(), 0.0, 1e-9);
}

}  // namespace
}  // namespace flexwave
