// `flexwave compare CASE --reference PATH` (issue 8, item 4): our results of a case against a
// reference (the CSV format of docs/REFERENCE_FORMAT.md, or WAMIT .1/.2/.3/.4 files), into
// out/<case>/compare/:
//   differences.csv  per quantity, mode (or point), heading and path: the number of reference
//                    points compared, max and mean |ours - reference|, max and mean of that over
//                    |reference|, the period of the largest relative difference, the unit;
//   values.csv       every compared point: reference and ours;
//   plots/*.png|svg  reference (markers) over our curves (fluid path solid, structural dashed).
// Ours are read from out/<case>/response/ (`flexwave run`: both paths) or out/<case>/hydro/
// (`flexwave hydro`: the fluid path), and interpolated to the reference periods by a cubic in
// omega through the four nearest of our periods (real and imaginary parts apart); reference
// periods outside our range are counted and skipped. Complex values are compared as complex
// numbers when the reference gives a phase, by magnitude otherwise.
#pragma once

#include <filesystem>
#include <string>

#include "core/CaseSpec.hpp"
#include "pipeline/Pipeline.hpp"

namespace flexwave {

struct CompareRequest {
  std::filesystem::path reference;
  std::string results = "auto";  // auto (response if present, else hydro), hydro or response
  int max_plots = 24;
  void validate() const;  // throws InputError naming the option
};

// Returns the exit code (0). Throws InputError when our results are missing (naming the command
// that makes them), the reference cannot be read, or nothing of the reference matches ours.
int run_compare(const CaseSpec& c, const CompareRequest& req, const RunOptions& opt);

}  // namespace flexwave
