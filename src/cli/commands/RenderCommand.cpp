#include "cli/commands/RenderCommand.hpp"

#include <complex>
#include <cstdio>
#include <numbers>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "pipeline/Format.hpp"
#include "pipeline/HydroStage.hpp"
#include "pipeline/ImagesStage.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/Pipeline.hpp"
#include "pipeline/ResponseStage.hpp"
#include "render/ContourRenderer.hpp"

namespace flexwave {
namespace {

using detail::fmt;

}  // namespace

void RenderRequest::validate() const {
  const auto bad = [](const std::string& opt, const std::string& what, const std::string& fix) {
    throw InputError("flexwave render " + opt, what, fix);
  };
  if (field != "total" && field != "incident" && field != "diffraction" && field != "radiation")
    bad("--field", "'" + field + "' is not a field",
        "use total, incident, diffraction or radiation");
  if (part != "real" && part != "imag" && part != "abs")
    bad("--part", "'" + part + "' is not a part", "use real, imag or abs");
  if (period < 0.0 || !std::isfinite(period))
    bad("--period", "value " + fmt("%g", period) + " is out of range", "give a period > 0 s");
  if (!std::isfinite(heading_deg)) bad("--heading", "is not finite", "give degrees");
  if (mesh != "fluid" && mesh != "structure" && mesh != "both")
    bad("--mesh", "'" + mesh + "' is not a mesh", "use fluid, structure or both");
  if (width < 0 || height < 0 || (width > 0 && width < 64) || (height > 0 && height < 64) ||
      width > 8192 || height > 8192)
    bad("--width/--height", "is out of range", "use 64 to 8192 pixels");
  if (!camera.empty() && camera != "iso_below" && camera != "iso_above" && camera != "side" &&
      camera != "bottom" && camera != "top")
    bad("--camera", "'" + camera + "' is not a camera preset",
        "use iso_below, iso_above, side, bottom or top");
}

PressureField compute_pressure_field(const CaseSpec& case_in, const RenderRequest& r, Log& log) {
  r.validate();
  if (case_in.periods.empty() && r.period <= 0.0)
    throw InputError(case_in.file.string(), "the case has no wave periods and --period is absent",
                     "give --period T (s)");
  CaseSpec c = case_in;
  PressureField out;
  out.period = r.period > 0.0 ? r.period : case_in.periods.front();
  c.periods = {out.period};
  c.headings_deg = {r.heading_deg};
  bool got = false;
  HydroStageOptions ho;
  ho.write_tables = false;
  ho.on_frequency = [&](const HydroFrequency& f) {
    const FrequencyResult& fl = *f.fluid;
    Eigen::VectorXcd phi = Eigen::VectorXcd::Zero(f.mesh->panel_count());
    if (r.field == "incident" || r.field == "total") phi += fl.incident_potential.col(0);
    if (r.field == "diffraction" || r.field == "total") phi += fl.scattered_potential.col(0);
    out.motion = f.motion->col(0);
    if (r.field == "radiation" || r.field == "total") {
      // Radiation potentials are per unit mode velocity; velocity = -i omega xi.
      const Eigen::VectorXcd velocity = std::complex<double>(0.0, -f.omega) * out.motion;
      phi += fl.radiation_potential * velocity;
    }
    out.omega = f.omega;
    out.pressure = std::complex<double>(0.0, f.omega * c.water_density) * phi;  // i omega rho phi
    out.mesh = *f.mesh;
    got = true;
  };
  const HydroOutcome h = run_hydro_stage(c, {}, log, ho);  // writes nothing (write_tables off)
  if (!got) throw NumericalError("render: the hydro stage returned no frequency");
  out.mass = h.mass;
  out.restoring = h.restoring;
  return out;
}

namespace {

// Structure or both meshes, or a flexible case: the response stage at the one period and heading.
int render_from_response(const CaseSpec& case_in, const RenderRequest& r,
                         const std::filesystem::path& dir, Log& log) {
  if (case_in.periods.empty() && r.period <= 0.0)
    throw InputError(case_in.file.string(), "the case has no wave periods and --period is absent",
                     "give --period T (s)");
  CaseSpec c = case_in;
  const double period = r.period > 0.0 ? r.period : case_in.periods.front();
  c.periods = {period};
  c.headings_deg = {r.heading_deg};
  ModesStageOptions mo;
  mo.write_mode_shapes = false;
  const ModesOutcome m = run_modes_stage(c, dir, log, mo);
  ResponseStageOptions ro;
  ro.keep = {{period, r.heading_deg}};
  ro.fields = ResponseStageOptions::Fields::none;
  ro.write_tables = false;
  const ResponseOutcome out = solve_response(c, m, dir, log, ro, nullptr);
  if (out.pressures.empty())
    throw NumericalError("render: the response stage failed at T = " + fmt("%g", period) + " s");
  PressureImageRequest q;
  for (int k = 0; k < 4; ++k)
    if (r.field == pressure_column_name(k)) q.column = k;
  q.part = r.part;
  q.meshes = r.mesh;
  q.camera =
      r.camera.empty() ? c.render.camera : camera_preset(r.camera, "flexwave render --camera");
  q.width = r.width > 0 ? r.width : c.render.width;
  q.height = r.height > 0 ? r.height : c.render.height;
  const PressureSnapshot& s = out.pressures.front();
  const ContourImage img = pressure_image(c, m, out, s, q);
  const std::filesystem::path path = dir / "images" / pressure_image_name(q, period, r.heading_deg);
  img.image.write_png(path);
  std::printf("   image %s (range %.4g .. %.4g kPa per m)\n", path.string().c_str(), img.range_min,
              img.range_max);
  return 0;
}

}  // namespace

int run_render(const CaseSpec& c, const RenderRequest& r, const RunOptions& opt) {
  r.validate();
  Log log(opt.quiet);
  const std::filesystem::path dir = output_directory(c, opt);
  if (r.mesh != "fluid" || !c.rigid) return render_from_response(c, r, dir, log);
  const PressureField pf = compute_pressure_field(c, r, log);
  const double period = pf.period;
  const Eigen::VectorXcd p = pf.pressure / 1000.0;  // kPa per m
  ContourPanel panel;
  panel.mesh = pf.mesh.surface;
  panel.location = FieldLocation::element;
  panel.values = r.part == "real"   ? Eigen::VectorXd(p.real())
                 : r.part == "imag" ? Eigen::VectorXd(p.imag())
                                    : Eigen::VectorXd(p.cwiseAbs());
  panel.label = "fluid mesh, " + std::to_string(pf.mesh.panel_count()) + " panels";

  const std::string part_name = r.part == "real"   ? "real part"
                                : r.part == "imag" ? "imaginary part"
                                                   : "magnitude";
  ContourOptions o;
  o.width = r.width > 0 ? r.width : c.render.width;
  o.height = r.height > 0 ? r.height : c.render.height;
  o.camera = camera_of(r.camera.empty() ? c.render.camera
                                        : camera_preset(r.camera, "flexwave render --camera"));
  o.edges = r.edges;
  o.field = (r.part == "real"   ? "Re "
             : r.part == "imag" ? "Im "
                                : "|") +
            std::string("p") + (r.part == "abs" ? "|" : "");
  o.units = "kPa per m";
  o.title = c.name + ": " + r.field + " pressure, " + part_name;
  o.caption = "T = " + fmt("%g", period) + " s, heading " + fmt("%g", r.heading_deg) +
              " deg, e^{-i omega t}, unit wave amplitude";
  const ContourImage img = render_contours({panel}, o);
  char name[128];
  std::snprintf(name, sizeof name, "pressure_%s_%s_T%g_h%g.png", r.field.c_str(), r.part.c_str(),
                period, r.heading_deg);
  const std::filesystem::path path = dir / "images" / name;
  img.image.write_png(path);
  std::printf("   image %s (range %.4g .. %.4g kPa per m)\n", path.string().c_str(), img.range_min,
              img.range_max);
  return 0;
}

}  // namespace flexwave
