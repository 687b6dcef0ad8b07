// Pure smoothing (transfer/SmoothingTransfer.hpp): appendix I constraints, exactness for linear
// fields on the box's flat patches, continuity across edges, seams and poles, convergence for
// smooth fields on the hemisphere and the half-cylinder, and bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>

#include "core/Error.hpp"
#include "core/generators/BoxGenerator.hpp"
#include "core/generators/HalfCylinderGenerator.hpp"
#include "core/generators/HemisphereGenerator.hpp"
#include "io/CaseReader.hpp"
#include "pipeline/CaseDomain.hpp"
#include "pipeline/CaseModels.hpp"
#include "support/TestSupport.hpp"
#include "transfer/NodalConstraints.hpp"
#include "transfer/PlanePatch.hpp"
#include "transfer/SmoothingTransfer.hpp"

namespace flexwave {
namespace {

constexpr double pi = std::numbers::pi;

// The seed's example (appendix I, eqs. I.4-I.7): bar element 3 between nodes 2 and 3 with
// u2 = u1 + 2 u4; T^T k T = k [1 2 -1; 2 4 -2; -1 -2 1] in (u1, u4, u3).
TEST(NodalConstraints, AppendixOneBarExample) {
  const NodalConstraints c(5, {{{{2, 1.0}, {1, -1.0}, {4, -2.0}}}});
  ASSERT_EQ(c.independent_count(), 4);
  EXPECT_TRUE(c.is_constrained(2));
  const Eigen::MatrixXd t = Eigen::MatrixXd(c.transform());
  // Element 3's dofs (u2, u3) in terms of the independent (u0, u1, u3, u4) -> columns 1, 3, 2.
  Eigen::MatrixXd te(2, 3);
  te << t(2, 1), t(2, 3), t(2, 2), t(3, 1), t(3, 3), t(3, 2);
  Eigen::Matrix2d k;
  k << 1, -1, -1, 1;
  Eigen::Matrix3d expected;
  expected << 1, 2, -1, 2, 4, -2, -1, -2, 1;
  EXPECT_LT((te.transpose() * k * te - expected).norm(), 1e-15);
}

TEST(NodalConstraints, ChainsAndRedundantRelationsResolve) {
  // d0 = d1, d1 = d2, d2 = d0 (redundant), d3 = 2 d2 + d4: two of five dofs independent... three.
  const std::vector<LinearRelation> r{{{{1, 1.0}, {0, -1.0}}},
                                      {{{2, 1.0}, {1, -1.0}}},
                                      {{{0, 1.0}, {2, -1.0}}},
                                      {{{3, 1.0}, {2, -2.0}, {4, -1.0}}}};
  const NodalConstraints c(6, r);
  EXPECT_EQ(c.independent_count(), 3);  // {d0 d1 d2} one, d4, d5
  const Eigen::MatrixXd d = Eigen::MatrixXd(c.transform()) * Eigen::MatrixXd::Random(3, 4);
  EXPECT_LT(c.max_residual(r, d), 1e-15);
}

// The smoothed field's value, p-gradient and theta at (patch, uv), parametric components.
struct FieldAt {
  double p;
  Eigen::Vector2d grad, theta;
};
FieldAt field_at(const SmoothingMesh& mesh, const Eigen::VectorXd& d, int patch,
                 const Eigen::Vector2d& uv) {
  const auto ev = mesh.evaluate(patch, uv);
  Eigen::Matrix<double, 9, 1> de;
  for (int i = 0; i < 9; ++i) de(i) = d(ev.dofs[static_cast<std::size_t>(i)]);
  const SmoothingTriangle t = mesh.triangle(ev.element, ev.triangle);
  return {ev.row * de, t.shape_gradient(uv) * de, t.rotations(uv) * de};
}

// Rigid modes at points x (n x 3): columns 3 m + c, m = surge..yaw, c = x, y, z.
Eigen::MatrixXd rigid_fields(const Eigen::MatrixX3d& x) {
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(x.rows(), 18);
  for (Eigen::Index q = 0; q < x.rows(); ++q) {
    const Eigen::Vector3d r = x.row(q).transpose();
    for (int m = 0; m < 3; ++m) f(q, 3 * m + m) = 1;
    for (int m = 0; m < 3; ++m) {
      const Eigen::Vector3d u = Eigen::Vector3d::Unit(m).cross(r);
      for (int c = 0; c < 3; ++c) f(q, 3 * (3 + m) + c) = u(c);
    }
  }
  return f;
}

// A smooth 3-D field for the convergence and continuity checks.
Eigen::VectorXd smooth_field(const Eigen::MatrixX3d& x, double r) {
  Eigen::VectorXd v(x.rows());
  for (Eigen::Index q = 0; q < x.rows(); ++q)
    v(q) = std::cos(1.3 * x(q, 0) / r) * std::exp(x(q, 2) / r) + 0.4 * x(q, 1) / r;
  return v;
}

TEST(SmoothingTransfer, RigidModesExactOnTheBoxPatches) {
  // Seed box: structure 192 quads (11.25 m) -> fluid 48 panels (22.5 m), 1-to-1 smoothing mesh.
  const BoxGeometry g;
  const SurfaceMesh structure = generate_box_surface(g, 11.25);
  const SurfaceMesh fluid = generate_box_surface(g, 22.5);
  const ParametricDomain box = box_domain(g.length, g.beam, g.draft);
  const double h = smoothing_size_for_ratio(box, structure.element_count(), 1.0);
  SmoothingMesh mesh(box, grids_for_size(box, h));
  const Eigen::MatrixX3d targets = fluid_transfer_points(fluid);
  const SmoothingTransfer tr(mesh, structure.nodes, targets);
  const Eigen::MatrixXd out = tr.apply(rigid_fields(structure.nodes));
  const Eigen::MatrixXd exact = rigid_fields(targets);
  const double err = (out - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
  std::printf("box rigid modes, %d smoothing elements: max error %.2e\n", mesh.element_count(),
              err);
  EXPECT_LT(err, 1e-10);
  EXPECT_LT(tr.summary().smoothing.max_constraint_residual, 1e-12);
  EXPECT_TRUE(tr.summary().warnings.empty());
  // Eight edges meet at shared nodes: every node of a side-side or bottom-side edge is tied.
  EXPECT_GT(tr.summary().smoothing.interface.fold_pairs, 0);
  EXPECT_EQ(tr.summary().smoothing.interface.smooth_pairs, 0);
  // The other way round: data at the 48 panels' centroids and vertices, one macroelement per
  // panel. With beta = 0 the C1 quadratic splines of the cross-diagonal mesh that vanish at the
  // nodes and centres are free (InputError); a curvature penalty fixes them and, since linear
  // fields have no curvature, leaves the modes exact (beta = 1e-6 here: with 1e-8 the round-off
  // of this poorly conditioned layout reached 1.2e-10).
  const SmoothingMesh coarse(box, grids_for_size(box, 22.5));
  SmoothingTransferOptions o;
  o.smoothing.beta = 0;
  EXPECT_THROW(SmoothingTransfer(coarse, targets, structure.nodes, o), InputError);
  o.smoothing.beta = 1e-6;
  const SmoothingTransfer back(coarse, targets, structure.nodes, o);
  const Eigen::MatrixXd out2 = back.apply(rigid_fields(targets));
  const double err2 = (out2 - rigid_fields(structure.nodes)).cwiseAbs().maxCoeff() / 45;
  std::printf("box rigid modes, fluid -> structure, beta = 1e-6: max error %.2e\n", err2);
  EXPECT_LT(err2, 1e-10);
}

// The same on the structure's 6-dof layout (ModalResult::shapes): rigid modes exact at the fluid
// panels' centroids and vertices.
TEST(SmoothingTransfer, ModeShapesInTheModalLayout) {
  const BoxGeometry g;
  const SurfaceMesh structure = generate_box_surface(g, 11.25);
  const SurfaceMesh fluid = generate_box_surface(g, 22.5);
  const ParametricDomain box = box_domain(g.length, g.beam, g.draft);
  const SmoothingTransfer tr(SmoothingMesh(box, grids_for_size(box, 11.25)), structure.nodes,
                             fluid_transfer_points(fluid));
  const int n = structure.node_count();
  Eigen::MatrixXd shapes = Eigen::MatrixXd::Zero(6 * n, 6);
  const Eigen::MatrixXd rf = rigid_fields(structure.nodes);
  for (int q = 0; q < n; ++q)
    for (int m = 0; m < 6; ++m) {
      for (int c = 0; c < 3; ++c) shapes(6 * q + c, m) = rf(q, 3 * m + c);
      if (m >= 3) shapes(6 * q + m, m) = 1;  // rotations: not transferred
    }
  std::vector<int> nodes(static_cast<std::size_t>(n));
  std::iota(nodes.begin(), nodes.end(), 0);
  const Eigen::MatrixXd out = transfer_mode_shapes(tr, shapes, nodes);
  const Eigen::MatrixXd exact = rigid_fields(fluid_transfer_points(fluid));
  ASSERT_EQ(out.rows(), 3 * exact.rows());
  double err = 0;
  for (Eigen::Index t = 0; t < exact.rows(); ++t)
    for (int m = 0; m < 6; ++m)
      for (int c = 0; c < 3; ++c)
        err = std::max(err, std::abs(out(3 * t + c, m) - exact(t, 3 * m + c)));
  EXPECT_LT(err / 45, 1e-10);
}

// Value and tangential derivative continuous across the box's folds for a field that is not
// linear: along the bottom / side+x edge and the side+x / side+y corner post.
TEST(SmoothingTransfer, BoxFoldContinuity) {
  const BoxGeometry g;
  const SurfaceMesh structure = generate_box_surface(g, 5.625);
  const ParametricDomain box = box_domain(g.length, g.beam, g.draft);
  const SmoothingMesh mesh(box, grids_for_size(box, 11.25));
  const SmoothingSystem sys(mesh, box.locate(structure.nodes, 1e-6, "node"), {1.0, 1e-8, {}});
  const Eigen::VectorXd d = sys.smooth(smooth_field(structure.nodes, 45));
  // Edge: patch a from uv0a along unit parametric direction ta, patch b likewise, length l.
  const auto jumps = [&](int a, Eigen::Vector2d ua, Eigen::Vector2d ta, int b, Eigen::Vector2d ub,
                         Eigen::Vector2d tb, double l) {
    double jv = 0, jt = 0;
    for (int k = 0; k < 40; ++k) {
      const double s = l * (k + 0.5) / 40;
      const FieldAt fa = field_at(mesh, d, a, ua + s * ta), fb = field_at(mesh, d, b, ub + s * tb);
      jv = std::max(jv, std::abs(fa.p - fb.p));
      jt = std::max({jt, std::abs(fa.grad.dot(ta) - fb.grad.dot(tb)),
                     std::abs(fa.theta.dot(ta) - fb.theta.dot(tb))});
    }
    return std::pair{jv, jt};
  };
  // bottom (u = 45, v from -45 up) and side+x (u = 45, v from -45 up): v = -y on both.
  const auto [v1, t1] = jumps(0, {45, -45}, {0, 1}, 1, {45, -45}, {0, 1}, 90);
  // side+x (v = -45, u = 45 + height) and side+y (u = 45, v = -45 - height): up is +u and -v.
  const auto [v2, t2] = jumps(1, {45, -45}, {1, 0}, 3, {45, -45}, {0, -1}, 40);
  std::printf("box folds: value jumps %.1e %.1e, tangential %.1e %.1e\n", v1, v2, t1, t2);
  EXPECT_LT(std::max(v1, v2), 1e-8);
  EXPECT_LT(std::max(t1, t2), 1e-8);
  // The field differs from the box corners' linear part, so the check is not vacuous.
  EXPECT_GT(sys.summary().interface.clusters, 0);
}

TEST(SmoothingTransfer, QuadraticsReproducedOnOnePlanePatchWithBetaZero) {
  // One plane patch (u, v) = (x, -y) on z = -4; data on a 21 x 13 grid;
  // p = 1 + 2x - 3y + x^2 - xy + 0.5 y^2.
  const ParametricDomain bottom({std::make_shared<PlanePatch>(
      "bottom", Eigen::Vector3d(0, 0, -4), Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(),
      Eigen::Vector2d::Zero(), Eigen::Vector2d(-5, -3), Eigen::Vector2d(5, 3))});
  Eigen::MatrixX3d pts(21 * 13, 3);
  for (int i = 0; i < 21; ++i)
    for (int j = 0; j < 13; ++j) pts.row(i * 13 + j) << -5 + 0.5 * i, -3 + 0.5 * j, -4;
  const auto f = [](const Eigen::MatrixX3d& x) {
    Eigen::VectorXd v(x.rows());
    for (Eigen::Index q = 0; q < x.rows(); ++q) {
      const double a = x(q, 0), b = x(q, 1);
      v(q) = 1 + 2 * a - 3 * b + a * a - a * b + 0.5 * b * b;
    }
    return v;
  };
  SmoothingTransferOptions o;
  o.smoothing.beta = 0;
  Eigen::MatrixX3d t = 0.97 * pts;
  t.col(2).setConstant(-4);
  const SmoothingTransfer tr(SmoothingMesh(bottom, {{5, 3}}), pts, t, o);
  EXPECT_LT((tr.apply(f(pts)) - f(t)).cwiseAbs().maxCoeff(), 1e-10 * f(pts).cwiseAbs().maxCoeff());
}

// Jumps of the smoothed field across every constrained edge, seam and pole of a domain.
struct Jumps {
  double value = 0, tangential = 0, theta = 0, pole = 0;
};

TEST(SmoothingTransfer, HemisphereSeamAndPoleContinuity) {
  const double r = 45;
  const SurfaceMesh data = generate_hemisphere_surface({r, 0.0, false}, 48, 18);
  const ParametricDomain dom = hemisphere_domain(r);
  SmoothingMesh mesh(dom, {{24, 6}});
  const SmoothingSystem sys(mesh, dom.locate(data.nodes, 1e-6, "node"), {1.0, 0.0, {}});
  const Eigen::VectorXd d = sys.smooth(smooth_field(data.nodes, r));
  Jumps j;
  const double a = 2 * pi * r;
  // Sample inside the edge (at a corner the p-gradient of two different sub-triangles would be
  // compared).
  for (int k = 0; k < 40; ++k) {
    const double t = 0.5 * pi * r * (k + 0.5) / 40;
    const FieldAt f0 = field_at(mesh, d, 0, {0, t}), f1 = field_at(mesh, d, 0, {a, t});
    j.value = std::max(j.value, std::abs(f0.p - f1.p));
    j.tangential = std::max(j.tangential, std::abs(f0.grad.y() - f1.grad.y()));
    j.theta = std::max(j.theta, (f0.theta - f1.theta).norm());
  }
  // Pole nodes: one value; theta_s = 0 and theta_t = g . (cos psi, sin psi) for one g.
  std::vector<double> p;
  Eigen::MatrixXd c(25, 2);
  Eigen::VectorXd th(25);
  for (int k = 0; k <= 24; ++k) {
    const double psi = 2 * pi * k / 24;
    const FieldAt f = field_at(mesh, d, 0, {r * psi, 0});
    p.push_back(f.p);
    j.pole = std::max(j.pole, std::abs(f.theta.x()));
    c.row(k) << std::cos(psi), std::sin(psi);
    th(k) = f.theta.y();
  }
  for (double v : p) j.pole = std::max(j.pole, std::abs(v - p[0]));
  const Eigen::Vector2d g = c.colPivHouseholderQr().solve(th);
  j.pole = std::max(j.pole, (c * g - th).cwiseAbs().maxCoeff());
  std::printf("hemisphere jumps: value %.1e, tangential %.1e, theta %.1e, pole %.1e\n", j.value,
              j.tangential, j.theta, j.pole);
  EXPECT_LT(j.value, 1e-8);
  EXPECT_LT(j.tangential, 1e-8);
  EXPECT_LT(j.theta, 1e-8);
  EXPECT_LT(j.pole, 1e-8);
  EXPECT_GT(sys.summary().interface.degenerate_nodes, 0);
  EXPECT_GT(sys.summary().interface.smooth_pairs, 0);
}

TEST(SmoothingTransfer, HalfCylinderRimAndCentreContinuity) {
  const double len = 90, r = 10;
  const SurfaceMesh data = generate_half_cylinder_surface({len, r}, 2.5);
  const ParametricDomain dom = half_cylinder_domain(len, r);
  SmoothingMesh mesh(dom, grids_for_size(dom, 5.0));
  const SmoothingSystem sys(mesh, dom.locate(data.nodes, 0.5, "node"), {1.0, 1e-8, {}});
  const Eigen::VectorXd d = sys.smooth(smooth_field(data.nodes, r));
  Jumps j;
  const double h = 0.5 * pi * r;
  for (int end = 1; end <= 2; ++end)
    for (int k = 0; k < 40; ++k) {
      const double s = -h + 2 * h * (k + 0.5) / 40;
      const double x = end == 1 ? -len / 2 : len / 2;
      const FieldAt fc = field_at(mesh, d, 0, {x, s}), fe = field_at(mesh, d, end, {s, r});
      j.value = std::max(j.value, std::abs(fc.p - fe.p));
      j.tangential = std::max(j.tangential, std::abs(fc.grad.y() - fe.grad.x()));
      j.theta = std::max(j.theta, std::abs(fc.theta.y() - fe.theta.x()));
      // Centre r = 0: one value, theta_s = 0, theta_t = g . (sin phi, -cos phi).
      const FieldAt f0 = field_at(mesh, d, end, {s, 0}), fa = field_at(mesh, d, end, {-h, 0});
      j.pole = std::max({j.pole, std::abs(f0.p - fa.p), std::abs(f0.theta.x())});
    }
  std::printf("half-cylinder jumps: value %.1e, tangential %.1e, theta %.1e, centre %.1e\n",
              j.value, j.tangential, j.theta, j.pole);
  EXPECT_LT(j.value, 1e-8);
  EXPECT_LT(j.tangential, 1e-8);
  EXPECT_LT(j.theta, 1e-8);
  EXPECT_LT(j.pole, 1e-8);
  // Polar map's slopes at r = 0 (eq. 4.3): opposite directions phi = -+pi/2 give opposite slopes
  // of the y-linear part: theta_t(s = -h) = -g_y... checked as a sinusoid through three angles.
  const double t1 = field_at(mesh, d, 2, {-h, 0}).theta.y();
  const double t2 = field_at(mesh, d, 2, {0, 0}).theta.y();
  const double t3 = field_at(mesh, d, 2, {h, 0}).theta.y();
  // theta_t(phi) = g_y sin phi - g_z cos phi: theta(-pi/2) = -theta(pi/2) (eq. 4.3).
  EXPECT_NEAR(t1, -t3, 1e-8 * (std::abs(t1) + std::abs(t2) + 1));
}

TEST(SmoothingTransfer, SmoothFieldConvergesOnHemisphereAndHalfCylinder) {
  // Data: nodes of fine meshes; targets: the seed's fluid meshes' centroids and vertices
  // (off the surface by the faceting; compared with the field at their projections).
  struct Row {
    double h, err;
  };
  const auto run = [](const ParametricDomain& dom, const SurfaceMesh& data, const SurfaceMesh& fl,
                      double r, const std::vector<double>& sizes, const char* name) {
    std::vector<Row> rows;
    const Eigen::MatrixX3d targets = fluid_transfer_points(fl);
    const ParametricPoints tp = dom.locate(targets, 0.05 * r, "target");
    Eigen::MatrixX3d on(targets.rows(), 3);
    for (Eigen::Index q = 0; q < targets.rows(); ++q)
      on.row(q) = dom.patch(tp.patch[static_cast<std::size_t>(q)])
                      .point(tp.uv[static_cast<std::size_t>(q)])
                      .transpose();
    const Eigen::VectorXd exact = smooth_field(on, r);
    for (double h : sizes) {
      SmoothingTransferOptions o;
      o.smoothing.beta = 0;
      o.projection_tolerance = 0.05 * r;
      const SmoothingTransfer tr(SmoothingMesh(dom, grids_for_size(dom, h)), data.nodes, targets,
                                 o);
      const Eigen::VectorXd got = tr.apply(smooth_field(data.nodes, r));
      rows.push_back({h, (got - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff()});
    }
    for (std::size_t i = 0; i < rows.size(); ++i)
      std::printf(
          "%s h = %6.3f m: max relative error %.3e rate %.2f\n", name, rows[i].h, rows[i].err,
          i ? test::observed_rate(rows[i - 1].h, rows[i - 1].err, rows[i].h, rows[i].err) : 0.0);
    return rows;
  };
  const double rs = 45;
  const auto hs = run(hemisphere_domain(rs), generate_hemisphere_surface({rs, 0.0, false}, 144, 36),
                      generate_hemisphere_surface({rs, 0.0, false}, 24, 18), rs,
                      {0.25 * pi * rs / 2, 0.25 * pi * rs / 4, 0.25 * pi * rs / 8}, "hemisphere");
  const double rc = 10;
  const auto hc = run(half_cylinder_domain(90, rc), generate_half_cylinder_surface({90, rc}, 0.5),
                      generate_half_cylinder_surface({90, rc}, 2.5), rc,
                      {0.25 * pi * rc, 0.125 * pi * rc, 0.0625 * pi * rc}, "half-cylinder");
  for (const auto* rows : {&hs, &hc}) {
    const auto& v = *rows;
    EXPECT_GT(test::observed_rate(v[1].h, v[1].err, v[2].h, v[2].err),
              2.5);  // p is quadratic-complete
    EXPECT_LT(v.back().err, 1e-3);
  }
}

TEST(SmoothingTransfer, BadInputNamesTheProblem) {
  const ParametricDomain box = box_domain(10, 10, 4);
  SmoothingMesh mesh(box, grids_for_size(box, 2.0));
  Eigen::MatrixX3d few(3, 3);
  few << 0, 0, -4, 1, 1, -4, 5, 0, -2;
  SmoothingTransferOptions o;
  o.smoothing.beta = 0;
  try {
    SmoothingTransfer(mesh, few, few, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no data point and beta = 0"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("macroelement"), std::string::npos);
  }
  // A node 1 m off the box: beyond a 0.1 m tolerance.
  Eigen::MatrixX3d off = few;
  off(1, 2) = -5;
  o.projection_tolerance = 0.1;
  EXPECT_THROW(SmoothingTransfer(mesh, off, few, o), InputError);
  // Non-conforming grids along the bottom/side+x edge.
  std::vector<PatchGrid> g = grids_for_size(box, 2.0);
  g[1].nv += 1;
  EXPECT_THROW(SmoothingSystem(SmoothingMesh(box, g), box.locate(few, 1, "p"), {1.0, 1e-6, {}}),
               InputError);
  EXPECT_THROW((SmoothingOptions{-1.0, 0.0, {}}).validate(), InputError);
}

}  // namespace
}  // namespace flexwave

namespace flexwave {
namespace {

// Displacement transfer as in the seed's section 4.4: the six rigid modes from a structural mesh
// of the hemisphere (seed: 84 quads + 12 triangles = 12 x 8) to the 432-panel fluid mesh
// (centroids and vertices), 1-to-1 smoothing mesh, beta = 1e-8; refined twice. The error is taken
// against the rigid field at the points' projections on the sphere (the transfer's own error; the
// faceting of the fluid mesh is a separate, geometric matter).
TEST(SmoothingTransfer, HemisphereRigidModesConverge) {
  const double r = 45;
  const ParametricDomain dom = hemisphere_domain(r);
  const SurfaceMesh fluid = generate_hemisphere_surface({r, 0.0, false}, 24, 18);
  const Eigen::MatrixX3d targets = fluid_transfer_points(fluid);
  std::vector<double> h, e;
  for (int k : {1, 2, 4}) {
    const SurfaceMesh st = generate_hemisphere_surface({r, 0.0, false}, 12 * k, 8 * k);
    SmoothingTransferOptions o;
    o.projection_tolerance = 0.05 * r;
    const double size = smoothing_size_for_ratio(dom, st.element_count(), 1.0);
    const SmoothingTransfer tr(SmoothingMesh(dom, grids_for_size(dom, size)), st.nodes, targets, o);
    Eigen::MatrixX3d on(targets.rows(), 3);
    for (Eigen::Index q = 0; q < targets.rows(); ++q)
      on.row(q) = dom.patch(0).point(tr.targets().uv[static_cast<std::size_t>(q)]).transpose();
    const Eigen::MatrixXd exact = rigid_fields(on);
    const Eigen::MatrixXd got = tr.apply(rigid_fields(st.nodes));
    // Translations in m, rotations' displacements in m per rad: relative to R for those.
    double err = 0;
    for (int m = 0; m < 6; ++m)
      err = std::max(err,
                     (got.middleCols(3 * m, 3) - exact.middleCols(3 * m, 3)).cwiseAbs().maxCoeff() /
                         (m < 3 ? 1.0 : r));
    h.push_back(size);
    e.push_back(err);
    std::printf(
        "hemisphere rigid modes, structure %d elements, %d smoothing elements (h = %.2f m): "
        "max error %.3e%s\n",
        st.element_count(), tr.system().mesh().element_count(), size, err,
        tr.summary().warnings.empty() ? "" : " (distance warnings)");
  }
  EXPECT_LT(e[0], 0.02);
  EXPECT_GT(test::observed_rate(h[1], e[1], h[2], e[2]), 2.0);
}

}  // namespace
}  // namespace flexwave

namespace flexwave {
namespace {

// The Wigley hull's two sides (arc-length parameters): keel and stems are folds; the smoothed
// field is continuous across them and close to the field sampled.
TEST(SmoothingTransfer, WigleyKeelAndStemContinuity) {
  const ParametricDomain dom = wigley_domain(100, 10, 6.25);
  Eigen::MatrixX3d pts(2 * 61 * 16, 3);
  int q = 0;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 61; ++i)
      for (int j = 0; j < 16; ++j) {
        const ParametricPatch& p = dom.patch(k);
        const Eigen::Vector2d t(i / 60.0, j / 15.0);
        pts.row(q++) = p.point(p.lower() + t.cwiseProduct(p.upper() - p.lower())).transpose();
      }
  const SmoothingMesh mesh(dom, grids_for_size(dom, 5.0));
  const SmoothingSystem sys(mesh, dom.locate(pts, 1e-6, "hull point"), {1.0, 1e-8, {}});
  const Eigen::VectorXd d = sys.smooth(smooth_field(pts, 10));
  const ParametricPatch& a = dom.patch(0);
  double jv = 0, jt = 0;
  for (int k = 0; k < 40; ++k) {
    // Keel v = lower, along u; stem u = upper, along v.
    const double u = a.lower().x() + (a.upper().x() - a.lower().x()) * (k + 0.5) / 40;
    const double v = a.lower().y() + (a.upper().y() - a.lower().y()) * (k + 0.5) / 40;
    for (const auto& [uv, dir] : {std::pair{Eigen::Vector2d(u, a.lower().y()), 0},
                                  std::pair{Eigen::Vector2d(a.upper().x(), v), 1}}) {
      const FieldAt f0 = field_at(mesh, d, 0, uv), f1 = field_at(mesh, d, 1, uv);
      jv = std::max(jv, std::abs(f0.p - f1.p));
      jt = std::max(
          {jt, std::abs(f0.grad(dir) - f1.grad(dir)), std::abs(f0.theta(dir) - f1.theta(dir))});
    }
  }
  std::printf("Wigley keel/stem jumps: value %.1e, tangential %.1e\n", jv, jt);
  EXPECT_LT(jv, 1e-8);
  EXPECT_LT(jt, 1e-8);
  // The smoothed field reproduces the data closely (the field is smooth, 16 data per element).
  const Eigen::VectorXd at = evaluation_matrix(mesh, dom.locate(pts, 1e-6, "p")) * d;
  const Eigen::VectorXd ref = smooth_field(pts, 10);
  EXPECT_LT((at - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff(), 1e-2);
}

}  // namespace
}  // namespace flexwave

namespace flexwave {
namespace {

// The flexible cylinder of cases/cylinder (docs/CASES.md): axis 1.7069 m above the water, wetted
// circular-segment shell and ends (cylinder_segment_domain). The structural nodes on the wetted
// surface: the nodes of the shell and end elements at z <= 0 (the generator cuts at z = 0).
struct CylinderCase {
  CaseSpec spec;
  SurfaceMesh structure;
  Eigen::MatrixX3d wet_nodes;
  int wet_elements = 0;
};

CylinderCase cylinder_case(double element_size = 0) {
  CylinderCase c;
  c.spec = read_case(test::source_dir() / "cases" / "cylinder" / "case.toml");
  if (element_size > 0) c.spec.structure_element_size = element_size;
  c.structure = build_structural_mesh(c.spec);
  const int shell = c.structure.group_index("shell"), end = c.structure.group_index("end");
  std::vector<bool> wet(static_cast<std::size_t>(c.structure.node_count()), false);
  for (const MeshElement& e : c.structure.elements) {
    if (e.group != shell && e.group != end) continue;
    bool below = true;
    for (int k = 0; k < e.node_count(); ++k)
      below = below && c.structure.nodes(e.nodes[static_cast<std::size_t>(k)], 2) <= 1e-9;
    if (!below) continue;
    ++c.wet_elements;
    for (int k = 0; k < e.node_count(); ++k) wet[static_cast<std::size_t>(e.nodes[k])] = true;
  }
  std::vector<int> idx;
  for (int n = 0; n < c.structure.node_count(); ++n)
    if (wet[static_cast<std::size_t>(n)]) idx.push_back(n);
  c.wet_nodes.resize(static_cast<Eigen::Index>(idx.size()), 3);
  for (std::size_t q = 0; q < idx.size(); ++q)
    c.wet_nodes.row(static_cast<Eigen::Index>(q)) = c.structure.nodes.row(idx[q]);
  return c;
}

// Displacement transfer on the flexible cylinder with the case's smoothing penalties (alpha = 100,
// beta = 1e-7): the six rigid modes and a smooth field from the structural mesh's wetted nodes
// (element size 0.3048 m) to the fluid meshes' centroids and vertices (panel size 0.3048 and
// 0.6096 m), on the 1-to-1 smoothing mesh; and from a structure twice as coarse, for the rate.
// Errors against the fields at the points' projections on the patches (the faceting of the fluid
// mesh is a geometric matter, printed). Translations are constants, which the SEA space holds
// exactly: what remains is round-off, eps / rcond with the case's penalties' rcond ~ 2e-10. The
// rotations' y and z components are sin and cos of s / R on the shell, reproduced to the
// interpolation error of the quadratic-complete element (h / R = 0.08): the bounds are about twice
// the values measured (2.3e-5 R and 1.4e-5 R; smooth field 1.8e-4 and 1.4e-4), and the observed
// rate between the two structures (2.7 for the rotations, 2.5 for the smooth field) must stay
// above 2.
TEST(SmoothingTransfer, FlexibleCylinderRigidModesAndSmoothField) {
  const CylinderCase cc = cylinder_case();
  const ParametricDomain dom = build_parametric_domain(cc.spec);
  const double r = cc.spec.structure.parameters.at("radius");
  SmoothingTransferOptions o;
  o.smoothing.alpha = cc.spec.smoothing.displacement_alpha;
  o.smoothing.beta = cc.spec.smoothing.displacement_beta;
  struct Row {
    double element, panel, size, translation, rotation, smooth, faceting;
  };
  std::vector<Row> rows;
  for (const auto& [element, panel] :
       {std::pair{0.3048, 0.3048}, std::pair{0.3048, 0.6096}, std::pair{0.6096, 0.6096}}) {
    const CylinderCase sc = cylinder_case(element);
    CaseSpec fs = cc.spec;
    fs.fluid_panel_size = panel;
    const Eigen::MatrixX3d targets = fluid_transfer_points(build_fluid_mesh(fs));
    const double size = smoothing_size_for_ratio(dom, sc.wet_elements, 1.0);
    const SmoothingTransfer tr(SmoothingMesh(dom, grids_for_size(dom, size)), sc.wet_nodes, targets,
                               o);
    // Every fluid point located (else the constructor throws), within the faceting's sag of
    // the panel's chord on R, h^2 / (8 R), and without distance warnings.
    EXPECT_EQ(tr.targets().size(), targets.rows());
    EXPECT_LT(tr.summary().max_target_distance, panel * panel / (8 * r) * 1.01);
    EXPECT_LT(tr.summary().max_source_distance, 1e-9);
    EXPECT_TRUE(tr.summary().warnings.empty()) << tr.summary().text();
    Eigen::MatrixX3d on(targets.rows(), 3);
    for (Eigen::Index q = 0; q < targets.rows(); ++q)
      on.row(q) = dom.patch(tr.targets().patch[static_cast<std::size_t>(q)])
                      .point(tr.targets().uv[static_cast<std::size_t>(q)])
                      .transpose();
    Eigen::MatrixXd src(sc.wet_nodes.rows(), 19), exact(targets.rows(), 19);
    src << rigid_fields(sc.wet_nodes), smooth_field(sc.wet_nodes, r);
    exact << rigid_fields(on), smooth_field(on, r);
    const Eigen::MatrixXd err = (tr.apply(src) - exact).cwiseAbs();
    const Row row{element,
                  panel,
                  size,
                  err.leftCols(9).maxCoeff(),
                  err.middleCols(9, 9).maxCoeff() / r,
                  err.col(18).maxCoeff() / exact.col(18).cwiseAbs().maxCoeff(),
                  (rigid_fields(targets) - rigid_fields(on)).cwiseAbs().maxCoeff() / r};
    rows.push_back(row);
    std::printf(
        "cylinder: structure %.4f m, panels %.4f m, smoothing h = %.4f m (%d elements, rcond "
        "%.1e): translations %.2e m, rotations %.2e R, smooth field %.2e; faceting (rotations "
        "at the points) %.2e R\n",
        element, panel, size, tr.system().mesh().element_count(), tr.summary().smoothing.rcond,
        row.translation, row.rotation, row.smooth, row.faceting);
  }
  for (const Row& row : rows) EXPECT_LT(row.translation, 1e-7);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(rows[static_cast<std::size_t>(i)].rotation, 5e-5);
    EXPECT_LT(rows[static_cast<std::size_t>(i)].smooth, 4e-4);
  }
  const double rate_rot =
      test::observed_rate(rows[2].size, rows[2].rotation, rows[1].size, rows[1].rotation);
  const double rate_smooth =
      test::observed_rate(rows[2].size, rows[2].smooth, rows[1].size, rows[1].smooth);
  std::printf("cylinder: observed rates, rotations %.2f, smooth field %.2f\n", rate_rot,
              rate_smooth);
  EXPECT_GT(rate_rot, 2.0);
  EXPECT_GT(rate_smooth, 2.0);
}

// The folds between the shell and the segment ends (rims) and the collapsed corners at the
// waterline, found by InterfaceConstraints from the geometry: counted, and the smoothed field's
// value and tangential derivative continuous across the rims, one value and zero t-derivative
// along the collapsed edges.
TEST(SmoothingTransfer, FlexibleCylinderRimsAndWaterlineCorners) {
  const CylinderCase cc = cylinder_case();
  const ParametricDomain dom = build_parametric_domain(cc.spec);
  const double r = cc.spec.structure.parameters.at("radius");
  const std::vector<PatchGrid> grids = grids_for_size(dom, 0.3048);
  const SmoothingMesh mesh(dom, grids);
  const SmoothingSystem sys(mesh, dom.locate(cc.wet_nodes, 1e-6, "node"), {100.0, 1e-7, {}});
  const int ns = grids[0].nv, nt = grids[1].nv;
  ASSERT_EQ(grids[1].nu, ns);
  const InterfaceReport& rep = sys.summary().interface;
  // Each rim: ns + 1 points, one cylinder node and one end node each, one fold relation (the
  // shared tangent), the two at the waterline corners included; the 4 corners collapse the ends'
  // sides (nt + 1 nodes each).
  EXPECT_EQ(rep.fold_pairs, 2 * (ns + 1));
  EXPECT_EQ(rep.clusters, 2 * (ns - 1) + 4);
  EXPECT_EQ(rep.degenerate_nodes, 4 * (nt + 1));
  EXPECT_EQ(rep.smooth_pairs, 0);
  EXPECT_LT(sys.summary().max_constraint_residual, 1e-12);
  const Eigen::VectorXd d = sys.smooth(smooth_field(cc.wet_nodes, r));
  const ParametricPatch& shell = dom.patch(0);
  const double sw = shell.upper().y(), l = shell.upper().x(), depth = dom.patch(1).upper().y();
  double jv = 0, jt = 0, jc = 0;
  for (int end = 1; end <= 2; ++end) {
    const double x = end == 1 ? -l : l;
    for (int k = 0; k < 60; ++k) {
      const double s = -sw + 2 * sw * (k + 0.5) / 60;
      const FieldAt fc = field_at(mesh, d, 0, {x, s}), fe = field_at(mesh, d, end, {s, depth});
      jv = std::max(jv, std::abs(fc.p - fe.p));
      // d/ds along the rim on both patches (R phi on both).
      jt = std::max(
          {jt, std::abs(fc.grad.y() - fe.grad.x()), std::abs(fc.theta.y() - fe.theta.x())});
    }
    // Collapsed sides s = +-sw: the shell's corner value everywhere, theta_t = 0.
    for (const double side : {-sw, sw}) {
      const double pc = field_at(mesh, d, 0, {x, side}).p;
      for (int k = 0; k <= 10; ++k) {
        const FieldAt f = field_at(mesh, d, end, {side, depth * k / 10});
        jc = std::max({jc, std::abs(f.p - pc), std::abs(f.theta.y())});
      }
    }
  }
  std::printf("flexible cylinder: rim jumps value %.1e, tangential %.1e; corners %.1e\n", jv, jt,
              jc);
  EXPECT_LT(jv, 1e-8);
  EXPECT_LT(jt, 1e-8);
  EXPECT_LT(jc, 1e-8);
}

}  // namespace
}  // namespace flexwave
