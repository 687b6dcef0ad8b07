// The stages in order (the only place that knows them all; docs/ARCHITECTURE.md): the dry modes,
// the mode transfer, the hydrostatic stiffness, the fluid solution, pressure transfer and
// response per period, the images and the exchange files.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/CaseSpec.hpp"
#include "core/Log.hpp"
#include "io/HydrostaticsWriter.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/ResponseStage.hpp"

namespace flexwave {

struct RunOptions {
  std::filesystem::path out_dir;  // empty: out/<case name>/ under the working directory
  bool quiet = false;
};

// Where a case's results go.
std::filesystem::path output_directory(const CaseSpec& c, const RunOptions& opt);

// Loads a case: a directory or .toml file; an empty path means the embedded default case.
CaseSpec load_case(const std::filesystem::path& path);

// The hydrostatic stiffness (flexible cases: the hydrostatics stage, whose summary goes to
// *hydrostatics when given), the structural damping and the response stage, on modes m; with
// write_exports the WAMIT and NetCDF files of out_dir/response/ (pipeline/HydroExport.hpp).
ResponseOutcome solve_response(const CaseSpec& c, const ModesOutcome& m,
                               const std::filesystem::path& dir, Log& log,
                               const ResponseStageOptions& opt,
                               std::optional<HydrostaticsSummaryRecord>* hydrostatics,
                               bool write_exports = false);
// The response options of `flexwave run`: the pressures the case's [render] images need, and the
// VTU/PVD fields of [render] pressure_fields.
ResponseStageOptions response_options_for_images(const CaseSpec& c);

}  // namespace flexwave
