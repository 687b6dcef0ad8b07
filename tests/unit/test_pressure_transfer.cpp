// Energy-constrained pressure transfer (transfer/PressureMapping.hpp and its four methods):
// exactness for quadratic fields, the virtual-work equality of GF-S (round-off) and LF-S
// (shrinking with lambda), the hydrostatic force on the box, one factorisation for many complex
// fields, one class per method from the factory, and bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <memory>

#include "core/Error.hpp"
#include "core/generators/BoxGenerator.hpp"
#include "core/generators/HemisphereGenerator.hpp"
#include "transfer/GffMapping.hpp"
#include "transfer/GfsMapping.hpp"
#include "transfer/LfsMapping.hpp"
#include "transfer/PlanePatch.hpp"
#include "transfer/PressureMapping.hpp"
#include "transfer/PureSmoothingMapping.hpp"

namespace flexwave {
namespace {

// The plate z = -4, x in [-5, 5], y in [-3, 3], normal -z out of the body; (u, v) = (x, -y).
ParametricDomain plate_domain() {
  return ParametricDomain({std::make_shared<PlanePatch>(
      "bottom", Eigen::Vector3d(0, 0, -4), Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(),
      Eigen::Vector2d::Zero(), Eigen::Vector2d(-5, -3), Eigen::Vector2d(5, 3))});
}

// nx x ny cells on the plate, normals -z; triangles = each cell split in two.
SurfaceMesh plate_mesh(int nx, int ny, bool triangles) {
  SurfaceMesh m;
  m.add_group("bottom");
  m.nodes.resize((nx + 1) * (ny + 1), 3);
  const auto id = [ny](int i, int j) { return i * (ny + 1) + j; };
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j)
      m.nodes.row(id(i, j)) << -5 + 10.0 * i / nx, -3 + 6.0 * j / ny, -4;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const int a = id(i, j), b = id(i, j + 1), c = id(i + 1, j + 1), d = id(i + 1, j);
      if (triangles) {
        m.elements.push_back({{a, b, c, -1}, 0});
        m.elements.push_back({{a, c, d, -1}, 0});
      } else {
        m.elements.push_back({{a, b, c, d}, 0});
      }
    }
  return m;
}

// Plate "modes": vertical translations w_i(x, y) = 1, x, y (heave, pitch, roll).
double plate_w(int i, double x, double y) {
  switch (i) {
    case 0:
      return 1;
    case 1:
      return x;
    default:
      return y;
  }
}
constexpr int plate_modes = 3;
Eigen::MatrixXd plate_translations(const Eigen::MatrixX3d& x) {
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(3 * x.rows(), plate_modes);
  for (Eigen::Index q = 0; q < x.rows(); ++q)
    for (int i = 0; i < plate_modes; ++i) t(3 * q + 2, i) = plate_w(i, x(q, 0), x(q, 1));
  return t;
}

// Rigid-body translations and rotations about the origin.
Eigen::MatrixXd rigid_translations(const Eigen::MatrixX3d& x) {
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(3 * x.rows(), 6);
  for (Eigen::Index q = 0; q < x.rows(); ++q) {
    const Eigen::Vector3d p = x.row(q).transpose();
    for (int k = 0; k < 3; ++k) {
      t(3 * q + k, k) = 1;
      t.block<3, 1>(3 * q, 3 + k) = Eigen::Vector3d::Unit(k).cross(p);
    }
  }
  return t;
}

Eigen::MatrixX3d centroids(const SurfaceMesh& m) {
  Eigen::MatrixX3d c(m.element_count(), 3);
  for (int e = 0; e < m.element_count(); ++e) c.row(e) = m.element_centroid(e).transpose();
  return c;
}

struct Plate {
  SurfaceMesh fluid = plate_mesh(40, 24, false);     // 960 panels, 0.25 m
  SurfaceMesh structure = plate_mesh(20, 12, true);  // 480 triangles
  ParametricDomain domain = plate_domain();
  std::unique_ptr<PressureMapping> make(PressureMethod method, double lambda = 1e4) const {
    PressureMappingOptions o;
    o.lambda = lambda;
    return make_pressure_mapping(method, SmoothingMesh(domain, {{10, 6}}),  // 4 panels per macro
                                 fluid_panels(fluid, plate_translations(centroids(fluid))),
                                 {structure, {}, plate_translations(structure.nodes)}, o);
  }
};

