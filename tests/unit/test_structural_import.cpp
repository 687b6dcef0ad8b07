// Structural-model readers (io/StructuralModelReader): the Abaqus/CalculiX deck
// tests/data/structure/plate.inp (two steel S4R quads, two aluminium S3 triangles, *INCLUDE,
// GENERATE sets, *STEP skipped) and the same model as Nastran bulk data in small, large and free
// fields (plus a CONM2), and the bad inputs, each naming file and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <sstream>

#include "core/Error.hpp"
#include "io/StructuralModelReader.hpp"
#include "support/TestSupport.hpp"

namespace flexwave {
namespace {

using ::testing::HasSubstr;

std::filesystem::path data(const std::string& name) {
  return test::source_dir() / "tests" / "data" / "structure" / name;
}

std::string error_of(const std::function<void()>& f) { return test::input_error_of(f); }

// Nodes 1-8 of plate.inp, in file order.
Eigen::MatrixX3d plate_nodes() {
  Eigen::MatrixX3d x(8, 3);
  x << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0, 2, 0, 1, 2, 1, 1;
  return x;
}

void expect_plate_mesh(const SurfaceMesh& m) {
  ASSERT_EQ(m.node_count(), 8);
  EXPECT_TRUE(m.nodes == plate_nodes());
  ASSERT_EQ(m.element_count(), 4);
  EXPECT_EQ(m.elements[0].nodes, (std::array<int, 4>{0, 1, 4, 3}));
  EXPECT_EQ(m.elements[1].nodes, (std::array<int, 4>{1, 2, 5, 4}));
  EXPECT_EQ(m.elements[2].nodes, (std::array<int, 4>{2, 5, 7, -1}));
  EXPECT_EQ(m.elements[3].nodes, (std::array<int, 4>{2, 7, 6, -1}));
  EXPECT_EQ(m.elements[0].group, 0);
  EXPECT_EQ(m.elements[3].group, 1);
}

TEST(StructuralImport, AbaqusDeck) {
  const StructuralModel m = read_structural_model(data("plate.inp"));
  expect_plate_mesh(m.mesh);
  EXPECT_EQ(m.mesh.group_names, (std::vector<std::string>{"BOTTOM", "SIDE"}));
  ASSERT_EQ(m.sets.size(), 2u);
  EXPECT_EQ(m.sets[0].material, "STEEL");
  EXPECT_EQ(m.sets[1].material, "Alu");
  const auto s = m.sections();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].thickness, 0.01);
  EXPECT_EQ(s[0].youngs_modulus, 2.1e11);
  EXPECT_EQ(s[0].poisson_ratio, 0.3);
  EXPECT_EQ(s[0].density, 7850.0);
  EXPECT_EQ(s[1].thickness, 0.008);
  EXPECT_EQ(s[1].youngs_modulus, 7.0e10);
  EXPECT_EQ(s[1].poisson_ratio, 0.33);
  EXPECT_EQ(s[1].density, 2700.0);
  EXPECT_EQ(m.node_sets.at("KEEL"), (std::vector<int>{0, 1, 2}));  // GENERATE 1, 3
  EXPECT_EQ(m.node_sets.at("NALL").size(), 8u);
  EXPECT_TRUE(m.point_masses.empty());
  // *BOUNDARY and *STEP are reported as skipped.
  ASSERT_EQ(m.warnings.size(), 2u);
  EXPECT_THAT(m.warnings[0], HasSubstr("*BOUNDARY"));
  EXPECT_THAT(m.warnings[1], HasSubstr("*STEP"));
  EXPECT_THAT(m.summary(), HasSubstr("8 nodes, 4 elements (2 triangles), 2 sets"));
}

