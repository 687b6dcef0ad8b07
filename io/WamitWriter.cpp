#include "io/WamitWriter.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "core/Error.hpp"
#include "core/Version.hpp"
#include "io/AtomicFile.hpp"

namespace flexwave {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string format(const char* f, auto... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

// Period indices, longest period first.
std::vector<std::size_t> descending(const std::vector<double>& periods) {
  std::vector<std::size_t> k(periods.size());
  std::iota(k.begin(), k.end(), std::size_t{0});
  std::stable_sort(k.begin(), k.end(),
                   [&](std::size_t a, std::size_t b) { return periods[a] > periods[b]; });
  return k;
}

// Our e^{-i omega t} phasor as WAMIT's (conjugate): modulus, phase (deg), re, im.
struct WamitComplex {
  double mod, phase_deg, re, im;
};
WamitComplex wamit_complex(std::complex<double> ours) {
  const std::complex<double> w = std::conj(ours);
  const double ph = std::abs(w) > 0.0 ? std::arg(w) * 180.0 / kPi : 0.0;
  return {std::abs(w), ph, w.real(), w.imag()};
}

const std::vector<Eigen::MatrixXcd>& force_table(const HydroDatabase& db, int which) {
  return which == 2 ? db.excitation_haskind : which == 3 ? db.excitation_pressure : db.motion;
}
double force_divisor(const HydroDatabase& db, int which) {
  return which == 4 ? 1.0 : wamit_force_scale(db.water_density, db.gravity);
}

void check_matrix(const Eigen::MatrixXd& m, int n, const std::string& what, bool may_be_empty) {
  if (may_be_empty && m.size() == 0) return;
  if (m.rows() != n || m.cols() != n)
    throw InputError("hydrodynamic database", what + " is " + std::to_string(m.rows()) + " x " +
                                                  std::to_string(m.cols()) + ", expected " +
                                                  std::to_string(n) + " x " + std::to_string(n));
  if (!m.allFinite()) throw InputError("hydrodynamic database", what + " is not finite");
}

void check_per_period(const std::vector<Eigen::MatrixXcd>& v, std::size_t np, int n, int nh,
                      const std::string& what) {
  if (v.empty()) return;
  if (v.size() != np)
    throw InputError("hydrodynamic database", what + " has " + std::to_string(v.size()) +
                                                  " periods, expected " + std::to_string(np));
  for (const auto& m : v)
    if (m.rows() != n || m.cols() != nh || !m.allFinite())
      throw InputError("hydrodynamic database", what + " must be " + std::to_string(n) + " x " +
                                                    std::to_string(nh) +
                                                    " and finite at every period");
}

}  // namespace

void HydroDatabase::validate() const {
  const int n = modes();
  if (n < 6)
    throw InputError("hydrodynamic database",
                     "has " + std::to_string(n) + " modes; the six rigid modes come first");
  if (body_name.empty() ||
      body_name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOP"
                                  "QRSTUVWXYZ0123456789_-") != std::string::npos)
    throw InputError(
        "hydrodynamic database", "body name '" + body_name + "' is not a plain name",
        "use letters, digits, '_' and '-' (BEMIO splits the .gdf name at '.' and ' ')");
  if (!(water_density > 0.0) || !(gravity > 0.0))
    throw InputError("hydrodynamic database", "water density and gravity must be positive");
  if (periods.size() < 2)
    throw InputError("hydrodynamic database", "has " + std::to_string(periods.size()) + " periods",
                     "BEMRosetta needs at least two periods to tell periods from frequencies");
  for (std::size_t k = 0; k < periods.size(); ++k) {
    if (!(periods[k] > 0.0) || !std::isfinite(periods[k]))
      throw InputError("hydrodynamic database",
                       "period " + std::to_string(periods[k]) + " s is not positive and finite");
    for (std::size_t l = 0; l < k; ++l)
      if (periods[l] == periods[k])
        throw InputError("hydrodynamic database",
                         "period " + std::to_string(periods[k]) + " s appears twice");
  }
  if (!wavenumbers.empty() && wavenumbers.size() != periods.size())
    throw InputError("hydrodynamic database", std::to_string(wavenumbers.size()) +
                                                  " wavenumbers for " +
                                                  std::to_string(periods.size()) + " periods");
  for (double k : wavenumbers)
    if (!(k > 0.0) || !std::isfinite(k))
      throw InputError("hydrodynamic database",
                       "wavenumber " + std::to_string(k) + " 1/m is not positive and finite");
  if (added_mass.size() != periods.size() || damping.size() != periods.size())
    throw InputError("hydrodynamic database", "added mass and damping need one matrix per period");
  for (std::size_t k = 0; k < periods.size(); ++k) {
    check_matrix(added_mass[k], n, "added mass", false);
    check_matrix(damping[k], n, "damping", false);
  }
  if (added_mass_zero_frequency) check_matrix(*added_mass_zero_frequency, n, "A(0)", false);
  if (added_mass_infinite_frequency)
    check_matrix(*added_mass_infinite_frequency, n, "A(inf)", false);
  const int nh = static_cast<int>(headings_deg.size());
  check_per_period(excitation_haskind, periods.size(), n, nh, "Haskind excitation");
  check_per_period(excitation_pressure, periods.size(), n, nh, "pressure excitation");
  check_per_period(excitation_froude_krylov, periods.size(), n, nh, "Froude-Krylov excitation");
  check_per_period(motion, periods.size(), n, nh, "motions");
  check_matrix(restoring, n, "restoring", false);
  check_matrix(mass, n, "mass", false);
  check_matrix(external_damping, n, "external damping", true);
  check_matrix(external_stiffness, n, "external stiffness", true);
}

