// The imported-files case (issue 8, items 2 and 5): cases/box_imported is the rigid box of
// cases/box with an STL fluid mesh and an Abaqus .inp structural model written from the box
// generator's meshes by the small writers below. The committed files must be what the writers
// give (FLEXWAVE_WRITE_CASE_FILES=1 rewrites them), and the imported case must give the
// generator case's dry modes and hydrodynamics (A, B, exciting forces of `flexwave hydro`)
// within 0.5 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "core/Log.hpp"
#include "io/CaseReader.hpp"
#include "pipeline/CaseModels.hpp"
#include "pipeline/HydroStage.hpp"
#include "solver/structure/ModalAnalysis.hpp"
#include "support/TempDir.hpp"
#include "support/TestSupport.hpp"

namespace {

using flexwave::CaseSpec;
using flexwave::SurfaceMesh;

std::string g(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", v == 0.0 ? 0.0 : v);  // no "-0"
  return b;
}

// ASCII STL, one solid per mesh group, each quad as the triangles (0, 1, 2) and (0, 2, 3).
std::string stl_text(const SurfaceMesh& m) {
  std::ostringstream s;
  for (int grp = 0; grp < static_cast<int>(m.group_names.size()); ++grp) {
    s << "solid " << m.group_names[static_cast<std::size_t>(grp)] << "\n";
    for (int e = 0; e < m.element_count(); ++e) {
      const flexwave::MeshElement& el = m.elements[static_cast<std::size_t>(e)];
      if (el.group != grp) continue;
      const Eigen::Vector3d n = m.element_normal(e);
      const auto tri = [&](int a, int b, int c) {
        s << "  facet normal " << g(n.x()) << " " << g(n.y()) << " " << g(n.z())
          << "\n    outer loop\n";
        for (int k : {a, b, c}) {
          const auto p = m.nodes.row(el.nodes[static_cast<std::size_t>(k)]);
          s << "      vertex " << g(p(0)) << " " << g(p(1)) << " " << g(p(2)) << "\n";
        }
        s << "    endloop\n  endfacet\n";
      };
      tri(0, 1, 2);
      if (!el.is_triangle()) tri(0, 2, 3);
    }
    s << "endsolid " << m.group_names[static_cast<std::size_t>(grp)] << "\n";
  }
  return s.str();
}

// Abaqus .inp: nodes, S4/S3 elements in one ELSET per group, one steel material and one shell
// section per set.
std::string inp_text(const SurfaceMesh& m, double thickness, double e, double nu, double rho) {
  std::ostringstream s;
  s << "*HEADING\nbox 90 x 90 m, draft 40 m: the box generator's structural mesh (flexwave "
       "tests/unit/test_imported_case.cpp)\n*NODE\n";
  for (int i = 0; i < m.node_count(); ++i)
    s << i + 1 << ", " << g(m.nodes(i, 0)) << ", " << g(m.nodes(i, 1)) << ", " << g(m.nodes(i, 2))
      << "\n";
  for (int grp = 0; grp < static_cast<int>(m.group_names.size()); ++grp)
    for (int tri = 0; tri < 2; ++tri) {
      bool header = false;
      for (int k = 0; k < m.element_count(); ++k) {
        const flexwave::MeshElement& el = m.elements[static_cast<std::size_t>(k)];
        if (el.group != grp || el.is_triangle() != (tri == 1)) continue;
        if (!header)
          s << "*ELEMENT, TYPE=" << (tri ? "S3" : "S4")
            << ", ELSET=" << m.group_names[static_cast<std::size_t>(grp)] << "\n";
        header = true;
        s << k + 1;
        for (int c = 0; c < el.node_count(); ++c)
          s << ", " << el.nodes[static_cast<std::size_t>(c)] + 1;
        s << "\n";
      }
    }
  s << "*MATERIAL, NAME=STEEL\n*ELASTIC\n"
    << g(e) << ", " << g(nu) << "\n*DENSITY\n"
    << g(rho) << "\n";
  for (const std::string& name : m.group_names)
    s << "*SHELL SECTION, ELSET=" << name << ", MATERIAL=STEEL\n" << g(thickness) << "\n";
  return s.str();
}

constexpr double kThickness = 0.05, kYoungs = 2.1e11, kPoisson = 0.3, kDensity = 7850.0;

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::filesystem::path imported_dir() { return flexwave::test::source_dir() / "cases/box_imported"; }

TEST(ImportedBoxCase, CommittedFilesAreTheGeneratorMeshes) {
  const CaseSpec box = flexwave::read_case(flexwave::test::source_dir() / "cases/box");
  const std::string stl = stl_text(flexwave::build_fluid_mesh(box));
  const std::string inp =
      inp_text(flexwave::build_structural_mesh(box), kThickness, kYoungs, kPoisson, kDensity);
  if (std::getenv("FLEXWAVE_WRITE_CASE_FILES")) {
    std::ofstream(imported_dir() / "hull.stl") << stl;
    std::ofstream(imported_dir() / "model.inp") << inp;
  }
  EXPECT_EQ(file_text(imported_dir() / "hull.stl"), stl)
      << "rewrite with FLEXWAVE_WRITE_CASE_FILES=1";
  EXPECT_EQ(file_text(imported_dir() / "model.inp"), inp)
      << "rewrite with FLEXWAVE_WRITE_CASE_FILES=1";
}

TEST(ImportedBoxCase, MeshesMatchTheGenerator) {
  const CaseSpec box = flexwave::read_case(flexwave::test::source_dir() / "cases/box");
  const CaseSpec imp = flexwave::read_case(imported_dir());
  const SurfaceMesh fg = flexwave::build_fluid_mesh(box), fi = flexwave::build_fluid_mesh(imp);
  // The STL's triangle pairs become the generator's quads again.
  ASSERT_EQ(fi.element_count(), fg.element_count());
  double area_g = 0, area_i = 0;
  for (int e = 0; e < fg.element_count(); ++e) area_g += fg.element_area(e);
  for (int e = 0; e < fi.element_count(); ++e) area_i += fi.element_area(e);
  EXPECT_NEAR(area_i, area_g, 1e-9 * area_g);
  const SurfaceMesh sg = flexwave::build_structural_mesh(box);
  const SurfaceMesh si = flexwave::build_structural_mesh(imp);
  ASSERT_EQ(si.element_count(), sg.element_count());
  ASSERT_EQ(si.node_count(), sg.node_count());
  EXPECT_LT((si.nodes - sg.nodes).cwiseAbs().maxCoeff(), 1e-9);
}

// The flexible variant of both: dry modes of the same shell with the same sections.
TEST(ImportedBoxCase, SameDryModes) {
  const std::string common = R"(
name = "box_flexible"
[modes]
flexible = 6
reference_point = [45.0, 0.0, -40.0]
)";
  const std::string gen = common + R"(
[materials.steel]
youngs_modulus = 2.1e11
poisson_ratio = 0.3
density = 7850.0
[structure]
generator = "box"
element_size = 22.5
[[structure.sets]]
name = "bottom"
thickness = 0.05
material = "steel"
[[structure.sets]]
name = "side_xpos"
thickness = 0.05
material = "steel"
[[structure.sets]]
name = "side_xneg"
thickness = 0.05
material = "steel"
[[structure.sets]]
name = "side_ypos"
thickness = 0.05
material = "steel"
[[structure.sets]]
name = "side_yneg"
thickness = 0.05
material = "steel"
)";
  const std::string imp = common + R"(
