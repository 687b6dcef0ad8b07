// pipeline/SizeEstimate: the counts and memory of a case before it is solved, the verdict against
// a machine's memory, and the extents that point at a length in the wrong unit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/Error.hpp"
#include "io/CaseReader.hpp"
#include "pipeline/SizeEstimate.hpp"
#include "support/TestSupport.hpp"

using flexwave::MachineMemory;
using flexwave::SizeEstimate;
using flexwave::SizeFinding;
using flexwave::SizeLevel;
using testing::HasSubstr;

namespace {

flexwave::CaseSpec box_case() {
  return flexwave::read_case(flexwave::test::source_dir() / "cases/box");
}

std::vector<SizeFinding> of_level(const std::vector<SizeFinding>& all, SizeLevel level) {
  std::vector<SizeFinding> out;
  for (const auto& f : all)
    if (f.level == level) out.push_back(f);
  return out;
}

}  // namespace

TEST(SizeEstimate, CountsTheBoxAndItsLidAndSizesTheInfluenceMatrices) {
  const SizeEstimate e = flexwave::estimate_case_size(box_case());
  EXPECT_EQ(e.fluid_panels, 192);    // 8 x 8 bottom, 8 x 4 per side (the seed's mesh)
  EXPECT_GT(e.lid_panels, 0);        // [fluid] lid is on by default
  EXPECT_EQ(e.structural_nodes, 0);  // rigid
  const double n = 192.0 + e.lid_panels;
  EXPECT_DOUBLE_EQ(e.fluid_bytes, 40.0 * n * n);
  EXPECT_DOUBLE_EQ(e.fluid_bytes_symmetric, 11.0 * n * n);
  EXPECT_NEAR(e.fluid_extent, 90.0, 1e-9);
  EXPECT_THAT(e.text(), HasSubstr("192 panels + "));
}

TEST(SizeEstimate, TheBargesStructureIsCounted) {
  const flexwave::CaseSpec c = flexwave::read_case(flexwave::test::source_dir() / "cases/barge");
  const SizeEstimate e = flexwave::estimate_case_size(c);
  EXPECT_GT(e.structural_nodes, 100);
  EXPECT_DOUBLE_EQ(e.structure_bytes, 4.6e3 * 6 * e.structural_nodes);
  EXPECT_NEAR(e.structure_extent, 30.48, 1e-6);
}

TEST(SizeEstimate, VerdictAgainstTheMachinesMemory) {
  SizeEstimate e;
  e.fluid_panels = 20000;
  e.fluid_bytes = 16e9;
  e.fluid_bytes_symmetric = 4.4e9;
  e.fluid_extent = 90;
  // Cannot fit even with symmetry: an error with the numbers and a fix.
  const auto small = flexwave::size_findings(e, MachineMemory{4e9, 3e9});
  ASSERT_EQ(of_level(small, SizeLevel::error).size(), 1u);
  EXPECT_THAT(small[0].text, HasSubstr("needs at least 4.4 GB and this machine has 4 GB"));
  EXPECT_THAT(small[0].fix, HasSubstr("larger element or panel size"));
  // Fits with symmetry, but not surely without: a warning.
  const auto close = flexwave::size_findings(e, MachineMemory{24e9, 20e9});
  EXPECT_TRUE(of_level(close, SizeLevel::error).empty());
  ASSERT_EQ(of_level(close, SizeLevel::warning).size(), 1u);
  EXPECT_THAT(close[0].text, HasSubstr("may need up to 16 GB"));
  // Far from the limit: information only.
  const auto roomy = flexwave::size_findings(e, MachineMemory{256e9, 200e9});
  EXPECT_TRUE(of_level(roomy, SizeLevel::error).empty());
  EXPECT_TRUE(of_level(roomy, SizeLevel::warning).empty());
}

