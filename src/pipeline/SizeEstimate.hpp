// The size of a case before anything that scales with it is allocated: the node, element and
// panel counts of its meshes, the memory of the fluid influence matrices and of the structural
// factorisation, compared with the machine's memory, and the meshes' extents against what a
// floating structure measures (a length in millimetres given as metres). `flexwave check` lists
// the findings; every solving command refuses a case that cannot fit before it starts.
//
// The memory model (docs/PERFORMANCE.md): the panel solver holds 40 N^2 bytes for N unknowns
// (panels + lid panels): the real Rankine S and D (16 N^2), the complex influence matrix (16 N^2)
// and its single-precision factors (8 N^2): 619 MB measured at 3 872 panels, 2 636 MB at 8 192.
// With both planes of symmetry the class systems take about a quarter (11 N^2 bytes measured on
// the box at 1 280-4 992 unknowns). The modal analysis takes about 4.6 kB per dof (CHOLMOD factor
// and Lanczos vectors: 62 MB at 12 918 dofs, 304 MB at 67 104, 962 MB at 215 514). One period is
// solved at a time (pipeline/FrequencyScheduler), so the peak is the larger of the two. A solver
// path that needs less (a compressed or distributed matrix) extends `estimate_case_size`, so
// that the check never refuses a case it can run.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/CaseSpec.hpp"
#include "core/MachineMemory.hpp"

namespace flexwave {

struct SizeEstimate {
  int structural_nodes = 0, structural_elements = 0;  // 0 for a rigid case
  int fluid_panels = 0, lid_panels = 0;               // 0 without a fluid mesh
  double structure_bytes = 0;                         // modal analysis
  double fluid_bytes = 0;                             // panel solver, no symmetry
  double fluid_bytes_symmetric = 0;                   // panel solver, both planes of symmetry
  double structure_extent = 0, fluid_extent = 0;      // largest side of the bounding box, m
  // The wave resolution: the longest panel edge (m), the shortest period of the case (s) and its
  // wavelength by the case's dispersion relation (m); 0 without a fluid mesh or periods.
  double largest_panel_edge = 0, shortest_period = 0, shortest_wavelength = 0;
  double peak_bytes() const;            // without symmetry
  double peak_bytes_symmetric() const;  // with both planes (the least the case can need)
  std::string text() const;             // one line: counts and memory
};

inline constexpr double kFluidBytesPerUnknownSquared = 40.0;
inline constexpr double kFluidBytesPerUnknownSquaredSymmetric = 11.0;
inline constexpr double kStructureBytesPerDof = 4.6e3;
// Largest sides outside which a length unit is likely wrong: floating structures measured in
// metres span about 0.1 m (tank models) to 1000 m (very large floating structures).
inline constexpr double kSmallestExpectedExtent = 0.05, kLargestExpectedExtent = 5000.0;

// Panels per wavelength at the shortest period: below the hard limit the fluid solution is
// meaningless there (negative radiation damping and the like), an error; below the soft limit
// (that of `flexwave check`) a warning. The shipped cases, at 4.8-5, run with the warning.
inline constexpr double kMinPanelsPerWavelength = 2.0, kSoftPanelsPerWavelength = 6.0;

// Builds the case's meshes (generated or read; cheap next to the solve) and counts.
SizeEstimate estimate_case_size(const CaseSpec& c);

enum class SizeLevel { info, warning, error };
struct SizeFinding {
  SizeLevel level = SizeLevel::info;
  std::string text, fix;
};

// The estimate against the machine: an error when even the symmetric estimate exceeds the
// physical memory, a warning when the estimate without symmetry exceeds half of the available
// memory, a warning for an extent outside [kSmallestExpectedExtent, kLargestExpectedExtent].
std::vector<SizeFinding> size_findings(const SizeEstimate& e, const MachineMemory& machine);

// The panels per wavelength at the shortest period against kMinPanelsPerWavelength (error) and
// kSoftPanelsPerWavelength (warning); nothing without a fluid mesh or periods.
std::vector<SizeFinding> wave_resolution_findings(const SizeEstimate& e);

// For the solving commands: throws InputError (with the numbers and a fix) when the case cannot
// fit or its shortest period is below the hard limit of the wave resolution; returns the
// warnings' texts.
std::vector<std::string> require_case_fits(const CaseSpec& c);

}  // namespace flexwave
