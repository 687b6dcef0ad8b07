#include "pipeline/HydroStage.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <sstream>
#include <utility>
#include <vector>

#include "core/DisplacedVolume.hpp"
#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/HydroTablesWriter.hpp"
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
const char* const kStage = "hydro";

bool rotation(int i) { return i >= 3; }  // 0-based mode index

using detail::fmt;

// max over pairs i < j of |A_ij - A_ji| / max(sqrt|A_ii A_jj|, floor_ij): the asymmetry measured
// against the diagonal (dimensionally consistent for mixed units), floor_ij = 1e-3 s
// sqrt(M_ii M_jj) so that modes with (almost) no hydrodynamic coefficient (yaw of a body of
// revolution) do not divide by zero.
void asymmetry(const Eigen::MatrixXd& a, const Matrix6d& m, double s, double t, HydroCheck& w) {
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

// The rigid body's mass properties: [rigid_body] (mass absent = rho V) or the shell model's.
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
  log.info(kStage, "flexible case: rigid-body hydrodynamics with the shell model's mass (" +
                       std::to_string(model.mesh.element_count()) + " elements, " +
                       fmt("%.2f", w.seconds()) + " s); flexible modes are not included");
  return m;
}

// The wetted panels, their interior lid and the displaced volume of the fluid mesh.
struct FluidGeometry {
  PanelMesh mesh;
  std::vector<PanelGeometry> lid;
  DisplacedVolume displaced;
  double body_size = 0.0;  // m
};

// Builds the fluid geometry, sets out's panel counts and logs them.
FluidGeometry fluid_geometry(const CaseSpec& c, Log& log, HydroOutcome& out) {
  Stopwatch watch;
  const SurfaceMesh wetted = build_fluid_mesh(c);
  const std::string source = !c.fluid.file.empty() ? c.fluid.file.filename().string()
                                                   : "generated " + c.fluid.generator + " mesh";
  FluidGeometry g{make_panel_mesh(wetted, source), {}, displaced_volume(wetted), 0.0};
  if (c.fluid_lid) g.lid = make_interior_lid(g.mesh, c.fluid_lid_rings);
  g.body_size = g.mesh.body_size;
  out.panels = g.mesh.panel_count();
  out.lid_panels = static_cast<int>(g.lid.size());
  log.info(kStage, "fluid mesh (" + source + "): " + std::to_string(out.panels) + " panels, " +
                       (c.fluid_lid ? std::to_string(out.lid_panels) + " interior-lid panels"
                                    : std::string("no interior lid ([fluid] lid = false)")) +
                       "; displaced volume " + fmt("%.6g", g.displaced.volume) +
                       " m^3, waterplane area " + fmt("%.6g", g.displaced.waterplane_area) +
                       " m^2");
  out.summary.seconds_mesh = watch.seconds();
  return g;
}

// The equilibrium check's log line (a warning when it fails).
void log_equilibrium(const HydroOutcome& out, double displaced_mass, Log& log) {
  const HydroSummary& s = out.summary;
  std::ostringstream m;
  m.precision(6);
  m << "mass " << s.mass << " kg (" << s.mass_source << "), displaced mass " << displaced_mass
    << " kg (" << fmt("%+.3f", 100.0 * s.mass_error) << " %), G - B horizontal offset "
    << s.horizontal_offset.norm() << " m; C33 " << out.restoring(2, 2) << " N/m, C44 "
    << out.restoring(3, 3) << " N m, C55 " << out.restoring(4, 4) << " N m: equilibrium "
    << (out.equilibrium_passed ? "PASSED" : "FAILED");
  if (out.equilibrium_passed)
    log.info(kStage, m.str());
  else
    log.warning(kStage, m.str() + " (the restoring matrix assumes a body in equilibrium)");
}

