// `flexwave hydrostatics CASE`: the dry modes (without their shape files) and the hydrostatic
// stiffness (pipeline/HydrostaticsStage), case_used.toml, summary.json and a short printed
// summary, into out/<case>/hydrostatics/.
#pragma once

#include "core/CaseSpec.hpp"
#include "pipeline/Pipeline.hpp"

namespace flexwave {

// Returns the exit code: 0 ok, 1 a check failed (support reactions left after inertia relief).
int run_hydrostatics(const CaseSpec& c, const RunOptions& opt);

}  // namespace flexwave
