// Fluid-mesh readers (io/MeshReader): every format reads the same hand-written open box
// (tests/data/meshes, 1 x 1 x 1 m, 12 quads, 17 nodes) to the same panels; symmetric files expand
// to the full body; Gmsh v2 and v4 give the same SurfaceMesh; bad input names file and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "core/Error.hpp"
#include "io/MeshReader.hpp"
#include "support/TempDir.hpp"
#include "support/TestSupport.hpp"

namespace flexwave {
namespace {

using ::testing::HasSubstr;
using Corner = std::array<double, 3>;
using Face = std::vector<Corner>;

std::filesystem::path data(const std::string& name) {
  return test::source_dir() / "tests" / "data" / "meshes" / name;
}

// The box of tests/data/meshes: bottom z = -1 as 2 x 2 quads, four sides as 2 quads each, corners
// counter-clockwise seen from outside (the same list the data files were written from).
std::vector<std::pair<std::string, Face>> box_faces() {
  std::vector<std::pair<std::string, Face>> q;
  const double xs[3] = {-0.5, 0.0, 0.5};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      q.push_back({"bottom",
                   {{xs[i], xs[j], -1},
                    {xs[i], xs[j + 1], -1},
                    {xs[i + 1], xs[j + 1], -1},
                    {xs[i + 1], xs[j], -1}}});
  for (int k = 0; k < 2; ++k) {
    const double a = xs[k], b = xs[k + 1];
    q.push_back({"side", {{0.5, a, -1}, {0.5, b, -1}, {0.5, b, 0}, {0.5, a, 0}}});
    q.push_back({"side", {{-0.5, b, -1}, {-0.5, a, -1}, {-0.5, a, 0}, {-0.5, b, 0}}});
    q.push_back({"side", {{b, 0.5, -1}, {a, 0.5, -1}, {a, 0.5, 0}, {b, 0.5, 0}}});
    q.push_back({"side", {{a, -0.5, -1}, {b, -0.5, -1}, {b, -0.5, 0}, {a, -0.5, 0}}});
  }
  return q;
}

// A face list independent of node numbering and element order: each face starts at its smallest
// corner (orientation kept), faces sorted; coordinates rounded to 1e-6.
std::vector<Face> canonical(std::vector<Face> faces) {
  for (Face& f : faces) {
    for (Corner& c : f)
      for (double& v : c) v = std::round(v * 1e6) / 1e6 + 0.0;
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}
std::vector<Face> faces_of(const SurfaceMesh& m) {
  std::vector<Face> out;
  for (const MeshElement& e : m.elements) {
    Face f;
    for (int k = 0; k < e.node_count(); ++k) {
      const auto p = m.nodes.row(e.nodes[static_cast<std::size_t>(k)]);
      f.push_back({p(0), p(1), p(2)});
    }
    out.push_back(f);
  }
  return canonical(out);
}
std::vector<Face> expected_box(bool triangulated = false) {
  std::vector<Face> out;
  for (const auto& [g, f] : box_faces()) {
    if (!triangulated) {
      out.push_back(f);
    } else {
      out.push_back({f[0], f[1], f[2]});
      out.push_back({f[0], f[2], f[3]});
    }
  }
  return canonical(out);
}

void expect_outward_box(const SurfaceMesh& m, const Eigen::Vector3d& centre) {
  double area = 0.0;
  for (int e = 0; e < m.element_count(); ++e) {
    area += m.element_area(e);
    EXPECT_GT(m.element_normal(e).dot(m.element_centroid(e) - centre), 0.0) << "element " << e;
  }
  EXPECT_NEAR(area, 5.0, 1e-12);
}

std::string error_of(const std::function<void()>& f) { return test::input_error_of(f); }

TEST(MeshImporters, GdfReadsTheFullBox) {
  const SurfaceMesh m = read_surface_mesh(data("box.gdf"));
  EXPECT_EQ(m.element_count(), 12);
  EXPECT_EQ(m.node_count(), 17);  // identical vertices welded
  EXPECT_EQ(faces_of(m), expected_box());
  expect_outward_box(m, {0, 0, -0.5});
}

TEST(MeshImporters, GdfQuarterWithIsxIsyExpandsToTheFullBody) {
  const SurfaceMesh m = read_surface_mesh(data("box_quarter.gdf"));
  EXPECT_EQ(m.element_count(), 12);  // 3 panels given, mirrored about x = 0 and y = 0
  EXPECT_EQ(m.node_count(), 17);     // nodes on the symmetry planes are shared with their images
  EXPECT_EQ(faces_of(m), expected_box());
  expect_outward_box(m, {0, 0, -0.5});
}

TEST(MeshImporters, NemohFullAndHalfMeshes) {
  const SurfaceMesh full = read_surface_mesh(data("box.dat"));
  const SurfaceMesh half = read_surface_mesh(data("box_half.dat"));  // ISYM = 1, y >= 0 given
  EXPECT_EQ(faces_of(full), expected_box());
  EXPECT_EQ(faces_of(half), expected_box());
  EXPECT_EQ(half.node_count(), 17);
  expect_outward_box(half, {0, 0, -0.5});
}

TEST(MeshImporters, HamsPnl) {
  const SurfaceMesh m = read_surface_mesh(data("box.pnl"));
  EXPECT_EQ(m.node_count(), 17);
  EXPECT_EQ(faces_of(m), expected_box());
}

TEST(MeshImporters, GmshV2AndV4GiveTheSameMesh) {
  const SurfaceMesh v2 = read_surface_mesh(data("box_v2.msh"));
  const SurfaceMesh v4 = read_surface_mesh(data("box_v4.msh"));
  EXPECT_EQ(faces_of(v2), expected_box());
  ASSERT_EQ(v2.group_names, (std::vector<std::string>{"bottom", "side"}));
  EXPECT_EQ(v4.group_names, v2.group_names);
  ASSERT_EQ(v4.node_count(), v2.node_count());
  EXPECT_EQ(v2.node_count(), 17);  // the point and line elements are skipped
  EXPECT_TRUE(v4.nodes == v2.nodes);
  ASSERT_EQ(v4.element_count(), v2.element_count());
  for (int e = 0; e < v2.element_count(); ++e) {
    EXPECT_EQ(v4.elements[static_cast<std::size_t>(e)].nodes,
              v2.elements[static_cast<std::size_t>(e)].nodes);
    EXPECT_EQ(v4.elements[static_cast<std::size_t>(e)].group,
              v2.elements[static_cast<std::size_t>(e)].group);
  }
  // Physical groups: 4 bottom quads (z = -1), 8 side quads.
  int bottom = 0;
  for (int e = 0; e < v2.element_count(); ++e)
    if (v2.elements[static_cast<std::size_t>(e)].group == 0) {
      ++bottom;
      EXPECT_NEAR(v2.element_centroid(e).z(), -1.0, 1e-15);
    }
  EXPECT_EQ(bottom, 4);
}

TEST(MeshImporters, AssimpStlIsWelded) {
  const SurfaceMesh m = read_surface_mesh(data("box.stl"));
  EXPECT_EQ(m.element_count(), 24);
  EXPECT_EQ(m.node_count(), 17);  // 72 STL corners welded to the 17 distinct points
  EXPECT_EQ(faces_of(m), expected_box(true));
  expect_outward_box(m, {0, 0, -0.5});
}

TEST(MeshImporters, AssimpObjPlyOffKeepQuads) {
  for (const char* name : {"box.obj", "box.ply", "box.off"}) {
    SCOPED_TRACE(name);
    const SurfaceMesh m = read_surface_mesh(data(name));
    EXPECT_EQ(m.element_count(), 12);
    EXPECT_EQ(m.node_count(), 17);
    EXPECT_EQ(faces_of(m), expected_box());
  }
  const SurfaceMesh obj = read_surface_mesh(data("box.obj"));
  EXPECT_EQ(obj.group_names, (std::vector<std::string>{"bottom", "side"}));
}

TEST(MeshImporters, AssimpGltfWithEmbeddedBuffer) {
  // One quad (two triangles) 2 m x 1 m in the file's x-z plane, y up, written with a base64 buffer.
  const float xyz[12] = {0, 0, 0, 2, 0, 0, 2, 0, -1, 0, 0, -1};
  const unsigned short idx[6] = {0, 1, 2, 0, 2, 3};
  std::string bytes(reinterpret_cast<const char*>(xyz), sizeof xyz);
  bytes.append(reinterpret_cast<const char*>(idx), sizeof idx);
  static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string enc;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
    enc += b64[(v >> 18) & 63];
    enc += b64[(v >> 12) & 63];
    enc += i + 1 < bytes.size() ? b64[(v >> 6) & 63] : '=';
    enc += i + 2 < bytes.size() ? b64[v & 63] : '=';
  }
  const std::string gltf =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
      R"("nodes":[{"mesh":0,"name":"plate"}],"meshes":[{"name":"plate","primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
      R"("buffers":[{"byteLength":60,"uri":"data:application/octet-stream;base64,)" +
      enc +
      R"("}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,-1],"max":[2,0,0]},)"
      R"({"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}]})";
  const test::TempDir dir_tmp("gltf_import");
  const std::filesystem::path& dir = dir_tmp.path();
  const auto path = dir / "plate.gltf";
  std::ofstream(path) << gltf;
  MeshReadOptions o;
  o.up = UpAxis::plus_y;
  const SurfaceMesh m = read_surface_mesh(path, o);
  ASSERT_EQ(m.element_count(), 2);
  EXPECT_EQ(m.node_count(), 4);
  EXPECT_NEAR(m.element_area(0) + m.element_area(1), 2.0, 1e-6);
  // y up -> z up: the file's -z (depth) becomes +y, the plate lies in z = 0.
  EXPECT_NEAR(m.nodes.col(2).cwiseAbs().maxCoeff(), 0.0, 1e-7);
  EXPECT_NEAR(m.nodes.col(1).maxCoeff(), 1.0, 1e-7);
}