// Mass properties, the mass and restoring matrices about the origin and the equilibrium check
// (weight = buoyancy within 0.1 %, G above B within 1e-3 of the body size, C44, C55 > 0).
void set_equilibrium(const CaseSpec& c, const FluidGeometry& g, Log& log, HydroOutcome& out) {
  const DisplacedVolume& dv = g.displaced;
  const MassSource ms = mass_properties_of(c, dv, log);
  out.mass = rigid_mass_matrix(ms.inertia, Eigen::Vector3d::Zero());
  ClassicalRestoringInput ri;
  ri.displaced = dv;
  ri.mass = ms.inertia.mass;
  ri.centre_of_gravity = ms.inertia.centre_of_gravity;
  ri.water_density = c.water_density;
  ri.gravity = c.gravity;
  ri.reference_point = Eigen::Vector3d::Zero();
  out.restoring = classical_restoring(ri);
  HydroSummary& s = out.summary;
  s.mass = ms.inertia.mass;
  s.mass_source = ms.source;
  s.centre_of_gravity = ms.inertia.centre_of_gravity;
  s.displaced = dv;
  const double displaced_mass = c.water_density * dv.volume;
  s.mass_error = (ms.inertia.mass - displaced_mass) / displaced_mass;
  s.horizontal_offset = ms.inertia.centre_of_gravity.head<2>() - dv.centre_of_buoyancy.head<2>();
  out.equilibrium_passed = std::abs(s.mass_error) <= 1e-3 &&
                           s.horizontal_offset.norm() <= 1e-3 * g.body_size &&
                           out.restoring(3, 3) > 0.0 && out.restoring(4, 4) > 0.0;
  log_equilibrium(out, displaced_mass, log);
}

// What every period shares: the solver with its Rankine matrices, the rigid-mode normals, the
// headings (rad), the mass and restoring matrices.
struct PeriodContext {
  const PanelSolver& solver;
  const Eigen::MatrixXd& normals;
  const std::vector<double>& headings;
  const HydroOutcome& out;
  const HydroStageOptions& opt;
};

// One period (one scheduler task): the panel solution, the rigid-body motions, the callback.
HydroPeriodResult solve_period(const PeriodContext& x, const FrequencyTask& t) {
  HydroPeriodResult p;
  p.period = t.period;
  p.omega = t.omega;
  const FrequencyResult r = x.solver.solve(t.omega, x.normals, x.headings);
  p.added_mass = r.added_mass;
  p.damping = r.damping;
  p.excitation_pressure = r.excitation_pressure;
  p.excitation_haskind = r.excitation_haskind;
  p.excitation_froude_krylov = r.excitation_froude_krylov;
  p.reciprocal_condition_fluid = r.reciprocal_condition;
  p.refinement_sweeps = r.refinement_sweeps;
  p.double_factorisations = r.double_factorisations;
  p.seconds_assembly = r.seconds_assembly;
  p.seconds_factorisation = r.seconds_factorisation;
  p.seconds_solution = r.seconds_solution;
  if (!x.headings.empty()) {
    Stopwatch mw;
    MotionEquation eq;
    eq.omega = t.omega;
    eq.mass = x.out.mass;
    eq.added_mass = r.added_mass;
    eq.damping = r.damping;
    eq.restoring = x.out.restoring;
    eq.excitation = r.excitation_pressure;
    const MotionResult m = solve_motion(eq);
    p.motion = m.response;
    p.reciprocal_condition_motion = m.reciprocal_condition;
    p.seconds_motion = mw.seconds();
  }
  if (x.opt.on_frequency) x.opt.on_frequency({t.period, t.omega, &x.solver.mesh(), &r, &p.motion});
  p.solved = true;
  return p;
}

// Every period through the frequency scheduler (a failed period is logged and left unsolved).
// Throws NumericalError when every period fails.
void solve_periods(const CaseSpec& c, const PanelSolver& solver, const HydroStageOptions& opt,
                   Log& log, HydroOutcome& out) {
  const Eigen::MatrixXd normals = solver.rigid_mode_normals(Eigen::Vector3d::Zero());
  std::vector<double> headings;
  for (double h : c.headings_deg) headings.push_back(h * kPi / 180.0);
  const std::vector<FrequencyTask> tasks = tasks_for_periods(c.periods);
  out.frequencies.resize(tasks.size());
  for (const FrequencyTask& t : tasks) {
    out.frequencies[static_cast<std::size_t>(t.index)].period = t.period;
    out.frequencies[static_cast<std::size_t>(t.index)].omega = t.omega;
  }
  const PeriodContext x{solver, normals, headings, out, opt};
  out.failures = run_frequency_tasks(
      tasks,
      [&](const FrequencyTask& t) {
        out.frequencies[static_cast<std::size_t>(t.index)] = solve_period(x, t);
      },
      log, kStage);
  if (!out.failures.empty() && out.failures.size() == tasks.size())
    throw NumericalError(
        "hydro: every period failed (T = " + fmt("%.6g", out.failures.front().period) +
        " s: " + out.failures.front().message + ")");
}

