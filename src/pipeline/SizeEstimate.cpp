#include "pipeline/SizeEstimate.hpp"

#include <algorithm>
#include <cstdio>
#include <numbers>

#include "core/Error.hpp"
#include "pipeline/CaseModels.hpp"
#include "solver/fluid/InteriorLid.hpp"
#include "solver/fluid/PanelMesh.hpp"

namespace flexwave {

namespace {

std::string gigabytes(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g GB", bytes / 1e9);
  return buf;
}

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g m", v);
  return buf;
}

double extent(const SurfaceMesh& m) {
  if (m.node_count() == 0) return 0.0;
  return (m.nodes.colwise().maxCoeff() - m.nodes.colwise().minCoeff()).maxCoeff();
}

bool has_fluid(const CaseSpec& c) { return !c.fluid.generator.empty() || !c.fluid.file.empty(); }

// The structural mesh's counts: the model file's mesh, or the generated or read mesh.
void count_structure(const CaseSpec& c, SizeEstimate& e) {
  const SurfaceMesh m = c.structure.is_model ? read_case_model(c).mesh : build_structural_mesh(c);
  e.structural_nodes = m.node_count();
  e.structural_elements = m.element_count();
  e.structure_extent = extent(m);
  e.structure_bytes = kStructureBytesPerDof * 6.0 * e.structural_nodes;
}

// The longest edge of any element of m, m.
double largest_edge(const SurfaceMesh& m) {
  double longest = 0;
  for (const MeshElement& el : m.elements) {
    const int n = el.node_count();
    for (int a = 0; a < n; ++a) {
      const int i = el.nodes[static_cast<std::size_t>(a)];
      const int j = el.nodes[static_cast<std::size_t>((a + 1) % n)];
      longest = std::max(longest, (m.nodes.row(i) - m.nodes.row(j)).norm());
    }
  }
  return longest;
}

// The shortest period of the case and its wavelength by the case's dispersion relation.
void shortest_wave(const CaseSpec& c, SizeEstimate& e) {
  if (c.periods.empty()) return;
  e.shortest_period = *std::min_element(c.periods.begin(), c.periods.end());
  const double omega = 2 * std::numbers::pi / e.shortest_period;
  e.shortest_wavelength =
      2 * std::numbers::pi / case_green_function(c)->wavenumber(omega, c.gravity);
}

// The fluid mesh's panels and the lid the panel solver would add.
void count_fluid(const CaseSpec& c, SizeEstimate& e) {
  const SurfaceMesh wetted = build_fluid_mesh(c);
  e.fluid_panels = wetted.element_count();
  e.fluid_extent = extent(wetted);
  e.largest_panel_edge = largest_edge(wetted);
  shortest_wave(c, e);
  if (c.fluid_lid && e.fluid_panels > 0)
    e.lid_panels = static_cast<int>(
        make_interior_lid(make_panel_mesh(wetted, "size estimate"), c.fluid_lid_rings).size());
  const double n = static_cast<double>(e.fluid_panels) + e.lid_panels;
  e.fluid_bytes = kFluidBytesPerUnknownSquared * n * n;
  e.fluid_bytes_symmetric = kFluidBytesPerUnknownSquaredSymmetric * n * n;
}

// A mesh whose largest side is far outside what floating structures measure.
void extent_finding(const std::string& what, double side, std::vector<SizeFinding>& out) {
  if (side <= 0 || (side >= kSmallestExpectedExtent && side <= kLargestExpectedExtent)) return;
  const bool large = side > kLargestExpectedExtent;
  out.push_back({SizeLevel::warning,
                 "the " + what + " is " + metres(side) + " across, " +
                     (large ? "larger than " + metres(kLargestExpectedExtent)
                            : "smaller than " + metres(kSmallestExpectedExtent)) +
                     ": likely a length in the wrong unit",
                 std::string("lengths are in metres: ") +
                     (large ? "a mesh in millimetres needs scale = 0.001 (a generator's lengths "
                              "divided by 1000)"
                            : "a mesh in kilometres needs scale = 1000")});
}

}  // namespace

double SizeEstimate::peak_bytes() const { return std::max(structure_bytes, fluid_bytes); }

double SizeEstimate::peak_bytes_symmetric() const {
  return std::max(structure_bytes, fluid_bytes_symmetric);
}

