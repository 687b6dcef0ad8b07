// `flexwave hydro CASE`: rigid-body hydrodynamics on the fluid mesh alone (pipeline/HydroStage),
// case_used.toml, the WAMIT and NetCDF files, the RAO plots and a short printed summary, into
// out/<case>/hydro/.
#pragma once

#include "core/CaseSpec.hpp"
#include "pipeline/Pipeline.hpp"

namespace flexwave {

// Returns the exit code: 0 ok, 1 the weight/buoyancy check failed or a period failed.
int run_hydro(const CaseSpec& c, const RunOptions& opt);

}  // namespace flexwave
