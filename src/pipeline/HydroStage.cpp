#include "pipeline/HydroStage.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <sstream>
#include <vector>

#include "core/DisplacedVolume.hpp"
#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/JsonWriter.hpp"
#include "io/TableWriter.hpp"
#include "pipeline/CaseModels.hpp"
#include "pipeline/Format.hpp"
#include "pipeline/HydroExport.hpp"
#include "pipeline/ImagesStage.hpp"
#include "solver/fluid/InteriorLid.hpp"
#include "solver/fluid/PanelMesh.hpp"
#include "solver/fluid/PanelSolver.hpp"
#include "solver/response/RigidBodyMotion.hpp"
#include "solver/structure/ShellModel.hpp"

namespace flexwave {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kModes = 6;
const char* const kModeNames[kModes] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

bool rotation(int i) { return i >= 3; }  // 0-based mode index

// Units of the entries of the 6 x 6 matrices and of the per-mode vectors (i, j 0-based).
std::string mass_unit(int i, int j) {
  const int r = static_cast<int>(rotation(i)) + static_cast<int>(rotation(j));
  return r == 0 ? "kg" : r == 1 ? "kg m" : "kg m^2";
}
std::string damping_unit(int i, int j) {
  const int r = static_cast<int>(rotation(i)) + static_cast<int>(rotation(j));
  return r == 0 ? "N s/m" : r == 1 ? "N s" : "N m s";
}
std::string restoring_unit(int i, int j) {
  const int r = static_cast<int>(rotation(i)) + static_cast<int>(rotation(j));
  return r == 0 ? "N/m" : r == 1 ? "N" : "N m";
}
std::string force_unit(int i) { return rotation(i) ? "N m/m" : "N/m"; }
std::string rao_unit(int i) { return rotation(i) ? "deg/m" : "m/m"; }

using detail::fmt;

// The worst value of a check over the frequency loop, with where it occurred.
struct Worst {
  double value = 0.0;
  int i = 0, j = 0;  // 1-based modes (j: the second mode of a pair, or 0)
  double period = 0.0, heading_deg = 0.0;
  void update(double v, int mode_i, int mode_j, double t, double h) {
    if (v > value) *this = Worst{v, mode_i, mode_j, t, h};
  }
};

// max over pairs i < j of |A_ij - A_ji| / max(sqrt|A_ii A_jj|, floor_ij): the asymmetry measured
// against the diagonal (dimensionally consistent for mixed units), floor_ij = 1e-3 s
// sqrt(M_ii M_jj) so that modes with (almost) no hydrodynamic coefficient (yaw of a body of
// revolution) do not divide by zero.
void asymmetry(const Eigen::MatrixXd& a, const Matrix6d& m, double s, double t, Worst& w) {
  for (int i = 0; i < kModes; ++i)
    for (int j = i + 1; j < kModes; ++j) {
      const double diag = std::sqrt(std::abs(a(i, i) * a(j, j)));
      const double floor = 1e-3 * s * std::sqrt(std::abs(m(i, i) * m(j, j)));
      const double den = std::max(diag, floor);
      if (den > 0.0) w.update(std::abs(a(i, j) - a(j, i)) / den, i + 1, j + 1, t, 0.0);
    }
}

struct MassSource {
  RigidBodyInertia inertia;
  std::string source;  // for the summary: where the mass came from
};

MassSource mass_properties_of(const CaseSpec& c, const DisplacedVolume& v, Log& log) {
  MassSource m;
  if (c.rigid) {
    m.inertia.mass = c.rigid_body.mass ? *c.rigid_body.mass : c.water_density * v.volume;
    m.source = c.rigid_body.mass ? "[rigid_body] mass" : "displaced mass rho V of the fluid mesh";
    m.inertia.centre_of_gravity = c.rigid_body.centre_of_gravity;
    m.inertia.inertia_cog = inertia_from_radii(m.inertia.mass, c.rigid_body.radii_of_gyration);
    return m;
  }
  // A flexible case: the six rigid modes only, with the shell model's mass.
  Stopwatch w;
  const ShellModel model = build_shell_model(c);
  const MassProperties p = mass_properties(model);
  m.inertia.mass = p.mass;
  m.inertia.centre_of_gravity = p.centre_of_gravity;
  m.inertia.inertia_cog = 0.5 * (p.inertia_cog + p.inertia_cog.transpose());
  m.source = "shell model (flexible case: six rigid modes only)";
  log.info("hydro", "flexible case: rigid-body hydrodynamics with the shell model's mass (" +
                        std::to_string(model.mesh.element_count()) + " elements, " +
                        fmt("%.2f", w.seconds()) + " s); flexible modes are not included");
  return m;
}

}  // namespace

