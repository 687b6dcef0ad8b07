// The hydrodynamic database of a stage in the ecosystem's formats (docs FORMATS.md,
// docs/EXCHANGE_FORMATS.md): WAMIT files (io/WamitWriter.hpp) and Capytaine-layout NetCDF
// (io/NetcdfWriter.hpp).
//  * `flexwave hydro`: out/<case>/hydro/wamit/<case>.{out,1,2,3,4,hst,mmx,cfg} and
//    out/<case>/hydro/<case>.nc, the six rigid modes;
//  * `flexwave run`: out/<case>/response/wamit/<case>.* with the generalized modes (fluid path),
//    out/<case>/response/<case>.nc (all modes) and, with generalized modes,
//    out/<case>/response/<case>_rigid.nc (modes 1-6, for BEMRosetta, which needs 6 dof a body).
// Our stages give the rigid modes about the origin; WAMIT's readers take XBODY as the CG, so the
// rigid modes are moved to the CG (move_reference_point) before anything is written.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <vector>

#include "core/CaseSpec.hpp"
#include "core/DisplacedVolume.hpp"
#include "core/Log.hpp"
#include "io/WamitWriter.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/ResponseStage.hpp"

namespace flexwave {

struct HydroOutcome;  // pipeline/HydroStage.hpp

// The database's fixed part from the case and its geometry: names, rho, g, CG, volume, B, Awp,
// lid; the reference point is the origin (what the stages compute about).
HydroDatabase database_of_case(const CaseSpec& c, const DisplacedVolume& dv,
                               const Eigen::Vector3d& centre_of_gravity, int generalized_modes);

// Moves the rigid modes 1-6 of every quantity from db.reference_point to p: with r = p - o and
// G = [I [r]x; 0 I] (identity on the generalized modes), xi_o = G xi_p, so matrices become
// G^T M G, forces G^T X and motions G^-1 xi. Exact for A, B, X, motions and the mass; for C exact
// when weight and buoyancy balance (the stages' equilibrium check).
void move_reference_point(HydroDatabase& db, const Eigen::Vector3d& p);

// `flexwave hydro`'s database: A, B, the exciting forces and (with headings) the motions of the
// solved periods, the rigid-body mass and restoring matrices.
HydroDatabase database_of_hydro(const CaseSpec& c, const HydroOutcome& h);

// `flexwave run`'s database: the fluid path's A, B, exciting forces and normal coordinates at the
// solved periods, m and C of the response, structural damping and modal stiffness as external
// matrices (.mmx). Empty (no modes) when the structure does not have six rigid modes first.
HydroDatabase database_of_response(const CaseSpec& c, const ModesOutcome& m,
                                   const ResponseInput& in, const ResponseOutcome& r);

// `flexwave run`: writes out_dir/response/wamit/<case>.*, out_dir/response/<case>.nc and
// <case>_rigid.nc (with generalized modes); nothing (a log line) without six rigid modes.
void write_response_exports(const CaseSpec& c, const ModesOutcome& m, const ResponseInput& in,
                            const ResponseOutcome& r, const std::filesystem::path& out_dir,
                            Log& log);

struct HydroExportFiles {
  std::vector<std::filesystem::path> files;
};

// Moves db to its CG and writes wamit_dir/<name>.* and the NetCDF files nc_path (all modes) and,
// when db has generalized modes and rigid_nc_path is not empty, rigid_nc_path (modes 1-6).
HydroExportFiles write_hydro_exports(HydroDatabase db, const std::filesystem::path& wamit_dir,
                                     const std::filesystem::path& nc_path,
                                     const std::filesystem::path& rigid_nc_path, Log& log,
                                     const std::string& stage);

}  // namespace flexwave