[structure]
model = "model.inp"
)";
  const CaseSpec cg = flexwave::parse_case(gen, "generated.toml", imported_dir());
  const CaseSpec ci = flexwave::parse_case(imp, "imported.toml", imported_dir());
  flexwave::ModalOptions mo;
  mo.flexible_modes = 6;
  mo.reference_point = cg.reference_point;
  const flexwave::ModalResult rg =
      flexwave::run_modal_analysis(flexwave::build_shell_model(cg), mo);
  const flexwave::ModalResult ri =
      flexwave::run_modal_analysis(flexwave::build_shell_model(ci), mo);
  ASSERT_EQ(rg.omega.size(), ri.omega.size());
  double worst = 0;
  for (Eigen::Index j = 6; j < rg.omega.size(); ++j) {
    ASSERT_GT(rg.omega(j), 0.0);
    worst = std::max(worst, std::abs(ri.omega(j) - rg.omega(j)) / rg.omega(j));
  }
  std::printf(
      "box flexible variant: first flexible frequency %.6g Hz, largest relative "
      "difference of the 6 flexible frequencies %.3g\n",
      rg.omega(6) / (2 * 3.14159265358979), worst);
  EXPECT_LT(worst, 5e-3);
  EXPECT_LT(worst, 1e-9);  // the same mesh and sections: the same eigenproblem
}

