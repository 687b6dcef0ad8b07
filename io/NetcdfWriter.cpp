#include "io/NetcdfWriter.hpp"

#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "core/Error.hpp"

namespace flexwave {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Throws InputError naming the file and libnetcdf's message when status is an error.
void check(int status, const std::filesystem::path& path, const std::string& what) {
  if (status != NC_NOERR)
    throw InputError(path.string(), "NetCDF: " + what + ": " + nc_strerror(status),
                     "check that the directory is writable and the disk not full");
}

// Closes the file on every path out (RAII over the NetCDF id).
class NcFile {
 public:
  explicit NcFile(const std::filesystem::path& path) : path_(path) {
    check(nc_create(path.c_str(), NC_NETCDF4 | NC_CLOBBER, &id_), path, "cannot create the file");
  }
  ~NcFile() {
    if (id_ >= 0) nc_close(id_);
  }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;
  int id() const { return id_; }
  void close() {
    const int s = nc_close(id_);
    id_ = -1;
    check(s, path_, "closing the file");
  }
  int dim(const char* name, std::size_t n) {
    int d = 0;
    check(nc_def_dim(id_, name, n, &d), path_, std::string("dimension ") + name);
    return d;
  }
  int var(const char* name, nc_type type, const std::vector<int>& dims) {
    int v = 0;
    check(nc_def_var(id_, name, type, static_cast<int>(dims.size()), dims.data(), &v), path_,
          std::string("variable ") + name);
    return v;
  }
  void text(int var, const char* name, const std::string& value) {
    check(nc_put_att_text(id_, var, name, value.size(), value.c_str()), path_,
          std::string("attribute ") + name);
  }
  void doubles(int var, const std::vector<double>& v) {
    check(nc_put_var_double(id_, var, v.data()), path_, "writing values");
  }
  void strings(int var, const std::vector<std::string>& v) {
    std::vector<const char*> p;
    for (const auto& s : v) p.push_back(s.c_str());
    check(nc_put_var_string(id_, var, p.data()), path_, "writing strings");
  }

 private:
  std::filesystem::path path_;
  int id_ = -1;
};

}  // namespace