TEST(StructuralImport, NastranSmallLargeAndFreeFieldsAreIdentical) {
  const StructuralModel small = read_structural_model(data("plate_small.bdf"));
  expect_plate_mesh(small.mesh);
  EXPECT_EQ(small.mesh.group_names, (std::vector<std::string>{"pshell_1", "pshell_2"}));
  const auto s = small.sections();
  EXPECT_EQ(s[0].thickness, 0.01);
  EXPECT_EQ(s[1].thickness, 8e-3);         // "8.-3"
  EXPECT_EQ(s[0].youngs_modulus, 2.1e11);  // "2.1+11"
  EXPECT_EQ(s[1].youngs_modulus, 7e10);    // "7.+10"
  EXPECT_EQ(s[1].poisson_ratio, 0.33);
  EXPECT_EQ(s[1].density, 2700.0);  // "2.7+3"
  ASSERT_EQ(small.point_masses.size(), 1u);
  const PointMass& p = small.point_masses[0];
  EXPECT_EQ(p.id, 10);
  EXPECT_EQ(p.node, 7);
  EXPECT_EQ(p.mass, 150.0);
  EXPECT_TRUE(p.offset.isApprox(Eigen::Vector3d(0.1, 0.2, -0.3)));
  Eigen::Matrix3d inertia;  // QRG sign convention of the products of inertia
  inertia << 1.5, -0.1, 0.2, -0.1, 2.5, -0.3, 0.2, -0.3, 3.5;
  EXPECT_TRUE(p.inertia.isApprox(inertia));
  EXPECT_THAT(small.warnings.at(0), HasSubstr("EIGRL"));

  for (const char* name : {"plate_large.bdf", "plate_free.bdf"}) {
    SCOPED_TRACE(name);
    const StructuralModel o = read_structural_model(data(name));
    EXPECT_TRUE(o.mesh.nodes == small.mesh.nodes);
    ASSERT_EQ(o.mesh.element_count(), small.mesh.element_count());
    for (std::size_t e = 0; e < o.mesh.elements.size(); ++e) {
      EXPECT_EQ(o.mesh.elements[e].nodes, small.mesh.elements[e].nodes);
      EXPECT_EQ(o.mesh.elements[e].group, small.mesh.elements[e].group);
    }
    EXPECT_EQ(o.mesh.group_names, small.mesh.group_names);
    ASSERT_EQ(o.sets.size(), small.sets.size());
    for (std::size_t k = 0; k < o.sets.size(); ++k) {
      EXPECT_EQ(o.sets[k].name, small.sets[k].name);
      EXPECT_EQ(o.sets[k].thickness, small.sets[k].thickness);
      EXPECT_EQ(o.sets[k].material, small.sets[k].material);
    }
    for (const auto& [name, mat] : small.materials) {
      EXPECT_EQ(o.materials.at(name).youngs_modulus, mat.youngs_modulus);
      EXPECT_EQ(o.materials.at(name).poisson_ratio, mat.poisson_ratio);
      EXPECT_EQ(o.materials.at(name).density, mat.density);
    }
    ASSERT_EQ(o.point_masses.size(), 1u);
    EXPECT_EQ(o.point_masses[0].node, p.node);
    EXPECT_EQ(o.point_masses[0].mass, p.mass);
    EXPECT_TRUE(o.point_masses[0].offset == p.offset);
    EXPECT_TRUE(o.point_masses[0].inertia == p.inertia);
  }
}

TEST(StructuralImport, NastranAndAbaqusDescribeTheSameSections) {
  const auto a = read_structural_model(data("plate.inp")).sections();
  const auto n = read_structural_model(data("plate_free.bdf")).sections();
  ASSERT_EQ(a.size(), n.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].thickness, n[k].thickness);
    EXPECT_EQ(a[k].youngs_modulus, n[k].youngs_modulus);
    EXPECT_EQ(a[k].poisson_ratio, n[k].poisson_ratio);
    EXPECT_EQ(a[k].density, n[k].density);
  }
}

