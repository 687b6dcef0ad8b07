// CalculiX (ccx) on meshes written by io/CalculixDeck: the NAFEMS FV12 free-free square plate
// validates the deck writer against published frequencies, and a two-material plate measures how
// ccx treats a massless section.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "core/generators/PlateGenerator.hpp"
#include "io/CalculixDeck.hpp"
#include "support/CalculixRunner.hpp"
#include "support/TestSupport.hpp"

namespace flexwave {
namespace {

using test_support::CalculixRun;
using test_support::run_calculix;

// Column f_setA_Hz of tests/reference_data/plate_free_square_nafems_fv12.csv (elastic modes 1, 2,
// ... up to the first row without a set-A value).
std::vector<double> nafems_fv12_frequencies() {
  const test::CsvData ref =
      test::read_reference_csv(test::reference_data_dir() / "plate_free_square_nafems_fv12.csv");
  const int column = ref.column("f_setA_Hz");
  EXPECT_GE(column, 0) << "no column f_setA_Hz";
  std::vector<double> frequencies;
  if (column < 0) return frequencies;
  for (const auto& row : ref.rows) {
    const std::string& f_a = row[static_cast<std::size_t>(column)];
    if (f_a.empty()) break;
    frequencies.push_back(std::stod(f_a));
  }
  return frequencies;
}

ShellSection steel(double density) {
  ShellSection s;
  s.thickness = 0.05;
  s.youngs_modulus = 200e9;
  s.poisson_ratio = 0.3;
  s.density = density;
  return s;
}

std::string deck_of(const SurfaceMesh& mesh, const std::vector<ShellSection>& sections,
                    const CalculixDeckOptions& options) {
  std::ostringstream os;
  write_calculix_frequency_deck(os, mesh, sections, options);
  return os.str();
}

// NAFEMS FV12: 10 m x 10 m x 0.05 m, E = 200 GPa, nu = 0.3, rho = 8000 kg/m^3, all edges free.
// 10 x 10 S8R elements (1 m, 20 per side) on the plate generator's mesh.
TEST(CalculixPlate, FreeSquarePlateMatchesNafemsFv12) {
  const std::vector<double> reference = nafems_fv12_frequencies();
  ASSERT_GE(reference.size(), 3u);
  EXPECT_DOUBLE_EQ(reference[0], 1.622);
  EXPECT_DOUBLE_EQ(reference[1], 2.360);
  EXPECT_DOUBLE_EQ(reference[2], 2.922);

  const SurfaceMesh mesh = generate_plate(10.0, 10.0, 10, 10);
  CalculixDeckOptions options;
  options.modes = 12;
  options.title = "NAFEMS FV12 free-free square plate";
  const CalculixRun run = run_calculix(deck_of(mesh, {steel(8000.0)}, options));
  ASSERT_EQ(run.eigenvalues.size(), 12u);

  const double first_elastic = run.eigenvalues[6].frequency_hz;
  for (int m = 0; m < 6; ++m) {
    EXPECT_LT(std::abs(run.eigenvalues[m].frequency_hz), 1e-3 * first_elastic) << "mode " << m + 1;
  }
  std::printf("NAFEMS FV12, ccx S8R 10 x 10 (%.1f s)\n  mode   ccx Hz   NAFEMS Hz   diff %%\n",
              run.seconds);
  for (std::size_t k = 0; k < 3; ++k) {
    const double f = run.eigenvalues[6 + k].frequency_hz;
    std::printf("  %4zu  %7.4f  %9.3f  %+7.3f\n", k + 1, f, reference[k],
                100.0 * (f / reference[k] - 1.0));
    EXPECT_NEAR(f / reference[k], 1.0, 0.01) << "elastic mode " << k + 1;
  }
}

// A 2 m x 1 m plate, half steel and half massless: *DENSITY 0 (what the deck writer writes) and a
// tiny density of 1e-6 kg/m^3 give the same elastic frequencies, so ccx needs no stand-in density.
TEST(CalculixPlate, MasslessSectionNeedsNoDensity) {
  SurfaceMesh mesh = generate_plate(2.0, 1.0, 8, 4);
  const int light = mesh.add_group("light");
  for (MeshElement& element : mesh.elements) {
    double x = 0.0;
    for (int k = 0; k < element.node_count(); ++k) x += mesh.nodes(element.nodes[k], 0);
    if (x / element.node_count() > 1.0) element.group = light;
  }
  CalculixDeckOptions options;
  options.modes = 12;
  const CalculixRun zero = run_calculix(deck_of(mesh, {steel(8000.0), steel(0.0)}, options));
  const CalculixRun tiny = run_calculix(deck_of(mesh, {steel(8000.0), steel(1e-6)}, options));
  ASSERT_EQ(zero.eigenvalues.size(), 12u);
  ASSERT_EQ(tiny.eigenvalues.size(), 12u);
  for (int m = 6; m < 12; ++m) {
    const double f0 = zero.eigenvalues[m].frequency_hz;
    const double f1 = tiny.eigenvalues[m].frequency_hz;
    EXPECT_GT(f0, 1.0) << "mode " << m + 1;
    EXPECT_LT(std::abs(f0 / f1 - 1.0), 1e-6) << "mode " << m + 1 << ": " << f0 << " vs " << f1;
  }
}

}  // namespace
}  // namespace flexwave
