// The total pressure of the response stage on both meshes (pipeline/ResponseStage's
// PressureSnapshot), its ParaView files and the side-by-side image, on the rigid box case at one
// period and heading (192 panels, 48 structural elements; about 1 s):
//  * on the fluid panels, -integral p n_j dS of the total pressure balances the body's equation of
//    motion, (-omega^2 M + C) q with the fluid path's q: true only if the incident, diffraction and
//    radiation parts (the latter weighted by -i omega q) carry the right signs and factors;
//  * at the wetted structural nodes the transferred incident part is the pressure that the
//    consistent loads of the closed form rho g e^{Kz} e^{iK(x cos b + y sin b)} apply (lumped as
//    in ResponseStage), to within the smoothing error of the LF-S transfer;
//  * the PVD lists the period's VTU, whose sizes are the meshes';
//  * the side-by-side image has two panels on one colour scale, each covering its mesh.
#include "core/Log.hpp"
#include "hydrostatics/ClassicalRestoring.hpp"
#include "pipeline/ImagesStage.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/Pipeline.hpp"
#include "pipeline/ResponseStage.hpp"
#include "support/TempDir.hpp"
#include "support/TestSupport.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <numbers>
#include <sstream>

namespace flexwave {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct BoxRun {
  CaseSpec c;
  ModesOutcome m;
  ResponseOutcome r;
  test::TempDir tmp{"response_pressure_box"};  // removed at the end of the test program
  std::filesystem::path dir = tmp.path();
};

const BoxRun& box_run() {
  static const BoxRun run = [] {
    BoxRun b;
    b.c = load_case(test::source_dir() / "cases/box");
    b.c.periods = {10.0};
    b.c.headings_deg = {30.0};
    Log log(true);
    b.m = run_modes_stage(b.c, b.dir, log);
    ResponseStageOptions o;
    o.keep = {{10.0, 30.0}};
    o.fields = ResponseStageOptions::Fields::kept;
    b.r = solve_response(b.c, b.m, b.dir, log, o, nullptr);
    return b;
  }();
  return run;
}

TEST(ResponsePressure, FluidTotalPressureBalancesTheEquationOfMotion) {
  const BoxRun& b = box_run();
  ASSERT_EQ(b.r.pressures.size(), 1u);
  const PressureSnapshot& s = b.r.pressures.front();
  const SurfaceMesh& fm = b.r.fluid_mesh;
  ASSERT_EQ(s.fluid.rows(), fm.element_count());
  ASSERT_EQ(s.fluid.cols(), 4);
  // -integral p n dS over the panels for the six rigid modes about the origin (n out of the body).
  Eigen::Matrix<cd, 6, 1> force = Eigen::Matrix<cd, 6, 1>::Zero();
  for (int e = 0; e < fm.element_count(); ++e) {
    const Eigen::Vector3d n = fm.element_normal(e), x = fm.element_centroid(e);
    Eigen::Matrix<double, 6, 1> g;
    g << n, x.cross(n);
    force -= s.fluid(e, kPressureTotal) * fm.element_area(e) * g.cast<cd>();
  }
  ClassicalRestoringInput ri;
  ri.displaced = b.m.displaced;
  ri.mass = b.m.mass.mass;
  ri.centre_of_gravity = b.m.mass.centre_of_gravity;
  ri.water_density = b.c.water_density;
  ri.gravity = b.c.gravity;
  const Matrix6d restoring = classical_restoring(ri);
  const double w = 2 * kPi / 10.0;
  ASSERT_EQ(b.r.frequencies.front().fluid.response.rows(), 6);
  const Eigen::Matrix<cd, 6, 1> q = b.r.frequencies.front().fluid.response.col(0);
  const Eigen::Matrix<cd, 6, 1> want = (-w * w * b.m.modes.modal_mass + restoring).cast<cd>() * q;
  const double scale = restoring(2, 2);  // heave restoring of a 1 m motion
  for (int j = 0; j < 6; ++j)
    EXPECT_LT(std::abs(force[j] - want[j]) / (j < 3 ? scale : 45.0 * scale), 1e-8)
        << "mode " << j + 1 << ": " << force[j] << " vs " << want[j];
  // The motions matter: incident + diffraction alone miss heave by the radiation force (3.7 % of
  // the 1 m heave restoring at this period, far above the 1e-8 balance).
  cd fid = 0;
  for (int e = 0; e < fm.element_count(); ++e)
    fid -= (s.fluid(e, kPressureIncident) + s.fluid(e, kPressureDiffraction)) * fm.element_area(e) *
           fm.element_normal(e).z();
  EXPECT_GT(std::abs(fid - want[2]) / scale, 0.01);
}

TEST(ResponsePressure, StructuralIncidentPressureIsTheLumpedClosedFormAtTheWettedNodes) {
  const BoxRun& b = box_run();
  const PressureSnapshot& s = b.r.pressures.front();
  const SurfaceMesh& sm = b.m.model.mesh;
  ASSERT_EQ(s.structure.rows(), sm.node_count());
  const double w = 2 * kPi / 10.0, k = w * w / b.c.gravity, beta = 30.0 * kPi / 180.0;
  const double rg = b.c.water_density * b.c.gravity;
  const auto incident = [&](const Eigen::Vector3d& x) {
    return rg * std::exp(k * x.z()) *
           std::exp(cd(0.0, k * (x.x() * std::cos(beta) + x.y() * std::sin(beta))));
  };
  // The consistent loads of the closed form, f_i = -int N_i p n dGamma (n out of the structure),
  // by 3 x 3 Gauss points on each wetted quadrilateral, and the lumped pressure of ResponseStage.
  const int n = sm.node_count();
  Eigen::VectorXcd fn = Eigen::VectorXcd::Zero(n);  // f_i . a_i
  Eigen::MatrixX3d a = Eigen::MatrixX3d::Zero(n, 3);
  for (int e : b.r.wetted_elements) {
    const MeshElement& el = sm.elements[static_cast<std::size_t>(e)];
    ASSERT_EQ(el.node_count(), 4);
    for (int q = 0; q < 4; ++q)
      a.row(el.nodes[static_cast<std::size_t>(q)]) +=
          sm.element_area(e) * sm.element_normal(e).transpose() / 4.0;
  }
  const double gx[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  for (int e : b.r.wetted_elements) {
    const MeshElement& el = sm.elements[static_cast<std::size_t>(e)];
    Eigen::Vector3d x[4];
    for (int q = 0; q < 4; ++q) x[q] = sm.nodes.row(el.nodes[static_cast<std::size_t>(q)]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double u = gx[i], v = gx[j];
        const double N[4] = {(1 - u) * (1 - v) / 4, (1 + u) * (1 - v) / 4, (1 + u) * (1 + v) / 4,
                             (1 - u) * (1 + v) / 4};
        const Eigen::Vector3d p = N[0] * x[0] + N[1] * x[1] + N[2] * x[2] + N[3] * x[3];
        const Eigen::Vector3d du = ((1 - v) * (x[1] - x[0]) + (1 + v) * (x[2] - x[3])) / 4;
        const Eigen::Vector3d dv = ((1 - u) * (x[3] - x[0]) + (1 + u) * (x[2] - x[1])) / 4;
        const Eigen::Vector3d nda = du.cross(dv) * gw[i] * gw[j];  // along the element normal
        for (int q = 0; q < 4; ++q) {
          const int node = el.nodes[static_cast<std::size_t>(q)];
          fn(node) -= N[q] * incident(p) * nda.dot(a.row(node).transpose());
        }
      }
  }
  double worst = 0, scale = 0;
  int checked = 0;
  for (int i = 0; i < n; ++i) {
    const double a2 = a.row(i).squaredNorm();
    if (a2 == 0) {
      EXPECT_EQ(s.structure(i, kPressureIncident), cd(0.0)) << "dry node " << i;
      continue;
    }
    const cd want = -fn(i) / a2;
    scale = std::max(scale, std::abs(want));
    worst = std::max(worst, std::abs(s.structure(i, kPressureIncident) - want));
    ++checked;
  }
  EXPECT_EQ(checked, 57);  // every node of the 48 wetted elements
  // What is left is the transfer's own error: SEA smoothing of 192 constant 11.25 m panels, 4 per
  // smoothing element, LF-S at lambda = 1e3, against a field that falls to e^{-Kd} = 0.2 over the
  // 40 m draft; measured 14.9 % of the largest value, at a waterline corner (docs/VERIFICATION.md).
  EXPECT_LT(worst / scale, 0.16) << "worst " << worst << " Pa of " << scale;
  // The total is the sum of its parts.
  const Eigen::VectorXcd sum = s.structure.col(kPressureIncident) +
                               s.structure.col(kPressureDiffraction) +
                               s.structure.col(kPressureRadiation);
  EXPECT_LT((sum - s.structure.col(kPressureTotal)).cwiseAbs().maxCoeff(), 1e-9 * rg);
  // The radiation part is there (the box heaves at 10 s).
  EXPECT_GT(s.structure.col(kPressureRadiation).cwiseAbs().maxCoeff(), 0.01 * rg);
}

TEST(ResponsePressure, ParaViewFilesListThePeriodWithTheMeshSizes) {
  const BoxRun& b = box_run();
  const std::filesystem::path pvd_f = b.dir / "response/pressure_fluid_h30.pvd";
  const std::filesystem::path pvd_s = b.dir / "response/pressure_structure_h30.pvd";
  ASSERT_TRUE(std::filesystem::exists(pvd_f));
  ASSERT_TRUE(std::filesystem::exists(pvd_s));
  EXPECT_EQ(b.r.field_files.size(), 2u);
  const std::string f = slurp(pvd_f);
  EXPECT_NE(f.find("type=\"Collection\""), std::string::npos);
  EXPECT_NE(f.find("timestep=\"10\""), std::string::npos);
  EXPECT_NE(f.find("file=\"fields/pressure_fluid_h30_T10.vtu\""), std::string::npos);
  const std::string vf = slurp(b.dir / "response/fields/pressure_fluid_h30_T10.vtu");
  EXPECT_NE(vf.find("NumberOfCells=\"" + std::to_string(b.r.fluid_mesh.element_count()) + "\""),
            std::string::npos);
  // Panel pressures are cell data, structural pressures point data.
  EXPECT_LT(vf.find("<CellData>"), vf.find("Name=\"p_re\""));
  const std::string vs = slurp(b.dir / "response/fields/pressure_structure_h30_T10.vtu");
  EXPECT_NE(vs.find("NumberOfPoints=\"" + std::to_string(b.m.model.mesh.node_count()) + "\""),
            std::string::npos);
  EXPECT_LT(vs.find("Name=\"p_abs\""), vs.find("<CellData>"));
}

TEST(ResponsePressure, SideBySideImageHasBothMeshesOnOneScale) {
  const BoxRun& b = box_run();
  PressureImageRequest q;
  q.part = "real";
  q.meshes = "both";
  q.width = 600;
  q.height = 320;
  const ContourImage img = pressure_image(b.c, b.m, b.r, b.r.pressures.front(), q);
  EXPECT_EQ(img.image.width(), 600);
  EXPECT_EQ(img.image.height(), 320);
  ASSERT_EQ(img.panels.size(), 2u);
  // Signed field: the diverging map on [-m, m], m the largest |Re p| on the fluid panels, kPa.
  const PressureSnapshot& s = b.r.pressures.front();
  const double m = s.fluid.col(0).real().cwiseAbs().maxCoeff() / 1000.0;
  EXPECT_EQ(img.color_map, ColorMapKind::cool_warm);
  EXPECT_NEAR(img.range_max, m, 1e-9 * m);
  EXPECT_NEAR(img.range_min, -m, 1e-9 * m);
  // Each panel covers a good part of its viewport with non-background pixels.
  for (const PanelView& v : img.panels) {
    int covered = 0, total = 0;
    for (int y = v.y0; y < v.y0 + v.height; y += 2)
      for (int x = v.x0; x < v.x0 + v.width; x += 2) {
        const Rgba8 p = img.image.pixel(x, y);
        ++total;
        if (!(p.r == 255 && p.g == 255 && p.b == 255)) ++covered;
      }
    EXPECT_GT(covered, total / 5) << "panel at x0 = " << v.x0;
  }
  EXPECT_EQ(pressure_image_name(q, 10.0, 30.0), "pressure_total_real_T10_h30.png");
}

TEST(ResponsePressure, WettedSubmeshRenumbersTheNodesOfTheElements) {
  SurfaceMesh m;
  m.nodes.resize(6, 3);
  m.nodes << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0;
  m.group_names = {"a"};
  MeshElement e0, e1;
  e0.nodes = {0, 1, 4, 3};
  e1.nodes = {1, 2, 5, 4};
  m.elements = {e0, e1};
  const WettedSubmesh w = wetted_submesh(m, {1});
  ASSERT_EQ(w.mesh.element_count(), 1);
  EXPECT_EQ(w.mesh.node_count(), 4);
  EXPECT_EQ(w.source_node, (std::vector<int>{1, 2, 5, 4}));
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(w.mesh.nodes.row(w.mesh.elements[0].nodes[static_cast<std::size_t>(k)]),
              m.nodes.row(e1.nodes[static_cast<std::size_t>(k)]));
}

}  // namespace
}  // namespace flexwave
