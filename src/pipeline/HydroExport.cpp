#include "pipeline/HydroExport.hpp"

#include <cctype>
#include <cstdio>
#include <numbers>

#include "io/NetcdfWriter.hpp"
#include "pipeline/CaseModels.hpp"
#include "pipeline/HydroStage.hpp"

namespace flexwave {
namespace {

// Appends period t (s) and its wavenumber from the case's dispersion relation.
void add_period(HydroDatabase& db, const CaseSpec& c, double t) {
  db.periods.push_back(t);
  db.wavenumbers.push_back(
      case_green_function(c)->wavenumber(2.0 * std::numbers::pi / t, c.gravity));
}

}  // namespace

HydroDatabase database_of_case(const CaseSpec& c, const DisplacedVolume& dv,
                               const Eigen::Vector3d& centre_of_gravity, int generalized_modes) {
  HydroDatabase db;
  db.body_name = c.name;
  for (char& ch : db.body_name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') ch = '_';
  if (db.body_name.empty()) db.body_name = "body";
  db.description = c.description;
  db.water_density = c.water_density;
  db.gravity = c.gravity;
  db.centre_of_gravity = centre_of_gravity;
  db.centre_of_buoyancy = dv.centre_of_buoyancy;
  db.volume = dv.volume;
  db.waterplane_area = dv.waterplane_area;
  db.irregular_frequency_removal = c.fluid_lid;
  db.reference_point = Eigen::Vector3d::Zero();
  db.mode_names = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int j = 0; j < generalized_modes; ++j) {
    char name[16];
    std::snprintf(name, sizeof name, "mode_%02d", j + 7);
    db.mode_names.push_back(name);
  }
  db.water_depth = case_green_function(c)->water_depth();
  for (double t : c.periods) add_period(db, c, t);
  db.headings_deg = c.headings_deg;
  return db;
}

void move_reference_point(HydroDatabase& db, const Eigen::Vector3d& p) {
  const int n = db.modes();
  const Eigen::Vector3d r = p - db.reference_point;
  Eigen::Matrix3d rx;
  rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;  // rx v = r x v
  Eigen::MatrixXd g = Eigen::MatrixXd::Identity(n, n), g_inv = g;
  g.block<3, 3>(0, 3) = rx;
  g_inv.block<3, 3>(0, 3) = -rx;
  const auto matrix = [&](Eigen::MatrixXd& m) {
    if (m.size()) m = g.transpose() * m * g;
  };
  for (auto& m : db.added_mass) matrix(m);
  for (auto& m : db.damping) matrix(m);
  if (db.added_mass_zero_frequency) matrix(*db.added_mass_zero_frequency);
  if (db.added_mass_infinite_frequency) matrix(*db.added_mass_infinite_frequency);
  matrix(db.restoring);
  matrix(db.mass);
  matrix(db.external_damping);
  matrix(db.external_stiffness);
  const Eigen::MatrixXcd gt = g.transpose().cast<std::complex<double>>();
  for (auto* v : {&db.excitation_haskind, &db.excitation_pressure, &db.excitation_froude_krylov})
    for (auto& x : *v) x = gt * x;
  const Eigen::MatrixXcd gi = g_inv.cast<std::complex<double>>();
  for (auto& x : db.motion) x = gi * x;
  db.reference_point = p;
}

HydroExportFiles write_hydro_exports(HydroDatabase db, const std::filesystem::path& wamit_dir,
                                     const std::filesystem::path& nc_path,
                                     const std::filesystem::path& rigid_nc_path, Log& log,
                                     const std::string& stage) {
  HydroExportFiles out;
  if (db.periods.size() < 2) {
    log.warning(stage,
                "one period only: no WAMIT or NetCDF files (BEMRosetta needs two periods "
                "or more to read the first column as periods)");
    return out;
  }
  move_reference_point(db, db.centre_of_gravity);
  const WamitFiles w = write_wamit(db, wamit_dir);
  out.files = w.files;
  write_netcdf(db, nc_path);
  out.files.push_back(nc_path);
  if (db.generalized_modes() > 0 && !rigid_nc_path.empty()) {
    NetcdfOptions o;
    o.rigid_only = true;
    write_netcdf(db, rigid_nc_path, o);
    out.files.push_back(rigid_nc_path);
  }
  log.info(stage, "WAMIT files (" + std::to_string(w.files.size()) + ") in " + wamit_dir.string() +
                      ", NetCDF " + nc_path.string() + " (" + std::to_string(db.modes()) +
                      " modes, rigid modes about the CG)");
  return out;
}

HydroDatabase database_of_hydro(const CaseSpec& c, const HydroOutcome& h) {
  HydroDatabase db = database_of_case(c, h.summary.displaced, h.summary.centre_of_gravity, 0);
  db.periods.clear();
  db.wavenumbers.clear();
  for (const HydroPeriodResult& f : h.frequencies) {
    if (!f.solved) continue;
    add_period(db, c, f.period);
    db.added_mass.push_back(f.added_mass);
    db.damping.push_back(f.damping);
    db.excitation_pressure.push_back(f.excitation_pressure);
    db.excitation_haskind.push_back(f.excitation_haskind);
    db.excitation_froude_krylov.push_back(f.excitation_froude_krylov);
    if (!c.headings_deg.empty()) db.motion.push_back(f.motion);
  }
  db.mass = h.mass;
  db.restoring = h.restoring;
  return db;
}

HydroDatabase database_of_response(const CaseSpec& c, const ModesOutcome& m,
                                   const ResponseInput& in, const ResponseOutcome& r) {
  const int nm = static_cast<int>(in.mass.rows());
  if (m.modes.rigid_modes != 6 || nm < 6) return {};
  HydroDatabase db = database_of_case(c, m.displaced, m.mass.centre_of_gravity, nm - 6);
  db.mode_names.resize(static_cast<std::size_t>(nm));
  db.periods.clear();
  db.wavenumbers.clear();
  for (const ResponseFrequency& f : r.frequencies) {
    if (!f.solved) continue;
    add_period(db, c, f.period);
    db.added_mass.push_back(f.fluid.added_mass);
    db.damping.push_back(f.fluid.damping);
    if (!c.headings_deg.empty()) {
      db.excitation_pressure.push_back(f.fluid.excitation);
      db.excitation_haskind.push_back(f.fluid.excitation_haskind);
      db.excitation_froude_krylov.push_back(f.fluid.excitation_froude_krylov);
      db.motion.push_back(f.fluid.response);
    }
  }
  db.mass = in.mass;
  db.restoring = in.restoring;
  db.external_damping = in.structural_damping;
  db.external_stiffness = in.stiffness;
  return db;
}

void write_response_exports(const CaseSpec& c, const ModesOutcome& m, const ResponseInput& in,
                            const ResponseOutcome& r, const std::filesystem::path& out_dir,
                            Log& log) {
  HydroDatabase db = database_of_response(c, m, in, r);
  if (db.modes() == 0) {
    log.info("response", "no WAMIT or NetCDF files: the structure does not have six rigid modes");
    return;
  }
  const std::filesystem::path dir = out_dir / "response";
  write_hydro_exports(std::move(db), dir / "wamit", dir / (c.name + ".nc"),
                      dir / (c.name + "_rigid.nc"), log, "response");
}

}  // namespace flexwave
