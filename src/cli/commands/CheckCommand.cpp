#include "cli/commands/CheckCommand.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <numeric>
#include <sstream>
#include <utility>

#include "core/DisplacedVolume.hpp"
#include "core/Error.hpp"
#include "pipeline/CaseDomain.hpp"
#include "pipeline/CaseModels.hpp"
#include "pipeline/Format.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/SizeEstimate.hpp"
#include "transfer/SmoothingTransfer.hpp"

namespace flexwave {

using detail::fmt;

void CheckReport::add(CheckLevel level, const std::string& topic, const std::string& text) {
  items.push_back({level, topic, text});
}

int CheckReport::count(CheckLevel level) const {
  return static_cast<int>(std::count_if(items.begin(), items.end(),
                                        [&](const CheckItem& i) { return i.level == level; }));
}

std::string CheckReport::text() const {
  std::ostringstream s;
  for (const CheckItem& i : items)
    s << (i.level == CheckLevel::error     ? "error: "
          : i.level == CheckLevel::warning ? "warning: "
                                           : "ok: ")
      << i.topic << ": " << i.text << "\n";
  s << count(CheckLevel::error) << " errors, " << count(CheckLevel::warning) << " warnings\n";
  return s.str();
}

namespace {

std::string g6(double v) { return fmt("%.6g", v); }

double length_scale(const SurfaceMesh& m) {
  if (m.node_count() == 0) return 1.0;
  return std::max((m.nodes.colwise().maxCoeff() - m.nodes.colwise().minCoeff()).norm(), 1e-300);
}

// Element edges (a, b) in the element's corner order.
std::vector<std::pair<int, int>> edges_of(const MeshElement& e) {
  std::vector<std::pair<int, int>> out;
  const int n = e.node_count();
  for (int k = 0; k < n; ++k)
    out.emplace_back(e.nodes[static_cast<std::size_t>(k)],
                     e.nodes[static_cast<std::size_t>((k + 1) % n)]);
  return out;
}

struct EdgeUse {
  int uses = 0;      // elements on the edge
  int forward = 0;   // of them, running a -> b with a < b
  int element = -1;  // the first element on it
};

std::map<std::pair<int, int>, EdgeUse> edge_table(const SurfaceMesh& m) {
  std::map<std::pair<int, int>, EdgeUse> t;
  for (int e = 0; e < m.element_count(); ++e)
    for (auto [a, b] : edges_of(m.elements[static_cast<std::size_t>(e)])) {
      EdgeUse& u = t[{std::min(a, b), std::max(a, b)}];
      if (u.uses == 0) u.element = e;
      ++u.uses;
      if (a < b) ++u.forward;
    }
  return t;
}

std::string element_name(const SurfaceMesh& m, int e) {
  const int g = m.elements[static_cast<std::size_t>(e)].group;
  std::string s = "element " + std::to_string(e + 1);
  if (g >= 0 && g < static_cast<int>(m.group_names.size()))
    s += " (group '" + m.group_names[static_cast<std::size_t>(g)] + "')";
  return s;
}

// Degenerate elements, aspect ratio and quad warp; returns the largest element size (its longest
// edge), m.
double check_quality(const SurfaceMesh& m, const std::string& topic, const std::string& what,
                     CheckReport& r, const MeshQualityLimits& limits) {
  const double scale = length_scale(m);
  int degenerate = 0, stretched = 0, warped = 0, worst_e = -1, first_bad = -1;
  double worst = 0, worst_warp = 0, size = 0;
  for (int e = 0; e < m.element_count(); ++e) {
    const MeshElement& el = m.elements[static_cast<std::size_t>(e)];
    const int n = el.node_count();
    double longest = 0;
    for (int k = 0; k < n; ++k) {
      const auto a = m.nodes.row(el.nodes[static_cast<std::size_t>(k)]);
      const auto b = m.nodes.row(el.nodes[static_cast<std::size_t>((k + 1) % n)]);
      longest = std::max(longest, (a - b).norm());
    }
    if (n == 4) {
      const auto p = [&](int k) -> Eigen::Vector3d {
        return m.nodes.row(el.nodes[static_cast<std::size_t>(k)]).transpose();
      };
      size = std::max(size, longest);
      const Eigen::Vector3d nrm = (p(1) - p(0)).cross(p(2) - p(0));
      const double diag = std::max((p(0) - p(2)).norm(), 1e-300);
      if (nrm.norm() > 0) {
        const double w = std::abs((p(3) - p(0)).dot(nrm.normalized())) / diag;
        if (w > limits.max_warp) ++warped;
        worst_warp = std::max(worst_warp, w);
      }
    } else {
      size = std::max(size, longest);
    }
    const double area = m.element_area(e);
    if (!(area > 1e-12 * scale * scale)) {
      ++degenerate;
      if (first_bad < 0) first_bad = e;
      continue;
    }
    const double aspect = longest * longest / (n == 4 ? area : 2.0 * area);
    if (aspect > limits.max_aspect_ratio) ++stretched;
    if (aspect > worst) {
      worst = aspect;
      worst_e = e;
    }
  }
  if (degenerate)
    r.add(CheckLevel::error, topic,
          std::to_string(degenerate) + " degenerate " + what + " (zero area), the first " +
              element_name(m, first_bad) + ": remove or re-mesh them");
  if (stretched)
    r.add(CheckLevel::warning, topic,
          std::to_string(stretched) + " " + what + " with aspect ratio above " +
              g6(limits.max_aspect_ratio) + ", the worst " + g6(worst) + " at " +
              element_name(m, worst_e));
  else if (worst_e >= 0)
    r.add(CheckLevel::info, topic, "largest aspect ratio " + g6(worst));
  if (warped)
    r.add(CheckLevel::warning, topic,
          std::to_string(warped) + " warped quadrilaterals (corner off the plane by more than " +
              g6(100 * limits.max_warp) + " % of the diagonal, worst " + g6(100 * worst_warp) +
              " %)");
  return size;
}

// Waterline: nothing of the wetted surface above z = 0.
void check_below_waterline(const SurfaceMesh& m, double tol, const std::string& topic,
                           CheckReport& r) {
  int above = 0;
  for (int i = 0; i < m.node_count(); ++i)
    if (m.nodes(i, 2) > tol) ++above;
  if (above)
    r.add(CheckLevel::error, topic,
          std::to_string(above) +
              " nodes above the still-water plane (highest z = " + g6(m.nodes.col(2).maxCoeff()) +
              " m): the fluid mesh is the wetted surface, z <= 0; cut the hull at the waterline "
              "or check [fluid] up and the draft");
}

// The edges of the fluid mesh, classified: flipped (shared by panels of opposite orientation),
// non-manifold, open on z = 0 (the waterline) and open below it.
struct FluidEdges {
  int flipped = 0, open_below = 0, nonmanifold = 0, waterline = 0, first_flip = -1, first_open = -1;
  double waterline_length = 0;
};

FluidEdges classify_fluid_edges(const SurfaceMesh& m, double tol) {
  FluidEdges f;
  for (const auto& [key, u] : edge_table(m)) {
    if (u.uses == 2 && u.forward != 1) {
      ++f.flipped;
      if (f.first_flip < 0) f.first_flip = u.element;
    } else if (u.uses > 2) {
      ++f.nonmanifold;
    } else if (u.uses == 1) {
      const bool on_plane =
          std::abs(m.nodes(key.first, 2)) <= tol && std::abs(m.nodes(key.second, 2)) <= tol;
      if (on_plane) {
        ++f.waterline;
        f.waterline_length += (m.nodes.row(key.first) - m.nodes.row(key.second)).norm();
      } else {
        ++f.open_below;
        if (f.first_open < 0) f.first_open = u.element;
      }
    }
  }
  return f;
}

// Orientation and closure from the edges.
void check_fluid_edges(const SurfaceMesh& m, double tol, const std::string& topic, CheckReport& r) {
  const FluidEdges f = classify_fluid_edges(m, tol);
  if (f.flipped)
    r.add(CheckLevel::error, topic,
          std::to_string(f.flipped) +
              " edges shared by panels of opposite orientation, the first at " +
              element_name(m, f.first_flip) +
              ": orient every panel the same way (normals out of the body, into the water)");
  if (f.nonmanifold)
    r.add(CheckLevel::error, topic,
          std::to_string(f.nonmanifold) +
              " edges shared by more than two panels: the wetted surface must be a single "
              "sheet (remove internal faces)");
  if (f.open_below)
    r.add(CheckLevel::error, topic,
          std::to_string(f.open_below) + " open edges below the waterline, the first at " +
              element_name(m, f.first_open) +
              ": the wetted surface has holes or unwelded seams (close the mesh, or give "
              "mirror_x / mirror_y for a half mesh)");
  if (f.waterline == 0)
    r.add(CheckLevel::warning, topic,
          "no waterline (no open edge on z = 0): a closed or fully submerged body; the interior "
          "lid and the waterplane restoring need a surface-piercing hull");
  else
    r.add(CheckLevel::info, topic,
          "waterline: " + std::to_string(f.waterline) + " edges, length " + g6(f.waterline_length) +
              " m");
}

// Normals out of the body: the enclosed volume sum z n_z A (divergence theorem, the lid at
// z = 0 adds nothing) is positive.
void check_fluid_orientation(const SurfaceMesh& m, const std::string& topic, CheckReport& r) {
  double volume = 0;
  for (int e = 0; e < m.element_count(); ++e)
    volume += m.element_centroid(e).z() * m.element_normal(e).z() * m.element_area(e);
  if (!(volume > 0))
    r.add(CheckLevel::error, topic,
          "the enclosed volume is " + g6(volume) +
              " m^3 (not positive): the normals point into the body; reverse the panel "
              "orientation (corner order) or check [fluid] up");
  else
    r.add(CheckLevel::info, topic,
          "normals out of the body: enclosed volume " + g6(volume) + " m^3");
}

// Panels per wavelength at the shortest period, against the largest panel `size`.
void check_panels_per_wavelength(double size, const std::vector<double>& periods, double gravity,
                                 const GreenFunction& water, const std::string& topic,
                                 CheckReport& r, const MeshQualityLimits& limits) {
  if (periods.empty()) return;
  const double t_min = *std::min_element(periods.begin(), periods.end());
  const double lambda =
      2 * std::numbers::pi / water.wavenumber(2 * std::numbers::pi / t_min, gravity);
  const double per_wave = lambda / size;
  const std::string text = "largest panel " + g6(size) + " m, shortest wavelength " + g6(lambda) +
                           " m (T = " + g6(t_min) + " s, " + water.name() +
                           "): " + fmt("%.1f", per_wave) + " panels per wavelength";
  if (per_wave < kMinPanelsPerWavelength)  // the hard limit of every solving command
    r.add(CheckLevel::error, topic,
          text + ", fewer than " + g6(kMinPanelsPerWavelength) +
              ": the fluid solution is meaningless there; refine the mesh or drop the shortest "
              "periods");
  else if (per_wave < limits.min_panels_per_wave)
    r.add(CheckLevel::warning, topic,
          text + ", fewer than " + g6(limits.min_panels_per_wave) +
              ": refine the mesh or drop the shortest periods");
  else
    r.add(CheckLevel::info, topic, text);
}

}  // namespace

void check_fluid_mesh(const SurfaceMesh& m, const std::vector<double>& periods, double gravity,
                      const GreenFunction& water, CheckReport& r, const MeshQualityLimits& limits) {
  const std::string topic = "fluid mesh";
  if (m.element_count() == 0) {
    r.add(CheckLevel::error, topic, "has no panels");
    return;
  }
  const double tol = 1e-6 * length_scale(m);
  r.add(CheckLevel::info, topic,
        std::to_string(m.element_count()) + " panels, " + std::to_string(m.node_count()) +
            " nodes, " + std::to_string(m.group_names.size()) + " groups");
  check_below_waterline(m, tol, topic, r);
  check_fluid_edges(m, tol, topic, r);
  check_fluid_orientation(m, topic, r);
  const double size = check_quality(m, topic, "panels", r, limits);
  check_panels_per_wavelength(size, periods, gravity, water, topic, r, limits);
}

void check_structural_mesh(const SurfaceMesh& m, CheckReport& r, const MeshQualityLimits& limits) {
  const std::string topic = "structure";
  if (m.element_count() == 0) {
    r.add(CheckLevel::error, topic, "has no elements");
    return;
  }
  r.add(CheckLevel::info, topic,
        std::to_string(m.element_count()) + " elements, " + std::to_string(m.node_count()) +
            " nodes, " + std::to_string(m.group_names.size()) + " element sets");
  // Connectivity: union-find over the nodes of each element.
  std::vector<int> parent(static_cast<std::size_t>(m.node_count()));
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int a) {
    while (parent[static_cast<std::size_t>(a)] != a)
      a = parent[static_cast<std::size_t>(a)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
    return a;
  };
  std::vector<char> used(static_cast<std::size_t>(m.node_count()), 0);
  for (const MeshElement& e : m.elements)
    for (int k = 0; k < e.node_count(); ++k) {
      const int a = e.nodes[static_cast<std::size_t>(k)];
      used[static_cast<std::size_t>(a)] = 1;
      parent[static_cast<std::size_t>(find(a))] = find(e.nodes[0]);
    }
  std::map<int, int> parts;  // root -> elements
  for (const MeshElement& e : m.elements) ++parts[find(e.nodes[0])];
  if (parts.size() > 1) {
    std::string sizes;
    for (const auto& [root, n] : parts) sizes += (sizes.empty() ? "" : ", ") + std::to_string(n);
    r.add(CheckLevel::error, topic,
          "the shell falls into " + std::to_string(parts.size()) +
              " unconnected parts (elements per part: " + sizes +
              "): each extra part adds six rigid modes; merge the coincident nodes");
  } else {
    r.add(CheckLevel::info, topic, "one connected shell");
  }
  const int unused = static_cast<int>(std::count(used.begin(), used.end(), 0));
  if (unused)
    r.add(CheckLevel::warning, topic, std::to_string(unused) + " nodes belong to no element");
  std::vector<int> per_group(m.group_names.size(), 0);
  for (const MeshElement& e : m.elements)
    if (e.group >= 0 && e.group < static_cast<int>(per_group.size()))
      ++per_group[static_cast<std::size_t>(e.group)];
  for (std::size_t g = 0; g < per_group.size(); ++g)
    if (per_group[g] == 0)
      r.add(CheckLevel::warning, topic, "element set '" + m.group_names[g] + "' has no elements");
  check_quality(m, topic, "elements", r, limits);
}

namespace {

// Adds the InputError of f() as an error item; returns false when f threw.
template <class F>
bool guarded(CheckReport& r, const std::string& topic, F&& f) {
  try {
    f();
    return true;
  } catch (const InputError& e) {
    r.add(CheckLevel::error, topic, e.what());
  } catch (const NumericalError& e) {
    r.add(CheckLevel::error, topic, std::string("numerical failure: ") + e.what());
  }
  return false;
}

void check_coverage(const CaseSpec& c, const SurfaceMesh& fluid, const SurfaceMesh& s,
                    CheckReport& r) {
  const std::string topic = "patches";
  ParametricDomain domain;
  if (!guarded(r, topic, [&] { domain = build_parametric_domain(c); })) return;
  const double tolerance = 0.02 * domain.size(), warn = 1e-3 * domain.size();
  const auto report = [&](const Eigen::MatrixX3d& x, const std::string& what) {
    guarded(r, topic, [&] {
      const ParametricPoints p = domain.locate(x, 1e3 * domain.size(), what);
      const double d = p.max_distance();
      const std::string text = std::to_string(x.rows()) + " " + what + "s on " +
                               std::to_string(domain.patch_count()) +
                               " patches, largest projection distance " + g6(d) + " m";
      if (d > tolerance)
        r.add(CheckLevel::error, topic,
              text + ", more than the transfer's tolerance " + g6(tolerance) +
                  " m (2 % of the domain): the [[patches]] do not describe this mesh");
      else if (d > warn)
        r.add(CheckLevel::warning, topic,
              text + " (over 0.1 % of the domain size: the meshes and patches differ)");
      else
        r.add(CheckLevel::info, topic, text);
    });
  };
  report(fluid_transfer_points(fluid), "fluid panel point");
  // Structural nodes of the wetted sets' elements below z = 0.
  std::vector<int> groups;
  for (const std::string& name : wetted_sets(c)) {
    const int g = s.group_index(name);
    if (g < 0) {
      r.add(CheckLevel::error, topic,
            "wetted set '" + name +
                "' is not an element set of the structure: fix "
                "[hydrostatics] wetted_sets");
      return;
    }
    groups.push_back(g);
  }
  const double tol = 1e-6 * length_scale(s);
  std::vector<char> wet(static_cast<std::size_t>(s.node_count()), 0);
  for (const MeshElement& e : s.elements) {
    if (!groups.empty() && std::find(groups.begin(), groups.end(), e.group) == groups.end())
      continue;
    bool below = true;
    for (int k = 0; k < e.node_count(); ++k)
      below = below && s.nodes(e.nodes[static_cast<std::size_t>(k)], 2) <= tol;
    if (below)
      for (int k = 0; k < e.node_count(); ++k)
        wet[static_cast<std::size_t>(e.nodes[static_cast<std::size_t>(k)])] = 1;
  }
  std::vector<int> nodes;
  for (int i = 0; i < s.node_count(); ++i)
    if (wet[static_cast<std::size_t>(i)]) nodes.push_back(i);
  if (nodes.empty()) {
    r.add(CheckLevel::error, topic,
          "no element of the structure's wetted sets lies below z = 0: check the draft and "
          "[hydrostatics] wetted_sets");
    return;
  }
  Eigen::MatrixX3d x(static_cast<Eigen::Index>(nodes.size()), 3);
  for (std::size_t q = 0; q < nodes.size(); ++q)
    x.row(static_cast<Eigen::Index>(q)) = s.nodes.row(nodes[q]);
  report(x, "wetted structural node");
}

void check_sets(const CaseSpec& c, const SurfaceMesh& s, CheckReport& r) {
  const std::string topic = "structure";
  for (const std::string& name : c.hydrostatics.wetted_sets)
    if (s.group_index(name) < 0)
      r.add(CheckLevel::error, topic,
            "[hydrostatics] wetted_sets names '" + name + "', which is not an element set");
  for (const OutputPoint& p : c.output_points)
    for (const std::string& name : p.sets)
      if (s.group_index(name) < 0)
        r.add(CheckLevel::error, topic,
              "[[output.points]] '" + p.name + "' names set '" + name +
                  "', which is not an element set");
  if (c.rigid) return;
  guarded(r, topic, [&] {
    const std::vector<ShellSection> sections = build_sections(c, s);
    std::string text;
    for (std::size_t g = 0; g < sections.size(); ++g)
      text += (text.empty() ? "" : "; ") + s.group_names[g] + ": t = " + g6(sections[g].thickness) +
              " m, E = " + g6(sections[g].youngs_modulus) +
              " Pa, rho = " + g6(sections[g].density) + " kg/m^3";
    r.add(CheckLevel::info, topic, "sections: " + text);
  });
}

}  // namespace

// The counts and the memory against this machine, and the meshes' extents (pipeline/SizeEstimate).
void check_size(const CaseSpec& c, CheckReport& r) {
  guarded(r, "size", [&] {
    for (const SizeFinding& f : size_findings(estimate_case_size(c), machine_memory())) {
      const CheckLevel level = f.level == SizeLevel::error     ? CheckLevel::error
                               : f.level == SizeLevel::warning ? CheckLevel::warning
                                                               : CheckLevel::info;
      r.add(level, "size", f.fix.empty() ? f.text : f.text + ": " + f.fix);
    }
  });
}

CheckReport check_case(const CaseSpec& c) {
  CheckReport r;
  r.add(CheckLevel::info, "case",
        "'" + c.name +
            "': " + (c.rigid ? "rigid" : std::to_string(c.flexible_modes) + " flexible modes") +
            ", " + std::to_string(c.periods.size()) + " periods, " +
            std::to_string(c.headings_deg.size()) + " headings");
  if (c.periods.empty())
    r.add(CheckLevel::warning, "case", "no [waves] periods: only `flexwave modes` can run");
  check_size(c, r);
  SurfaceMesh fluid, structure;
  const bool has_fluid = !c.fluid.generator.empty() || !c.fluid.file.empty();
  bool fluid_ok = false;
  if (has_fluid) {
    fluid_ok = guarded(r, "fluid mesh", [&] { fluid = build_fluid_mesh(c); });
    if (fluid_ok) check_fluid_mesh(fluid, c.periods, c.gravity, *case_green_function(c), r);
  } else {
    r.add(CheckLevel::warning, "fluid mesh", "the case has no [fluid]: no hydrodynamics");
  }
  const bool structure_ok = guarded(r, "structure", [&] { structure = build_structural_mesh(c); });
  if (structure_ok) {
    check_structural_mesh(structure, r);
    check_sets(c, structure, r);
  }
  if (fluid_ok && structure_ok) check_coverage(c, fluid, structure, r);
  // Equilibrium.
  if (fluid_ok && structure_ok) {
    guarded(r, "equilibrium", [&] {
      const DisplacedVolume v = displaced_volume(fluid);
      const MassProperties mp =
          c.rigid ? rigid_mass_properties(c, v) : mass_properties(build_shell_model(c));
      const EquilibriumCheck e =
          check_equilibrium(mp, v, c.water_density, mesh_length_scale(structure));
      const std::string text = "centre of gravity (" + g6(mp.centre_of_gravity.x()) + ", " +
                               g6(mp.centre_of_gravity.y()) + ", " + g6(mp.centre_of_gravity.z()) +
                               ") m, centre of buoyancy (" + g6(v.centre_of_buoyancy.x()) + ", " +
                               g6(v.centre_of_buoyancy.y()) + ", " + g6(v.centre_of_buoyancy.z()) +
                               ") m; " + e.text();
      if (e.passed)
        r.add(CheckLevel::info, "equilibrium", text);
      else if (c.hydrostatics.accept_imbalance)
        r.add(CheckLevel::warning, "equilibrium",
              text + " ([hydrostatics] accept_imbalance = true)");
      else
        r.add(CheckLevel::error, "equilibrium",
              text + ": adjust the mass or the draft, or set [hydrostatics] accept_imbalance");
    });
  }
  return r;
}

int run_check(const CaseSpec& c) {
  const CheckReport r = check_case(c);
  std::fputs(r.text().c_str(), stdout);
  std::fputs("\n", stdout);
  std::fputs(c.effective_settings.c_str(), stdout);
  std::printf("\n%s: %s\n", c.file.string().c_str(), r.passed() ? "check PASSED" : "check FAILED");
  return r.passed() ? 0 : 1;
}

}  // namespace flexwave