// The solver's conditioning, refinement and timing over the solved periods.
void add_solver_statistics(HydroOutcome& out) {
  HydroSummary& s = out.summary;
  for (const HydroPeriodResult& p : out.frequencies) {
    if (!p.solved) continue;
    s.seconds_assembly += p.seconds_assembly;
    s.seconds_factorisation += p.seconds_factorisation;
    s.seconds_solution += p.seconds_solution;
    s.seconds_motion += p.seconds_motion;
    s.min_rcond_influence = std::min(s.min_rcond_influence, p.reciprocal_condition_fluid);
    s.min_rcond_motion = std::min(s.min_rcond_motion, p.reciprocal_condition_motion);
    s.max_refinement_sweeps = std::max(s.max_refinement_sweeps, p.refinement_sweeps);
    s.double_fallbacks += p.double_factorisations;
  }
}

// The checks over the solved periods: Haskind vs pressure (relative to the entry itself, floored
// at 1e-3 of the hydrostatic force scale rho g Awp, times L for moments, so that forces that
// vanish by symmetry do not count) overall and per period, and the asymmetry of A and B.
void add_checks(const CaseSpec& c, const FluidGeometry& g, HydroOutcome& out) {
  HydroSummary& s = out.summary;
  const double force_scale = c.water_density * c.gravity * g.displaced.waterplane_area;
  for (const HydroPeriodResult& p : out.frequencies) {
    if (!p.solved) continue;
    asymmetry(p.added_mass, out.mass, 1.0, p.period, s.added_mass_asymmetry);
    asymmetry(p.damping, out.mass, p.omega, p.period, s.damping_asymmetry);
    HydroCheck here;
    for (Eigen::Index h = 0; h < p.excitation_pressure.cols(); ++h) {
      const double hd = c.headings_deg[static_cast<std::size_t>(h)];
      for (int i = 0; i < kModes; ++i) {
        const std::complex<double> xp = p.excitation_pressure(i, h),
                                   xh = p.excitation_haskind(i, h);
        const double floor = 1e-3 * force_scale * (rotation(i) ? g.body_size : 1.0);
        const double d = std::abs(xp - xh) / std::max(std::abs(xp), floor);
        s.haskind.update(d, i + 1, 0, p.period, hd);
        here.update(d, i + 1, 0, p.period, hd);
      }
    }
    here.period = p.period;
    s.haskind_by_period.push_back(here);
  }
}

// The heave RAO and heave exciting force over rho g Awp at the longest solved period.
void add_long_period(const CaseSpec& c, const FluidGeometry& g, HydroOutcome& out) {
  const HydroPeriodResult* longest = nullptr;
  for (const HydroPeriodResult& p : out.frequencies)
    if (p.solved && (!longest || p.period > longest->period)) longest = &p;
  HydroSummary& s = out.summary;
  s.long_period = longest->period;
  const double force_scale = c.water_density * c.gravity * g.displaced.waterplane_area;
  for (Eigen::Index h = 0; h < longest->motion.cols(); ++h) {
    s.long_period_heave_rao.push_back(std::abs(longest->motion(2, h)));
    s.long_period_heave_excitation.push_back(std::abs(longest->excitation_pressure(2, h)) /
                                             force_scale);
  }
}

// The CSV tables' record: the solved periods, the mass and restoring matrices.
HydroTablesRecord tables_record(const CaseSpec& c, const HydroOutcome& h) {
  HydroTablesRecord r;
  r.headings_deg = c.headings_deg;
  for (const HydroPeriodResult& p : h.frequencies)
    if (p.solved)
      r.periods.push_back(HydroPeriodRecord{p.period, p.omega, p.added_mass, p.damping,
                                            p.excitation_pressure, p.excitation_haskind, p.motion});
  r.mass = h.mass;
  r.restoring = h.restoring;
  return r;
}

// The io record of a check.
HydroCheckRecord check_record(const HydroCheck& w) {
  return {w.value, w.i, w.j, w.period, w.heading_deg};
}