TEST(MeshImporters, ScaleAndUpOptions) {
  MeshReadOptions o;
  o.scale = 2.0;
  o.up = UpAxis::plus_y;  // the file's +y becomes +z: (x, y, z) -> (x, -z, y)
  const SurfaceMesh m = read_surface_mesh(data("box.obj"), o);
  std::vector<Face> turned;
  for (const auto& [g, f] : box_faces()) {
    Face t;
    for (const Corner& c : f) t.push_back({2 * c[0], -2 * c[2], 2 * c[1]});
    turned.push_back(t);
  }
  EXPECT_EQ(faces_of(m), canonical(turned));
  double area = 0.0;
  for (int e = 0; e < m.element_count(); ++e) {
    area += m.element_area(e);
    EXPECT_GT(m.element_normal(e).dot(m.element_centroid(e) - Eigen::Vector3d(0, 1, 0)), 0.0);
  }
  EXPECT_NEAR(area, 20.0, 1e-12);
  for (UpAxis up : {UpAxis::plus_x, UpAxis::minus_x, UpAxis::minus_y, UpAxis::minus_z}) {
    o.up = up;
    o.scale = 1.0;
    const SurfaceMesh r = read_surface_mesh(data("box.gdf"), o);
    double volume_sign = 0.0;  // divergence theorem on the open box: orientation kept
    for (int e = 0; e < r.element_count(); ++e) volume_sign += r.element_area(e);
    EXPECT_NEAR(volume_sign, 5.0, 1e-12);
  }
  EXPECT_EQ(parse_up_axis("-Y", "t"), UpAxis::minus_y);
  EXPECT_THAT(error_of([] { parse_up_axis("w", "case.toml:3"); }), HasSubstr("case.toml:3"));
  o.scale = -1.0;
  EXPECT_THAT(error_of([&] { read_surface_mesh(data("box.gdf"), o); }), HasSubstr("scale"));
}

