// io/HydroTablesWriter: the CSV tables and summary.json of `flexwave hydro` from plain records.
#include "io/HydroTablesWriter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/JsonWriter.hpp"
#include "support/TempDir.hpp"

namespace {

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// One period, one heading: A = diag(1..6), B = 2 A, X = 1 + 2i, motion i (|x| = 1, arg = 90 deg).
flexwave::HydroTablesRecord one_period() {
  flexwave::HydroTablesRecord r;
  r.headings_deg = {30.0};
  flexwave::HydroPeriodRecord p;
  p.period = 10.0;
  p.omega = 2.0 * 3.14159265358979323846 / 10.0;
  p.added_mass = Eigen::VectorXd::LinSpaced(6, 1.0, 6.0).asDiagonal();
  p.damping = 2.0 * p.added_mass;
  p.excitation_pressure = Eigen::MatrixXcd::Constant(6, 1, {1.0, 2.0});
  p.excitation_haskind = p.excitation_pressure;
  p.motion = Eigen::MatrixXcd::Constant(6, 1, {0.0, 1.0});
  r.periods.push_back(p);
  r.mass = Eigen::MatrixXd::Identity(6, 6);
  r.restoring = 3.0 * Eigen::MatrixXd::Identity(6, 6);
  return r;
}

TEST(HydroTablesWriter, TablesHaveTheirHeadersRowsAndUnits) {
  const flexwave::test::TempDir dir("hydro_tables_writer");
  flexwave::write_hydro_tables(one_period(), dir.path());
  const auto coef = lines_of(dir.path() / "coefficients.csv");
  ASSERT_EQ(coef.size(), 37u);
  EXPECT_EQ(coef[0], "omega_rad_s,period_s,i,j,added_mass,damping,added_mass_unit,damping_unit");
  EXPECT_NE(coef[1].find(",kg,N s/m"), std::string::npos) << coef[1];        // surge-surge
  EXPECT_NE(coef[36].find(",kg m^2,N m s"), std::string::npos) << coef[36];  // yaw-yaw
  const auto exc = lines_of(dir.path() / "excitation.csv");
  ASSERT_EQ(exc.size(), 13u);
  EXPECT_NE(exc[1].find("pressure,N/m"), std::string::npos) << exc[1];
  EXPECT_NE(exc[2].find("haskind,N/m"), std::string::npos) << exc[2];
  const auto rao = lines_of(dir.path() / "rao.csv");
  ASSERT_EQ(rao.size(), 7u);
  EXPECT_EQ(rao[0], "omega_rad_s,period_s,heading_deg,mode,abs,phase_deg,unit");
  EXPECT_NE(rao[1].find(",-90,m/m"), std::string::npos) << rao[1];  // lead = -arg(i)
  EXPECT_NE(rao[4].find(",deg/m"), std::string::npos) << rao[4];    // roll in deg/m
  EXPECT_EQ(lines_of(dir.path() / "mass.csv").size(), 37u);
  EXPECT_EQ(lines_of(dir.path() / "restoring.csv").size(), 37u);
}

TEST(HydroTablesWriter, FailedPeriodsOnlyWhenThereAreSome) {
  const flexwave::test::TempDir dir("hydro_summary_writer");
  flexwave::HydroSummaryRecord s;
  s.case_name = "box";
  s.periods = 2;
  s.periods_s = {6.0, 8.0};
  s.restoring_diagonal = Eigen::VectorXd::Ones(6);
  s.haskind_by_period = {{0.01, 3, 0, 6.0, 0.0}};
  flexwave::write_hydro_summary(s, dir.path() / "a.json");
  const nlohmann::json a = flexwave::read_json_or_empty(dir.path() / "a.json");
  EXPECT_FALSE(a.contains("failed_periods"));
  EXPECT_EQ(a["command"], "hydro");
  EXPECT_EQ(a["checks"]["haskind_vs_pressure_by_period"][0]["mode"], 3);
  s.failed_periods = {{8.0, "singular"}};
  flexwave::write_hydro_summary(s, dir.path() / "b.json");
  const nlohmann::json b = flexwave::read_json_or_empty(dir.path() / "b.json");
  ASSERT_EQ(b["failed_periods"].size(), 1u);
  EXPECT_EQ(b["failed_periods"][0]["period_s"], 8.0);
  EXPECT_EQ(b["failed_periods"][0]["message"], "singular");
}

}  // namespace