HydroOutcome run_hydro_stage(const CaseSpec& c, const std::filesystem::path& out_dir, Log& log,
                             const HydroStageOptions& opt) {
  const std::string stage = "hydro";
  if (c.periods.empty())
    throw InputError(c.file.string(), "the case has no wave periods",
                     "add [waves] periods = [...] (s) or { start, stop, step }");
  HydroOutcome out;
  nlohmann::json& s = out.summary;
  Stopwatch total;

  // Fluid mesh, lid, displaced volume.
  Stopwatch watch;
  const SurfaceMesh wetted = build_fluid_mesh(c);
  const std::string source = !c.fluid.file.empty() ? c.fluid.file.filename().string()
                                                   : "generated " + c.fluid.generator + " mesh";
  PanelMesh mesh = make_panel_mesh(wetted, source);
  std::vector<PanelGeometry> lid;
  if (c.fluid_lid) lid = make_interior_lid(mesh, c.fluid_lid_rings);
  out.panels = mesh.panel_count();
  out.lid_panels = static_cast<int>(lid.size());
  const DisplacedVolume dv = displaced_volume(wetted);
  const double body_size = mesh.body_size;
  log.info(stage, "fluid mesh (" + source + "): " + std::to_string(out.panels) + " panels, " +
                      (c.fluid_lid ? std::to_string(out.lid_panels) + " interior-lid panels"
                                   : std::string("no interior lid ([fluid] lid = false)")) +
                      "; displaced volume " + fmt("%.6g", dv.volume) + " m^3, waterplane area " +
                      fmt("%.6g", dv.waterplane_area) + " m^2");
  const double seconds_mesh = watch.seconds();

  // Mass properties, restoring, equilibrium.
  const MassSource ms = mass_properties_of(c, dv, log);
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  out.mass = rigid_mass_matrix(ms.inertia, origin);
  ClassicalRestoringInput ri;
  ri.displaced = dv;
  ri.mass = ms.inertia.mass;
  ri.centre_of_gravity = ms.inertia.centre_of_gravity;
  ri.water_density = c.water_density;
  ri.gravity = c.gravity;
  ri.reference_point = origin;
  out.restoring = classical_restoring(ri);
  const double displaced_mass = c.water_density * dv.volume;
  const double mass_error = (ms.inertia.mass - displaced_mass) / displaced_mass;
  const Eigen::Vector2d offset =
      ms.inertia.centre_of_gravity.head<2>() - dv.centre_of_buoyancy.head<2>();
  out.equilibrium_passed = std::abs(mass_error) <= 1e-3 && offset.norm() <= 1e-3 * body_size &&
                           out.restoring(3, 3) > 0.0 && out.restoring(4, 4) > 0.0;
  {
    std::ostringstream m;
    m.precision(6);
    m << "mass " << ms.inertia.mass << " kg (" << ms.source << "), displaced mass "
      << displaced_mass << " kg (" << fmt("%+.3f", 100.0 * mass_error)
      << " %), G - B horizontal offset " << offset.norm() << " m; C33 " << out.restoring(2, 2)
      << " N/m, C44 " << out.restoring(3, 3) << " N m, C55 " << out.restoring(4, 4)
      << " N m: equilibrium " << (out.equilibrium_passed ? "PASSED" : "FAILED");
    if (out.equilibrium_passed)
      log.info(stage, m.str());
    else
      log.warning(stage, m.str() + " (the restoring matrix assumes a body in equilibrium)");
  }

  // Frequency-independent Rankine influence matrices.
  watch = Stopwatch();
  const PanelSolver solver(std::move(mesh), panel_options(c), std::move(lid));
  const Eigen::MatrixXd normals = solver.rigid_mode_normals(origin);
  const double seconds_rankine = watch.seconds();
  log.info(stage, "Rankine influence matrices in " + fmt("%.2f", seconds_rankine) + " s");

  std::vector<double> headings;
  for (double h : c.headings_deg) headings.push_back(h * kPi / 180.0);
  const int nh = static_cast<int>(headings.size());
  const int nf = static_cast<int>(c.periods.size());

  CsvTable coefficients({"omega_rad_s", "period_s", "i", "j", "added_mass", "damping",
                         "added_mass_unit", "damping_unit"});
  CsvTable excitation(
      {"omega_rad_s", "period_s", "heading_deg", "mode", "re", "im", "method", "unit"});
  CsvTable rao({"omega_rad_s", "period_s", "heading_deg", "mode", "abs", "phase_deg", "unit"});

  // Force scales for the Haskind check: rho g Awp (N/m) and rho g Awp L (N m/m).
  const double force_scale = c.water_density * c.gravity * dv.waterplane_area;
  Worst haskind, asym_a, asym_b;
  nlohmann::json haskind_by_period = nlohmann::json::array();
  double seconds_assembly = 0, seconds_factorisation = 0, seconds_solution = 0, seconds_motion = 0;
  double min_rcond_fluid = 1.0, min_rcond_motion = 1.0;
  int max_refinement_sweeps = 0, double_factorisations = 0;
  int longest = 0;
  for (int k = 1; k < nf; ++k)
    if (c.periods[static_cast<std::size_t>(k)] > c.periods[static_cast<std::size_t>(longest)])
      longest = k;
  nlohmann::json long_heave = nlohmann::json::array(), long_force = nlohmann::json::array();

  log.begin_loop(stage);
  for (int k = 0; k < nf; ++k) {
    const double t = c.periods[static_cast<std::size_t>(k)];
    const double w = 2.0 * kPi / t;
    const FrequencyResult r = solver.solve(w, normals, headings);
    seconds_assembly += r.seconds_assembly;
    seconds_factorisation += r.seconds_factorisation;
    seconds_solution += r.seconds_solution;
    min_rcond_fluid = std::min(min_rcond_fluid, r.reciprocal_condition);
    max_refinement_sweeps = std::max(max_refinement_sweeps, r.refinement_sweeps);
    double_factorisations += r.double_factorisations;

    for (int i = 0; i < kModes; ++i)
      for (int j = 0; j < kModes; ++j)
        coefficients.add_row({w, t, static_cast<long long>(i + 1), static_cast<long long>(j + 1),
                              r.added_mass(i, j), r.damping(i, j), mass_unit(i, j),
                              damping_unit(i, j)});
    asymmetry(r.added_mass, out.mass, 1.0, t, asym_a);
    asymmetry(r.damping, out.mass, w, t, asym_b);

    Worst haskind_here;
    for (int h = 0; h < nh; ++h) {
      const double hd = c.headings_deg[static_cast<std::size_t>(h)];
      for (int i = 0; i < kModes; ++i) {
        const std::complex<double> xp = r.excitation_pressure(i, h),
                                   xh = r.excitation_haskind(i, h);
        excitation.add_row({w, t, hd, static_cast<long long>(i + 1), xp.real(), xp.imag(),
                            std::string("pressure"), force_unit(i)});
        excitation.add_row({w, t, hd, static_cast<long long>(i + 1), xh.real(), xh.imag(),
                            std::string("haskind"), force_unit(i)});
        // Relative to the entry itself, floored at 1e-3 of the hydrostatic force scale so that
        // forces that vanish by symmetry do not count.
        const double floor = 1e-3 * force_scale * (rotation(i) ? body_size : 1.0);
        const double d = std::abs(xp - xh) / std::max(std::abs(xp), floor);
        haskind.update(d, i + 1, 0, t, hd);
        haskind_here.update(d, i + 1, 0, t, hd);
      }
    }
    haskind_by_period.push_back({{"period_s", t},
                                 {"worst_relative", haskind_here.value},
                                 {"mode", haskind_here.i},
                                 {"heading_deg", haskind_here.heading_deg}});

    Eigen::MatrixXcd motion;
    if (nh > 0) {
      Stopwatch mw;
      MotionEquation eq;
      eq.omega = w;
      eq.mass = out.mass;
      eq.added_mass = r.added_mass;
      eq.damping = r.damping;
      eq.restoring = out.restoring;
      eq.excitation = r.excitation_pressure;
      const MotionResult m = solve_motion(eq);
      motion = m.response;
      min_rcond_motion = std::min(min_rcond_motion, m.reciprocal_condition);
      for (int h = 0; h < nh; ++h)
        for (int i = 0; i < kModes; ++i) {
          const std::complex<double> x = m.response(i, h);
          const double scale = rotation(i) ? 180.0 / kPi : 1.0;
          rao.add_row({w, t, c.headings_deg[static_cast<std::size_t>(h)],
                       static_cast<long long>(i + 1), scale * std::abs(x),
                       -std::arg(x) * 180.0 / kPi, rao_unit(i)});
        }
      if (k == longest)
        for (int h = 0; h < nh; ++h) {
          long_heave.push_back(std::abs(m.response(2, h)));
          long_force.push_back(std::abs(r.excitation_pressure(2, h)) / force_scale);
        }
      seconds_motion += mw.seconds();
    }
    if (opt.on_frequency) opt.on_frequency({t, w, &solver.mesh(), &r, &motion});
    log.progress(stage, k + 1, nf);
  }

  // Tables.
  watch = Stopwatch();
  const std::filesystem::path dir = out_dir / "hydro";
  CsvTable restoring({"i", "j", "value", "unit"}), mass({"i", "j", "value", "unit"});
  for (int i = 0; i < kModes; ++i)
    for (int j = 0; j < kModes; ++j) {
      restoring.add_row({static_cast<long long>(i + 1), static_cast<long long>(j + 1),
                         out.restoring(i, j), restoring_unit(i, j)});
      mass.add_row({static_cast<long long>(i + 1), static_cast<long long>(j + 1), out.mass(i, j),
                    mass_unit(i, j)});
    }
  if (!opt.write_tables) return out;
  coefficients.write(dir / "coefficients.csv");
  excitation.write(dir / "excitation.csv");
  rao.write(dir / "rao.csv");
  restoring.write(dir / "restoring.csv");
  mass.write(dir / "mass.csv");
  const double seconds_write = watch.seconds();

  // summary.json
  s["case"] = c.name;
  s["description"] = c.description;
  s["command"] = "hydro";
  s["panels"] = out.panels;
  s["lid"] = c.fluid_lid;
  s["lid_panels"] = out.lid_panels;
  s["periods"] = nf;
  s["periods_s"] = c.periods;
  s["headings_deg"] = c.headings_deg;
  s["modes"] = nlohmann::json::array();
  for (const char* name : kModeNames) s["modes"].push_back(name);
  s["reference_point_m"] = detail::json_array(origin);
  s["water_density_kg_m3"] = c.water_density;
  s["gravity_m_s2"] = c.gravity;
  s["mass_kg"] = ms.inertia.mass;
  s["mass_source"] = ms.source;
  s["cg_m"] = detail::json_array(ms.inertia.centre_of_gravity);
  s["displaced_volume_m3"] = dv.volume;
  s["centre_of_buoyancy_m"] = detail::json_array(dv.centre_of_buoyancy);
  s["waterplane_area_m2"] = dv.waterplane_area;
  s["equilibrium"] = {{"mass_error", mass_error},
                      {"horizontal_offset_m", detail::json_array(offset)},
                      {"passed", out.equilibrium_passed}};
  s["restoring_diagonal"] = detail::json_array(out.restoring.diagonal());
  s["checks"]["haskind_vs_pressure"] = {
      {"worst_relative", haskind.value},
      {"mode", haskind.i},
      {"period_s", haskind.period},
      {"heading_deg", haskind.heading_deg},
      {"definition",
       "|X_pressure - X_haskind| / max(|X_pressure|, 1e-3 rho g Awp (L for moments))"}};
  s["checks"]["haskind_vs_pressure_by_period"] = haskind_by_period;
  s["checks"]["added_mass_asymmetry"] = {
      {"worst_relative", asym_a.value},
      {"i", asym_a.i},
      {"j", asym_a.j},
      {"period_s", asym_a.period},
      {"definition", "|A_ij - A_ji| / max(sqrt|A_ii A_jj|, 1e-3 sqrt(M_ii M_jj))"}};
  s["checks"]["damping_asymmetry"] = {
      {"worst_relative", asym_b.value},
      {"i", asym_b.i},
      {"j", asym_b.j},
      {"period_s", asym_b.period},
      {"definition", "|B_ij - B_ji| / max(sqrt|B_ii B_jj|, 1e-3 omega sqrt(M_ii M_jj))"}};
  s["long_period"] = {{"period_s", c.periods[static_cast<std::size_t>(longest)]},
                      {"heave_rao_m_per_m", long_heave},
                      {"heave_excitation_over_rho_g_awp", long_force}};
  s["min_reciprocal_condition"] = {{"influence_matrix", min_rcond_fluid},
                                   {"equation_of_motion", min_rcond_motion}};
  s["influence_lu"] = {{"precision", c.fluid_mixed_precision_lu ? "mixed" : "double"},
                       {"max_refinement_sweeps", max_refinement_sweeps},
                       {"double_fallbacks", double_factorisations}};
  s["conventions"] =
      "modes 1..6 surge, sway, heave, roll, pitch, yaw about the origin; complex values are "
      "phasors of exp(-i omega t) per m of wave amplitude: value(t) = Re{(re + i im) exp(-i omega "
      "t)}; rao.csv phase_deg is the lead over the incident wave elevation at the origin: "
      "value(t) = abs cos(omega t + phase_deg); rotations in deg/m";
  s["timing_s"] = {{"mesh_and_lid", seconds_mesh}, {"rankine_influence", seconds_rankine},
                   {"assembly", seconds_assembly}, {"factorisation", seconds_factorisation},
                   {"solution", seconds_solution}, {"motions", seconds_motion},
                   {"write", seconds_write},       {"total", total.seconds()}};
  write_json(dir / "summary.json", s);

  if (haskind.value > 0.01)
    log.warning(stage, "Haskind and pressure-integrated exciting forces differ by " +
                           fmt("%.2f", 100.0 * haskind.value) + " % (mode " +
                           std::to_string(haskind.i) + ", T = " + fmt("%.3g", haskind.period) +
                           " s, heading " + fmt("%.4g", haskind.heading_deg) +
                           " deg; limit 1 %): refine the fluid mesh");
  if (asym_a.value > 0.005 || asym_b.value > 0.005)
    log.warning(stage, "added mass or damping asymmetric by " +
                           fmt("%.2f", 100.0 * std::max(asym_a.value, asym_b.value)) +
                           " % (limit 0.5 %): refine the fluid mesh");
  return out;
}