TEST(MeshImporters, ReaderChosenByContent) {
  const test::TempDir dir_tmp("mesh_detect");
  const std::filesystem::path& dir = dir_tmp.path();
  std::filesystem::copy_file(data("box.dat"), dir / "nemoh.dat");
  std::filesystem::copy_file(test::source_dir() / "tests/data/structure/plate_small.bdf",
                             dir / "nastran.dat");
  std::filesystem::copy_file(test::source_dir() / "tests/data/structure/plate_free.bdf",
                             dir / "free.dat");
  std::filesystem::copy_file(data("box_v4.msh"), dir / "gmsh.txt");
  std::filesystem::copy_file(data("box.pnl"), dir / "hull.txt");
  EXPECT_EQ(detect_mesh_format(dir / "nemoh.dat"), MeshFormat::nemoh);
  EXPECT_EQ(detect_mesh_format(dir / "nastran.dat"), MeshFormat::nastran);
  EXPECT_EQ(detect_mesh_format(dir / "free.dat"), MeshFormat::nastran);
  EXPECT_EQ(detect_mesh_format(dir / "gmsh.txt"), MeshFormat::gmsh);
  EXPECT_EQ(detect_mesh_format(dir / "hull.txt"), MeshFormat::hams_pnl);
  EXPECT_EQ(detect_mesh_format(data("box.gdf")), MeshFormat::wamit_gdf);
  EXPECT_EQ(detect_mesh_format(test::source_dir() / "tests/data/structure/plate.inp"),
            MeshFormat::abaqus);
  EXPECT_EQ(faces_of(read_surface_mesh(dir / "nemoh.dat")), expected_box());
  const SurfaceMesh bdf = read_surface_mesh(dir / "nastran.dat");
  EXPECT_EQ(bdf.group_names, (std::vector<std::string>{"pshell_1", "pshell_2"}));
  EXPECT_EQ(bdf.element_count(), 4);
  const SurfaceMesh inp = read_mesh_file(test::source_dir() / "tests/data/structure/plate.inp");
  EXPECT_EQ(inp.group_names, (std::vector<std::string>{"BOTTOM", "default"}));
  std::ofstream(dir / "unknown.dat") << "AQWA deck\n";
  EXPECT_THAT(error_of([&] { read_surface_mesh(dir / "unknown.dat"); }),
              HasSubstr("is not a mesh format flexwave reads"));
  EXPECT_THAT(error_of([&] { read_surface_mesh(dir / "missing.gdf"); }),
              HasSubstr("cannot be opened"));
}