TEST(StructuralImport, NastranNumberForms) {
  // Implied exponents, D exponents, a derived E (from G and NU), CONM2 with CID = -1.
  std::istringstream in(
      "GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,1.,1.,0.\n"
      "CTRIA3,1,5,1,2,3\nPSHELL,5,7,1.5D-2,7\n"
      "MAT1,7,,8.+10,.25,-.5+1\n"
      "CONM2,2,3,-1,1.-3,1.,1.,2.\n");
  const std::string msg = error_of([&] { read_nastran_model(in, "n.bdf"); });
  EXPECT_THAT(msg, HasSubstr("n.bdf:6: MAT1 7 needs E > 0, 0 <= NU < 0.5 and RHO >= 0"));
  std::istringstream ok(
      "GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,1.,1.,0.\n"
      "CTRIA3,1,5,1,2,3\nPSHELL,5,7,1.5D-2,7\n"
      "MAT1,7,,8.+10,.25,.5+1\n"
      "CONM2,2,3,-1,1.-3,1.,1.,2.\n");
  const StructuralModel m = read_nastran_model(ok, "n.bdf");
  const auto s = m.sections();
  EXPECT_DOUBLE_EQ(s[0].thickness, 0.015);
  EXPECT_DOUBLE_EQ(s[0].youngs_modulus, 2.0 * 1.25 * 8e10);  // E = 2 (1 + nu) G
  EXPECT_DOUBLE_EQ(s[0].density, 5.0);
  ASSERT_EQ(m.point_masses.size(), 1u);
  EXPECT_DOUBLE_EQ(m.point_masses[0].mass, 1e-3);
  EXPECT_TRUE(m.point_masses[0].offset.isApprox(Eigen::Vector3d(0, 0, 2)));  // X - grid 3
}

struct BadCase {
  const char* reader;
  std::string text;
  const char* message;
};

void read_as(const std::string& reader, const std::string& text) {
  std::istringstream in(text);
  if (reader == "inp")
    read_abaqus_model(in, "bad.inp", data(""));
  else
    read_nastran_model(in, "bad.bdf");
}