int run_hydro(const CaseSpec& c, const RunOptions& opt) {
  Log log(opt.quiet);
  const std::filesystem::path dir = output_directory(c, opt);
  log.info("hydro", "case '" + c.name + "' from " + c.file.string() + " -> " + dir.string());
  write_atomically(dir / "case_used.toml", [&](std::ostream& os) { os << c.effective_settings; });
  std::vector<double> periods;
  std::vector<Eigen::MatrixXcd> motions;
  HydroDatabase db;  // the WAMIT and NetCDF files (pipeline/HydroExport.hpp)
  HydroStageOptions ho;
  ho.on_frequency = [&](const HydroFrequency& f) {
    periods.push_back(f.period);
    motions.push_back(*f.motion);
    db.added_mass.push_back(f.fluid->added_mass);
    db.damping.push_back(f.fluid->damping);
    db.excitation_pressure.push_back(f.fluid->excitation_pressure);
    db.excitation_haskind.push_back(f.fluid->excitation_haskind);
    db.excitation_froude_krylov.push_back(f.fluid->excitation_froude_krylov);
    db.motion.push_back(*f.motion);
  };
  const HydroOutcome h = run_hydro_stage(c, dir, log, ho);
  {
    const nlohmann::json& js = h.summary;
    DisplacedVolume dv;
    dv.volume = js["displaced_volume_m3"].get<double>();
    dv.waterplane_area = js["waterplane_area_m2"].get<double>();
    for (int i = 0; i < 3; ++i)
      dv.centre_of_buoyancy(i) = js["centre_of_buoyancy_m"][static_cast<std::size_t>(i)];
    Eigen::Vector3d cg;
    for (int i = 0; i < 3; ++i) cg(i) = js["cg_m"][static_cast<std::size_t>(i)];
    HydroDatabase full = database_of_case(c, dv, cg, 0);
    full.added_mass = std::move(db.added_mass);
    full.damping = std::move(db.damping);
    full.excitation_pressure = std::move(db.excitation_pressure);
    full.excitation_haskind = std::move(db.excitation_haskind);
    full.excitation_froude_krylov = std::move(db.excitation_froude_krylov);
    if (!c.headings_deg.empty()) full.motion = std::move(db.motion);
    full.mass = h.mass;
    full.restoring = h.restoring;
    write_hydro_exports(std::move(full), dir / "hydro" / "wamit", dir / "hydro" / (c.name + ".nc"),
                        {}, log, "hydro");
  }
  const std::vector<std::filesystem::path> plots = write_rao_plots(c, periods, motions, dir, log);
  const nlohmann::json& s = h.summary;

  std::printf("\n== flexwave hydro: %s\n", c.name.c_str());
  std::printf("   %d panels, %d lid panels, %d periods, %zu headings\n", h.panels, h.lid_panels,
              s["periods"].get<int>(), c.headings_deg.size());
  std::printf("   mass %.6g kg, displaced mass %.6g kg: equilibrium %s\n",
              s["mass_kg"].get<double>(), c.water_density * s["displaced_volume_m3"].get<double>(),
              h.equilibrium_passed ? "PASSED" : "FAILED");
  std::printf("   C33 %.6g N/m, C44 %.6g N m, C55 %.6g N m\n", h.restoring(2, 2), h.restoring(3, 3),
              h.restoring(4, 4));
  const auto& chk = s["checks"];
  std::printf("   Haskind vs pressure: worst %.3f %% (mode %d, T = %.3g s)\n",
              100.0 * chk["haskind_vs_pressure"]["worst_relative"].get<double>(),
              chk["haskind_vs_pressure"]["mode"].get<int>(),
              chk["haskind_vs_pressure"]["period_s"].get<double>());
  std::printf("   asymmetry: added mass %.3f %%, damping %.3f %%\n",
              100.0 * chk["added_mass_asymmetry"]["worst_relative"].get<double>(),
              100.0 * chk["damping_asymmetry"]["worst_relative"].get<double>());
  const auto& lp = s["long_period"];
  for (std::size_t hh = 0; hh < lp["heave_rao_m_per_m"].size(); ++hh)
    std::printf("   T = %.4g s, heading %.4g deg: heave RAO %.4f m/m, X3 / (rho g Awp) %.4f\n",
                lp["period_s"].get<double>(), c.headings_deg[hh],
                lp["heave_rao_m_per_m"][hh].get<double>(),
                lp["heave_excitation_over_rho_g_awp"][hh].get<double>());
  for (const auto& f : plots) std::printf("   plot %s\n", f.string().c_str());
  std::printf("   results in %s (%.1f s)\n", (dir / "hydro").string().c_str(), log.elapsed());
  return h.equilibrium_passed ? 0 : 1;
}

}  // namespace flexwave
