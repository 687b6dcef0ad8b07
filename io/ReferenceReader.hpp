// Reference results in (issue 8, item 4): WAMIT numeric files .1/.2/.3/.4/.hst into a
// HydroDatabase (dimensional, our conventions: the inverse of io/WamitWriter.hpp), and the CSV
// reference format of docs/REFERENCE_FORMAT.md (HYDRAN-style tables: one value per row), plus the
// small CSV reader that reads our own result tables back.
#pragma once

#include <complex>
#include <filesystem>
#include <string>
#include <vector>

#include "io/WamitWriter.hpp"

namespace flexwave {

struct WamitReadOptions {
  double water_density = 1025.0;  // kg/m^3 (WAMIT numeric files do not carry rho)
  double gravity = 9.80665;       // m/s^2
  double length_scale = 1.0;      // ULEN; generalized modes are read only with ULEN = 1
};

// Reads <stem>.1 (required) and whichever of <stem>.2, .3, .4, .hst exist, where stem is `path`
// without its extension (path may name any of them, or the .out). The first column is the period
// unless <stem>.cfg says IPEROUT=2 (omega). Rows PER = -1 / 0 of .1 give A(0) / A(inf). Phases
// are conjugated back to e^{-i omega t} and the WAMIT nondimensionalisation undone. Modes and
// periods missing from a file are zero. reference_point = XBODY of <stem>.out when that exists
// (the rigid modes are about it), else the origin. Throws InputError naming file and line.
HydroDatabase read_wamit(const std::filesystem::path& path, const WamitReadOptions& opt = {});

// One row of a reference table, in the units of our CSV tables (docs/REFERENCE_FORMAT.md):
// added_mass / damping: the signed value (kg, N s/m, ...); excitation (N/m, N m/m), rao and
// normal coordinates (m/m, deg/m for rotations), displacement (m/m), stress (Pa/m): magnitude
// and phase lead over the incident wave elevation at the origin (deg; NaN = no phase given).
struct ReferenceValue {
  double period = 0.0;       // s
  double heading_deg = 0.0;  // NaN for added_mass and damping
  std::string quantity;      // added_mass, damping, excitation, rao, displacement, stress
  std::string item;          // "3", "3-5", or "<point>:<component>" (displacement, stress)
  double abs = 0.0;          // signed value for added_mass and damping
  double phase_deg = 0.0;    // NaN when absent
  int line = 0;              // source line (0 for values from WAMIT files)
};

struct ReferenceSet {
  std::string source;  // file name
  std::vector<ReferenceValue> values;
};

// The CSV reference format. Throws InputError naming file and line: unknown columns or quantity,
// a missing period, non-numeric fields, a mode pair for a force, a phase on added mass.
ReferenceSet read_reference_csv(const std::filesystem::path& path, double gravity = 9.80665);

// A WAMIT database as reference values: A and B of every mode pair (diagonal and couplings that
// are not negligible), exciting forces (.3, else .2) and RAOs of every mode and heading.
ReferenceSet reference_from_database(const HydroDatabase& db, const std::string& source);

// A CSV file as text cells by header name (our result tables): '#' lines skipped, RFC 4180
// quotes honoured.
struct CsvRows {
  std::filesystem::path file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;                     // the file line of each row
  int column(const std::string& name) const;  // -1 if absent
  // Throws InputError naming the file if the column is missing.
  int require(const std::string& name) const;
  double number(std::size_t row, int column) const;  // InputError naming file and line
};
CsvRows read_csv_rows(const std::filesystem::path& path);

}  // namespace flexwave
