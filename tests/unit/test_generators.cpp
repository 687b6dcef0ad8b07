// Mesh generators (src/core/generators): areas, volumes and counts against closed forms,
// conformity, waterline exactness, orientation, and input checks.
#include "core/Error.hpp"
#include "core/SurfaceMesh.hpp"
#include "core/generators/BargeGenerator.hpp"
#include "core/generators/BoxGenerator.hpp"
#include "core/generators/CylinderGenerator.hpp"
#include "core/generators/HalfCylinderGenerator.hpp"
#include "core/generators/HemisphereGenerator.hpp"
#include "core/generators/PlateGenerator.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <utility>

namespace flexwave {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d node(const SurfaceMesh& m, int i) { return m.nodes.row(i).transpose(); }

// The flat triangles of element e, split as SurfaceMesh does (quads about the corner mean).
void for_each_triangle(const SurfaceMesh& m, int e,
                       const std::function<void(const Eigen::Vector3d&, const Eigen::Vector3d&,
                                                const Eigen::Vector3d&)>& f) {
  const MeshElement& el = m.elements[static_cast<std::size_t>(e)];
  if (el.is_triangle()) {
    f(node(m, el.nodes[0]), node(m, el.nodes[1]), node(m, el.nodes[2]));
    return;
  }
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) c += node(m, el.nodes[static_cast<std::size_t>(k)]) / 4.0;
  for (int k = 0; k < 4; ++k)
    f(node(m, el.nodes[static_cast<std::size_t>(k)]),
      node(m, el.nodes[static_cast<std::size_t>((k + 1) % 4)]), c);
}

bool in_groups(const SurfaceMesh& m, int e, const std::set<std::string>& groups) {
  return groups.empty() || groups.count(m.group_names[static_cast<std::size_t>(
                               m.elements[static_cast<std::size_t>(e)].group)]) > 0;
}

double area(const SurfaceMesh& m, const std::set<std::string>& groups = {}) {
  double a = 0.0;
  for (int e = 0; e < m.element_count(); ++e)
    if (in_groups(m, e, groups)) a += m.element_area(e);
  return a;
}

int count(const SurfaceMesh& m, const std::string& group, int corners = 0) {
  int n = 0;
  for (const MeshElement& el : m.elements)
    if (m.group_names[static_cast<std::size_t>(el.group)] == group &&
        (corners == 0 || el.node_count() == corners))
      ++n;
  return n;
}

// Sum of n dA (exact for the faceted surface).
Eigen::Vector3d vector_area(const SurfaceMesh& m, const std::set<std::string>& groups = {}) {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (int e = 0; e < m.element_count(); ++e)
    if (in_groups(m, e, groups))
      for_each_triangle(
          m, e, [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r) {
            s += 0.5 * (q - p).cross(r - p);
          });
  return s;
}

// Volume below the surface with normals out of the body: V = integral of z n_z dA, which needs no
// lid on the waterplane z = 0 (exact for the faceted surface).
double volume_z(const SurfaceMesh& m, const std::set<std::string>& groups = {}) {
  double v = 0.0;
  for (int e = 0; e < m.element_count(); ++e)
    if (in_groups(m, e, groups))
      for_each_triangle(
          m, e, [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r) {
            v += (p.z() + q.z() + r.z()) / 3.0 * 0.5 * (q - p).cross(r - p).z();
          });
  return v;
}

// Volume of a closed surface, V = sum of (centroid . n) dA / 3 (divergence theorem).
double volume_closed(const SurfaceMesh& m, const std::set<std::string>& groups = {}) {
  double v = 0.0;
  for (int e = 0; e < m.element_count(); ++e)
    if (in_groups(m, e, groups))
      for_each_triangle(
          m, e, [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r) {
            v += (p + q + r).dot(0.5 * (q - p).cross(r - p)) / 9.0;
          });
  return v;
}

using Edge = std::pair<int, int>;
// Directed edge uses of the elements.
std::map<Edge, int> directed_edges(const SurfaceMesh& m) {
  std::map<Edge, int> d;
  for (const MeshElement& el : m.elements)
    for (int k = 0; k < el.node_count(); ++k)
      ++d[{el.nodes[static_cast<std::size_t>(k)],
           el.nodes[static_cast<std::size_t>((k + 1) % el.node_count())]}];
  return d;
}
std::map<Edge, int> undirected_edges(const SurfaceMesh& m) {
  std::map<Edge, int> u;
  for (const auto& [e, n] : directed_edges(m))
    u[{std::min(e.first, e.second), std::max(e.first, e.second)}] += n;
  return u;
}
int edges_used_once(const SurfaceMesh& m) {
  int n = 0;
  for (const auto& [e, k] : undirected_edges(m)) n += k == 1 ? 1 : 0;
  return n;
}

// An orientable manifold surface, consistently oriented: every edge is used at most once in each
// direction, and by at most two elements. Returns the boundary edges (used once).
std::vector<Edge> check_consistent_orientation(const SurfaceMesh& m) {
  std::vector<Edge> boundary;
  const std::map<Edge, int> d = directed_edges(m);
  for (const auto& [e, k] : d) {
    EXPECT_EQ(k, 1) << "edge " << e.first << "-" << e.second << " used twice the same way";
    if (d.find({e.second, e.first}) == d.end()) boundary.push_back(e);
  }
  return boundary;
}

