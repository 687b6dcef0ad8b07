// The io writers of the modes, hydrostatics and transfer stages: which parts of the summaries a
// record's optional fields switch on, and the rows of the tables.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "io/HydrostaticsWriter.hpp"
#include "io/ModesWriter.hpp"
#include "io/TransferWriter.hpp"
#include "support/TempDir.hpp"

namespace {

using namespace flexwave;

// The whole text of a file.
std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The number of lines of a text.
int line_count(const std::string& text) {
  int n = 0;
  for (char ch : text) n += ch == '\n';
  return n;
}

TEST(StageWriters, ModesSummaryHasEquilibriumAndSolverOnlyWhenGiven) {
  ModesSummaryRecord r;
  r.frequencies_hz = Eigen::Vector2d(0.0, 1.5);
  r.mode_types = {"surge", "vertical bending 1"};
  r.mass = 2.0;
  r.dofs = 12;
  r.elements = 3;
  nlohmann::json j = modes_summary_json(r);
  EXPECT_FALSE(j.contains("equilibrium"));
  EXPECT_FALSE(j.contains("displaced_volume_m3"));
  EXPECT_FALSE(j.contains("solver"));
  EXPECT_EQ(j["mode_types"][1], "vertical bending 1");
  EXPECT_EQ(j["frequencies_hz"].size(), 2u);
  EXPECT_EQ(j["inertia_cog_kg_m2"].size(), 3u);
  EXPECT_EQ(j["dofs"], 12);

  r.equilibrium = ModesEquilibriumRecord{};
  r.equilibrium->passed = true;
  r.solver = ModalSolverRecord{};
  r.solver->iterations = 7;
  j = modes_summary_json(r);
  EXPECT_EQ(j["equilibrium"]["passed"], true);
  EXPECT_EQ(j["equilibrium"]["horizontal_offset_m"].size(), 2u);
  EXPECT_TRUE(j.contains("centre_of_buoyancy_m"));
  EXPECT_EQ(j["solver"]["iterations"], 7);
}

TEST(StageWriters, ModeTablesHaveOneRowPerModeAndPerMatrixEntry) {
  const test::TempDir dir("stage-writers-modes");
  ModeTableRecord r;
  r.omega = Eigen::Vector3d(0.0, 2.0, 3.0);
  r.rigid_modes = 1;
  r.types = {"heave", "bending", "torsion"};
  r.normalisation = {"rigid", "unit", "unit"};
  r.modal_mass = Eigen::Matrix3d::Identity();
  r.modal_stiffness = Eigen::Matrix3d::Identity();
  write_mode_tables(dir.path(), r);
  const std::string freq = read_text(dir.path() / "frequencies.csv");
  EXPECT_EQ(line_count(freq), 4);
  EXPECT_NE(freq.find("rigid"), std::string::npos);
  EXPECT_NE(freq.find("torsion"), std::string::npos);
  EXPECT_EQ(line_count(read_text(dir.path() / "modal_matrices.csv")), 10);
}

TEST(StageWriters, HydrostaticsSummaryNamesTheFormulationAndTheChecks) {
  HydrostaticsSummaryRecord r;
  r.case_name = "plate";
  r.formulation = "complete";
  r.wetted_sets = {"bottom"};
  r.checks.asymmetry = 1e-9;
  r.equilibrium.support_dofs = {1, 2, 3, 4, 5, 6};
  const nlohmann::json j = hydrostatics_summary_json(r);
  EXPECT_EQ(j["case"], "plate");
  EXPECT_EQ(j["command"], "hydrostatics");
  EXPECT_EQ(j["wetted_sets"][0], "bottom");
  EXPECT_DOUBLE_EQ(j["checks"]["asymmetry"].get<double>(), 1e-9);
  EXPECT_EQ(j["equilibrium"]["support_dofs"].size(), 6u);
  EXPECT_EQ(j["equilibrium"]["load_resultant"].size(), 6u);
  for (const char* k : {"static_equilibrium", "stiffness", "write", "total"})
    EXPECT_TRUE(j["timing_s"].contains(k)) << k;
}

TEST(StageWriters, TransferSummaryHasThePressurePartOnlyOnceBuilt) {
  TransferSummary s;
  s.rigid_mode_normal_error = Eigen::VectorXd::Zero(6);
  s.seconds_modes = 0.5;
  nlohmann::json j = transfer_summary_json(s);
  EXPECT_EQ(j["rigid_modes_on_the_panels"], "exact");
  EXPECT_EQ(j["rigid_mode_normal_error_of_the_transfer"].size(), 6u);
  EXPECT_FALSE(j.contains("pressure_method"));
  EXPECT_FALSE(j["seconds"].contains("pressure_setup"));
  s.rigid_modes_transferred = true;
  s.pressure = PressureTransferSummary{0.25, "LF-S", 1.0, 0.1};
  j = transfer_summary_json(s);
  EXPECT_EQ(j["rigid_modes_on_the_panels"], "transferred");
  EXPECT_EQ(j["pressure_method"], "LF-S");
  EXPECT_DOUBLE_EQ(j["seconds"]["pressure_setup"].get<double>(), 0.1);
  EXPECT_EQ(transfer_seconds_json(s), j["seconds"]);
}

TEST(StageWriters, TransferForcesSkipFailedPeriodsAndMethodsNotSetUp) {
  const test::TempDir dir("stage-writers-transfer");
  TransferComparisonRecord r;
  r.modes = 2;
  r.periods = {5.0, 6.0};
  r.headings_deg = {30.0};
  TransferMethodRecord ok, failed;
  ok.name = "LF-S";
  ok.set_up = true;
  ok.fluid_forces = {Eigen::MatrixXcd::Ones(2, 3), Eigen::MatrixXcd()};  // period 6 s failed
  ok.structure_forces = ok.fluid_forces;
  failed.name = "GF-S";
  failed.failure = "singular";
  failed.fluid_forces.resize(2);
  failed.structure_forces.resize(2);
  r.methods = {ok, failed};
  r.failed_periods = {{6.0, "no convergence"}};
  write_transfer_forces(dir.path() / "generalized_forces.csv", r);
  const std::string text = read_text(dir.path() / "generalized_forces.csv");
  EXPECT_EQ(line_count(text), 1 + 2 * 3);  // header, 2 modes x (2 radiation + 1 diffraction)
  EXPECT_NE(text.find("radiation_02"), std::string::npos);
  EXPECT_NE(text.find("diffraction_30"), std::string::npos);
  EXPECT_EQ(text.find("GF-S"), std::string::npos);
  const nlohmann::json j = transfer_comparison_json(r);
  EXPECT_EQ(j["methods"]["GF-S"]["failed"], "singular");
  EXPECT_TRUE(j["methods"]["LF-S"].contains("worst_generalized_force_difference"));
  EXPECT_EQ(j["failed_periods"].size(), 1u);
  EXPECT_EQ(j["periods"], 2);
}

}  // namespace
