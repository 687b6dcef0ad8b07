// NetCDF-4 in Capytaine's xarray layout (docs FORMATS.md section 4), written with libnetcdf, so
// that xarray/Capytaine (`capytaine.io.xarray.merge_complex_values`), BEMIO's readCAPYTAINE and
// BEMRosetta's CapyNC_Load open it:
//   dimensions  omega (ascending, rad/s), wave_direction (rad), radiating_dof, influenced_dof,
//               complex (= 2: "re", "im")
//   coordinates omega, period(omega), wavenumber(omega) (HydroDatabase::wavenumbers, the water's
//               dispersion relation), wavelength(omega) = 2 pi / wavenumber,
//               wave_direction, radiating_dof / influenced_dof (mode names: Surge .. Yaw, then the
//               generalized modes' names), complex; scalars g, rho, water_depth (inf = deep),
//               forward_speed (0), body_name (string)
//   variables   added_mass, radiation_damping (omega, radiating_dof, influenced_dof);
//               excitation_force, Froude_Krylov_force, diffraction_force
//               (complex, omega, wave_direction, influenced_dof); RAO (same, when motions are
//               known); inertia_matrix, hydrostatic_stiffness (influenced_dof, radiating_dof).
// Values in SI, complex values as phasors of e^{-i omega t} (Capytaine's convention and ours:
// no conjugation here), per m of wave amplitude, rigid modes about HydroDatabase::reference_point.
// added_mass(omega, j, i) = A_ij: the force in mode i from a motion in mode j.
//
// BEMRosetta needs exactly 6 dof per body: write a rigid-only file (rigid_only = true: modes 1-6)
// beside the full one with the generalized modes.
#pragma once

#include <filesystem>

#include "io/WamitWriter.hpp"

namespace flexwave {

struct NetcdfOptions {
  bool rigid_only = false;  // modes 1-6 only
};

// Writes path atomically (a temporary file renamed over it). The database needs its wavenumbers,
// and Froude-Krylov and pressure excitation when it has headings. Throws InputError for an invalid
// database or a file libnetcdf cannot create, naming the path and libnetcdf's message.
void write_netcdf(const HydroDatabase& db, const std::filesystem::path& path,
                  const NetcdfOptions& opt = {});

// Capytaine's name of rigid mode i (0-based): Surge, Sway, Heave, Roll, Pitch, Yaw.
const char* capytaine_dof_name(int i);

}  // namespace flexwave
