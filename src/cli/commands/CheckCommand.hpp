// `flexwave check CASE`: validates a case without solving (issue 8, item 6). It reads the case
// and its meshes and reports, without assembling a fluid solution:
//   fluid mesh    orientation (every shared edge run in opposite senses, the enclosed volume
//                 positive, i.e. normals out of the body), the waterline (no node above z = 0,
//                 every open edge on z = 0: a closed wetted surface), quality (degenerate panels,
//                 aspect ratio, quad warp) and the panel size against the shortest wavelength of
//                 the case's periods (lambda = 2 pi / k, k of the case's Green function: deep
//                 water lambda = g T^2 / (2 pi)); fewer than 6 panels per
//                 wavelength is a warning)
//   structure     connectivity (one connected shell), element quality, the sets (every element set
//                 with a section, wetted sets and output-point sets present)
//   patches       every fluid panel centroid and node and every wetted structural node located on
//                 the case's parametric domain, with the largest projection distance (over 2 % of
//                 the domain size, the transfer's tolerance, is an error; over 0.1 % a warning)
//   equilibrium   weight against buoyancy and G over B (docs/CASES.md), as the modes stage does
// and prints the effective settings (every key with its default filled in, TOML).
#pragma once

#include <string>
#include <vector>

#include "core/CaseSpec.hpp"
#include "core/SurfaceMesh.hpp"
#include "solver/fluid/GreenFunction.hpp"

namespace flexwave {

enum class CheckLevel { info, warning, error };

struct CheckItem {
  CheckLevel level = CheckLevel::info;
  std::string topic;  // "fluid mesh", "structure", "patches", "equilibrium", "case"
  std::string text;
};

struct CheckReport {
  std::vector<CheckItem> items;
  void add(CheckLevel level, const std::string& topic, const std::string& text);
  int count(CheckLevel level) const;
  bool passed() const { return count(CheckLevel::error) == 0; }
  // One line per item ("error: fluid mesh: ..."), then "N errors, M warnings".
  std::string text() const;
};

struct MeshQualityLimits {
  double max_aspect_ratio = 10.0;    // longest edge^2 / area (quad), / (2 area) (triangle)
  double max_warp = 0.05;            // quad corner off the plane of the other three / diagonal
  double min_panels_per_wave = 6.0;  // shortest wavelength / largest panel size
};

// The fluid (wetted) mesh: orientation, waterline, closure, quality, panel size against the
// shortest wavelength 2 pi / k of periods (s) at gravity g (m/s^2), k from the dispersion
// relation of `water` (the case's Green function); periods may be empty.
void check_fluid_mesh(const SurfaceMesh& mesh, const std::vector<double>& periods, double gravity,
                      const GreenFunction& water, CheckReport& report,
                      const MeshQualityLimits& limits = {});
// The structural shell mesh: connectivity, element quality, empty groups.
void check_structural_mesh(const SurfaceMesh& mesh, CheckReport& report,
                           const MeshQualityLimits& limits = {});

// Every check of the case. Input errors met on the way (a mesh file that does not read, a set
// without a section, patches that do not describe the body) become error items.
CheckReport check_case(const CaseSpec& c);

// The `flexwave check` command: the report and the effective settings on stdout. Returns 0 when no
// check failed, 1 otherwise.
int run_check(const CaseSpec& c);

}  // namespace flexwave