// summary.json's record from the outcome and the case.
HydroSummaryRecord summary_record(const CaseSpec& c, const HydroOutcome& h) {
  const HydroSummary& s = h.summary;
  HydroSummaryRecord r;
  r.case_name = c.name;
  r.description = c.description;
  r.panels = h.panels;
  r.lid_panels = h.lid_panels;
  r.lid = c.fluid_lid;
  r.periods = static_cast<int>(c.periods.size());
  r.periods_s = c.periods;
  r.headings_deg = c.headings_deg;
  r.modes.assign(std::begin(kModeNames), std::end(kModeNames));
  r.water_density = c.water_density;
  r.gravity = c.gravity;
  r.mass = s.mass;
  r.mass_source = s.mass_source;
  r.centre_of_gravity = s.centre_of_gravity;
  r.displaced_volume = s.displaced.volume;
  r.centre_of_buoyancy = s.displaced.centre_of_buoyancy;
  r.waterplane_area = s.displaced.waterplane_area;
  r.mass_error = s.mass_error;
  r.horizontal_offset = s.horizontal_offset;
  r.equilibrium_passed = h.equilibrium_passed;
  r.restoring_diagonal = h.restoring.diagonal();
  r.haskind = check_record(s.haskind);
  r.added_mass_asymmetry = check_record(s.added_mass_asymmetry);
  r.damping_asymmetry = check_record(s.damping_asymmetry);
  for (const HydroCheck& p : s.haskind_by_period) r.haskind_by_period.push_back(check_record(p));
  r.long_period = s.long_period;
  r.long_period_heave_rao = s.long_period_heave_rao;
  r.long_period_heave_excitation = s.long_period_heave_excitation;
  r.min_rcond_influence = s.min_rcond_influence;
  r.min_rcond_motion = s.min_rcond_motion;
  r.mixed_precision_lu = c.fluid_mixed_precision_lu;
  r.max_refinement_sweeps = s.max_refinement_sweeps;
  r.double_fallbacks = s.double_fallbacks;
  r.timing = {s.seconds_mesh,     s.seconds_rankine, s.seconds_assembly, s.seconds_factorisation,
              s.seconds_solution, s.seconds_motion,  s.seconds_write,    s.seconds_total};
  for (const FrequencyFailure& f : h.failures) r.failed_periods.push_back({f.period, f.message});
  return r;
}

// The checks' warnings: Haskind vs pressure above 1 %, asymmetry above 0.5 %.
void log_check_warnings(const HydroSummary& s, Log& log) {
  const HydroCheck& h = s.haskind;
  if (h.value > 0.01)
    log.warning(kStage, "Haskind and pressure-integrated exciting forces differ by " +
                            fmt("%.2f", 100.0 * h.value) + " % (mode " + std::to_string(h.i) +
                            ", T = " + fmt("%.3g", h.period) + " s, heading " +
                            fmt("%.4g", h.heading_deg) + " deg; limit 1 %): refine the fluid mesh");
  const double asym = std::max(s.added_mass_asymmetry.value, s.damping_asymmetry.value);
  if (asym > 0.005)
    log.warning(kStage, "added mass or damping asymmetric by " + fmt("%.2f", 100.0 * asym) +
                            " % (limit 0.5 %): refine the fluid mesh");
}

}  // namespace

HydroOutcome compute_hydro(const CaseSpec& c, Log& log, const HydroStageOptions& opt) {
  if (c.periods.empty())
    throw InputError(c.file.string(), "the case has no wave periods",
                     "add [waves] periods = [...] (s) or { start, stop, step }");
  Stopwatch total;
  HydroOutcome out;
  FluidGeometry g = fluid_geometry(c, log, out);
  set_equilibrium(c, g, log, out);

  // Frequency-independent Rankine influence matrices.
  Stopwatch watch;
  const PanelSolver solver(std::move(g.mesh), panel_options(c), std::move(g.lid));
  out.summary.seconds_rankine = watch.seconds();
  log.info(kStage,
           "Rankine influence matrices in " + fmt("%.2f", out.summary.seconds_rankine) + " s");

  solve_periods(c, solver, opt, log, out);
  add_solver_statistics(out);
  add_checks(c, g, out);
  add_long_period(c, g, out);
  out.summary.seconds_total = total.seconds();
  return out;
}

void write_hydro_outputs(const CaseSpec& c, HydroOutcome& h, const std::filesystem::path& out_dir,
                         Log& log) {
  Stopwatch watch;
  const std::filesystem::path dir = out_dir / "hydro";
  write_hydro_tables(tables_record(c, h), dir);
  h.summary.seconds_write = watch.seconds();
  h.summary.seconds_total += h.summary.seconds_write;
  write_hydro_summary(summary_record(c, h), dir / "summary.json");
  log_check_warnings(h.summary, log);
}

HydroOutcome run_hydro_stage(const CaseSpec& c, const std::filesystem::path& out_dir, Log& log,
                             const HydroStageOptions& opt) {
  HydroOutcome h = compute_hydro(c, log, opt);
  if (opt.write_tables) write_hydro_outputs(c, h, out_dir, log);
  return h;
}

}  // namespace flexwave