double min_node_distance(const SurfaceMesh& m) {
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < m.node_count(); ++i)
    for (int j = i + 1; j < m.node_count(); ++j) d = std::min(d, (node(m, i) - node(m, j)).norm());
  return d;
}

// Every node within 1e-7 of the waterplane lies on it exactly; returns how many do.
int waterline_nodes(const SurfaceMesh& m) {
  int n = 0;
  for (int i = 0; i < m.node_count(); ++i)
    if (std::abs(m.nodes(i, 2)) < 1e-7) {
      EXPECT_EQ(m.nodes(i, 2), 0.0) << "node " << i;
      ++n;
    }
  return n;
}

// Every node of `part` is a node of `whole` (to 1e-9).
void expect_nodes_subset(const SurfaceMesh& part, const SurfaceMesh& whole) {
  for (int i = 0; i < part.node_count(); ++i) {
    const Eigen::Vector3d p = node(part, i);
    EXPECT_LT((node(whole, whole.nearest_node(p)) - p).norm(), 1e-9) << "node " << i;
  }
}

void expect_group_normals(const SurfaceMesh& m, const std::string& group,
                          const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& expected,
                          double tol = 1e-12) {
  const int g = m.group_index(group);
  ASSERT_GE(g, 0) << group;
  for (int e = 0; e < m.element_count(); ++e) {
    if (m.elements[static_cast<std::size_t>(e)].group != g) continue;
    const Eigen::Vector3d c = m.element_centroid(e);
    EXPECT_GT(m.element_normal(e).dot(expected(c)), 1.0 - tol) << group << " element " << e;
  }
}

void expect_input_error(const std::function<void()>& f, const std::string& name) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << name;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

double observed_rate(double e_coarse, double e_fine) { return std::log2(e_coarse / e_fine); }

// ------------------------------------------------------------------------------------------ plate

TEST(PlateGenerator, QuadsCountsAreaAndNormals) {
  const SurfaceMesh m = generate_plate(3.0, 2.0, 6, 4);
  EXPECT_EQ(m.node_count(), 7 * 5);
  EXPECT_EQ(m.element_count(), 24);
  EXPECT_EQ(m.group_names, std::vector<std::string>{"plate"});
  EXPECT_NEAR(area(m), 6.0, 1e-12);
  EXPECT_NEAR(m.element_area(0), 0.25, 1e-15);
  expect_group_normals(m, "plate", [](const Eigen::Vector3d&) { return Eigen::Vector3d::UnitZ(); });
  EXPECT_EQ(m.nodes(7 * 5 - 1, 0), 3.0);
  EXPECT_EQ(m.nodes(7 * 5 - 1, 1), 2.0);
  EXPECT_EQ(check_consistent_orientation(m).size(), 20u);  // 2 (6 + 4) boundary edges
}

TEST(PlateGenerator, TrianglesAlternateDiagonals) {
  const SurfaceMesh m = generate_plate(3.0, 2.0, 6, 4, true);
  EXPECT_EQ(m.element_count(), 48);
  for (const MeshElement& el : m.elements) EXPECT_TRUE(el.is_triangle());
  EXPECT_NEAR(area(m), 6.0, 1e-12);
  expect_group_normals(m, "plate", [](const Eigen::Vector3d&) { return Eigen::Vector3d::UnitZ(); });
  EXPECT_EQ(check_consistent_orientation(m).size(), 20u);
  // Cell (0, 0) (nodes 0 1 8 7) is cut along 0 - 8, cell (1, 0) (nodes 1 2 9 8) along 2 - 8.
  const auto u = undirected_edges(m);
  auto has_edge = [&](int a, int b) { return u.count({std::min(a, b), std::max(a, b)}) > 0; };
  EXPECT_TRUE(has_edge(0, 8));
  EXPECT_FALSE(has_edge(1, 7));
  EXPECT_TRUE(has_edge(2, 8));
  EXPECT_FALSE(has_edge(1, 9));
}

TEST(PlateGenerator, RejectsInvalidInput) {
  expect_input_error([] { generate_plate(-1.0, 1.0, 2, 2); }, "lx");
  expect_input_error([] { generate_plate(1.0, 0.0, 2, 2); }, "ly");
  expect_input_error([] { generate_plate(1.0, 1.0, 0, 2); }, "nx");
  expect_input_error([] { generate_plate(1.0, 1.0, 2, -3); }, "ny");
}

// ------------------------------------------------------------------------------------------ barge

const BargeGeometry kBarge{};