Eigen::VectorXd quadratic(const Eigen::MatrixX3d& x) {
  Eigen::VectorXd v(x.rows());
  for (Eigen::Index q = 0; q < x.rows(); ++q) {
    const double u = x(q, 0), w = -x(q, 1);
    v(q) = 1 + 2 * u - 3 * w + u * u - u * w + 0.5 * w * w;
  }
  return v;
}

TEST(PressureTransfer, QuadraticFieldOnThePlate) {
  const Plate plate;
  const Eigen::MatrixXcd p = quadratic(centroids(plate.fluid)).cast<std::complex<double>>();
  const Eigen::VectorXd exact = quadratic(plate.structure.nodes);
  // int p dA over the plate: 60 + int u^2 (500) + int w^2 / 2 (90).
  const double total = 650;
  for (PressureMethod m :
       {PressureMethod::pure, PressureMethod::gf_s, PressureMethod::gf_f, PressureMethod::lf_s}) {
    const std::unique_ptr<PressureMapping> tr = plate.make(m);
    const PressureMappingResult r = tr->apply(p);
    const double err =
        (r.node_pressure.col(0).real() - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
    const double ferr = std::abs(r.total_force(0, 2).real() - total) / total;
    std::printf(
        "plate quadratic, %s: max nodal error %.2e, total force error %.2e, work "
        "mismatch %.2e\n",
        to_string(m), err, ferr, r.work_mismatch(0));
    EXPECT_LT(r.node_pressure.imag().cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(std::abs(r.total_force(0, 0)) + std::abs(r.total_force(0, 1)), 1e-9 * total);
    if (m == PressureMethod::pure || m == PressureMethod::gf_f) {
      // Quadratics are in the smoothing space and the Gauss rules integrate them exactly; the
      // field that fits the centroid data exactly also meets the fluid-side (GF-F) constraint.
      EXPECT_LT(err, 1e-10);
      EXPECT_LT(ferr, 1e-10);
    } else if (m == PressureMethod::gf_s) {
      // The structural constraint moves the field by the fluid side's midpoint-rule error of
      // int z p (O(h^2)): three global corrections.
      EXPECT_LT(err, 2e-3);
      EXPECT_LT(ferr, 2e-3);
    } else {
      // LF-S imposes that midpoint-rule error per macroelement (3 x 60 penalties, lambda = 1e4).
      EXPECT_LT(err, 1e-1);
      EXPECT_LT(ferr, 2e-3);
      EXPECT_LT(r.work_mismatch(0), 1e-4);
    }
    if (m == PressureMethod::gf_s) {
      EXPECT_EQ(tr->summary().constrained_modes, plate_modes);
      EXPECT_EQ(tr->summary().constraint_rank, plate_modes);
      EXPECT_LT(r.work_mismatch(0), 1e-12);
    }
  }
}

Eigen::VectorXd wavy(const Eigen::MatrixX3d& x) {
  Eigen::VectorXd v(x.rows());
  for (Eigen::Index q = 0; q < x.rows(); ++q) {
    const double u = x(q, 0), w = -x(q, 1);
    v(q) = std::cos(0.9 * u) * std::exp(0.2 * w) + std::sin(1.3 * w);
  }
  return v;
}

TEST(PressureTransfer, VirtualWorkGfsExactLfsShrinksWithLambda) {
  const Plate plate;
  const Eigen::MatrixXcd p = wavy(centroids(plate.fluid)).cast<std::complex<double>>();
  const double pure = plate.make(PressureMethod::pure)->apply(p).work_mismatch(0);
  const double gfs = plate.make(PressureMethod::gf_s)->apply(p).work_mismatch(0);
  const double gff = plate.make(PressureMethod::gf_f)->apply(p).work_mismatch(0);
  std::printf("plate wavy field, work mismatch: pure %.2e, GF-S %.2e, GF-F %.2e\n", pure, gfs, gff);
  EXPECT_GT(pure, 1e-6);  // there is something to correct
  EXPECT_LT(gfs, 1e-12);
  double previous = pure;
  for (double lambda : {1e-2, 1.0, 1e2, 1e4, 1e6, 1e8}) {
    const std::unique_ptr<PressureMapping> tr = plate.make(PressureMethod::lf_s, lambda);
    const PressureMappingResult r = tr->apply(p);
    const Eigen::VectorXd exact = wavy(plate.structure.nodes);
    const double err =
        (r.node_pressure.col(0).real() - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
    std::printf("  LF-S lambda %.0e: work mismatch %.2e, max nodal error %.2e\n", lambda,
                r.work_mismatch(0), err);
    EXPECT_LT(r.work_mismatch(0), previous);
    if (lambda >= 1e6) {
      EXPECT_LT(r.work_mismatch(0), 0.05 * previous);  // ~ 1 / lambda
    }
    EXPECT_LT(err, 5e-2);  // the penalty does not spoil the field
    previous = r.work_mismatch(0);
  }
  EXPECT_LT(previous, 1e-8);
}

// Modes that are nearly dependent over one energy patch (a bending-like cos(pi x / 10) beside
// heave, pitch and roll on 1.25 m patches of the 10 m plate: its departure from a plane there is
// about 1 % of its size): with every work equality kept, a large lambda makes the field take up
// the patches' small midpoint-rule mismatch along those nearly dependent directions, a large
// local distortion; patch_rank_tolerance drops them (PressureMappingOptions) and the field stays
// close to the exact one while the generalized forces stay within the panels' own error.
TEST(PressureTransfer, NearlyDependentModesDroppedPerPatch) {
  const Plate plate;
  const auto modes = [](const Eigen::MatrixX3d& x) {
    Eigen::MatrixXd t = Eigen::MatrixXd::Zero(3 * x.rows(), 4);
    for (Eigen::Index q = 0; q < x.rows(); ++q) {
      for (int i = 0; i < 3; ++i) t(3 * q + 2, i) = plate_w(i, x(q, 0), x(q, 1));
      t(3 * q + 2, 3) = std::cos(3.14159265358979323846 * x(q, 0) / 10.0);
    }
    return t;
  };
  const Eigen::MatrixXcd p = wavy(centroids(plate.fluid)).cast<std::complex<double>>();
  const Eigen::VectorXd exact = wavy(plate.structure.nodes);
  double error[2] = {0, 0}, force[2] = {0, 0};
  int dropped[2] = {0, 0};
  const double tolerance[2] = {0.0, 3e-2};
  for (int k = 0; k < 2; ++k) {
    PressureMappingOptions o;
    o.lambda = 1e6;
    o.patch_rank_tolerance = tolerance[k];
    const LfsMapping lfs(SmoothingMesh(plate.domain, {{10, 6}}),
                         fluid_panels(plate.fluid, modes(centroids(plate.fluid))),
                         {plate.structure, {}, modes(plate.structure.nodes)}, o);
    const PressureMappingResult r = lfs.apply(p);
    error[k] =
        (r.node_pressure.col(0).real() - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
    force[k] = r.work_mismatch(0);
    dropped[k] = lfs.summary().energy_directions_dropped;
    std::printf(
        "plate, 4 modes, LF-S lambda 1e6, rank tolerance %.0e: %d of %d directions dropped, max "
        "nodal error %.2e, work mismatch %.2e\n",
        tolerance[k], dropped[k], 4 * lfs.summary().energy_patches, error[k], force[k]);
  }
  EXPECT_EQ(dropped[0], 0);
  EXPECT_GT(dropped[1], 0);
  EXPECT_LT(error[1], 0.5 * error[0]);
  EXPECT_LT(error[1], 5e-2);
  EXPECT_LT(force[1], 1e-3);  // pure smoothing: 1.3e-2 (the panels' midpoint-rule error)
}

TEST(PressureTransfer, HydrostaticForceOnTheBox) {
  const BoxGeometry g;
  const SurfaceMesh fluid = generate_box_surface(g, 11.25);     // 192 panels
  const SurfaceMesh structure = generate_box_surface(g, 15.0);  // non-matching quads
  const ParametricDomain box = box_domain(g.length, g.beam, g.draft);
  const double rho_g = 1025 * 9.80665;
  const Eigen::MatrixX3d c = centroids(fluid);
  const Eigen::MatrixXcd p = (-rho_g * c.col(2)).cast<std::complex<double>>();
  const double buoyancy = rho_g * g.length * g.beam * g.draft;
  for (PressureMethod m : {PressureMethod::pure, PressureMethod::gf_s, PressureMethod::lf_s}) {
    PressureMappingOptions o;
    o.lambda = 1e4;  // as measured when the default was 1e4
    const std::unique_ptr<PressureMapping> tr = make_pressure_mapping(
        m, SmoothingMesh(box, grids_for_size(box, smoothing_size_for_ratio(box, 192, 4.0))),
        fluid_panels(fluid, rigid_translations(c)),
        {structure, {}, rigid_translations(structure.nodes)}, o);
    const PressureMappingResult r = tr->apply(p);
    const double err = std::abs(r.total_force(0, 2).real() - buoyancy) / buoyancy;
    const double side = (std::abs(r.total_force(0, 0)) + std::abs(r.total_force(0, 1))) / buoyancy;
    const double ferr = std::abs(r.fluid_total_force(0, 2).real() - buoyancy) / buoyancy;
    std::printf(
        "box hydrostatic, %s: heave force error %.2e (fluid side %.2e), horizontal %.2e, "
        "work mismatch %.2e\n",
        to_string(m), err, ferr, side, r.work_mismatch(0));
    EXPECT_LT(ferr, 1e-12);
    // Linear in z: exact on the patches for pure smoothing and GF-S. LF-S's energy patches
    // (22.5 m macroelements) hold parts of 15 m structural elements and whole 11.25 m panels, so
    // its per-patch equalities are not all met by the exact field: small, bounded error.
    const double tol = m == PressureMethod::lf_s ? 1e-3 : 1e-9;
    EXPECT_LT(err, tol);
    EXPECT_LT(side, tol);
    EXPECT_LT(r.work_mismatch(0), tol);
    // Heave generalized force = buoyancy on the structural mesh.
    EXPECT_LT(std::abs(r.structure_forces(2, 0).real() - buoyancy) / buoyancy, tol);
  }
}

// The seed's hemisphere meshes (fluid 24 x 18 = 432 panels, structure 12 x 8), radius 45 m: the
// transferred hydrostatic pressure's heave force against the fluid side's sum -p A n_z (the same
// faceted panels: ~1.5 % below Archimedes' 2/3 pi R^3 rho g) and GF-S's exact work equality.
TEST(PressureTransfer, HydrostaticForceOnTheHemisphere) {
  const double r = 45, rho_g = 1025 * 9.80665;
  const SurfaceMesh fluid = generate_hemisphere_surface({r, 0.0, false}, 24, 18);
  const SurfaceMesh structure = generate_hemisphere_surface({r, 0.0, false}, 12, 8);
  const ParametricDomain dom = hemisphere_domain(r);
  const Eigen::MatrixX3d c = centroids(fluid);
  const Eigen::MatrixXcd p = (-rho_g * c.col(2)).cast<std::complex<double>>();
  const double archimedes = rho_g * 2.0 / 3.0 * 3.14159265358979 * r * r * r;
  for (PressureMethod m : {PressureMethod::pure, PressureMethod::gf_s, PressureMethod::lf_s}) {
    PressureMappingOptions o;
    o.lambda = 1e4;  // as measured when the default was 1e4
    const std::unique_ptr<PressureMapping> tr = make_pressure_mapping(
        m, SmoothingMesh(dom, grids_for_size(dom, smoothing_size_for_ratio(dom, 432, 4.0))),
        fluid_panels(fluid, rigid_translations(c)),
        {structure, {}, rigid_translations(structure.nodes)}, o);
    const PressureMappingResult res = tr->apply(p);
    const double fz = res.fluid_total_force(0, 2).real();
    const double err = std::abs(res.total_force(0, 2).real() - fz) / fz;
    const double side = (std::abs(res.total_force(0, 0)) + std::abs(res.total_force(0, 1))) / fz;
    std::printf(
        "hemisphere hydrostatic, %s: fluid heave force / Archimedes - 1 = %.2e, structure "
        "vs fluid %.2e, horizontal %.2e, work mismatch %.2e\n",
        to_string(m), fz / archimedes - 1, err, side, res.work_mismatch(0));
    EXPECT_LT(std::abs(fz / archimedes - 1), 0.02);
    if (m == PressureMethod::gf_s) {
      // Heave is a mode: the structural heave force equals the fluid one to round-off.
      EXPECT_LT(res.work_mismatch(0), 1e-12);
      EXPECT_LT(err, 1e-12);
      EXPECT_LT(side, 1e-12);
    } else if (m == PressureMethod::lf_s) {
      EXPECT_LT(err, 1e-3);  // lambda = 1e4
      EXPECT_LT(side, 1e-4);
    } else {
      // Pure smoothing integrates the smooth field over the coarser 12 x 8 facets (their
      // inscribed volume is ~5 % short against the fluid mesh's 1.3 %).
      EXPECT_LT(err, 0.05);
      EXPECT_LT(side, 1e-12);
    }
  }
}

TEST(PressureTransfer, OneFactorisationForManyComplexFields) {
  const Plate plate;
  const std::unique_ptr<PressureMapping> tr = plate.make(PressureMethod::gf_s);
  const Eigen::MatrixX3d c = centroids(plate.fluid);
  const Eigen::Index nf = 12;
  Eigen::MatrixXcd p(c.rows(), nf);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (Eigen::Index q = 0; q < c.rows(); ++q)
      p(q, f) = {std::cos(0.3 * f * c(q, 0) + 0.1 * c(q, 1)), std::sin(0.2 * f * c(q, 1))};
  const PressureMappingResult all = tr->apply(p);
  EXPECT_EQ(tr->summary().factorisations, 1);
  double diff = 0;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const PressureMappingResult one = tr->apply(p.col(f));
    diff =
        std::max(diff, (one.nodal_forces.col(0) - all.nodal_forces.col(f)).cwiseAbs().maxCoeff());
    // Real and imaginary parts are transferred independently.
    const PressureMappingResult re = tr->apply(p.col(f).real().cast<std::complex<double>>());
    diff = std::max(
        diff,
        (re.node_pressure.col(0).real() - all.node_pressure.col(f).real()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(diff, 1e-10 * all.nodal_forces.cwiseAbs().maxCoeff());
  EXPECT_LT(all.work_mismatch.maxCoeff(), 1e-12);
  std::printf("%s\n", tr->summary().text().c_str());
}

// make_pressure_mapping gives each method of the name table its own class, named as the table
// says; the case-file names are read exactly (case-sensitive) and nothing else is a method.
TEST(PressureTransfer, OneClassPerMethodFromTheFactory) {
  const Plate plate;
  ASSERT_EQ(pressure_methods().size(), 4u);
  for (const PressureMethodName& n : pressure_methods()) {
    const std::unique_ptr<PressureMapping> tr = plate.make(n.method);
    EXPECT_EQ(tr->method(), n.method);
    EXPECT_STREQ(tr->name(), n.label);
    EXPECT_EQ(tr->summary().text().rfind(std::string(n.label) + ": ", 0), 0u);
    EXPECT_EQ(pressure_method_named(n.key), n.method);
    EXPECT_STREQ(case_name(n.method), n.key);
    const PressureMapping* p = tr.get();
    const bool right_class =
        n.method == PressureMethod::pure   ? dynamic_cast<const PureSmoothingMapping*>(p) != nullptr
        : n.method == PressureMethod::gf_s ? dynamic_cast<const GfsMapping*>(p) != nullptr
        : n.method == PressureMethod::gf_f ? dynamic_cast<const GffMapping*>(p) != nullptr
                                           : dynamic_cast<const LfsMapping*>(p) != nullptr;
    EXPECT_TRUE(right_class) << n.key;
  }
  EXPECT_STREQ(to_string(PressureMethod::pure), "pure smoothing");
  EXPECT_FALSE(pressure_method_named("lf-s"));
  EXPECT_FALSE(pressure_method_named("nearest"));
}

TEST(PressureTransfer, BadInputIsAnInputError) {
  const Plate plate;
  PressureMappingOptions o;
  o.lambda = 0;
  EXPECT_THROW(o.validate(), InputError);
  o = {};
  FluidPanels f = fluid_panels(plate.fluid, plate_translations(centroids(plate.fluid)));
  f.areas(3) = 0;
  EXPECT_THROW(
      PureSmoothingMapping(SmoothingMesh(plate.domain, {{10, 6}}), f,
                           {plate.structure, {}, plate_translations(plate.structure.nodes)}),
      InputError);
  // Structural modes of the wrong size.
  EXPECT_THROW(GfsMapping(SmoothingMesh(plate.domain, {{10, 6}}),
                          fluid_panels(plate.fluid, plate_translations(centroids(plate.fluid))),
                          {plate.structure, {}, Eigen::MatrixXd::Zero(3, plate_modes)}),
               InputError);
  const std::unique_ptr<PressureMapping> tr = plate.make(PressureMethod::lf_s);
  EXPECT_THROW(tr->apply(Eigen::MatrixXcd::Zero(5, 1)), InputError);
  Eigen::MatrixXcd nan = Eigen::MatrixXcd::Zero(plate.fluid.element_count(), 1);
  nan(0, 0) = std::nan("");
  EXPECT_THROW(tr->apply(nan), InputError);
}

}  // namespace
}  // namespace flexwave