TEST(MeshImporters, TrianglesFromRepeatedVertices) {
  std::istringstream gdf("tri\n1 9.80665\n0 0\n1\n0 0 -1\n1 0 -1\n1 1 -1\n1 1 -1\n");
  const SurfaceMesh g = read_gdf_mesh(gdf, "tri.gdf");
  ASSERT_EQ(g.element_count(), 1);
  EXPECT_TRUE(g.elements[0].is_triangle());
  EXPECT_NEAR(g.element_area(0), 0.5, 1e-15);
  std::istringstream nemoh("2 0\n1 0 0 -1\n2 1 0 -1\n3 1 1 -1\n0 0 0 0\n1 2 3 3\n0 0 0 0\n");
  EXPECT_TRUE(read_nemoh_mesh(nemoh, "tri.dat").elements[0].is_triangle());
  std::istringstream pnl("# Number\n1 3 0 0\n1 0 0 -1\n2 1 0 -1\n3 1 1 -1\n1 3 1 2 3\n");
  EXPECT_TRUE(read_pnl_mesh(pnl, "tri.pnl").elements[0].is_triangle());
}

TEST(MeshImporters, GdfInFeetNeedsAScale) {
  const std::string text = "feet\n1.0 32.174\n0 0\n1\n0 0 -1\n1 0 -1\n1 1 -1\n0 1 -1\n";
  std::istringstream in(text);
  EXPECT_THAT(error_of([&] { read_gdf_mesh(in, "ft.gdf"); }),
              HasSubstr("ft.gdf:2: GRAV = 32.174 says the coordinates are in feet"));
  const test::TempDir dir_tmp("gdf_feet");
  const std::filesystem::path& dir = dir_tmp.path();
  std::ofstream(dir / "ft.gdf") << text;
  MeshReadOptions o;
  o.scale = 0.3048;
  const SurfaceMesh m = read_surface_mesh(dir / "ft.gdf", o);
  EXPECT_NEAR(m.element_area(0), 0.3048 * 0.3048, 1e-15);
}

// Bad input: each reader names the file and the line.
struct BadCase {
  const char* reader;
  std::string text;
  const char* message;
};

SurfaceMesh read_as(const std::string& reader, const std::string& text) {
  std::istringstream in(text);
  if (reader == "gdf") return read_gdf_mesh(in, "bad.gdf");
  if (reader == "nemoh") return read_nemoh_mesh(in, "bad.dat");
  if (reader == "pnl") return read_pnl_mesh(in, "bad.pnl");
  if (reader == "gmsh") return read_gmsh_mesh(in, "bad.msh");
  if (reader == "stl") return read_assimp_mesh(text, "stl", "bad.stl");
  if (reader == "off") return read_assimp_mesh(text, "off", "bad.off");
  return read_abaqus_mesh(in, "bad.inp");
}

