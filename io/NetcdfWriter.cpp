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
#include "core/Version.hpp"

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

// The coordinates: frequencies ascending (Capytaine's order), directions in rad, dof names.
struct Coordinates {
  std::vector<std::size_t> order;  // the database's frequency index of each omega
  std::vector<double> omega, period, wavenumber, wavelength, direction;
  std::vector<std::string> dofs;
};

// Dimension ids.
struct Dims {
  int omega = -1, dir = -1, rad = -1, inf = -1, cplx = -1;
};

// Variable ids; the wave variables are -1 when the database has no headings (RAO: no motion).
struct Vars {
  int omega = -1, period = -1, k = -1, lambda = -1, dir = -1, rad = -1, inf = -1, cplx = -1;
  int g = -1, rho = -1, depth = -1, speed = -1, body = -1;
  int a = -1, b = -1, ex = -1, fk = -1, dif = -1, rao = -1, m = -1, c = -1;
};

Coordinates coordinates(const HydroDatabase& db, int n) {
  Coordinates co;
  co.order.resize(db.periods.size());
  std::iota(co.order.begin(), co.order.end(), std::size_t{0});
  std::sort(co.order.begin(), co.order.end(),
            [&](std::size_t a, std::size_t b) { return db.periods[a] > db.periods[b]; });
  for (std::size_t k : co.order) {
    const double w = 2.0 * kPi / db.periods[k];
    const double kw = db.wavenumbers[k];
    co.omega.push_back(w);
    co.period.push_back(db.periods[k]);
    co.wavenumber.push_back(kw);
    co.wavelength.push_back(2.0 * kPi / kw);
  }
  for (double h : db.headings_deg) co.direction.push_back(h * kPi / 180.0);
  for (int i = 0; i < n; ++i)
    co.dofs.push_back(i < 6 ? capytaine_dof_name(i) : db.mode_names[static_cast<std::size_t>(i)]);
  return co;
}

// The dimensions and the coordinate variables with their long names and units.
Dims define_coordinates(NcFile& f, std::size_t nf, std::size_t nh, int n, Vars& v) {
  Dims d;
  d.omega = f.dim("omega", nf);
  d.dir = f.dim("wave_direction", nh > 0 ? nh : 1);
  d.rad = f.dim("radiating_dof", static_cast<std::size_t>(n));
  d.inf = f.dim("influenced_dof", static_cast<std::size_t>(n));
  d.cplx = f.dim("complex", 2);
  const auto coordinate = [&](const char* name, int dim, const char* long_name, const char* units) {
    const int id = f.var(name, NC_DOUBLE, {dim});
    f.text(id, "long_name", long_name);
    f.text(id, "units", units);
    return id;
  };
  v.omega = coordinate("omega", d.omega, "Angular frequency", "rad/s");
  v.period = coordinate("period", d.omega, "Period", "s");
  v.k = coordinate("wavenumber", d.omega, "Angular wavenumber", "rad/m");
  v.lambda = coordinate("wavelength", d.omega, "Wave length", "m");
  v.dir = coordinate("wave_direction", d.dir, "Wave direction", "rad");
  v.rad = f.var("radiating_dof", NC_STRING, {d.rad});
  f.text(v.rad, "long_name", "Radiating DOF");
  v.inf = f.var("influenced_dof", NC_STRING, {d.inf});
  f.text(v.inf, "long_name", "Influenced DOF");
  v.cplx = f.var("complex", NC_STRING, {d.cplx});
  const auto scalar = [&](const char* name, const char* units) {
    const int id = f.var(name, NC_DOUBLE, {});
    f.text(id, "units", units);
    return id;
  };
  v.g = scalar("g", "m/s^2");
  v.rho = scalar("rho", "kg/m^3");
  v.depth = scalar("water_depth", "m");
  v.speed = scalar("forward_speed", "m/s");
  v.body = f.var("body_name", NC_STRING, {});
  return d;
}

// The data variables (added mass, damping, the exciting forces and the RAO where there are
// headings, inertia and hydrostatic stiffness) and the global attributes.
void define_data(NcFile& f, const Dims& d, const HydroDatabase& db, bool waves, Vars& v) {
  const std::string coords =
      "period wavenumber wavelength g rho water_depth forward_speed body_name";
  const auto data = [&](const char* name, const std::vector<int>& dims, const char* long_name,
                        const char* units) {
    const int id = f.var(name, NC_DOUBLE, dims);
    f.text(id, "long_name", long_name);
    f.text(id, "units", units);
    f.text(id, "coordinates", coords);
    return id;
  };
  v.a = data("added_mass", {d.omega, d.rad, d.inf}, "Added mass", "SI");
  v.b = data("radiation_damping", {d.omega, d.rad, d.inf}, "Radiation damping", "SI");
  if (waves) {
    const std::vector<int> wave_dims = {d.cplx, d.omega, d.dir, d.inf};
    v.ex = data("excitation_force", wave_dims, "Excitation force", "N/m or N m/m");
    v.fk = data("Froude_Krylov_force", wave_dims, "Froude Krylov force", "N/m or N m/m");
    v.dif = data("diffraction_force", wave_dims, "Diffraction force", "N/m or N m/m");
    if (!db.motion.empty())
      v.rao = data("RAO", wave_dims, "Response amplitude operator", "m/m or rad/m");
  }
  v.m = data("inertia_matrix", {d.inf, d.rad}, "Inertia matrix", "SI");
  v.c = data("hydrostatic_stiffness", {d.inf, d.rad}, "Hydrostatic stiffness", "SI");
  f.text(NC_GLOBAL, "title", "flexwave hydrodynamic database in Capytaine's xarray layout");
  f.text(NC_GLOBAL, "convention",
         "phasors of exp(-i omega t) per m of wave amplitude; added_mass(omega, j, i) = A_ij, "
         "the force in influenced dof i from radiating dof j; rigid dofs about (" +
             std::to_string(db.reference_point.x()) + ", " +
             std::to_string(db.reference_point.y()) + ", " +
             std::to_string(db.reference_point.z()) + ") m");
  f.text(NC_GLOBAL, "source", std::string("flexwave ") + kFlexwaveVersion);
}