// coefficients.csv / excitation.csv of one hydro run: key -> value.
std::map<std::string, double> read_table(const std::filesystem::path& p,
                                         const std::vector<std::string>& keys,
                                         const std::vector<std::string>& values) {
  const flexwave::test::CsvData d = flexwave::test::read_reference_csv(p);
  std::map<std::string, double> out;
  for (const auto& row : d.rows) {
    std::string key;
    for (const auto& k : keys) key += row[static_cast<std::size_t>(d.column(k))] + "|";
    for (const auto& v : values)
      out[key + v] = std::stod(row[static_cast<std::size_t>(d.column(v))]);
  }
  return out;
}

// Largest difference per series (the key without its period), relative to the series' largest
// magnitude; series below 1e-6 of the table's largest magnitude (zero by symmetry) are skipped.
double worst_relative(const std::map<std::string, double>& ref,
                      const std::map<std::string, double>& got, std::string& where) {
  std::map<std::string, double> scale;
  double top = 0;
  const auto series = [](const std::string& key) { return key.substr(key.find('|') + 1); };
  for (const auto& [k, v] : ref) {
    double& s = scale[series(k)];
    s = std::max(s, std::abs(v));
    top = std::max(top, std::abs(v));
  }
  double worst = 0;
  for (const auto& [k, v] : ref) {
    const double s = scale[series(k)];
    if (s < 1e-6 * top) continue;
    const auto it = got.find(k);
    if (it == got.end()) {
      where = "missing " + k;
      return 1e300;
    }
    const double e = std::abs(it->second - v) / s;
    if (e > worst) {
      worst = e;
      where = k;
    }
  }
  return worst;
}

TEST(ImportedBoxCase, SameHydrodynamics) {
  const CaseSpec box = flexwave::read_case(flexwave::test::source_dir() / "cases/box");
  const CaseSpec imp = flexwave::read_case(imported_dir());
  const flexwave::test::TempDir dir_tmp("imported_box_hydro");
  const std::filesystem::path& dir = dir_tmp.path();
  flexwave::Log log(true);
  flexwave::run_hydro_stage(box, dir / "generator", log);
  flexwave::run_hydro_stage(imp, dir / "imported", log);
  for (const auto& [file, keys, values] :
       std::vector<std::tuple<std::string, std::vector<std::string>, std::vector<std::string>>>{
           {"coefficients.csv", {"period_s", "i", "j"}, {"added_mass", "damping"}},
           {"excitation.csv", {"period_s", "heading_deg", "mode", "method"}, {"re", "im"}}}) {
    const auto ref = read_table(dir / "generator/hydro" / file, keys, values);
    const auto got = read_table(dir / "imported/hydro" / file, keys, values);
    ASSERT_FALSE(ref.empty());
    std::string where;
    const double worst = worst_relative(ref, got, where);
    std::printf("box_imported vs box, %s: largest relative difference %.3g (at %s)\n", file.c_str(),
                worst, where.c_str());
    EXPECT_LT(worst, 5e-3) << file << " at " << where;
  }
}

}  // namespace
