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

namespace flexwave {

struct ModeImageOptions {
  int max_modes = 4;  // flexible modes drawn, lowest first
  int width = 800, height = 420;
};

// Returns the files written; none for a rigid case (no structural model).
std::vector<std::filesystem::path> write_mode_images(const CaseSpec& c, const ModesOutcome& m,
                                                     const std::filesystem::path& out_dir, Log& log,
                                                     const ModeImageOptions& opt = {});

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
