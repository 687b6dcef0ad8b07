// WAMIT-format result files (docs FORMATS.md section 1), so that WEC-Sim's BEMIO, BEMRosetta and
// OrcaFlex read our hydrodynamic database as they read a WAMIT run:
//   <name>.out   the text report (BEMIO and OrcaFlex take A, B and X only from here)
//   <name>.1     added mass and damping        PER I J Abar Bbar
//   <name>.2     exciting forces by Haskind     PER beta I |X| phase Re Im
//   <name>.3     exciting forces by pressure    same
//   <name>.4     motions (RAOs)                 same
//   <name>.hst   hydrostatic + gravitational    I J Cbar (the full n x n list)
//   <name>.mmx   body mass, external damping and stiffness (generalized modes: BEMIO reads it)
//   <name>.cfg   IPERIN/IPEROUT = 1 (the first column is the period) and NEWMDS (generalized modes)
//
// Conventions of the files (the data struct is in SI and our own conventions):
//  * ULEN = 1: nondimensional values are Abar = A / rho, Bbar = B / (rho omega), Xbar = X / (rho
//  g),
//    Cbar = C / (rho g), RAOs unchanged (m/m, rad/m). With L = 1 the powers of L of FORMATS.md drop
//    out, which is why generalized modes (BEMRosetta picks L powers by mode number) stay right.
//    .mmx and the .out mass matrix are dimensional (kg, N s/m, N/m; as the .out of a WAMIT run
//    prints the "Global body and external mass matrix").
//  * Phases: our phasors are of e^{-i omega t}; WAMIT's of e^{+i omega t}. Re/Im are written
//    conjugated (Im negated), the phase is the lead over the incident wave elevation at the origin
//    (value(t) = |X| cos(omega t + phase)).
//  * Periods descending (BEMRosetta reads a decreasing first column as periods; .cfg says so too),
//    after the PER = -1 (omega = 0, A(0)) and PER = 0 (omega = infinity, A(inf)) rows, which are
//    written only when the database has them (our panel solver does not compute these limits, so
//    the pipeline's files have neither).
//  * No header line in .1/.2/.3/.4/.hst (BEMIO drops line 1 of .hst: it loses C(1,1) = 0 only).
//  * XBODY = the centre of gravity (BEMIO reads XBODY as the CG): every rigid-mode quantity must be
//    about that point; the struct documents it, HydroExport in the pipeline moves our origin-based
//    results there.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace flexwave {

// A hydrodynamic database of one body: what the WAMIT and NetCDF writers write and the
// reference readers read. SI units, phasors of e^{-i omega t} per m of wave amplitude. Modes 1-6
// are the rigid modes surge..yaw about `reference_point` (the CG), modes 7.. generalized modes.
struct HydroDatabase {
  std::string body_name = "body";  // file stem and the .gdf name in .out: letters, digits, _ and -
  std::string description;         // one line for the file headers
  double water_density = 1025.0;   // kg/m^3
  double gravity = 9.80665;        // m/s^2
  double water_depth = std::numeric_limits<double>::infinity();  // m; infinity = deep water
  Eigen::Vector3d reference_point = Eigen::Vector3d::Zero();     // XBODY: the CG, m
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();   // global, m
  Eigen::Vector3d centre_of_buoyancy = Eigen::Vector3d::Zero();  // global, m
  double volume = 0.0;                                           // displaced volume, m^3
  double waterplane_area = 0.0;                                  // m^2
  bool irregular_frequency_removal = false;                      // an interior lid (IRR = 1)

  std::vector<std::string> mode_names;  // n: surge .. yaw, then the generalized modes
  std::vector<double> periods;          // s, > 0, any order (the writers sort)
  // Per period, the wavenumber k of the water's dispersion relation (1/m, > 0; the Green
  // function's, GreenFunction::wavenumber): NetCDF wavenumber and wavelength. Empty = not known
  // (the NetCDF writer needs it).
  std::vector<double> wavenumbers;
  std::vector<double> headings_deg;  // deg

  std::vector<Eigen::MatrixXd> added_mass, damping;          // per period, n x n (kg, N s/m, ...)
  std::optional<Eigen::MatrixXd> added_mass_zero_frequency;  // A(omega = 0), if known
  std::optional<Eigen::MatrixXd> added_mass_infinite_frequency;  // A(omega = inf), if known
  // Per period, n x n_headings (N/m, N m/m, generalized force per m); empty = not available.
  std::vector<Eigen::MatrixXcd> excitation_haskind, excitation_pressure;
  // The incident-wave (Froude-Krylov) part of excitation_pressure (NetCDF: the diffraction force
  // is the rest); empty = not available.
  std::vector<Eigen::MatrixXcd> excitation_froude_krylov;
  std::vector<Eigen::MatrixXcd> motion;  // per period, n x n_headings (m/m, rad/m); empty = none

  Eigen::MatrixXd restoring;           // C, n x n (hydrostatic + gravitational; row = force)
  Eigen::MatrixXd mass;                // n x n body mass (rigid block: about reference_point)
  Eigen::MatrixXd external_damping;    // n x n (structural damping); empty = zero
  Eigen::MatrixXd external_stiffness;  // n x n (structural modal stiffness); empty = zero

  int modes() const { return static_cast<int>(mode_names.size()); }
  int generalized_modes() const { return modes() > 6 ? modes() - 6 : 0; }
  // Throws InputError naming the field whose size or value is wrong.
  void validate() const;
};

// The files written, in the order above.
struct WamitFiles {
  std::vector<std::filesystem::path> files;
};

// Writes dir/<body_name>.{out,1,2,3,4,hst,mmx,cfg} atomically (.2, .3, .4 only when the database
// has those quantities). Throws InputError for an invalid database or an unwritable directory.
WamitFiles write_wamit(const HydroDatabase& db, const std::filesystem::path& dir);

// The numeric text of each file (for tests and for write_wamit).
std::string wamit_out_text(const HydroDatabase& db);
std::string wamit_1_text(const HydroDatabase& db);
// which: 2 = Haskind, 3 = pressure, 4 = motions.
std::string wamit_force_text(const HydroDatabase& db, int which);
std::string wamit_hst_text(const HydroDatabase& db);
std::string wamit_mmx_text(const HydroDatabase& db);
std::string wamit_cfg_text(const HydroDatabase& db);

// The WAMIT nondimensionalisation with ULEN = 1 (FORMATS.md section 1): divisors.
inline double wamit_added_mass_scale(double rho) { return rho; }
inline double wamit_damping_scale(double rho, double omega) { return rho * omega; }
inline double wamit_force_scale(double rho, double g) { return rho * g; }

}  // namespace flexwave
