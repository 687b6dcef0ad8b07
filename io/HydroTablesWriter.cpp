#include "io/HydroTablesWriter.hpp"

#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>

#include "io/JsonWriter.hpp"
#include "io/TableWriter.hpp"

namespace flexwave {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kModes = 6;

bool rotation(int i) { return i >= 3; }  // 0-based mode index

// Units of the entries of the 6 x 6 matrices and of the per-mode vectors (i, j 0-based).
int rotations(int i, int j) {
  return static_cast<int>(rotation(i)) + static_cast<int>(rotation(j));
}
std::string mass_unit(int i, int j) {
  const int r = rotations(i, j);
  return r == 0 ? "kg" : r == 1 ? "kg m" : "kg m^2";
}
std::string damping_unit(int i, int j) {
  const int r = rotations(i, j);
  return r == 0 ? "N s/m" : r == 1 ? "N s" : "N m s";
}
std::string restoring_unit(int i, int j) {
  const int r = rotations(i, j);
  return r == 0 ? "N/m" : r == 1 ? "N" : "N m";
}
std::string force_unit(int i) { return rotation(i) ? "N m/m" : "N/m"; }
std::string rao_unit(int i) { return rotation(i) ? "deg/m" : "m/m"; }
long long mode_number(int i) { return static_cast<long long>(i + 1); }

// coefficients.csv: A_ij and B_ij of every period.
CsvTable coefficients_table(const HydroTablesRecord& r) {
  CsvTable t({"omega_rad_s", "period_s", "i", "j", "added_mass", "damping", "added_mass_unit",
              "damping_unit"});
  for (const HydroPeriodRecord& p : r.periods)
    for (int i = 0; i < kModes; ++i)
      for (int j = 0; j < kModes; ++j)
        t.add_row({p.omega, p.period, mode_number(i), mode_number(j), p.added_mass(i, j),
                   p.damping(i, j), mass_unit(i, j), damping_unit(i, j)});
  return t;
}

// excitation.csv: the exciting forces by pressure integration and by Haskind, per heading.
CsvTable excitation_table(const HydroTablesRecord& r) {
  CsvTable t({"omega_rad_s", "period_s", "heading_deg", "mode", "re", "im", "method", "unit"});
  for (const HydroPeriodRecord& p : r.periods)
    for (std::size_t h = 0; h < r.headings_deg.size(); ++h) {
      const double hd = r.headings_deg[h];
      const Eigen::Index c = static_cast<Eigen::Index>(h);
      for (int i = 0; i < kModes; ++i) {
        const std::complex<double> xp = p.excitation_pressure(i, c),
                                   xh = p.excitation_haskind(i, c);
        t.add_row({p.omega, p.period, hd, mode_number(i), xp.real(), xp.imag(),
                   std::string("pressure"), force_unit(i)});
        t.add_row({p.omega, p.period, hd, mode_number(i), xh.real(), xh.imag(),
                   std::string("haskind"), force_unit(i)});
      }
    }
  return t;
}

// rao.csv: |motion| (rotations in deg/m) and its phase lead in degrees.
CsvTable rao_table(const HydroTablesRecord& r) {
  CsvTable t({"omega_rad_s", "period_s", "heading_deg", "mode", "abs", "phase_deg", "unit"});
  for (const HydroPeriodRecord& p : r.periods)
    for (Eigen::Index h = 0; h < p.motion.cols(); ++h)
      for (int i = 0; i < kModes; ++i) {
        const std::complex<double> x = p.motion(i, h);
        const double scale = rotation(i) ? 180.0 / kPi : 1.0;
        t.add_row({p.omega, p.period, r.headings_deg[static_cast<std::size_t>(h)], mode_number(i),
                   scale * std::abs(x), -std::arg(x) * 180.0 / kPi, rao_unit(i)});
      }
  return t;
}

// A 6 x 6 matrix as rows i, j, value, unit.
CsvTable matrix_table(const Eigen::MatrixXd& m, std::string (*unit)(int, int)) {
  CsvTable t({"i", "j", "value", "unit"});
  for (int i = 0; i < kModes; ++i)
    for (int j = 0; j < kModes; ++j)
      t.add_row({mode_number(i), mode_number(j), m(i, j), unit(i, j)});
  return t;
}

// summary.json's "checks": the worst Haskind difference (overall and per period), the asymmetry.
nlohmann::json checks_json(const HydroSummaryRecord& s) {
  nlohmann::json c;
  const HydroCheckRecord& h = s.haskind;
  c["haskind_vs_pressure"] = {
      {"worst_relative", h.worst_relative},
      {"mode", h.i},
      {"period_s", h.period},
      {"heading_deg", h.heading_deg},
      {"definition",
       "|X_pressure - X_haskind| / max(|X_pressure|, 1e-3 rho g Awp (L for moments))"}};
  c["haskind_vs_pressure_by_period"] = nlohmann::json::array();
  for (const HydroCheckRecord& p : s.haskind_by_period)
    c["haskind_vs_pressure_by_period"].push_back({{"period_s", p.period},
                                                  {"worst_relative", p.worst_relative},
                                                  {"mode", p.i},
                                                  {"heading_deg", p.heading_deg}});
  const auto asymmetry = [](const HydroCheckRecord& a, const char* definition) {
    return nlohmann::json{{"worst_relative", a.worst_relative},
                          {"i", a.i},
                          {"j", a.j},
                          {"period_s", a.period},
                          {"definition", definition}};
  };
  c["added_mass_asymmetry"] = asymmetry(
      s.added_mass_asymmetry, "|A_ij - A_ji| / max(sqrt|A_ii A_jj|, 1e-3 sqrt(M_ii M_jj))");
  c["damping_asymmetry"] = asymmetry(
      s.damping_asymmetry, "|B_ij - B_ji| / max(sqrt|B_ii B_jj|, 1e-3 omega sqrt(M_ii M_jj))");
  return c;
}

// summary.json's case, mesh, water and mass-property part.
void add_case_json(const HydroSummaryRecord& s, nlohmann::json& j) {
  j["case"] = s.case_name;
  j["description"] = s.description;
  j["command"] = "hydro";
  j["panels"] = s.panels;
  j["lid"] = s.lid;
  j["lid_panels"] = s.lid_panels;
  j["periods"] = s.periods;
  j["periods_s"] = s.periods_s;
  j["headings_deg"] = s.headings_deg;
  j["modes"] = s.modes;
  j["reference_point_m"] = json_array(s.reference_point);
  j["water_density_kg_m3"] = s.water_density;
  j["gravity_m_s2"] = s.gravity;
  j["mass_kg"] = s.mass;
  j["mass_source"] = s.mass_source;
  j["cg_m"] = json_array(s.centre_of_gravity);
  j["displaced_volume_m3"] = s.displaced_volume;
  j["centre_of_buoyancy_m"] = json_array(s.centre_of_buoyancy);
  j["waterplane_area_m2"] = s.waterplane_area;
  j["equilibrium"] = {{"mass_error", s.mass_error},
                      {"horizontal_offset_m", json_array(s.horizontal_offset)},
                      {"passed", s.equilibrium_passed}};
  j["restoring_diagonal"] = json_array(s.restoring_diagonal);
}

// summary.json's solver part: long-period values, conditioning, LU, timing, failed periods.
void add_solver_json(const HydroSummaryRecord& s, nlohmann::json& j) {
  j["long_period"] = {{"period_s", s.long_period},
                      {"heave_rao_m_per_m", s.long_period_heave_rao},
                      {"heave_excitation_over_rho_g_awp", s.long_period_heave_excitation}};
  j["min_reciprocal_condition"] = {{"influence_matrix", s.min_rcond_influence},
                                   {"equation_of_motion", s.min_rcond_motion}};
  j["influence_lu"] = {{"precision", s.mixed_precision_lu ? "mixed" : "double"},
                       {"max_refinement_sweeps", s.max_refinement_sweeps},
                       {"double_fallbacks", s.double_fallbacks}};
  j["conventions"] =
      "modes 1..6 surge, sway, heave, roll, pitch, yaw about the origin; complex values are "
      "phasors of exp(-i omega t) per m of wave amplitude: value(t) = Re{(re + i im) exp(-i omega "
      "t)}; rao.csv phase_deg is the lead over the incident wave elevation at the origin: "
      "value(t) = abs cos(omega t + phase_deg); rotations in deg/m";
  const HydroTimingRecord& t = s.timing;
  j["timing_s"] = {{"mesh_and_lid", t.mesh_and_lid},
                   {"rankine_influence", t.rankine_influence},
                   {"assembly", t.assembly},
                   {"factorisation", t.factorisation},
                   {"solution", t.solution},
                   {"motions", t.motions},
                   {"write", t.write},
                   {"total", t.total}};
  if (s.failed_periods.empty()) return;
  j["failed_periods"] = nlohmann::json::array();
  for (const HydroFailedPeriodRecord& f : s.failed_periods)
    j["failed_periods"].push_back({{"period_s", f.period}, {"message", f.message}});
}

}  // namespace

void write_hydro_tables(const HydroTablesRecord& r, const std::filesystem::path& dir) {
  coefficients_table(r).write(dir / "coefficients.csv");
  excitation_table(r).write(dir / "excitation.csv");
  rao_table(r).write(dir / "rao.csv");
  matrix_table(r.restoring, restoring_unit).write(dir / "restoring.csv");
  matrix_table(r.mass, mass_unit).write(dir / "mass.csv");
}

void write_hydro_summary(const HydroSummaryRecord& s, const std::filesystem::path& path) {
  nlohmann::json j;
  add_case_json(s, j);
  j["checks"] = checks_json(s);
  add_solver_json(s, j);
  write_json(path, j);
}

}  // namespace flexwave