TEST(BargeGenerator, StructureCountsAndAreasPerGroup) {
  // h = 0.762: each transverse bay (1.524) 2 cells, each longitudinal bay (1.2192) 2 cells, the
  // draft (1.2192) 2 and the freeboard (0.6096) 1: nx = 40, ny = 12, nz = 3.
  const SurfaceMesh m = generate_barge_structure(kBarge, 1.524 / 2);
  const double l = kBarge.length, b = kBarge.beam, d = kBarge.depth;
  EXPECT_EQ(count(m, "deck", 4), 480);
  EXPECT_EQ(count(m, "bottom", 4), 480);
  EXPECT_EQ(count(m, "side", 4), 2 * 40 * 3);
  EXPECT_EQ(count(m, "end", 4), 2 * 12 * 3);
  EXPECT_EQ(count(m, "long_bulkhead", 4), 5 * 40 * 3);
  EXPECT_EQ(count(m, "trans_bulkhead", 4), 19 * 12 * 3);
  EXPECT_EQ(m.element_count(), 2556);
  // Nodes: the 41 x 13 x 4 grid points on the outer box or on a bulkhead plane.
  EXPECT_EQ(m.node_count(), 41 * 13 * 4 - 39 * 11 * 2 + 19 * 11 * 2 + 5 * 39 * 2 - 19 * 5 * 2);
  EXPECT_NEAR(area(m, {"deck"}), l * b, 1e-9);
  EXPECT_NEAR(area(m, {"bottom"}), l * b, 1e-9);
  EXPECT_NEAR(area(m, {"side"}), 2 * l * d, 1e-9);
  EXPECT_NEAR(area(m, {"end"}), 2 * b * d, 1e-9);
  EXPECT_NEAR(area(m, {"long_bulkhead"}), 5 * l * d, 1e-9);
  EXPECT_NEAR(area(m, {"trans_bulkhead"}), 19 * b * d, 1e-9);

  const SurfaceMesh coarse = generate_barge_structure(kBarge, 1.524);  // nx 20, ny 6, nz 1 + 1
  EXPECT_EQ(count(coarse, "deck"), 120);
  EXPECT_EQ(count(coarse, "side"), 2 * 20 * 2);
  EXPECT_EQ(count(coarse, "trans_bulkhead"), 19 * 6 * 2);
}

TEST(BargeGenerator, StructureIsClosedConformingAndOriented) {
  const SurfaceMesh m = generate_barge_structure(kBarge, 0.5);
  EXPECT_EQ(edges_used_once(m), 0);  // closed, no hanging nodes at any plate intersection
  EXPECT_GT(min_node_distance(m), 1e-6);
  const std::set<std::string> outer{"deck", "bottom", "side", "end"};
  EXPECT_LT(vector_area(m, outer).norm(), 1e-9);
  EXPECT_NEAR(volume_closed(m, outer), kBarge.length * kBarge.beam * kBarge.depth, 1e-9);
  expect_group_normals(m, "deck", [](const Eigen::Vector3d&) { return Eigen::Vector3d::UnitZ(); });
  expect_group_normals(m, "bottom",
                       [](const Eigen::Vector3d&) { return -Eigen::Vector3d::UnitZ(); });
  expect_group_normals(m, "side", [](const Eigen::Vector3d& c) {
    return Eigen::Vector3d(0, c.y() > 0 ? 1 : -1, 0);
  });
  expect_group_normals(
      m, "end", [](const Eigen::Vector3d& c) { return Eigen::Vector3d(c.x() > 0 ? 1 : -1, 0, 0); });
  expect_group_normals(m, "long_bulkhead",
                       [](const Eigen::Vector3d&) { return Eigen::Vector3d::UnitY(); });
  expect_group_normals(m, "trans_bulkhead",
                       [](const Eigen::Vector3d&) { return Eigen::Vector3d::UnitX(); });
  EXPECT_GT(waterline_nodes(m), 0);
  EXPECT_EQ(m.nodes.col(2).minCoeff(), -kBarge.draft);
  EXPECT_EQ(m.nodes.col(2).maxCoeff(), kBarge.depth - kBarge.draft);
}

TEST(BargeGenerator, WithoutBulkheadsIsAClosedBox) {
  BargeGeometry g;
  g.longitudinal_bulkhead_spacing = 0;
  g.transverse_bulkhead_spacing = 0;
  const SurfaceMesh m = generate_barge_structure(g, 1.0);
  EXPECT_EQ(count(m, "long_bulkhead") + count(m, "trans_bulkhead"), 0);
  EXPECT_EQ(edges_used_once(m), 0);
  EXPECT_TRUE(check_consistent_orientation(m).empty());
  EXPECT_NEAR(volume_closed(m), g.length * g.beam * g.depth, 1e-9);
}

