// Displacements and stresses at output points per mode (solver/response/ModalRecovery.hpp): rigid
// motions give their displacement and no stress, a prescribed pure bending of a plate gives the
// closed-form fibre stresses, the recovery axes follow global x (not the element edges), and bad
// points and sets are input errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <string>

#include "core/Error.hpp"
#include "core/generators/BargeGenerator.hpp"
#include "core/generators/PlateGenerator.hpp"
#include "solver/response/ModalRecovery.hpp"
#include "solver/structure/ModalAnalysis.hpp"
#include "solver/structure/StressRecovery.hpp"

namespace {

using flexwave::RecoveryPointSpec;
using flexwave::ShellModel;
using flexwave::ShellSection;

constexpr double kE = 7.9e7, kNu = 0.3, kT = 0.03048;

void expect_input_error(const std::function<void()>& f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << text;
  } catch (const flexwave::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

// The barge of cases/barge at 1.524 m elements (built once for the tests of this file).
const ShellModel& coarse_barge() {
  static const ShellModel model = [] {
    flexwave::SurfaceMesh m = flexwave::generate_barge_structure(flexwave::BargeGeometry{}, 1.524);
    std::vector<ShellSection> s(m.group_names.size(), ShellSection{kT, kE, kNu, 0.0});
    s[static_cast<std::size_t>(m.group_index("deck"))].density = 30897.0;
    s[static_cast<std::size_t>(m.group_index("bottom"))].density = 10068.0;
    return flexwave::assemble_shell_model(std::move(m), std::move(s));
  }();
  return model;
}

// A 2 x 1 m plate (8 x 4 quads) rotated by phi about z.
ShellModel plate(double phi) {
  flexwave::SurfaceMesh m = flexwave::generate_plate(2.0, 1.0, 8, 4, false);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int i = 0; i < m.node_count(); ++i)
    m.nodes.row(i) = (r * m.nodes.row(i).transpose()).transpose();
  return flexwave::assemble_shell_model(std::move(m), {ShellSection{kT, kE, kNu, 7850.0}});
}

// Pure bending about the plate's own y' axis, curvature kappa: w = -kappa x'^2 / 2 with the
// rotation theta_y' = kappa x' (no transverse shear), at every fe node (quad centres included).
Eigen::VectorXd pure_bending(const ShellModel& model, double phi, double kappa) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::VectorXd d = Eigen::VectorXd::Zero(model.dof_count());
  for (Eigen::Index i = 0; i < model.fe_nodes.rows(); ++i) {
    const Eigen::Vector3d xp = r.transpose() * model.fe_nodes.row(i).transpose();
    d(6 * i + 2) = -0.5 * kappa * xp.x() * xp.x();
    d.segment<3>(6 * i + 3) = r * Eigen::Vector3d(0.0, kappa * xp.x(), 0.0);
  }
  return d;
}

Eigen::Vector3d node(const ShellModel& m, int i) { return m.mesh.nodes.row(i).transpose(); }

}  // namespace

TEST(ModalRecovery, UniformTranslationGivesTheNodeDisplacementAndNoStress) {
  const ShellModel& model = coarse_barge();
  Eigen::MatrixXd shapes = Eigen::MatrixXd::Zero(model.dof_count(), 2);
  for (Eigen::Index i = 0; i < model.fe_nodes.rows(); ++i) {
    shapes.block<3, 1>(6 * i, 0) = Eigen::Vector3d(1.0, 2.0, -0.5);
    shapes(6 * i + 2, 1) = 1.0;  // heave
  }
  const std::vector<RecoveryPointSpec> pts = {{"bow", {-15.24, 0.0, -1.2192}, {}},
                                              {"midship", {0.0, 0.0, -1.2192}, {"bottom"}}};
  const auto r = flexwave::modal_recovery(model, shapes, pts, 1e-6);
  ASSERT_EQ(r.points.size(), 2u);
  ASSERT_EQ(r.displacement.rows(), 6);
  ASSERT_EQ(r.displacement.cols(), 2);
  ASSERT_EQ(r.stress.rows(), 2 * flexwave::kStressComponents);
  ASSERT_EQ(r.stress.cols(), 2);
  for (int p = 0; p < 2; ++p) {
    EXPECT_EQ(r.points[static_cast<std::size_t>(p)].name, pts[static_cast<std::size_t>(p)].name);
    EXPECT_LT(r.points[static_cast<std::size_t>(p)].distance, 1e-9);
    EXPECT_LT((node(model, r.points[static_cast<std::size_t>(p)].node) -
               pts[static_cast<std::size_t>(p)].position)
                  .norm(),
              1e-9);
    EXPECT_LT((r.displacement.block<3, 1>(3 * p, 0) - Eigen::Vector3d(1.0, 2.0, -0.5)).norm(),
              1e-15);
    EXPECT_LT((r.displacement.block<3, 1>(3 * p, 1) - Eigen::Vector3d(0.0, 0.0, 1.0)).norm(),
              1e-15);
  }
  // 1 m over an element of 1.5 m would be ~5e7 Pa: round-off only.
  EXPECT_LT(r.stress.cwiseAbs().maxCoeff(), 1e-6);
  // The midship bottom node is shared by bottom, longitudinal and transverse bulkhead elements:
  // only the four bottom ones are used.
  ASSERT_EQ(r.points[1].elements.size(), 4u);
  for (int e : r.points[1].elements)
    EXPECT_EQ(model.mesh.group_names[static_cast<std::size_t>(
                  model.mesh.elements[static_cast<std::size_t>(e)].group)],
              "bottom");
  EXPECT_GT(r.points[0].elements.size(), 2u);  // bow: bottom, end (and a bulkhead)
}