std::string wamit_1_text(const HydroDatabase& db) {
  std::ostringstream os;
  const int n = db.modes();
  const double rho = db.water_density;
  const auto limit = [&](double per, const Eigen::MatrixXd& a) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        os << format("%14.6E%6d%6d% 17.9E\n", per, i + 1, j + 1,
                     a(i, j) / wamit_added_mass_scale(rho));
  };
  if (db.added_mass_zero_frequency) limit(-1.0, *db.added_mass_zero_frequency);
  if (db.added_mass_infinite_frequency) limit(0.0, *db.added_mass_infinite_frequency);
  for (std::size_t k : descending(db.periods)) {
    const double t = db.periods[k], w = 2.0 * kPi / t;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        os << format("%14.6E%6d%6d% 17.9E% 17.9E\n", t, i + 1, j + 1,
                     db.added_mass[k](i, j) / wamit_added_mass_scale(rho),
                     db.damping[k](i, j) / wamit_damping_scale(rho, w));
  }
  return os.str();
}

std::string wamit_force_text(const HydroDatabase& db, int which) {
  std::ostringstream os;
  const auto& table = force_table(db, which);
  if (table.empty()) return {};
  const double div = force_divisor(db, which);
  for (std::size_t k : descending(db.periods))
    for (std::size_t h = 0; h < db.headings_deg.size(); ++h)
      for (int i = 0; i < db.modes(); ++i) {
        const WamitComplex c = wamit_complex(table[k](i, static_cast<Eigen::Index>(h)) / div);
        os << format("%14.6E%14.6E%6d% 17.9E% 15.7E% 17.9E% 17.9E\n", db.periods[k],
                     db.headings_deg[h], i + 1, c.mod, c.phase_deg, c.re, c.im);
      }
  return os.str();
}

std::string wamit_hst_text(const HydroDatabase& db) {
  std::ostringstream os;
  const double div = db.water_density * db.gravity;
  for (int i = 0; i < db.modes(); ++i)
    for (int j = 0; j < db.modes(); ++j)
      os << format("%6d%6d % 17.9E\n", i + 1, j + 1, db.restoring(i, j) / div);
  return os.str();
}

std::string wamit_mmx_text(const HydroDatabase& db) {
  std::ostringstream os;
  const int n = db.modes();
  os << " " << db.body_name
     << ".mmx written by flexwave: dimensional SI (kg, N s/m, N/m and the products with m), "
        "rigid modes about XBODY\n";
  os << " External force matrices:\n";
  os << "     I     J         M(I,J)           B(I,J)           C(I,J)\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double b = db.external_damping.size() ? db.external_damping(i, j) : 0.0;
      const double c = db.external_stiffness.size() ? db.external_stiffness(i, j) : 0.0;
      os << format("%6d%6d% 17.9E% 17.9E% 17.9E\n", i + 1, j + 1, db.mass(i, j), b, c);
    }
  return os.str();
}

std::string wamit_cfg_text(const HydroDatabase& db) {
  std::ostringstream os;
  os << "IPERIN=1\nIPEROUT=1\nILOWHI=0\nIRR=" << (db.irregular_frequency_removal ? 1 : 0)
     << "\nISCATT=0\nNUMHDR=0\n";
  if (db.generalized_modes() > 0) os << "NEWMDS=" << db.generalized_modes() << "\n";
  return os.str();
}