TEST(BargeGenerator, FluidMeshVolumeWaterlineAndOrientation) {
  const SurfaceMesh m = generate_barge_fluid(kBarge, 1.524 / 2);
  const double l = kBarge.length, b = kBarge.beam, t = kBarge.draft;
  EXPECT_EQ(count(m, "bottom", 4), 480);
  EXPECT_EQ(count(m, "side", 4), 2 * 40 * 2);
  EXPECT_EQ(count(m, "end", 4), 2 * 12 * 2);
  EXPECT_EQ(m.element_count(), 688);
  EXPECT_NEAR(area(m), l * b + 2 * (l + b) * t, 1e-9);
  EXPECT_NEAR(volume_z(m), l * b * t, 1e-9);
  EXPECT_LT((vector_area(m) - Eigen::Vector3d(0, 0, -l * b)).norm(), 1e-9);
  EXPECT_EQ(m.nodes.col(2).maxCoeff(), 0.0);
  EXPECT_EQ(waterline_nodes(m), 2 * (40 + 12));
  EXPECT_GT(min_node_distance(m), 1e-6);
  const std::vector<Edge> boundary = check_consistent_orientation(m);
  EXPECT_EQ(boundary.size(), 2u * (40 + 12));
  for (const Edge& e : boundary) {
    EXPECT_EQ(m.nodes(e.first, 2), 0.0);
    EXPECT_EQ(m.nodes(e.second, 2), 0.0);
  }
  expect_group_normals(m, "bottom",
                       [](const Eigen::Vector3d&) { return -Eigen::Vector3d::UnitZ(); });
  expect_group_normals(
      m, "end", [](const Eigen::Vector3d& c) { return Eigen::Vector3d(c.x() > 0 ? 1 : -1, 0, 0); });
  // The fluid panels' nodes are structural nodes at the same size.
  expect_nodes_subset(m, generate_barge_structure(kBarge, 1.524 / 2));
}

TEST(BargeGenerator, RejectsInvalidInput) {
  BargeGeometry g;
  g.draft = 2.0;
  expect_input_error([&] { generate_barge_structure(g, 0.5); }, "draft");
  g = BargeGeometry{};
  g.transverse_bulkhead_spacing = 1.0;
  expect_input_error([&] { generate_barge_structure(g, 0.5); }, "transverse_bulkhead_spacing");
  g = BargeGeometry{};
  g.longitudinal_bulkhead_spacing = -1.2192;
  expect_input_error([&] { generate_barge_fluid(g, 0.5); }, "longitudinal_bulkhead_spacing");
  g = BargeGeometry{};
  g.beam = 0.0;
  expect_input_error([&] { generate_barge_structure(g, 0.5); }, "beam");
  expect_input_error([] { generate_barge_structure(BargeGeometry{}, 0.0); }, "element_size");
  expect_input_error([] { generate_barge_structure(BargeGeometry{}, 2.0); }, "element_size");
  expect_input_error([] { generate_barge_fluid(BargeGeometry{}, -1.0); }, "panel_size");
}

// -------------------------------------------------------------------------------------------- box

TEST(BoxGenerator, SeedPanelCountsAreaVolume) {
  const BoxGeometry g;
  const SurfaceMesh m48 = generate_box_surface(g, 22.5);  // 4 x 4 bottom, 4 x 2 per side
  EXPECT_EQ(m48.element_count(), 48);
  const SurfaceMesh m = generate_box_surface(g, 11.25);  // 8 x 8 bottom, 8 x 4 per side
  EXPECT_EQ(m.element_count(), 192);
  EXPECT_EQ(count(m, "bottom"), 64);
  for (const char* s : {"side_xpos", "side_xneg", "side_ypos", "side_yneg"})
    EXPECT_EQ(count(m, s, 4), 32);
  EXPECT_NEAR(area(m), 90 * 90 + 4 * 90 * 40, 1e-8);
  EXPECT_NEAR(area(m, {"side_xpos"}), 90 * 40, 1e-9);
  EXPECT_NEAR(volume_z(m), 90 * 90 * 40, 1e-7);
  EXPECT_LT((vector_area(m) - Eigen::Vector3d(0, 0, -90 * 90)).norm(), 1e-8);
  EXPECT_EQ(waterline_nodes(m), 32);
  EXPECT_GT(min_node_distance(m), 1e-6);
  for (const Edge& e : check_consistent_orientation(m)) EXPECT_EQ(m.nodes(e.first, 2), 0.0);
  expect_group_normals(m, "side_xpos",
                       [](const Eigen::Vector3d&) { return Eigen::Vector3d::UnitX(); });
  expect_group_normals(m, "side_xneg",
                       [](const Eigen::Vector3d&) { return -Eigen::Vector3d::UnitX(); });
  expect_group_normals(m, "side_ypos",
                       [](const Eigen::Vector3d&) { return Eigen::Vector3d::UnitY(); });
  expect_group_normals(m, "side_yneg",
                       [](const Eigen::Vector3d&) { return -Eigen::Vector3d::UnitY(); });
  expect_group_normals(m, "bottom",
                       [](const Eigen::Vector3d&) { return -Eigen::Vector3d::UnitZ(); });
}

TEST(BoxGenerator, RejectsInvalidInput) {
  expect_input_error([] { generate_box_surface(BoxGeometry{}, -1); }, "element_size");
  expect_input_error([] { generate_box_surface(BoxGeometry{}, 41); }, "element_size");
  expect_input_error([] { generate_box_surface(BoxGeometry{90, 90, 0}, 10); }, "draft");
}