std::string SizeEstimate::text() const {
  std::string s;
  if (structural_nodes > 0)
    s += std::to_string(structural_nodes) + " structural nodes (" +
         std::to_string(6 * structural_nodes) + " dofs), " + std::to_string(structural_elements) +
         " elements: modal analysis about " + gigabytes(structure_bytes);
  if (fluid_panels > 0)
    s += (s.empty() ? "" : "; ") + std::to_string(fluid_panels) + " panels + " +
         std::to_string(lid_panels) + " lid panels: panel solver about " + gigabytes(fluid_bytes) +
         " (" + gigabytes(fluid_bytes_symmetric) + " with two planes of symmetry)";
  return s.empty() ? "no mesh" : s;
}

SizeEstimate estimate_case_size(const CaseSpec& c) {
  SizeEstimate e;
  if (!c.rigid) count_structure(c, e);
  if (has_fluid(c)) count_fluid(c, e);
  return e;
}

std::vector<SizeFinding> size_findings(const SizeEstimate& e, const MachineMemory& machine) {
  std::vector<SizeFinding> out;
  const std::string fix =
      "give a larger element or panel size (the fluid memory goes as the square of the panel "
      "count), use a half mesh with mirror_x / mirror_y, or a machine with more memory";
  if (machine.physical_bytes > 0 && e.peak_bytes_symmetric() > machine.physical_bytes)
    out.push_back({SizeLevel::error,
                   "the case needs at least " + gigabytes(e.peak_bytes_symmetric()) +
                       " and this machine has " + gigabytes(machine.physical_bytes) + " (" +
                       e.text() + ")",
                   fix});
  else if (machine.available_bytes > 0 && e.peak_bytes() > 0.5 * machine.available_bytes)
    out.push_back({SizeLevel::warning,
                   "the case may need up to " + gigabytes(e.peak_bytes()) +
                       ", more than half of the " + gigabytes(machine.available_bytes) +
                       " available now (" + e.text() + ")",
                   fix});
  else
    out.push_back({SizeLevel::info, e.text(), ""});
  extent_finding("structural mesh", e.structure_extent, out);
  extent_finding("fluid mesh", e.fluid_extent, out);
  return out;
}

std::vector<SizeFinding> wave_resolution_findings(const SizeEstimate& e) {
  if (e.largest_panel_edge <= 0 || e.shortest_wavelength <= 0) return {};
  const double per_wave = e.shortest_wavelength / e.largest_panel_edge;
  if (per_wave >= kSoftPanelsPerWavelength) return {};
  char text[256];
  std::snprintf(
      text, sizeof text,
      "the shortest period T = %.4g s has a wavelength of %.4g m: %.2g panels per "
      "wavelength (largest panel edge %.4g m), fewer than %g",
      e.shortest_period, e.shortest_wavelength, per_wave, e.largest_panel_edge,
      per_wave < kMinPanelsPerWavelength ? kMinPanelsPerWavelength : kSoftPanelsPerWavelength);
  if (per_wave >= kMinPanelsPerWavelength)
    return {{SizeLevel::warning, std::string(text) + ": the shortest periods are less accurate",
             "refine the fluid mesh or drop the shortest periods"}};
  char fix[256];
  std::snprintf(fix, sizeof fix,
                "drop the periods where the wavelength is below %.4g m (%g panels), or refine the "
                "fluid mesh to panel edges of at most %.4g m",
                kMinPanelsPerWavelength * e.largest_panel_edge, kMinPanelsPerWavelength,
                e.shortest_wavelength / kMinPanelsPerWavelength);
  return {{SizeLevel::error, std::string(text) + ": the fluid solution is meaningless there", fix}};
}

std::vector<std::string> require_case_fits(const CaseSpec& c) {
  std::vector<std::string> warnings;
  const SizeEstimate e = estimate_case_size(c);
  std::vector<SizeFinding> findings = size_findings(e, machine_memory());
  for (SizeFinding& f : wave_resolution_findings(e)) findings.push_back(std::move(f));
  for (const SizeFinding& f : findings) {
    if (f.level == SizeLevel::error) throw InputError(c.file.string(), f.text, f.fix);
    if (f.level == SizeLevel::warning) warnings.push_back(f.text + " (" + f.fix + ")");
  }
  return warnings;
}

}  // namespace flexwave