namespace {

const std::string kRule(72, '-'), kStars(72, '*');

// The .out file's POTEN part: title, input file, the periods run, gravity and depth.
void write_out_run_header(std::ostream& os, const HydroDatabase& db,
                          const std::vector<std::size_t>& order) {
  os << " " << kRule << "\n\n";
  os << "                        WAMIT-format report written by flexwave " << kFlexwaveVersion
     << "\n";
  os << "     (not a WAMIT run: a panel solution of flexwave in WAMIT's layout, ULEN = 1)\n\n";
  os << " " << kRule << "\n\n";
  os << " Low-order panel method  (ILOWHI=0)\n\n";
  os << " Input from Geometric Data File:         " << db.body_name << ".gdf\n";
  os << " " << (db.description.empty() ? db.body_name : db.description) << "\n\n";
  os << " POTEN run date and starting time:        01-Jan-2000  --  00:00:00\n";
  os << "    Period       Time           RAD      DIFF  (max iterations)\n";
  if (db.added_mass_zero_frequency) os << "   -1.0000    00:00:00         -1\n";
  if (db.added_mass_infinite_frequency) os << "    0.0000    00:00:00         -1\n";
  for (std::size_t k : order)
    os << format("  %9.4f    00:00:00         -1      -1\n", db.periods[k]);
  os << "\n";
  os << format(" Gravity:     %.6f                Length scale:        %.5f\n", db.gravity, 1.0);
  if (std::isfinite(db.water_depth))
    os << format(" Water depth:  %14.5f    Water density:  %14.5f\n", db.water_depth,
                 db.water_density);
  else
    os << format(" Water depth:        infinite    Water density:  %14.5f\n", db.water_density);
}

// BODY PARAMETERS: reference point, volume, centres of buoyancy and gravity relative to it, the
// restoring coefficients / (rho g), the rigid-body mass matrix; then the FORCE part's header.
void write_out_body(std::ostream& os, const HydroDatabase& db) {
  const double rho = db.water_density, g = db.gravity;
  os << "\n BODY PARAMETERS:\n\n";
  const Eigen::Vector3d& x0 = db.reference_point;
  os << format(" XBODY = %12.6f YBODY = %12.6f ZBODY = %12.6f PHIBODY =   0.0\n", x0.x(), x0.y(),
               x0.z());
  os << format(" Volumes (VOLX,VOLY,VOLZ):      %14.6E %14.6E %14.6E\n", db.volume, db.volume,
               db.volume);
  const Eigen::Vector3d b = db.centre_of_buoyancy - x0, cg = db.centre_of_gravity - x0;
  os << format(" Center of Buoyancy (Xb,Yb,Zb): %14.6E %14.6E %14.6E\n", b.x(), b.y(), b.z());
  const Eigen::MatrixXd c = db.restoring / (rho * g);
  os << " Hydrostatic and gravitational restoring coefficients:\n";
  os << format(" C(3,3),C(3,4),C(3,5): %14.6E %14.6E %14.6E\n", c(2, 2), c(2, 3), c(2, 4));
  os << format(" C(4,4),C(4,5),C(4,6): %14.6E %14.6E %14.6E\n", c(3, 3), c(3, 4), c(3, 5));
  os << format("        C(5,5),C(5,6): %14.6E %14.6E\n", c(4, 4), c(4, 5));
  os << format(" Center of Gravity  (Xg,Yg,Zg): %14.6E %14.6E %14.6E\n\n", cg.x(), cg.y(), cg.z());
  os << " Global body and external mass matrix:\n";
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) os << format(" %13.6E", db.mass(i, j));
    os << "\n";
  }
  if (db.generalized_modes() > 0)
    os << "\n Generalized modes: " << db.generalized_modes() << " (NEWMDS in " << db.body_name
       << ".cfg; mass, damping, stiffness in " << db.body_name << ".mmx)\n";
  os << "\n\n " << kRule << "\n";
  os << "                            Output from  WAMIT\n";
  os << " " << kRule << "\n";
  os << " FORCE run date and starting time:                01-Jan-2000 -- 00:00:00\n";
  os << " " << kRule << "\n";
  os << " I/O Files:  " << db.body_name << ".frc   " << db.body_name << ".out\n\n";
}