// A length in the wrong unit (millimetres as metres, a stray exponent) is an input error that
// names the units, before the memory runs out or a count overflows.
TEST(BoxGenerator, LengthsFarTooLargeForTheElementSizeAreUnitErrors) {
  expect_input_error(
      [] {
        generate_box_surface(BoxGeometry{9.7e10, 90, 40}, 10);
      },
      "cells, more than 5000");
  expect_input_error([] { generate_box_surface(BoxGeometry{90, 1e308, 40}, 10); }, "metres");
  // 1500 x 1500 cells on the bottom: refused before its nodes are added.
  expect_input_error(
      [] {
        generate_box_surface(BoxGeometry{15000, 15000, 40}, 10);
      },
      "more than 2000000 elements");
}

// ------------------------------------------------------------------------------------- hemisphere

TEST(HemisphereGenerator, SeedCountsNodesOnSphereOrientation) {
  const HemisphereGeometry g;
  const SurfaceMesh m = generate_hemisphere_surface(g, 24, 18);
  EXPECT_EQ(count(m, "hemisphere", 4), 408);
  EXPECT_EQ(count(m, "hemisphere", 3), 24);
  EXPECT_EQ(m.node_count(), 24 * 18 + 1);  // seam and pole merged
  for (int i = 0; i < m.node_count(); ++i) EXPECT_NEAR(node(m, i).norm(), 45.0, 1e-11);
  EXPECT_EQ(m.nodes.col(2).maxCoeff(), 0.0);
  EXPECT_EQ(m.nodes.col(2).minCoeff(), -45.0);
  EXPECT_EQ(waterline_nodes(m), 24);
  EXPECT_GT(min_node_distance(m), 1e-6);
  const std::vector<Edge> boundary = check_consistent_orientation(m);
  EXPECT_EQ(boundary.size(), 24u);
  expect_group_normals(
      m, "hemisphere", [](const Eigen::Vector3d& c) { return c.normalized(); }, 0.01);
  // Closed with the waterplane polygon: sum n dA = -(0, 0, A_waterplane).
  const double a_wp = 0.5 * 24 * 45.0 * 45.0 * std::sin(2 * kPi / 24);
  EXPECT_LT((vector_area(m) - Eigen::Vector3d(0, 0, -a_wp)).norm(), 1e-9);
}

TEST(HemisphereGenerator, AreaAndVolumeConvergeAtSecondOrder) {
  const double r = 45.0, a_exact = 2 * kPi * r * r, v_exact = 2.0 / 3.0 * kPi * r * r * r;
  std::vector<double> ea, ev;
  for (int n : {4, 8, 16, 32}) {
    const SurfaceMesh m = generate_hemisphere_surface({r}, 4 * n, n);
    ea.push_back(std::abs(area(m) - a_exact) / a_exact);
    ev.push_back(std::abs(volume_z(m) - v_exact) / v_exact);
  }
  for (std::size_t k = 0; k + 1 < ea.size(); ++k) {
    EXPECT_NEAR(observed_rate(ea[k], ea[k + 1]), 2.0, 0.1) << k;
    EXPECT_NEAR(observed_rate(ev[k], ev[k + 1]), 2.0, 0.1) << k;
  }
  EXPECT_LT(ea.back(), 2e-3);
  EXPECT_LT(ev.back(), 3e-3);
}

TEST(HemisphereGenerator, WaterlineGradingHalvesTheTopRowAndKeepsTheSphere) {
  HemisphereGeometry g;
  g.waterline_grading = 0.5;
  const SurfaceMesh m = generate_hemisphere_surface(g, 24, 12);
  const SurfaceMesh u = generate_hemisphere_surface(HemisphereGeometry{}, 24, 12);
  for (int i = 0; i < m.node_count(); ++i) EXPECT_NEAR(node(m, i).norm(), 45.0, 1e-11);
  // Depth of the first row below the waterline: R sin(theta(1/12)) of the header's formula, about
  // (1 - g) times the uniform one.
  double top_graded = 45.0, top_uniform = 45.0;
  for (int i = 0; i < m.node_count(); ++i)
    if (node(m, i).z() < 0) top_graded = std::min(top_graded, -node(m, i).z());
  for (int i = 0; i < u.node_count(); ++i)
    if (node(u, i).z() < 0) top_uniform = std::min(top_uniform, -node(u, i).z());
  const double s1 = 0.5 * kPi * 11.0 / 12.0;
  const double theta1 = 0.5 * kPi - (0.5 * s1 + 0.5 * 0.5 * kPi * std::sin(s1));
  EXPECT_NEAR(top_graded, 45.0 * std::sin(theta1), 1e-10);
  EXPECT_NEAR(top_uniform, 45.0 * std::sin(0.5 * kPi / 12.0), 1e-10);
  EXPECT_NEAR(top_graded / top_uniform, 0.5, 0.06);
  EXPECT_EQ(m.element_count(), u.element_count());
  EXPECT_EQ(check_consistent_orientation(m).size(), 24u);
}

