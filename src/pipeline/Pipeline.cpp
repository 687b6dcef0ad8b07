#include "pipeline/Pipeline.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "hydrostatics/ClassicalRestoring.hpp"
#include "io/AtomicFile.hpp"
#include "io/CaseReader.hpp"
#include "io/JsonWriter.hpp"
#include "pipeline/DefaultCase.hpp"
#include "pipeline/HydroExport.hpp"
#include "pipeline/HydrostaticsStage.hpp"
#include "pipeline/ImagesStage.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/ResponseStage.hpp"
#include "solver/response/ModalDamping.hpp"

namespace flexwave {

std::filesystem::path output_directory(const CaseSpec& c, const RunOptions& opt) {
  return opt.out_dir.empty() ? std::filesystem::path("out") / c.name : opt.out_dir;
}

CaseSpec load_case(const std::filesystem::path& path) {
  if (path.empty())
    return parse_case(default_case_toml(), "<embedded default case: cases/barge/case.toml>",
                      std::filesystem::current_path());
  return read_case(path);
}

ResponseOutcome solve_response(const CaseSpec& c, const ModesOutcome& m,
                               const std::filesystem::path& dir, Log& log,
                               const ResponseStageOptions& opt,
                               std::optional<HydrostaticsSummaryRecord>* hydrostatics,
                               bool write_exports) {
  // The hydrostatic stiffness (flexible: stage 5; rigid: the classical matrix), then the
  // response on both paths.
  ResponseInput in;
  in.mass = m.modes.modal_mass;
  in.stiffness = m.modes.modal_stiffness;
  if (c.rigid) {
    ClassicalRestoringInput ri;
    ri.displaced = m.displaced;
    ri.mass = m.mass.mass;
    ri.centre_of_gravity = m.mass.centre_of_gravity;
    ri.water_density = c.water_density;
    ri.gravity = c.gravity;
    in.restoring = classical_restoring(ri);
  } else {
    const HydrostaticsOutcome h = run_hydrostatics_stage(c, m, dir, log);
    in.restoring = h.stiffness;
    if (c.hydrostatics.formulation == "complete" || c.hydrostatics.formulation == "riggs")
      in.restoring_pressure_only = h.pressure_part;
    if (hydrostatics) *hydrostatics = h.summary;
  }
  // Modal structural damping of the flexible modes ([response] structural_damping).
  const Eigen::Index n = in.mass.rows();
  Eigen::VectorXd zeta = Eigen::VectorXd::Zero(n);
  const std::vector<double>& z = c.response.structural_damping;
  for (Eigen::Index j = m.modes.rigid_modes; j < n && !z.empty(); ++j)
    zeta(j) = z.size() == 1 ? z[0] : z[static_cast<std::size_t>(j - m.modes.rigid_modes)];
  in.structural_damping = modal_structural_damping(in.mass, m.modes.omega, zeta);
  ResponseOutcome r = run_response_stage(c, m, in, dir, log, opt);
  // WAMIT and NetCDF files (pipeline/HydroExport.hpp).
  if (write_exports) write_response_exports(c, m, in, r, dir, log);
  return r;
}

ResponseStageOptions response_options_for_images(const CaseSpec& c) {
  ResponseStageOptions o;
  for (const ImageSpec& im : c.render.images)
    if (im.field != "mode") o.keep.emplace_back(im.period, im.heading_deg);
  o.fields = c.render.pressure_fields == "all"    ? ResponseStageOptions::Fields::all
             : c.render.pressure_fields == "none" ? ResponseStageOptions::Fields::none
                                                  : ResponseStageOptions::Fields::kept;
  return o;
}

}  // namespace flexwave
