// Reference results in (io/ReferenceReader.hpp): the CSV reference format of
// docs/REFERENCE_FORMAT.md (the hemisphere's Hulme file, and bad input with file and line), and
// WAMIT numeric files with headers, omega as the first column and bad rows.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "io/ReferenceReader.hpp"
#include "support/TempDir.hpp"
#include "support/TestSupport.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

std::filesystem::path write(const std::filesystem::path& dir, const std::string& name,
                            const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

}  // namespace

TEST(ReferenceReader, HulmeHemisphereFileIsReadAsDimensionalAddedMassAndDamping) {
  const auto path =
      flexwave::test::source_dir() / "cases" / "hemisphere" / "reference" / "hulme_heave.csv";
  const flexwave::ReferenceSet r = flexwave::read_reference_csv(path);
  ASSERT_EQ(r.values.size(), 50u);  // 25 K a, A and B each
  // K a = 1.0 (line 12 of the table): omega = sqrt(g / a), A = 0.4284 rho 2/3 pi a^3.
  const double a = 45.0, rho = 1025.0, g = 9.80665, m = rho * 2.0 / 3.0 * kPi * a * a * a;
  const double w = std::sqrt(g / a);
  bool found = false;
  for (const auto& v : r.values)
    if (std::abs(v.period - 2 * kPi / w) < 1e-6 && v.quantity == "added_mass") {
      found = true;
      EXPECT_EQ(v.item, "3-3");
      EXPECT_NEAR(v.abs / m, 0.4284, 1e-6);
      EXPECT_TRUE(std::isnan(v.phase_deg));
      EXPECT_TRUE(std::isnan(v.heading_deg));
    }
  EXPECT_TRUE(found);
}

TEST(ReferenceReader, CsvFormatAcceptsOmegaAndModePairsAndPhases) {
  const flexwave::test::TempDir dir_tmp("reference_csv");
  const std::filesystem::path& dir = dir_tmp.path();
  const auto p = write(dir, "ref.csv",
                       "# a comment\n"
                       "omega_rad_s,heading_deg,mode,quantity,abs,phase_deg\n"
                       "0.5,,3,added_mass,1e6,\n"
                       "0.5,,1-5,damping,-2e4,\n"
                       "0.5,90,4,rao,2.5,-30\n"
                       "0.5,90,P1:uz,displacement,0.1,\n");
  const flexwave::ReferenceSet r = flexwave::read_reference_csv(p);
  ASSERT_EQ(r.values.size(), 4u);
  EXPECT_NEAR(r.values[0].period, 4 * kPi, 1e-12);
  EXPECT_EQ(r.values[0].item, "3-3");
  EXPECT_EQ(r.values[1].item, "1-5");
  EXPECT_EQ(r.values[1].abs, -2e4);
  EXPECT_EQ(r.values[2].heading_deg, 90.0);
  EXPECT_EQ(r.values[2].phase_deg, -30.0);
  EXPECT_EQ(r.values[3].item, "P1:uz");
  EXPECT_TRUE(std::isnan(r.values[3].phase_deg));
  EXPECT_EQ(r.values[2].line, 5);
}

TEST(ReferenceReader, BadCsvIsAClearErrorNamingFileAndLine) {
  const flexwave::test::TempDir dir_tmp("reference_bad");
  const std::filesystem::path& dir = dir_tmp.path();
  const std::string head = "period_s,heading_deg,mode,quantity,abs,phase_deg\n";
  const auto err = [&](const std::string& body) {
    const auto p = write(dir, "bad.csv", head + body);
    return flexwave::test::input_error_of([&] { flexwave::read_reference_csv(p); });
  };
  EXPECT_NE(err("10,,3,added_mas,1,\n").find("bad.csv:2"), std::string::npos);
  EXPECT_NE(err("10,,3,added_mas,1,\n").find("quantity 'added_mas' is unknown"), std::string::npos);
  EXPECT_NE(err("10,,3,added_mass,1,20\n").find("leave phase_deg empty"), std::string::npos);
  EXPECT_NE(err("10,,3,excitation,1,20\n").find("needs a heading_deg"), std::string::npos);
  EXPECT_NE(err("10,0,3,excitation,big,20\n").find("bad.csv:2"), std::string::npos);
  EXPECT_NE(err("10,0,3-4,excitation,1,20\n").find("not a mode number"), std::string::npos);
  EXPECT_NE(err("-1,,3,added_mass,1,\n").find("must be positive"), std::string::npos);
  EXPECT_NE(err("10,,3,added_mass\n").find("has 4 fields"), std::string::npos);
  const auto p = write(dir, "nocol.csv", "heading_deg,mode,quantity,abs\n0,3,rao,1\n");
  EXPECT_NE(flexwave::test::input_error_of([&] {
              flexwave::read_reference_csv(p);
            }).find("neither a 'period_s' nor an 'omega_rad_s'"),
            std::string::npos);
}

TEST(ReferenceReader, WamitFilesWithHeaderAndOmegaColumn) {
  const flexwave::test::TempDir dir_tmp("reference_wamit");
  const std::filesystem::path& dir = dir_tmp.path();
  // IPEROUT = 2: the first column is omega. One header line (NUMHDR = 1). Abar = 2, Bbar = 0.5.
  write(dir, "w.cfg", "IPEROUT=2\n");
  write(dir, "w.1",
        "WAMIT .1 with a header\n"
        "  1.0  3  3  2.0  0.5\n"
        "  2.0  3  3  2.5  0.25\n");
  write(dir, "w.3",
        "  1.0  0.0  3  4.0  -90.0  0.0  -4.0\n"
        "  2.0  0.0  3  3.0    0.0  3.0   0.0\n");
  flexwave::WamitReadOptions o;
  o.water_density = 1000.0;
  o.gravity = 10.0;
  const flexwave::HydroDatabase db = flexwave::read_wamit(dir / "w.1", o);
  ASSERT_EQ(db.periods.size(), 2u);
  EXPECT_NEAR(db.periods[0], 2 * kPi, 1e-12);
  EXPECT_NEAR(db.added_mass[0](2, 2), 2000.0, 1e-9);
  EXPECT_NEAR(db.damping[0](2, 2), 0.5 * 1000.0 * 1.0, 1e-9);
  EXPECT_NEAR(db.damping[1](2, 2), 0.25 * 1000.0 * 2.0, 1e-9);
  // WAMIT's -4i (phase -90, lags) is ours +4i rho g.
  EXPECT_NEAR(std::abs(db.excitation_pressure[0](2, 0) - std::complex<double>(0.0, 4.0e4)), 0.0,
              1e-6);
  // The reference values: magnitude and the lead (-90 deg).
  const flexwave::ReferenceSet r = flexwave::reference_from_database(db, "w");
  bool found = false;
  for (const auto& v : r.values)
    if (v.quantity == "excitation" && std::abs(v.period - 2 * kPi) < 1e-9) {
      found = true;
      EXPECT_NEAR(v.abs, 4.0e4, 1e-6);
      EXPECT_NEAR(v.phase_deg, -90.0, 1e-9);
    }
  EXPECT_TRUE(found);

  write(dir, "t.1", "  10.0  3  3  2.0  0.5\n  9.0  3\n");
  const std::string msg =
      flexwave::test::input_error_of([&] { flexwave::read_wamit(dir / "t.1"); });
  EXPECT_NE(msg.find("t.1:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("has 2 fields"), std::string::npos) << msg;
}