TEST(HemisphereGenerator, FacetMatchingGivesTheExactVolumeOrAreaFacetByFacet) {
  // Per-facet sagitta correction: volume_preserving makes the faceted volume 2/3 pi R^3 and
  // area_preserving the area 2 pi R^2 exactly (to round-off), while an inscribed mesh is short of
  // both; and each facet's own area is close to that of the spherical patch it subtends, R^2
  // Omega (Omega by Van Oosterom & Strackee's formula), where the worst inscribed facet is short
  // by more than 0.2 %: the correction is local, not one scale for the whole mesh.
  const double r = 45.0, a_exact = 2 * kPi * r * r, v_exact = 2.0 / 3.0 * kPi * r * r * r;
  HemisphereGeometry g;
  g.waterline_grading = 0.85;
  const SurfaceMesh inscribed = generate_hemisphere_surface(g, 24, 12);
  g.volume_preserving = true;
  const SurfaceMesh by_volume = generate_hemisphere_surface(g, 24, 12);
  g.volume_preserving = false;
  g.area_preserving = true;
  const SurfaceMesh by_area = generate_hemisphere_surface(g, 24, 12);
  EXPECT_LT(volume_z(inscribed), (1 - 1e-3) * v_exact);
  EXPECT_LT(area(inscribed), (1 - 1e-3) * a_exact);
  EXPECT_NEAR(volume_z(by_volume), v_exact, 1e-12 * v_exact);
  EXPECT_NEAR(area(by_area), a_exact, 1e-12 * a_exact);
  EXPECT_GT(area(by_volume), a_exact);    // the volume-matched facets stand further out
  EXPECT_LT(volume_z(by_area), v_exact);  // than the area-matched ones
  // Largest |A_f / (R^2 Omega_f) - 1| over the facets.
  auto worst_facet = [r](const SurfaceMesh& m) {
    double worst = 0.0;
    for (const MeshElement& e : m.elements) {
      double a = 0.0, omega = 0.0;
      for (int t = 0; t + 2 < e.node_count(); ++t) {
        const Eigen::Vector3d p = node(m, e.nodes[0]), q = node(m, e.nodes[1 + t]),
                              w = node(m, e.nodes[2 + t]);
        a += 0.5 * ((q - p).cross(w - p)).norm();
        const double den = p.norm() * q.norm() * w.norm() + p.dot(q) * w.norm() +
                           p.dot(w) * q.norm() + q.dot(w) * p.norm();
        omega += 2.0 * std::atan2(p.dot(q.cross(w)), den);
      }
      worst = std::max(worst, std::abs(a / (r * r * omega) - 1.0));
    }
    return worst;
  };
  EXPECT_GT(worst_facet(inscribed), 2e-3);
  EXPECT_LT(worst_facet(by_area), 0.2 * worst_facet(inscribed));
  EXPECT_EQ(check_consistent_orientation(by_area).size(), 24u);
}

TEST(HemisphereGenerator, RejectsInvalidInput) {
  expect_input_error(
      [] {
        HemisphereGeometry g;
        g.waterline_grading = 1.0;
        generate_hemisphere_surface(g, 8, 4);
      },
      "waterline_grading");
  expect_input_error(
      [] {
        HemisphereGeometry g;
        g.volume_preserving = g.area_preserving = true;
        generate_hemisphere_surface(g, 8, 4);
      },
      "area_preserving");
  expect_input_error([] { generate_hemisphere_surface({-1}, 8, 4); }, "radius");
  expect_input_error([] { generate_hemisphere_surface({45}, 2, 4); }, "n_longitude");
  expect_input_error([] { generate_hemisphere_surface({45}, 8, 0); }, "n_latitude");
}

// ---------------------------------------------------------------------------------- half-cylinder

TEST(HalfCylinderGenerator, CountsExactFacetedAreasVolume) {
  const HalfCylinderGeometry g;  // L 90, R 10
  const double h = 5.0;          // n_x 18, n_phi ceil(10 pi / 5) = 7, n_r 2
  const SurfaceMesh m = generate_half_cylinder_surface(g, h);
  const int nx = 18, np = 7, nr = 2;
  EXPECT_EQ(count(m, "body", 4), nx * np);
  EXPECT_EQ(count(m, "end", 4), 2 * np * (nr - 1));
  EXPECT_EQ(count(m, "end", 3), 2 * np);
  const double r = g.radius, l = g.length;
  EXPECT_NEAR(area(m, {"body"}), l * np * 2 * r * std::sin(kPi / (2 * np)), 1e-9);
  const double polygon = 0.5 * np * r * r * std::sin(kPi / np);
  EXPECT_NEAR(area(m, {"end"}), 2 * polygon, 1e-9);
  EXPECT_NEAR(volume_z(m), polygon * l, 1e-8);
  EXPECT_LT((vector_area(m) - Eigen::Vector3d(0, 0, -2 * r * l)).norm(), 1e-9);
  // The two waterlines of the body and, on each end, the centre and the other ring nodes at z = 0.
  EXPECT_EQ(waterline_nodes(m), 2 * (nx + 1) + 2 * (2 * (nr - 1) + 1));
  EXPECT_GT(min_node_distance(m), 1e-6);
  for (const Edge& e : check_consistent_orientation(m)) EXPECT_EQ(m.nodes(e.first, 2), 0.0);
  expect_group_normals(
      m, "body",
      [](const Eigen::Vector3d& c) { return Eigen::Vector3d(0, c.y(), c.z()).normalized(); }, 1e-2);
  expect_group_normals(
      m, "end", [](const Eigen::Vector3d& c) { return Eigen::Vector3d(c.x() > 0 ? 1 : -1, 0, 0); });
}

