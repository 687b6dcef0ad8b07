// `flexwave hydro`'s stage runs its periods through the frequency scheduler: a period that fails
// (here: its on_frequency callback throws a NumericalError, as a failed solve would) is reported
// and left out, and the other periods are solved and written.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "io/CaseReader.hpp"
#include "io/JsonWriter.hpp"
#include "pipeline/HydroStage.hpp"
#include "support/TempDir.hpp"
#include "support/TestSupport.hpp"

namespace {

// The box case at three periods (a second or so).
flexwave::CaseSpec three_period_box() {
  flexwave::CaseSpec c = flexwave::read_case(flexwave::test::source_dir() / "cases/box");
  c.periods = {6.0, 8.0, 10.0};
  return c;
}

// Options whose callback throws at T = 8 s.
flexwave::HydroStageOptions failing_at_8s() {
  flexwave::HydroStageOptions o;
  o.on_frequency = [](const flexwave::HydroFrequency& f) {
    if (f.period == 8.0) throw flexwave::NumericalError("injected failure at T = 8 s");
  };
  return o;
}

int line_count(const std::filesystem::path& file) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST(HydroStage, AFailedPeriodDoesNotStopTheOthers) {
  const flexwave::test::TempDir dir("hydro_failed_period");
  flexwave::Log log(true);
  const flexwave::CaseSpec c = three_period_box();
  ASSERT_NO_THROW(flexwave::run_hydro_stage(c, dir.path(), log, failing_at_8s()));
  const std::filesystem::path hydro = dir.path() / "hydro";
  const int headings = static_cast<int>(c.headings_deg.size());
  EXPECT_EQ(line_count(hydro / "coefficients.csv"), 1 + 2 * 36);
  EXPECT_EQ(line_count(hydro / "excitation.csv"), 1 + 2 * headings * 12);
  EXPECT_EQ(line_count(hydro / "rao.csv"), 1 + 2 * headings * 6);
  const nlohmann::json s = flexwave::read_json_or_empty(hydro / "summary.json");
  ASSERT_TRUE(s.contains("failed_periods"));
  ASSERT_EQ(s["failed_periods"].size(), 1u);
  EXPECT_EQ(s["failed_periods"][0]["period_s"].get<double>(), 8.0);
  EXPECT_NE(s["failed_periods"][0]["message"].get<std::string>().find("injected failure"),
            std::string::npos);
  EXPECT_EQ(s["checks"]["haskind_vs_pressure_by_period"].size(), 2u);
  EXPECT_EQ(s["periods"].get<int>(), 3);  // the case's periods, failed ones included
}

// The outcome says the same in its typed fields: the failed period is listed and unsolved, the
// others are solved, and the checks cover the solved periods only.
TEST(HydroStage, TheOutcomeListsTheFailedPeriod) {
  flexwave::Log log(true);
  const flexwave::HydroOutcome h =
      flexwave::compute_hydro(three_period_box(), log, failing_at_8s());
  ASSERT_EQ(h.failures.size(), 1u);
  EXPECT_EQ(h.failures[0].index, 1);
  EXPECT_EQ(h.failures[0].period, 8.0);
  ASSERT_EQ(h.frequencies.size(), 3u);
  EXPECT_TRUE(h.frequencies[0].solved);
  EXPECT_FALSE(h.frequencies[1].solved);
  EXPECT_TRUE(h.frequencies[2].solved);
  EXPECT_EQ(h.frequencies[2].added_mass.rows(), 6);
  EXPECT_EQ(h.summary.haskind_by_period.size(), 2u);
  EXPECT_EQ(h.summary.long_period, 10.0);
}

// Every period failing is a NumericalError naming the first failure.
TEST(HydroStage, EveryPeriodFailingThrows) {
  flexwave::Log log(true);
  flexwave::HydroStageOptions o;
  o.on_frequency = [](const flexwave::HydroFrequency&) {
    throw flexwave::NumericalError("injected failure");
  };
  try {
    flexwave::compute_hydro(three_period_box(), log, o);
    FAIL() << "no exception";
  } catch (const flexwave::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("every period failed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("injected failure"), std::string::npos) << e.what();
  }
}

}  // namespace