TEST(ModalRecovery, RigidRotationGivesThetaCrossRAndNoStress) {
  const ShellModel& model = coarse_barge();
  const Eigen::Vector3d theta(0.01, -0.02, 0.015);
  const Eigen::MatrixXd shapes = flexwave::rigid_body_modes(model).rightCols(3) * theta;
  const std::vector<RecoveryPointSpec> pts = {{"bow", {-15.24, 0.0, -1.2192}, {}},
                                              {"quarter", {7.62, 0.0, -1.2192}, {"bottom"}},
                                              {"deck", {3.1, 2.5, 0.55}, {"deck"}}};
  const auto r = flexwave::modal_recovery(model, shapes, pts, 1.0);
  for (std::size_t p = 0; p < pts.size(); ++p) {
    const Eigen::Vector3d x = node(model, r.points[p].node);
    const Eigen::Vector3d expected = theta.cross(x);
    EXPECT_LT((r.displacement.block<3, 1>(3 * static_cast<Eigen::Index>(p), 0) - expected).norm(),
              1e-14)
        << pts[p].name;
  }
  EXPECT_GT(r.points[2].distance, 0.1);  // the deck point was moved to its nearest node
  EXPECT_LT(r.stress.cwiseAbs().maxCoeff(), 1e-6);
}

TEST(ModalRecovery, PrescribedPureBendingGivesTheClosedFormFibreStresses) {
  const ShellModel model = plate(0.0);
  const double kappa = 1e-3;  // 1/m
  Eigen::MatrixXd shapes(model.dof_count(), 2);
  shapes.col(0) = pure_bending(model, 0.0, kappa);
  shapes.col(1) = -2.0 * shapes.col(0);
  const std::vector<RecoveryPointSpec> pts = {{"centre", {1.0, 0.5, 0.0}, {}},
                                              {"edge", {0.25, 0.0, 0.0}, {"plate"}}};
  const auto r = flexwave::modal_recovery(model, shapes, pts, 1e-9);
  // eps_xx = z kappa, eps_yy = 0: s11 = E/(1 - nu^2) z kappa, s22 = nu s11 at z = +-t/2.
  const double s = kE / (1.0 - kNu * kNu) * 0.5 * kT * kappa;
  EXPECT_EQ(r.points[0].elements.size(), 4u);
  EXPECT_EQ(r.points[1].elements.size(), 2u);
  for (int p = 0; p < 2; ++p) {
    const Eigen::VectorXd c =
        r.stress.block(flexwave::kStressComponents * p, 0, flexwave::kStressComponents, 1);
    const Eigen::Matrix<double, 9, 1> expected =
        (Eigen::Matrix<double, 9, 1>() << s, kNu * s, 0, -s, -kNu * s, 0, 0, 0, 0).finished();
    EXPECT_LT((c - expected).cwiseAbs().maxCoeff(), 1e-9 * s)
        << pts[static_cast<std::size_t>(p)].name;
    EXPECT_LT((r.stress.block(flexwave::kStressComponents * p, 1, flexwave::kStressComponents, 1) +
               2.0 * c)
                  .cwiseAbs()
                  .maxCoeff(),
              1e-9 * s);  // linear in the mode
    const Eigen::Vector3d x = node(model, r.points[static_cast<std::size_t>(p)].node);
    EXPECT_NEAR(r.displacement(3 * p + 2, 0), -0.5 * kappa * x.x() * x.x(), 1e-15);
  }
  EXPECT_STREQ(flexwave::stress_component_name(0), "s11_top");
  EXPECT_STREQ(flexwave::stress_component_name(5), "s12_bottom");
  EXPECT_STREQ(flexwave::stress_component_name(8), "s12_membrane");
  EXPECT_EQ(flexwave::stress_component_name(9), nullptr);
}

