// `flexwave render CASE --field total --part real --period 5 --heading 30`: a pressure-contour
// image of one period and heading on the fluid mesh (issue 7). The fluid solution and the
// rigid-body motions come from the hydro stage run at that one period and heading (no tables
// written). Fields, per m of wave amplitude, in kPa:
//   incident     p_I = i omega rho phi_I
//   diffraction  p_S = i omega rho phi_S (the scattered part)
//   radiation    p_R = i omega rho sum_j phi_j (-i omega xi_j), xi the rigid-body RAOs
//   total        p_I + p_S + p_R
// (time dependence e^{-i omega t}, solver/fluid/PanelSolver.hpp). Parts: real, imag, abs.
// --mesh fluid|structure|both: the fluid panels, the wetted structural mesh (the transferred
// fields, nodal values) or both side by side on one colour scale. A rigid case on the fluid mesh
// alone takes the hydro stage (rigid-body motions); otherwise the modes, the hydrostatics and the
// response stage run at the one period and heading (all modes, both paths; ImagesStage.hpp's
// pressure_image; the response tables are not written). The camera is --camera, else the case's
// [render] camera.
#pragma once

#include <filesystem>
#include <string>

#include <Eigen/Core>

#include "core/CaseSpec.hpp"
#include "core/Log.hpp"
#include "hydrostatics/ClassicalRestoring.hpp"
#include "pipeline/Pipeline.hpp"
#include "solver/fluid/PanelMesh.hpp"

namespace flexwave {

struct RenderRequest {
  std::string field = "total";  // total, incident, diffraction, radiation
  std::string part = "real";    // real, imag, abs
  double period = 0.0;          // s, > 0; 0 = the case's first period
  double heading_deg = 0.0;     // deg
  std::string camera;           // iso_below, iso_above, side, bottom, top; "" = the case's
  std::string mesh = "fluid";   // fluid, structure, both
  int width = 0, height = 0;    // pixels; 0 = the case's [render] size
  bool edges = true;
  void validate() const;  // throws InputError naming the option
};

// The complex pressure field of the request on the fluid panels, with what made it.
struct PressureField {
  double period = 0.0, omega = 0.0;  // s, rad/s
  PanelMesh mesh;                    // the wetted panels (mesh.surface = the fluid mesh)
  Eigen::VectorXcd pressure;         // n_panels, Pa per m of wave amplitude, of r.field
  Eigen::VectorXcd motion;           // 6 rigid-body motions (m/m, rad/m) at r.heading_deg
  Matrix6d mass = Matrix6d::Zero(), restoring = Matrix6d::Zero();  // about the origin
};
// Runs the hydro stage at the one period and heading (no tables written).
PressureField compute_pressure_field(const CaseSpec& c, const RenderRequest& r, Log& log);

// Writes out_dir/images/pressure_<field>_<part>_T<period>_h<heading>.png; prints its path.
// Returns the exit code (0).
int run_render(const CaseSpec& c, const RenderRequest& r, const RunOptions& opt);

}  // namespace flexwave