// A(0) or A(inf) (WAMIT labels them by period: "infinite" and "zero").
void write_out_limit(std::ostream& os, const HydroDatabase& db, const char* which,
                     const Eigen::MatrixXd& a) {
  const int n = db.modes();
  os << " " << kStars << "\n\n";
  os << " Wave period = " << which << "\n";
  os << " " << kRule << "\n\n\n";
  os << "    ADDED-MASS COEFFICIENTS\n";
  os << "     I     J         A(I,J)\n\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      os << format("%6d%6d  % 14.6E\n", i + 1, j + 1,
                   a(i, j) / wamit_added_mass_scale(db.water_density));
  os << "\n\n";
}

// One force table (2 Haskind, 3 diffraction, 4 RAO) at period k, every heading.
void write_out_forces(std::ostream& os, const HydroDatabase& db, int which, const char* title,
                      std::size_t k) {
  const auto& table = force_table(db, which);
  if (table.empty() || db.headings_deg.empty()) return;
  const double div = force_divisor(db, which);
  os << "    " << title << "\n\n";
  for (std::size_t h = 0; h < db.headings_deg.size(); ++h) {
    os << format("  Wave Heading (deg) :  %12.6f\n\n", db.headings_deg[h]);
    os << "     I     Mod[Xh(I)]     Pha[Xh(I)]\n\n";
    for (int i = 0; i < db.modes(); ++i) {
      const WamitComplex x = wamit_complex(table[k](i, static_cast<Eigen::Index>(h)) / div);
      os << format("%6d   %14.6E   %10.4f\n", i + 1, x.mod, x.phase_deg);
    }
    os << "\n\n";
  }
}

// Period k: added mass and damping, then the exciting forces and the RAOs.
void write_out_period(std::ostream& os, const HydroDatabase& db, std::size_t k) {
  const int n = db.modes();
  const double rho = db.water_density;
  const double t = db.periods[k], w = 2.0 * kPi / t;
  os << " " << kStars << "\n\n";
  os << format(" Wave period (sec) = %14.6E\n", t);
  os << " " << kRule << "\n\n\n";
  os << "    ADDED-MASS AND DAMPING COEFFICIENTS\n";
  os << "     I     J         A(I,J)         B(I,J)\n\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      os << format("%6d%6d  % 14.6E  % 14.6E\n", i + 1, j + 1,
                   db.added_mass[k](i, j) / wamit_added_mass_scale(rho),
                   db.damping[k](i, j) / wamit_damping_scale(rho, w));
  os << "\n\n\n\n";
  write_out_forces(os, db, 2, "HASKIND EXCITING FORCES AND MOMENTS", k);
  write_out_forces(os, db, 3, "DIFFRACTION EXCITING FORCES AND MOMENTS", k);
  write_out_forces(os, db, 4, "RESPONSE AMPLITUDE OPERATORS", k);
}

}  // namespace

std::string wamit_out_text(const HydroDatabase& db) {
  std::ostringstream os;
  const std::vector<std::size_t> order = descending(db.periods);
  write_out_run_header(os, db, order);
  write_out_body(os, db);
  if (db.added_mass_zero_frequency)
    write_out_limit(os, db, "infinite", *db.added_mass_zero_frequency);
  if (db.added_mass_infinite_frequency)
    write_out_limit(os, db, "zero", *db.added_mass_infinite_frequency);
  for (std::size_t k : order) write_out_period(os, db, k);
  os << " " << kStars << "\n";
  return os.str();
}

WamitFiles write_wamit(const HydroDatabase& db, const std::filesystem::path& dir) {
  db.validate();
  WamitFiles out;
  const auto put = [&](const std::string& ext, const std::string& text) {
    const std::filesystem::path p = dir / (db.body_name + ext);
    write_atomically(p, [&](std::ostream& os) { os << text; });
    out.files.push_back(p);
  };
  put(".out", wamit_out_text(db));
  put(".1", wamit_1_text(db));
  const bool waves = !db.headings_deg.empty();
  if (waves && !db.excitation_haskind.empty()) put(".2", wamit_force_text(db, 2));
  if (waves && !db.excitation_pressure.empty()) put(".3", wamit_force_text(db, 3));
  if (waves && !db.motion.empty()) put(".4", wamit_force_text(db, 4));
  put(".hst", wamit_hst_text(db));
  put(".mmx", wamit_mmx_text(db));
  put(".cfg", wamit_cfg_text(db));
  return out;
}

}  // namespace flexwave