TEST(ModalRecovery, AxesFollowGlobalXNotTheElementEdges) {
  // The plate turned by 30 degrees about z: its element axes run along the turned edges, the
  // recovery axes along global x: s11 is sigma_xx of the global tensor (ElementStress::top_global).
  const double phi = 30.0 * 3.14159265358979323846 / 180.0, kappa = 2e-3;
  const ShellModel model = plate(phi);
  const Eigen::MatrixXd shapes = pure_bending(model, phi, kappa);
  const Eigen::Vector3d centre =
      Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(1.0, 0.5, 0.0);
  const auto r = flexwave::modal_recovery(model, shapes, {{"centre", centre, {}}}, 1e-9);
  const std::vector<flexwave::ElementStress> es = flexwave::element_stresses(model, shapes.col(0));
  double sxx_top = 0, syy_bottom = 0, sxy_top = 0, edge_s11 = 0, area = 0;
  for (int e : r.points[0].elements) {
    const double a = model.mesh.element_area(e);
    const auto& st = es[static_cast<std::size_t>(e)];
    sxx_top += a * st.top_global(0, 0);
    sxy_top += a * st.top_global(0, 1);
    syy_bottom += a * st.bottom_global(1, 1);
    edge_s11 += a * st.top(0);
    area += a;
  }
  EXPECT_NEAR(r.stress(0, 0), sxx_top / area, 1e-9 * std::abs(sxx_top / area));
  EXPECT_NEAR(r.stress(2, 0), sxy_top / area, 1e-9 * std::abs(sxx_top / area));
  EXPECT_NEAR(r.stress(4, 0), syy_bottom / area, 1e-9 * std::abs(sxx_top / area));
  // Closed form: s11 = s (cos^2 phi + nu sin^2 phi), s = E/(1 - nu^2) (t/2) kappa, while the
  // element-axis s11 is s itself.
  const double s = kE / (1.0 - kNu * kNu) * 0.5 * kT * kappa;
  const double c = std::cos(phi), sn = std::sin(phi);
  EXPECT_NEAR(r.stress(0, 0), s * (c * c + kNu * sn * sn), 1e-9 * s);
  EXPECT_NEAR(edge_s11 / area, s, 1e-9 * s);
  EXPECT_GT(std::abs(r.stress(0, 0) - s), 0.1 * s);
}

TEST(ModalRecovery, MatchesElementStressesInRecoveryAxesOnTheBarge) {
  // Any displacement (here a pseudo-random one): the point's rows are the area-weighted means of
  // element_stresses over its elements, rotated into recovery axes; membrane = mean of the fibres.
  const ShellModel& model = coarse_barge();
  Eigen::MatrixXd shapes = Eigen::MatrixXd::Zero(model.dof_count(), 1);
  for (Eigen::Index i = 0; i < shapes.rows(); ++i) shapes(i, 0) = 1e-3 * std::sin(0.37 * i + 1.0);
  const std::vector<RecoveryPointSpec> pts = {{"bilge", {-3.048, -3.6576, -1.2192}, {}},
                                              {"bulkhead", {0.0, 2.4384, 0.0}, {"trans_bulkhead"}}};
  const auto r = flexwave::modal_recovery(model, shapes, pts, 1e-6);
  const std::vector<flexwave::ElementStress> es = flexwave::element_stresses(model, shapes.col(0));
  EXPECT_GT(r.points[0].elements.size(), 4u);  // bottom, side and a transverse bulkhead
  EXPECT_EQ(r.points[1].elements.size(), 4u);
  for (std::size_t p = 0; p < pts.size(); ++p) {
    Eigen::Matrix<double, 9, 1> expected = Eigen::Matrix<double, 9, 1>::Zero();
    double area = 0;
    for (int e : r.points[p].elements) area += model.mesh.element_area(e);
    for (int e : r.points[p].elements) {
      const Eigen::Matrix3d ax = flexwave::recovery_axes(model.mesh.element_normal(e));
      const auto& st = es[static_cast<std::size_t>(e)];
      const Eigen::Matrix3d t = ax * st.top_global * ax.transpose();
      const Eigen::Matrix3d b = ax * st.bottom_global * ax.transpose();
      const double w = model.mesh.element_area(e) / area;
      expected += w * (Eigen::Matrix<double, 9, 1>() << t(0, 0), t(1, 1), t(0, 1), b(0, 0), b(1, 1),
                       b(0, 1), 0.5 * (t(0, 0) + b(0, 0)), 0.5 * (t(1, 1) + b(1, 1)),
                       0.5 * (t(0, 1) + b(0, 1)))
                          .finished();
    }
    const Eigen::VectorXd got =
        r.stress.block(flexwave::kStressComponents * static_cast<Eigen::Index>(p), 0,
                       flexwave::kStressComponents, 1);
    EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff())
        << pts[p].name;
    EXPECT_GT(expected.cwiseAbs().maxCoeff(), 1e3);  // a real stress, not round-off
  }
  // The bulkhead (normal +x) elements measure s11 along global y.
  const Eigen::Matrix3d ax =
      flexwave::recovery_axes(model.mesh.element_normal(r.points[1].elements[0]));
  EXPECT_NEAR(std::abs(ax(0, 1)), 1.0, 1e-12);
}