TEST(HalfCylinderGenerator, ConvergesToClosedForms) {
  const HalfCylinderGeometry g;
  const double r = g.radius, l = g.length;
  std::vector<double> ea, ev;
  for (double h : {4.0, 2.0, 1.0, 0.5}) {
    const SurfaceMesh m = generate_half_cylinder_surface(g, h);
    ea.push_back(std::abs(area(m, {"body"}) / (kPi * r * l) - 1));
    ev.push_back(std::abs(volume_z(m) / (0.5 * kPi * r * r * l) - 1));
  }
  for (std::size_t k = 0; k + 1 < ea.size(); ++k) {
    EXPECT_NEAR(observed_rate(ea[k], ea[k + 1]), 2.0, 0.3) << k;
    EXPECT_NEAR(observed_rate(ev[k], ev[k + 1]), 2.0, 0.3) << k;
  }
  EXPECT_LT(ev.back(), 1e-3);
}

TEST(HalfCylinderGenerator, RejectsInvalidInput) {
  expect_input_error([] { generate_half_cylinder_surface({90, 10}, 0); }, "element_size");
  expect_input_error([] { generate_half_cylinder_surface({90, 10}, 11); }, "element_size");
  expect_input_error([] { generate_half_cylinder_surface({90, -1}, 1); }, "radius");
}

// --------------------------------------------------------------------------- flexible cylinder

const CylinderGeometry kCyl{};

// Polygon of the shell nodes in the plane x = xc (the shell is a graph over y: sorted by y):
// its perimeter and the area it encloses with the chord between its ends (which lie at z = zc).
std::pair<double, double> shell_ring(const SurfaceMesh& m, double xc, double zc) {
  const int g = m.group_index("shell");
  std::set<int> ids;
  for (const MeshElement& el : m.elements)
    if (el.group == g)
      for (int k = 0; k < el.node_count(); ++k)
        if (std::abs(m.nodes(el.nodes[static_cast<std::size_t>(k)], 0) - xc) < 1e-9)
          ids.insert(el.nodes[static_cast<std::size_t>(k)]);
  std::vector<Eigen::Vector2d> p;
  for (int i : ids) p.emplace_back(m.nodes(i, 1), m.nodes(i, 2) - zc);
  std::sort(p.begin(), p.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x(); });
  double perimeter = 0.0, twice_area = 0.0;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    perimeter += (p[k + 1] - p[k]).norm();
    twice_area += p[k].x() * p[k + 1].y() - p[k + 1].x() * p[k].y();
  }
  return {perimeter, 0.5 * std::abs(twice_area)};
}

TEST(CylinderGenerator, StructureClosedConformingAreas) {
  const double h = 1.524 / 2;
  const SurfaceMesh m = generate_cylinder_structure(kCyl, h);
  const double r = kCyl.radius, l = kCyl.length, zc = r - kCyl.draft, s = 1.2192;
  EXPECT_EQ(edges_used_once(m), 0);
  EXPECT_GT(min_node_distance(m), 1e-6);
  const auto [perimeter, section] = shell_ring(m, 0.5 * l, zc);
  EXPECT_NEAR(area(m, {"shell"}), l * perimeter, 1e-9);
  EXPECT_NEAR(area(m, {"shell"}) / (kPi * r * l), 1.0, 5e-3);
  EXPECT_NEAR(area(m, {"deck"}), 2 * r * l, 1e-9);
  // Ends and transverse bulkheads tile the shell polygon exactly (no gaps, no folds).
  EXPECT_NEAR(area(m, {"end"}), 2 * section, 1e-9);
  EXPECT_NEAR(area(m, {"trans_bulkhead"}), 19 * section, 1e-8);
  EXPECT_NEAR(section / (0.5 * kPi * r * r), 1.0, 1e-2);
  const double heights = r + 2 * std::sqrt(r * r - s * s) + 2 * std::sqrt(r * r - 4 * s * s);
  EXPECT_NEAR(area(m, {"long_bulkhead"}), l * heights, 1e-9);
  EXPECT_NEAR(volume_closed(m, {"shell", "deck", "end"}), section * l, 1e-8);
  EXPECT_LT(vector_area(m, {"shell", "deck", "end"}).norm(), 1e-9);
  // Quads, with triangles only in the sections' corners where a column side has zero height.
  EXPECT_EQ(count(m, "shell", 3) + count(m, "deck", 3) + count(m, "long_bulkhead", 3), 0);
  EXPECT_GT(count(m, "end", 3), 0);
  EXPECT_EQ(m.nodes.col(2).maxCoeff(), zc);
  EXPECT_EQ(m.nodes.col(2).minCoeff(), -kCyl.draft);
  EXPECT_GT(waterline_nodes(m), 0);
}