TEST(StructuralImport, BadInputNamesFileAndLine) {
  const std::string nodes = "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 1, 1, 0\n4, 0, 1, 0\n";
  const std::string mat = "*MATERIAL, NAME=S\n*ELASTIC\n2e11, 0.3\n*DENSITY\n7850\n";
  const std::string quad = "*ELEMENT, TYPE=S4, ELSET=A\n1, 1, 2, 3, 4\n";
  const std::string grids = "GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,1.,1.,0.\n";
  const std::vector<BadCase> cases = {
      {"inp", nodes + "*ELEMENT, TYPE=S8R, ELSET=A\n",
       "bad.inp:6: TYPE=S8R is a second-order shell; flexwave's shell element is linear (fix: "
       "remesh with linear shells TYPE=S4R or S3"},
      {"inp", nodes + "*ELEMENT, TYPE=B31\n", "bad.inp:6: element type 'B31'"},
      {"inp", nodes + quad + mat, "bad.inp:7: element set 'A' has no *SHELL SECTION"},
      {"inp", nodes + quad + mat + "*SHELL SECTION, ELSET=B, MATERIAL=S\n0.01\n",
       "bad.inp:13: *SHELL SECTION names element set 'B', which is not defined"},
      {"inp", nodes + quad + "*SHELL SECTION, ELSET=A, MATERIAL=S\n0.01\n",
       "bad.inp:8: material 'S' is not defined"},
      {"inp", nodes + quad + mat + "*SHELL SECTION, ELSET=A, MATERIAL=S\n*STEP\n",
       "bad.inp:13: *SHELL SECTION has no thickness line"},
      {"inp", nodes + quad + mat + "*SHELL SECTION, ELSET=A, MATERIAL=S, OFFSET=SPOS\n0.01\n",
       "bad.inp:13: OFFSET=SPOS is not supported"},
      {"inp", "*NODE\n1, 0, zero, 0\n", "bad.inp:2: y 'zero' is not a finite number"},
      {"inp", nodes + "*ELEMENT, TYPE=S4\n1, 1, 2, 3\n",
       "bad.inp:7: an element line needs an id and 4 node ids, found 4 fields"},
      {"inp",
       nodes + "*ELEMENT, TYPE=S3, ELSET=A\n1, 1, 2, 9\n" + mat +
           "*SHELL SECTION, ELSET=A, MATERIAL=S\n0.01\n",
       "bad.inp:7: element 1 refers to node 9, which is not defined"},
      {"inp", nodes + quad + "*ELSET, ELSET=B, GENERATE\n5, 1\n",
       "bad.inp:9: GENERATE needs 1 <= first <= last"},
      {"inp",
       nodes + quad + "*ELSET, ELSET=B\n1, 7\n" + mat +
           "*SHELL SECTION, ELSET=B, MATERIAL=S\n0.01\n",
       "bad.inp:9: set 'B' names element 7, which is not defined"},
      {"inp",
       nodes + quad + "*MATERIAL, NAME=S\n*ELASTIC\n2e11, 0.3\n" +
           "*SHELL SECTION, ELSET=A, MATERIAL=S\n0.01\n",
       "bad.inp:8: material 'S' has no *DENSITY"},
      {"inp", "*INCLUDE, INPUT=no_such_file.inc\n", "bad.inp:1: *INCLUDE file"},
      {"inp", nodes + "*ELEMENT, TYPE=S4, ELSET=A\n1, 1, 2,\n",
       "bad.inp:7: the file ends inside an element line"},
      {"bdf", grids + "CTRIA3,1,5,1,2,3\n",
       "bad.bdf:4: element 1 names PSHELL 5, which is not defined"},
      {"bdf", grids + "CHEXA,1,5,1,2,3\n", "bad.bdf:4: element type CHEXA is not supported"},
      {"bdf", "GRID,1,3,0.,0.,0.\n", "bad.bdf:1: GRID 1 uses coordinate system CP = 3"},
      {"bdf", "GRID,1,,0.,abc,0.\n", "bad.bdf:1: GRID field 5 (X2) 'abc' is not a number"},
      {"bdf", "GRID,x,,0.,0.,0.\n", "bad.bdf:1: GRID field 2 (ID) 'x' is not an integer"},
      {"bdf", grids + "CTRIA3,1,5,1,2,3\nPSHELL,5,7,.01\n", "bad.bdf:5: PSHELL 5 has no MID2"},
      {"bdf", grids + "CTRIA3,1,5,1,2,3\nPSHELL,5,7,.01,7\n",
       "bad.bdf:5: PSHELL 5 names MAT1 7, which is not defined"},
      {"bdf", grids + "CTRIA3,1,5,1,2,3,,0.1\n", "bad.bdf:4: CTRIA3 1 has ZOFFS = 0.1"},
      {"bdf", grids + "CTRIA3,1,5,1,2,9\nPSHELL,5,7,.01,7\nMAT1,7,2.+11,,.3\n",
       "bad.bdf:4: element 1 refers to GRID 9, which is not defined"},
      {"bdf", grids + "CONM2,1,2,4,1.\n", "bad.bdf:4: CONM2 1 uses coordinate system CID = 4"},
      {"bdf", grids + "MAT1,7,2.+11\n", "bad.bdf:4: MAT1 7 gives fewer than two of E, G, NU"},
      {"bdf", std::string("GRID    ") + "       1" + "        " + "  1 0.0 " + "\n",
       "bad.bdf:1: field '1 0.0' has a blank inside"},
      {"bdf", "+C1,1.\n", "bad.bdf:1: a continuation line without an entry"},
      {"bdf", "GRID,1,,0.,0.,0.,,,,,7\n", "bad.bdf:1: a free-field line has more than 8 data"},
      {"bdf", "BEGIN BULK\nGRID,1,,0.,0.,0.\nENDDATA\n", "bad.bdf: has no CQUAD4 or CTRIA3"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.text);
    EXPECT_THAT(error_of([&] { read_as(c.reader, c.text); }), HasSubstr(c.message));
  }
  EXPECT_THAT(error_of([] { read_structural_model(data("../meshes/box.gdf")); }),
              HasSubstr("is a WAMIT .gdf file, not a structural model"));
}

}  // namespace
}  // namespace flexwave