TEST(ModalRecovery, RecoveryAxesOfHullAndBulkheadElements) {
  using flexwave::recovery_axes;
  // Bottom (normal -z): e1 = x, e2 = -y.
  Eigen::Matrix3d r = recovery_axes(-Eigen::Vector3d::UnitZ());
  EXPECT_LT((r.row(0).transpose() - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  EXPECT_LT((r.row(1).transpose() + Eigen::Vector3d::UnitY()).norm(), 1e-15);
  // Side (normal +y): e1 = x, e2 = y x x = -z.
  r = recovery_axes(Eigen::Vector3d::UnitY());
  EXPECT_LT((r.row(0).transpose() - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  EXPECT_LT((r.row(1).transpose() + Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  // Transverse bulkhead (normal +x): e1 = global y, e2 = x x y = z.
  r = recovery_axes(Eigen::Vector3d::UnitX());
  EXPECT_LT((r.row(0).transpose() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((r.row(1).transpose() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  // A flared bow plate: x projected on the plane, right-handed orthonormal axes.
  const Eigen::Vector3d n = Eigen::Vector3d(-0.6, 0.0, -0.8);
  r = recovery_axes(n);
  EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  EXPECT_LT((r.row(0).transpose() - Eigen::Vector3d(0.8, 0.0, -0.6)).norm(), 1e-14);
}

TEST(ModalRecovery, BadPointsSetsAndShapesAreInputErrors) {
  const ShellModel model = plate(0.0);
  const Eigen::MatrixXd shapes = Eigen::MatrixXd::Zero(model.dof_count(), 1);
  using flexwave::modal_recovery;
  expect_input_error(
      [&] {
        modal_recovery(model, shapes, {{"bow", {1.0, 0.5, 0.3}, {}}}, 0.1);
      },
      "output point 'bow': position (1, 0.5, 0.3) m is 0.3 m from the nearest structural node");
  expect_input_error(
      [&] {
        modal_recovery(model, shapes, {{"bow", {1.0, 0.5, 0.3}, {}}}, 0.1);
      },
      "more than the tolerance 0.1 m");
  expect_input_error(
      [&] {
        modal_recovery(model, shapes, {{"p", {1.0, 0.5, 0.0}, {"keel"}}}, 0.1);
      },
      "set 'keel' is not an element set of the structure");
  expect_input_error(
      [&] {
        modal_recovery(model, shapes, {{"p", {1.0, 0.5, 0.0}, {"keel"}}}, 0.1);
      },
      "use one of: plate");
  expect_input_error(
      [&] {
        modal_recovery(model, Eigen::MatrixXd::Zero(12, 1), {{"p", {1, 0.5, 0}, {}}}, 0.1);
      },
      "the mode shapes have 12 rows");
  expect_input_error(
      [&] {
        modal_recovery(model, shapes, {{"p", {1, 0.5, 0}, {}}}, -1.0);
      },
      "tolerance");
  // A node on the bottom only: no deck element at it.
  const ShellModel& barge = coarse_barge();
  expect_input_error(
      [&] {
        modal_recovery(barge, Eigen::MatrixXd::Zero(barge.dof_count(), 1),
                       {{"midship", {0.0, 0.0, -1.2192}, {"deck"}}}, 1e-6);
      },
      "output point 'midship': no element of the sets deck contains its node");
}