TEST(CylinderGenerator, StructureOrientation) {
  const SurfaceMesh m = generate_cylinder_structure(kCyl, 0.5);
  const double zc = kCyl.radius - kCyl.draft;
  EXPECT_EQ(edges_used_once(m), 0);
  expect_group_normals(
      m, "shell",
      [&](const Eigen::Vector3d& c) { return Eigen::Vector3d(0, c.y(), c.z() - zc).normalized(); },
      1e-2);
  expect_group_normals(m, "deck", [](const Eigen::Vector3d&) { return Eigen::Vector3d::UnitZ(); });
  expect_group_normals(
      m, "end", [](const Eigen::Vector3d& c) { return Eigen::Vector3d(c.x() > 0 ? 1 : -1, 0, 0); });
  expect_group_normals(m, "long_bulkhead",
                       [](const Eigen::Vector3d&) { return Eigen::Vector3d::UnitY(); });
  expect_group_normals(m, "trans_bulkhead",
                       [](const Eigen::Vector3d&) { return Eigen::Vector3d::UnitX(); });
  // Shell nodes at the waterline, exactly, at every x station.
  int on_waterline = 0;
  for (int i = 0; i < m.node_count(); ++i)
    if (m.nodes(i, 2) == 0.0 && std::abs(std::hypot(m.nodes(i, 1), zc) - kCyl.radius) < 1e-12)
      ++on_waterline;
  EXPECT_EQ(on_waterline % 2, 0);
  EXPECT_GT(on_waterline, 0);
}

TEST(CylinderGenerator, WithoutBulkheadsStillClosed) {
  CylinderGeometry g;
  g.longitudinal_bulkhead_spacing = 0;
  g.transverse_bulkhead_spacing = 0;
  const SurfaceMesh m = generate_cylinder_structure(g, 0.6);
  EXPECT_EQ(count(m, "long_bulkhead") + count(m, "trans_bulkhead"), 0);
  EXPECT_EQ(edges_used_once(m), 0);
  EXPECT_TRUE(check_consistent_orientation(m).empty());
  const auto [perimeter, section] = shell_ring(m, 0.5 * g.length, g.radius - g.draft);
  EXPECT_NEAR(volume_closed(m), section * g.length, 1e-8);
  EXPECT_GT(perimeter, 0.0);
}

TEST(CylinderGenerator, FluidVolumeConvergesWaterlineExact) {
  const double r = kCyl.radius, l = kCyl.length, zc = r - kCyl.draft;
  const double yw = std::sqrt(r * r - zc * zc);
  const double segment = r * r * std::acos(zc / r) - zc * yw;  // circular segment below z = 0
  std::vector<double> ev;
  for (double h : {1.2, 0.6, 0.3}) {
    const SurfaceMesh m = generate_cylinder_fluid(kCyl, h);
    ev.push_back(std::abs(volume_z(m) / (segment * l) - 1));
    EXPECT_LT((vector_area(m) - Eigen::Vector3d(0, 0, -2 * yw * l)).norm(), 1e-9);
    EXPECT_EQ(m.nodes.col(2).maxCoeff(), 0.0);
    EXPECT_GT(waterline_nodes(m), 0);
    EXPECT_GT(min_node_distance(m), 1e-6);
    for (const Edge& e : check_consistent_orientation(m)) {
      EXPECT_EQ(m.nodes(e.first, 2), 0.0);
      EXPECT_EQ(m.nodes(e.second, 2), 0.0);
    }
    expect_group_normals(m, "end", [](const Eigen::Vector3d& c) {
      return Eigen::Vector3d(c.x() > 0 ? 1 : -1, 0, 0);
    });
    expect_nodes_subset(m, generate_cylinder_structure(kCyl, h));
    // Displaced volume = length x the polygon of the wet shell nodes closed by the waterline, and
    // the ends tile that polygon.
    const double wet_polygon = shell_ring(m, 0.5 * l, 0.0).second;
    EXPECT_NEAR(volume_z(m), l * wet_polygon, 1e-8);
    EXPECT_NEAR(area(m, {"end"}), 2 * wet_polygon, 1e-9);
  }
  // The column cell counts do not double exactly with 1 / h, so no clean rate: the error falls
  // faster than h (about h^1.5 here) and is the faceting error of the shell polygon exactly.
  EXPECT_GT(observed_rate(ev[0], ev[1]), 1.0);
  EXPECT_GT(observed_rate(ev[1], ev[2]), 1.0);
  EXPECT_LT(ev.back(), 2e-3);
}

TEST(CylinderGenerator, RejectsInvalidInput) {
  CylinderGeometry g;
  g.draft = 4.0;
  expect_input_error([&] { generate_cylinder_structure(g, 0.5); }, "draft");
  g = CylinderGeometry{};
  g.transverse_bulkhead_spacing = 1.0;
  expect_input_error([&] { generate_cylinder_fluid(g, 0.5); }, "transverse_bulkhead_spacing");
  g = CylinderGeometry{};
  g.longitudinal_bulkhead_spacing = -1;
  expect_input_error([&] { generate_cylinder_structure(g, 0.5); }, "longitudinal_bulkhead_spacing");
  expect_input_error([] { generate_cylinder_structure(CylinderGeometry{}, 0); }, "element_size");
  expect_input_error([] { generate_cylinder_fluid(CylinderGeometry{}, 5); }, "panel_size");
}

}  // namespace
}  // namespace flexwave
