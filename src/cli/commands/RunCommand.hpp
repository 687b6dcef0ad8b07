// `flexwave run CASE` (every stage: dry modes, hydrostatic stiffness, transfer, fluid solution,
// response on both paths, exchange files, plots and images) and `flexwave modes CASE` (stage 1
// only), into out/<case>/: the stages of pipeline/Pipeline.hpp, summary.json and a short printed
// summary.
#pragma once

#include "core/CaseSpec.hpp"
#include "pipeline/Pipeline.hpp"

namespace flexwave {

// Return the exit code: 0 ok, 1 the weight/buoyancy check or a period failed.
int run_modes(const CaseSpec& c, const RunOptions& opt);
int run_all(const CaseSpec& c, const RunOptions& opt);

}  // namespace flexwave