void write_coordinates(NcFile& f, const Vars& v, const Coordinates& co, const HydroDatabase& db) {
  f.doubles(v.omega, co.omega);
  f.doubles(v.period, co.period);
  f.doubles(v.k, co.wavenumber);
  f.doubles(v.lambda, co.wavelength);
  f.doubles(v.dir, !co.direction.empty() ? co.direction : std::vector<double>{0.0});
  f.strings(v.rad, co.dofs);
  f.strings(v.inf, co.dofs);
  f.strings(v.cplx, {"re", "im"});
  f.doubles(v.g, {db.gravity});
  f.doubles(v.rho, {db.water_density});
  f.doubles(v.depth, {std::isfinite(db.water_depth) ? db.water_depth
                                                    : std::numeric_limits<double>::infinity()});
  f.doubles(v.speed, {0.0});
  f.strings(v.body, {db.body_name});
}

// A complex wave variable (complex, omega, wave_direction, influenced_dof): value(k, h, i) for
// database frequency k, heading h, dof i.
template <class Value>
void write_complex(NcFile& f, int var, const std::vector<std::size_t>& order, std::size_t nh, int n,
                   Value value) {
  std::vector<double> x;
  for (int part = 0; part < 2; ++part)
    for (std::size_t k : order)
      for (std::size_t h = 0; h < nh; ++h)
        for (int i = 0; i < n; ++i) {
          const std::complex<double> z = value(k, static_cast<Eigen::Index>(h), i);
          x.push_back(part == 0 ? z.real() : z.imag());
        }
  f.doubles(var, x);
}

// Added mass and damping as (omega, radiating j, influenced i) = A_ij, the exciting forces and
// the RAO, then the inertia and hydrostatic stiffness as (influenced i, radiating j).
void write_data(NcFile& f, const Vars& v, const Coordinates& co, const HydroDatabase& db, int n) {
  std::vector<double> a, b;
  for (std::size_t k : co.order)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        a.push_back(db.added_mass[k](i, j));
        b.push_back(db.damping[k](i, j));
      }
  f.doubles(v.a, a);
  f.doubles(v.b, b);
  const std::size_t nh = db.headings_deg.size();
  if (nh > 0) {
    write_complex(f, v.ex, co.order, nh, n, [&](std::size_t k, Eigen::Index h, int i) {
      return db.excitation_pressure[k](i, h);
    });
    write_complex(f, v.fk, co.order, nh, n, [&](std::size_t k, Eigen::Index h, int i) {
      return db.excitation_froude_krylov[k](i, h);
    });
    write_complex(f, v.dif, co.order, nh, n, [&](std::size_t k, Eigen::Index h, int i) {
      return db.excitation_pressure[k](i, h) - db.excitation_froude_krylov[k](i, h);
    });
    if (v.rao >= 0)
      write_complex(f, v.rao, co.order, nh, n,
                    [&](std::size_t k, Eigen::Index h, int i) { return db.motion[k](i, h); });
  }
  std::vector<double> m, c;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.push_back(db.mass(i, j));
      c.push_back(db.restoring(i, j));
    }
  f.doubles(v.m, m);
  f.doubles(v.c, c);
}

}  // namespace

const char* capytaine_dof_name(int i) {
  static const char* const names[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  return i >= 0 && i < 6 ? names[i] : "";
}

void write_netcdf(const HydroDatabase& db, const std::filesystem::path& path,
                  const NetcdfOptions& opt) {
  db.validate();
  const int n = opt.rigid_only ? 6 : db.modes();
  const bool waves = !db.headings_deg.empty();
  if (waves && (db.excitation_pressure.empty() || db.excitation_froude_krylov.empty()))
    throw InputError(path.string(),
                     "the database has headings but no pressure or Froude-Krylov "
                     "exciting forces (Capytaine's layout needs both)");
  if (db.wavenumbers.size() != db.periods.size())
    throw InputError(path.string(),
                     "the database has no wavenumbers (Capytaine's layout has them)");
  std::filesystem::create_directories(path.parent_path().empty() ? "." : path.parent_path());
  const std::filesystem::path tmp = path.string() + ".tmp";
  const Coordinates co = coordinates(db, n);
  {
    NcFile f(tmp);
    Vars v;
    const Dims d = define_coordinates(f, db.periods.size(), db.headings_deg.size(), n, v);
    define_data(f, d, db, waves, v);
    check(nc_enddef(f.id()), tmp, "leaving define mode");
    write_coordinates(f, v, co, db);
    write_data(f, v, co, db, n);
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