TEST(SizeEstimate, RequireCaseFitsThrowsOnlyWhenItCannotFit) {
  EXPECT_NO_THROW(flexwave::require_case_fits(box_case()));
  SizeEstimate e;
  e.fluid_bytes = e.fluid_bytes_symmetric = 1e15;
  const auto f = flexwave::size_findings(e, flexwave::machine_memory());
  EXPECT_EQ(of_level(f, SizeLevel::error).size(), 1u);  // no machine has a petabyte
}

// A box given in millimetres (with a panel size to match, so that it meshes): its extent is
// named as a likely unit mistake.
TEST(SizeEstimate, AnExtentFarOutsideFloatingStructuresIsAUnitWarning) {
  flexwave::CaseSpec c = box_case();
  c.fluid.parameters["length"] = 90000;
  c.fluid.parameters["beam"] = 90000;
  c.fluid.parameters["draft"] = 40000;
  c.fluid_panel_size = 11250;
  c.fluid_lid = false;
  const auto f = flexwave::size_findings(flexwave::estimate_case_size(c), MachineMemory{});
  const auto w = of_level(f, SizeLevel::warning);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_THAT(w[0].text, HasSubstr("the fluid mesh is 9e+04 m across"));
  EXPECT_THAT(w[0].text, HasSubstr("likely a length in the wrong unit"));
  EXPECT_THAT(w[0].fix, HasSubstr("millimetres"));
}

// Panels per wavelength at the shortest period: an error below 2, a warning below 6, nothing
// above; the shipped hemisphere (4.8 at T = 6 s) runs with the warning.
TEST(SizeEstimate, WaveResolutionAtTheShortestPeriod) {
  SizeEstimate e;
  e.largest_panel_edge = 1.0;
  e.shortest_period = 2.0;
  e.shortest_wavelength = 10.0;
  EXPECT_TRUE(flexwave::wave_resolution_findings(e).empty());
  e.shortest_wavelength = 5.0;
  const auto soft = flexwave::wave_resolution_findings(e);
  ASSERT_EQ(soft.size(), 1u);
  EXPECT_EQ(soft[0].level, SizeLevel::warning);
  EXPECT_THAT(soft[0].text, HasSubstr("5 panels per wavelength (largest panel edge 1 m), fewer "
                                      "than 6"));
  e.shortest_wavelength = 1.5;
  const auto hard = flexwave::wave_resolution_findings(e);
  ASSERT_EQ(hard.size(), 1u);
  EXPECT_EQ(hard[0].level, SizeLevel::error);
  EXPECT_THAT(hard[0].text, HasSubstr("1.5 panels per wavelength"));
  EXPECT_THAT(hard[0].text, HasSubstr("fewer than 2: the fluid solution is meaningless"));
  EXPECT_THAT(hard[0].fix, HasSubstr("panel edges of at most 0.75 m"));

  const flexwave::CaseSpec hemisphere =
      flexwave::read_case(flexwave::test::source_dir() / "cases/hemisphere");
  const SizeEstimate h = flexwave::estimate_case_size(hemisphere);
  EXPECT_DOUBLE_EQ(h.shortest_period, 6.0);
  EXPECT_NEAR(h.shortest_wavelength, 9.80665 * 36 / (2 * 3.14159265358979), 1e-2);
  const auto w = flexwave::wave_resolution_findings(h);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].level, SizeLevel::warning);
  EXPECT_THAT(w[0].text, HasSubstr("4.8 panels per wavelength"));
  std::vector<std::string> warnings;
  EXPECT_NO_THROW(warnings = flexwave::require_case_fits(hemisphere));
  EXPECT_EQ(warnings.size(), 1u);
}

// A case whose shortest period is far below what its panels resolve is refused before the solve.
TEST(SizeEstimate, RequireCaseFitsRefusesAnUnresolvedShortestPeriod) {
  flexwave::CaseSpec c = box_case();  // 11.25 m panels
  c.periods = {1.0, 10.0};            // lambda 1.56 m at 1 s
  try {
    flexwave::require_case_fits(c);
    ADD_FAILURE() << "no InputError";
  } catch (const flexwave::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("T = 1 s"));
    EXPECT_THAT(e.what(), HasSubstr("fewer than 2"));
  }
}
