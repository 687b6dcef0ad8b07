#include "io/ResponseTablesWriter.hpp"

#include <cmath>
#include <complex>

#include "io/JsonWriter.hpp"
#include "io/TableWriter.hpp"

namespace flexwave {
namespace {

constexpr double kPi = 3.14159265358979323846;
using cd = std::complex<double>;
const char* const kPaths[2] = {"fluid", "structure"};

// The phase of a phasor of e^{-i omega t} as its lead, deg.
double lead_deg(const cd& v) { return -std::arg(v) * 180.0 / kPi; }

long long one_based(int i) { return static_cast<long long>(i + 1); }

// The five tables of the periods' values (wet_frequencies.csv aside).
struct PeriodTables {
  CsvTable q{{"path", "period_s", "heading_deg", "mode", "abs", "phase_deg", "unit"}};
  CsvTable coefficients{{"path", "period_s", "i", "j", "added_mass", "damping"}};
  CsvTable excitation{{"path", "period_s", "heading_deg", "mode", "re", "im"}};
  CsvTable displacements{
      {"path", "period_s", "heading_deg", "point", "component", "abs", "phase_deg", "unit"}};
  CsvTable stresses{
      {"path", "period_s", "heading_deg", "point", "component", "abs", "phase_deg", "unit"}};
};

// The coefficient, excitation and normal-coordinate rows of one path at one period.
void add_mode_rows(const ResponseTablesRecord& t, const std::string& path, double period,
                   const ResponsePathTables& p, PeriodTables& out) {
  const int nm = static_cast<int>(p.added_mass.rows());
  for (int i = 0; i < nm; ++i)
    for (int j = 0; j < nm; ++j)
      out.coefficients.add_row(
          {path, period, one_based(i), one_based(j), p.added_mass(i, j), p.damping(i, j)});
  for (std::size_t h = 0; h < t.headings_deg.size(); ++h)
    for (int j = 0; j < nm; ++j) {
      const double hd = t.headings_deg[h];
      const Eigen::Index hc = static_cast<Eigen::Index>(h);
      const cd x = p.excitation(j, hc), v = p.response(j, hc);
      const std::size_t js = static_cast<std::size_t>(j);
      out.excitation.add_row({path, period, hd, one_based(j), x.real(), x.imag()});
      out.q.add_row({path, period, hd, one_based(j), t.mode_scales[js] * std::abs(v), lead_deg(v),
                     t.mode_units[js]});
    }
}

// The displacement and stress rows of one path at one period.
void add_point_rows(const ResponseTablesRecord& t, const std::string& path, double period,
                    const ResponsePathTables& p, PeriodTables& out) {
  const char* const xyz[3] = {"ux", "uy", "uz"};
  const int ns = static_cast<int>(t.stress_components.size());
  for (std::size_t h = 0; h < t.headings_deg.size(); ++h)
    for (std::size_t pt = 0; pt < t.point_names.size(); ++pt) {
      const double hd = t.headings_deg[h];
      const Eigen::Index hc = static_cast<Eigen::Index>(h), row = static_cast<Eigen::Index>(pt);
      const std::string& name = t.point_names[pt];
      for (int k = 0; k < 3; ++k) {
        const cd v = p.displacement(3 * row + k, hc);
        out.displacements.add_row({path, period, hd, name, std::string(xyz[k]), std::abs(v),
                                   lead_deg(v), std::string("m/m")});
      }
      for (int k = 0; k < ns; ++k) {
        const cd v = p.stress(ns * row + k, hc);
        out.stresses.add_row({path, period, hd, name,
                              t.stress_components[static_cast<std::size_t>(k)], std::abs(v),
                              lead_deg(v), std::string("Pa/m")});
      }
    }
}

// wet_frequencies.csv (the frequency without C's geometric part is 0 where there is none).
CsvTable wet_frequency_table(const std::vector<WetFrequencyRecord>& wet) {
  CsvTable table({"mode", "type", "dry_hz", "wet_hz", "wet_hz_pressure_part_only", "converged",
                  "outside_table"});
  for (const WetFrequencyRecord& w : wet)
    table.add_row({static_cast<long long>(w.mode), w.type, w.dry_hz, w.wet_hz,
                   w.wet_hz_pressure_part_only.value_or(0.0),
                   std::string(w.converged ? "yes" : "no"),
                   std::string(w.outside_table ? "yes" : "no")});
  return table;
}

// One path difference; its quantity's index keyed by `what` ("mode" or "row").
nlohmann::json path_difference_json(const PathDifferenceRecord& d, const char* what) {
  return {{"worst_relative", d.worst_relative},
          {what, d.index},
          {"period_s", d.period_s},
          {"heading_deg", d.heading_deg},
          {"series", d.series},
          {"series_below_floor", d.series_below_floor}};
}

// summary.json "path_difference".
nlohmann::json path_differences_json(const ResponsePathDifferences& d) {
  const UnitDisplacementDifference& u = d.at_unit_displacement;
  return {
      {"normal_coordinates", path_difference_json(d.normal_coordinates, "mode")},
      {"excitation", path_difference_json(d.excitation, "mode")},
      {"displacements", path_difference_json(d.displacements, "row")},
      {"stresses", path_difference_json(d.stresses, "row")},
      {"added_mass_over_diagonal", d.added_mass_over_diagonal},
      {"damping_over_diagonal", d.damping_over_diagonal},
      {"energy_mismatch_of_the_transfer", d.energy_mismatch_of_the_transfer},
      {"at_unit_displacement",
       {{"rotation_arm_m", u.rotation_arm_m},
        {"added_mass", u.added_mass},
        {"damping", u.damping},
        {"excitation", u.excitation},
        {"definition",
         "max over the periods (and headings) of max_ij |structural - fluid| / the largest "
         "diagonal entry of the fluid path (A, B) or its largest force (F), with the rigid "
         "rotations per unit displacement at rotation_arm_m"}}},
      {"definition",
       "max |structural - fluid| / |fluid| over the periods where |fluid| > 5 % of the series' "
       "peak, series (one quantity, one heading) below 1e-6 of the largest peak skipped; A and B "
       "relative to max(sqrt(|X_ii X_jj|), 1e-3 sqrt(m_ii m_jj) (omega for B)) of the fluid "
       "path"}};
}

// One entry of summary.json "wet_frequencies" (null: no frequency without C's geometric part).
nlohmann::json wet_frequency_json(const WetFrequencyRecord& w) {
  return {{"mode", w.mode},
          {"type", w.type},
          {"dry_hz", w.dry_hz},
          {"wet_hz", w.wet_hz},
          {"wet_hz_pressure_part_only", w.wet_hz_pressure_part_only
                                            ? nlohmann::json(*w.wet_hz_pressure_part_only)
                                            : nlohmann::json(nullptr)},
          {"converged", w.converged},
          {"outside_table", w.outside_table},
          {"mac", w.mac}};
}

// summary.json "timing_s".
nlohmann::json timings_json(const ResponseSummary& s) {
  const ResponseTimings& t = s.timing_s;
  return {{"transfer_setup", transfer_seconds_json(s.transfer)},
          {"rankine_influence", t.rankine_influence},
          {"fluid", t.fluid},
          {"pressure_transfer", t.pressure_transfer},
          {"motions_and_recovery", t.motions_and_recovery},
          {"pressure_fields", t.pressure_fields},
          {"wet_frequencies", t.wet_frequencies},
          {"write", t.write},
          {"total", t.total}};
}

// The lists of the summary: wet frequencies, output points, peaks and failed periods.
void add_lists(const ResponseSummary& s, nlohmann::json& j) {
  j["wet_frequencies"] = nlohmann::json::array();
  for (const WetFrequencyRecord& w : s.wet_frequencies)
    j["wet_frequencies"].push_back(wet_frequency_json(w));
  j["output_points"] = nlohmann::json::array();
  for (const OutputPointRecord& p : s.output_points)
    j["output_points"].push_back({{"name", p.name},
                                  {"node", p.node},
                                  {"distance_m", p.distance_m},
                                  {"elements_averaged", p.elements_averaged}});
  j["peaks"] = nlohmann::json::array();
  for (const ResponsePeakRecord& p : s.peaks)
    j["peaks"].push_back({{"mode", p.mode},
                          {"abs", p.abs},
                          {"unit", p.unit},
                          {"period_s", p.period_s},
                          {"heading_deg", p.heading_deg}});
  j["failed_periods"] = nlohmann::json::array();
  for (const FailedPeriodRecord& f : s.failed_periods)
    j["failed_periods"].push_back({{"period_s", f.period}, {"message", f.message}});
}

}  // namespace

// Every period, fluid path first, then structural path (the tables' row order).
void write_response_tables(const std::filesystem::path& dir, const ResponseTablesRecord& t) {
  PeriodTables tables;
  for (const ResponsePeriodTables& p : t.periods)
    for (int pth = 0; pth < 2; ++pth) {
      const ResponsePathTables& values = pth == 0 ? p.fluid : p.structure;
      add_mode_rows(t, kPaths[pth], p.period_s, values, tables);
      if (t.output_points) add_point_rows(t, kPaths[pth], p.period_s, values, tables);
    }
  tables.q.write(dir / "normal_coordinates.csv");
  tables.coefficients.write(dir / "coefficients.csv");
  tables.excitation.write(dir / "excitation.csv");
  if (t.output_points) {
    tables.displacements.write(dir / "displacements.csv");
    tables.stresses.write(dir / "stresses.csv");
  }
  wet_frequency_table(t.wet_frequencies).write(dir / "wet_frequencies.csv");
}

nlohmann::json response_summary_json(const ResponseSummary& s) {
  nlohmann::json j;
  j["periods"] = s.periods;
  j["headings_deg"] = s.headings_deg;
  j["modes"] = s.modes;
  j["panels"] = s.panels;
  j["lid_panels"] = s.lid_panels;
  j["symmetry"] = s.symmetry;
  j["transfer"] = transfer_summary_json(s.transfer);
  add_lists(s, j);
  j["path_difference"] = path_differences_json(s.path_difference);
  j["conventions"] =
      "modes 1..6 surge, sway, heave, roll, pitch, yaw about the origin, then the dry flexible "
      "modes (unit displacement at the reference point); phasors of exp(-i omega t) per m of wave "
      "amplitude; phase_deg = lead over the incident wave elevation at the origin";
  j["timing_s"] = timings_json(s);
  j["pressure_field_files"] = s.pressure_field_files;
  return j;
}

void write_response_summary(const std::filesystem::path& dir, const ResponseSummary& s) {
  write_json(dir / "summary.json", response_summary_json(s));
}

}  // namespace flexwave