const char* capytaine_dof_name(int i) {
  static const char* const names[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  return i >= 0 && i < 6 ? names[i] : "";
}

void write_netcdf(const HydroDatabase& db, const std::filesystem::path& path,
                  const NetcdfOptions& opt) {
  db.validate();
  const int n = opt.rigid_only ? 6 : db.modes();
  const std::size_t nf = db.periods.size(), nh = db.headings_deg.size();
  const bool waves = nh > 0;
  if (waves && (db.excitation_pressure.empty() || db.excitation_froude_krylov.empty()))
    throw InputError(path.string(),
                     "the database has headings but no pressure or Froude-Krylov "
                     "exciting forces (Capytaine's layout needs both)");
  if (db.wavenumbers.size() != nf)
    throw InputError(path.string(),
                     "the database has no wavenumbers (Capytaine's layout has them)");
  std::filesystem::create_directories(path.parent_path().empty() ? "." : path.parent_path());
  const std::filesystem::path tmp = path.string() + ".tmp";

  // Frequencies ascending (Capytaine's order).
  std::vector<std::size_t> order(nf);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return db.periods[a] > db.periods[b]; });
  std::vector<double> omega, period, wavenumber, wavelength, direction;
  for (std::size_t k : order) {
    const double w = 2.0 * kPi / db.periods[k];
    const double kw = db.wavenumbers[k];
    omega.push_back(w);
    period.push_back(db.periods[k]);
    wavenumber.push_back(kw);
    wavelength.push_back(2.0 * kPi / kw);
  }
  for (double h : db.headings_deg) direction.push_back(h * kPi / 180.0);
  std::vector<std::string> dofs;
  for (int i = 0; i < n; ++i)
    dofs.push_back(i < 6 ? capytaine_dof_name(i) : db.mode_names[static_cast<std::size_t>(i)]);

  {
    NcFile f(tmp);
    const int d_omega = f.dim("omega", nf);
    const int d_dir = f.dim("wave_direction", nh > 0 ? nh : 1);
    const int d_rad = f.dim("radiating_dof", static_cast<std::size_t>(n));
    const int d_inf = f.dim("influenced_dof", static_cast<std::size_t>(n));
    const int d_cplx = f.dim("complex", 2);
    const std::string coords =
        "period wavenumber wavelength g rho water_depth forward_speed body_name";

    const int v_omega = f.var("omega", NC_DOUBLE, {d_omega});
    f.text(v_omega, "long_name", "Angular frequency");
    f.text(v_omega, "units", "rad/s");
    const int v_period = f.var("period", NC_DOUBLE, {d_omega});
    f.text(v_period, "long_name", "Period");
    f.text(v_period, "units", "s");
    const int v_k = f.var("wavenumber", NC_DOUBLE, {d_omega});
    f.text(v_k, "long_name", "Angular wavenumber");
    f.text(v_k, "units", "rad/m");
    const int v_lambda = f.var("wavelength", NC_DOUBLE, {d_omega});
    f.text(v_lambda, "long_name", "Wave length");
    f.text(v_lambda, "units", "m");
    const int v_dir = f.var("wave_direction", NC_DOUBLE, {d_dir});
    f.text(v_dir, "long_name", "Wave direction");
    f.text(v_dir, "units", "rad");
    const int v_rad = f.var("radiating_dof", NC_STRING, {d_rad});
    f.text(v_rad, "long_name", "Radiating DOF");
    const int v_inf = f.var("influenced_dof", NC_STRING, {d_inf});
    f.text(v_inf, "long_name", "Influenced DOF");
    const int v_cplx = f.var("complex", NC_STRING, {d_cplx});
    const int v_g = f.var("g", NC_DOUBLE, {});
    f.text(v_g, "units", "m/s^2");
    const int v_rho = f.var("rho", NC_DOUBLE, {});
    f.text(v_rho, "units", "kg/m^3");
    const int v_depth = f.var("water_depth", NC_DOUBLE, {});
    f.text(v_depth, "units", "m");
    const int v_speed = f.var("forward_speed", NC_DOUBLE, {});
    f.text(v_speed, "units", "m/s");
    const int v_body = f.var("body_name", NC_STRING, {});

    const auto data = [&](const char* name, const std::vector<int>& dims, const char* long_name,
                          const char* units) {
      const int v = f.var(name, NC_DOUBLE, dims);
      f.text(v, "long_name", long_name);
      f.text(v, "units", units);
      f.text(v, "coordinates", coords);
      return v;
    };
    const int v_a = data("added_mass", {d_omega, d_rad, d_inf}, "Added mass", "SI");
    const int v_b = data("radiation_damping", {d_omega, d_rad, d_inf}, "Radiation damping", "SI");
    int v_ex = -1, v_fk = -1, v_dif = -1, v_rao = -1;
    if (waves) {
      v_ex = data("excitation_force", {d_cplx, d_omega, d_dir, d_inf}, "Excitation force",
                  "N/m or N m/m");
      v_fk = data("Froude_Krylov_force", {d_cplx, d_omega, d_dir, d_inf}, "Froude Krylov force",
                  "N/m or N m/m");
      v_dif = data("diffraction_force", {d_cplx, d_omega, d_dir, d_inf}, "Diffraction force",
                   "N/m or N m/m");
      if (!db.motion.empty())
        v_rao = data("RAO", {d_cplx, d_omega, d_dir, d_inf}, "Response amplitude operator",
                     "m/m or rad/m");
    }
    const int v_m = data("inertia_matrix", {d_inf, d_rad}, "Inertia matrix", "SI");
    const int v_c = data("hydrostatic_stiffness", {d_inf, d_rad}, "Hydrostatic stiffness", "SI");
    f.text(NC_GLOBAL, "title", "flexwave hydrodynamic database in Capytaine's xarray layout");
    f.text(NC_GLOBAL, "convention",
           "phasors of exp(-i omega t) per m of wave amplitude; added_mass(omega, j, i) = A_ij, "
           "the force in influenced dof i from radiating dof j; rigid dofs about (" +
               std::to_string(db.reference_point.x()) + ", " +
               std::to_string(db.reference_point.y()) + ", " +
               std::to_string(db.reference_point.z()) + ") m");
    f.text(NC_GLOBAL, "source", "flexwave 0.1.0");
    check(nc_enddef(f.id()), tmp, "leaving define mode");

    f.doubles(v_omega, omega);
    f.doubles(v_period, period);
    f.doubles(v_k, wavenumber);
    f.doubles(v_lambda, wavelength);
    f.doubles(v_dir, waves ? direction : std::vector<double>{0.0});
    f.strings(v_rad, dofs);
    f.strings(v_inf, dofs);
    f.strings(v_cplx, {"re", "im"});
    f.doubles(v_g, {db.gravity});
    f.doubles(v_rho, {db.water_density});
    f.doubles(v_depth, {std::isfinite(db.water_depth) ? db.water_depth
                                                      : std::numeric_limits<double>::infinity()});
    f.doubles(v_speed, {0.0});
    f.strings(v_body, {db.body_name});

    std::vector<double> a, b;
    for (std::size_t k : order)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          a.push_back(db.added_mass[k](i, j));
          b.push_back(db.damping[k](i, j));
        }
    f.doubles(v_a, a);
    f.doubles(v_b, b);
    if (waves) {
      const auto complex_var = [&](int v, auto value) {  // value(k, h, i) -> complex
        std::vector<double> x;
        for (int part = 0; part < 2; ++part)
          for (std::size_t k : order)
            for (std::size_t h = 0; h < nh; ++h)
              for (int i = 0; i < n; ++i) {
                const std::complex<double> z = value(k, static_cast<Eigen::Index>(h), i);
                x.push_back(part == 0 ? z.real() : z.imag());
              }
        f.doubles(v, x);
      };
      complex_var(v_ex, [&](std::size_t k, Eigen::Index h, int i) {
        return db.excitation_pressure[k](i, h);
      });
      complex_var(v_fk, [&](std::size_t k, Eigen::Index h, int i) {
        return db.excitation_froude_krylov[k](i, h);
      });
      complex_var(v_dif, [&](std::size_t k, Eigen::Index h, int i) {
        return db.excitation_pressure[k](i, h) - db.excitation_froude_krylov[k](i, h);
      });
      if (v_rao >= 0)
        complex_var(v_rao,
                    [&](std::size_t k, Eigen::Index h, int i) { return db.motion[k](i, h); });
    }
    std::vector<double> m, c;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        m.push_back(db.mass(i, j));
        c.push_back(db.restoring(i, j));
      }
    f.doubles(v_m, m);
    f.doubles(v_c, c);
    f.close();
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(path.string(), "cannot move the NetCDF file into place",
                     "check that the directory is writable");
  }
}

}  // namespace flexwave
