// Shared helpers of the test suite: relative errors, observed convergence rates, reading the
// published reference tables of tests/reference_data, and paths inside the repository.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace flexwave::test {

double relative_error(double value, double reference);

// Observed convergence rate between two meshes of sizes h1 > h2 with errors e1, e2:
// log(e1 / e2) / log(h1 / h2).
double observed_rate(double h1, double e1, double h2, double e2);

// Reads a CSV whose leading lines start with '#'; returns the header and the rows as strings.
struct CsvData {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const;  // -1 if absent
};
CsvData read_reference_csv(const std::filesystem::path& path);

std::filesystem::path source_dir();          // the repository root
std::filesystem::path reference_data_dir();  // tests/reference_data (its README.md lists the files)
// <build>/test-out/NAME, created if absent: for a file a test writes for the reader to keep (a
// scan's table); anything else goes to a TempDir (support/TempDir.hpp).
std::filesystem::path build_output_dir(const std::string& name);
// The message of the flexwave::InputError that f throws; a test failure (and "") if it throws none.
std::string input_error_of(const std::function<void()>& f);

}  // namespace flexwave::test