TEST(MeshImporters, BadInputNamesFileAndLine) {
  const std::string quad = "0 0 -1\n1 0 -1\n1 1 -1\n0 1 -1\n";
  const std::string msh2 =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 1 1 0\n";
  const std::vector<BadCase> cases = {
      {"gdf", "t\n1 9.8\n0 0\n2\n0 0 -1\n1 0 -1\n1 1 -1\n0 1 -1\n",
       "bad.gdf:8: the file ends after 1 of NPAN = 2 panels"},
      {"gdf", "t\n1 9.8\n0 0\n1\n0 0 -1\n1 x -1\n1 1 -1\n0 1 -1\n",
       "bad.gdf:6: coordinate 'x' is not a finite number"},
      {"gdf", "t\n1 9.8\n2 0\n1\n0 0 -1\n", "bad.gdf:3: ISX is 2"},
      {"gdf", "t\n1 9.8\n0 0\n1\n" + quad + "1 2 3\n", "bad.gdf:9: data after the NPAN = 1 panels"},
      {"gdf", "t\n1 9.8\n0 0\n1 1\n", "bad.gdf:4: IGDEF = 1"},
      {"gdf", "t\n1 9.8\n0 0\n1\n0 0 0\n0 0 0\n0 0 0\n1 1 1\n",
       "bad.gdf:8: panel 1 has fewer than 3 distinct vertices"},
      {"nemoh", "2 0\n1 0 0 0\n2 1 0 0\n", "bad.dat:3: the file ends inside the node list"},
      {"nemoh", "2 0\n1 0 0 0\n2 1 0\n", "bad.dat:3: a node line needs 'id x y z', found 3"},
      {"nemoh", "2 0\n1 0 0 0\n2 1 0 0\n3 1 1 0\n0 0 0 0\n1 2 9 3\n0 0 0 0\n",
       "bad.dat:6: the panel names node 9, which is not defined"},
      {"nemoh", "3 0\n", "bad.dat:1: the first line is not '2 ISYM'"},
      {"pnl", "# h\n2 3 0 0\n1 0 0 0\n2 1 0 0\n3 1 1 0\n1 3 1 2 3\n",
       "bad.pnl:6: the file ends before panel 2 of NPanels = 2"},
      {"pnl", "# h\n1 3 0 0\n1 0 0 0\n2 1 0 0\n3 1 1 0\n1 4 1 2 3\n",
       "bad.pnl:6: a panel line needs 'id nv' and nv = 3 or 4 vertex ids"},
      {"pnl", "# h\n1 3 0 0\n1 0 0 0\n2 1 z 0\n", "bad.pnl:4: y 'z' is not a finite number"},
      {"gmsh", msh2 + "$EndNodes\n$Elements\n1\n1 999 0 1 2 3\n$EndElements\n",
       "bad.msh:12: element type 999 is unknown"},
      {"gmsh", msh2 + "$EndNodes\n$Elements\n1\n1 9 0 1 2 3 1 2 3\n$EndElements\n",
       "bad.msh:12: element type 9 is a second-order element"},
      {"gmsh", msh2 + "$EndNodes\n$Elements\n2\n1 2 0 1 2 3\n$EndElements\n",
       "bad.msh:13: an element line 'id type ntags ...' needs 3 fields, found 1"},
      {"gmsh", msh2 + "$EndNodes\n$Elements\n1\n1 2 0 1 2\n$EndElements\n",
       "bad.msh:12: a type 2 element needs 3 nodes, found 2"},
      {"gmsh", msh2, "bad.msh:8: the file ends before $EndNodes"},
      {"gmsh", "$MeshFormat\n4.1 1 8\n$EndMeshFormat\n", "bad.msh:2: binary .msh files"},
      {"gmsh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", "bad.msh:2: mesh format version 3.0"},
      {"inp", "*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=C3D8\n", "bad.inp:3: element type 'C3D8'"},
      {"inp", "*NODE\n1, 0, 0\n", "bad.inp:2: a *NODE line needs id, x, y, z"},
      {"stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n", "bad.stl"},
      {"off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "bad.off"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.text);
    EXPECT_THAT(error_of([&] { read_as(c.reader, c.text); }), HasSubstr(c.message));
  }
}

}  // namespace
}  // namespace flexwave
