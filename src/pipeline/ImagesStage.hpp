// The default images and plots of a case (issue 7):
//  * dry modes (`flexwave run`): each of the first flexible modes as the deformed structural mesh
//    coloured by |displacement| (the seed's figures 5.2-5.3 and 5.9-5.10, structural half),
//    out_dir/images/mode_NN.png;
//  * rigid-body RAOs (`flexwave hydro`): magnitude and phase of each of the six modes against
//    period, one curve per heading, out_dir/plots/rao_<mode>.png and .svg;
//  * the hydroelastic response (`flexwave run`): each mode's normal coordinate, the vertical
//    displacement and the bottom-fibre s11 at each output point against period, one colour per
//    heading, fluid path solid and structural path dashed with markers (the seed's figures
//    5.5-5.7 and 5.12-5.14), out_dir/plots/response_*.png and .svg.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <vector>

#include "core/CaseSpec.hpp"
#include "core/Log.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/ResponseStage.hpp"
#include "render/ContourRenderer.hpp"

namespace flexwave {

struct ModeImageOptions {
  int max_modes = 4;  // flexible modes drawn, lowest first
  int width = 800, height = 420;
};

// Returns the files written; none for a rigid case (no structural model).
std::vector<std::filesystem::path> write_mode_images(const CaseSpec& c, const ModesOutcome& m,
                                                     const std::filesystem::path& out_dir, Log& log,
                                                     const ModeImageOptions& opt = {});

// The case's camera (a preset name or an explicit eye/target/up) as the renderer's view.
Camera camera_of(const CameraSpec& spec);
// A preset name (iso_below, iso_above, side, bottom, top); throws InputError naming `where`.
CameraSpec camera_preset(const std::string& name, const std::string& where);

// The wetted elements of the structural mesh as a mesh of their own (nodes renumbered), and the
// structural node each of its nodes came from.
struct WettedSubmesh {
  SurfaceMesh mesh;
  std::vector<int> source_node;
};
WettedSubmesh wetted_submesh(const SurfaceMesh& structure, const std::vector<int>& elements);

// One pressure image: the snapshot's column (kPressureTotal ..) and part (real, imag, abs) in kPa
// per m on the fluid panels (per panel) and/or the wetted structural mesh (per node), side by side
// on one colour scale. meshes: both, fluid, structure. With both meshes and range_from_fluid the
// scale is the fluid panels' (symmetric about zero for real and imag): the structural values beyond
// it are drawn at the end colours and their range is given in the caption.
struct PressureImageRequest {
  bool range_from_fluid = true;
  int column = kPressureTotal;
  std::string part = "real";
  std::string meshes = "both";
  CameraSpec camera;
  int width = 900, height = 500;
};
ContourImage pressure_image(const CaseSpec& c, const ModesOutcome& m, const ResponseOutcome& r,
                            const PressureSnapshot& s, const PressureImageRequest& q);
// The file name of such an image: pressure_<field>_<part>_T<period>_h<heading>[_<meshes>].png.
std::string pressure_image_name(const PressureImageRequest& q, double period, double heading_deg);

// The images of the case's [render] table (c.render.images): pressure images from r.pressures and
// mode shapes as deformed meshes coloured by |u| on the structural mesh and, transferred, on the
// fluid mesh (same exaggeration, one colour scale), out_dir/images/. r may be null (no response:
// mode images on the structural mesh only). Returns the files written.
std::vector<std::filesystem::path> write_case_images(const CaseSpec& c, const ModesOutcome& m,
                                                     const ResponseOutcome* r,
                                                     const std::filesystem::path& out_dir,
                                                     Log& log);

// periods: n_periods (s); motions[k]: 6 x n_headings rigid-body motions at periods[k] per m of
// wave amplitude (m/m, rad/m; phasors of e^{-i omega t}). The phase plotted is the lead over the
// wave elevation at the origin, -arg (rao.csv's phase_deg). Returns the files written.
std::vector<std::filesystem::path> write_rao_plots(const CaseSpec& c,
                                                   const std::vector<double>& periods,
                                                   const std::vector<Eigen::MatrixXcd>& motions,
                                                   const std::filesystem::path& out_dir, Log& log);

// names: one per mode (surge .. yaw, then the flexible modes' types). Returns the files written.
std::vector<std::filesystem::path> write_response_plots(const CaseSpec& c, const ResponseOutcome& r,
                                                        const std::vector<std::string>& names,
                                                        const std::filesystem::path& out_dir,
                                                        Log& log);

}  // namespace flexwave
