// `flexwave transfer CASE` (issue 5, item 6): the transfer step on its own, every pressure method
// side by side. Dry modes, the modes carried to the fluid panels, the fluid solution at every
// period, and each radiation (per unit mode velocity) and diffraction (per m of wave amplitude)
// pressure field carried back to the structure by pure smoothing, GF-S, GF-F and LF-S; for every
// field the generalized force of every mode on the fluid panels and on the structural mesh.
//
// Writes out_dir/transfer/: generalized_forces.csv (method, field, period_s, heading_deg, mode,
// fluid_re, fluid_im, structure_re, structure_im; field = radiation_<mode> or
// diffraction_<heading>, heading_deg empty for radiation), fluid_modes.vtu (the transferred modes
// at the fluid nodes, psi . n per panel) and summary.json (per method: its set-up, the largest
// structural-vs-fluid generalized-force difference, or why it failed).
#pragma once

#include <string>

#include "core/CaseSpec.hpp"
#include "pipeline/Pipeline.hpp"

namespace flexwave {

// Returns the exit code: 0, or 1 when no method could be set up.
int run_transfer(const CaseSpec& c, const RunOptions& opt);

}  // namespace flexwave
