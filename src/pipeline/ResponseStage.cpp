#include "pipeline/ResponseStage.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "core/Error.hpp"
#include "io/VtuWriter.hpp"
#include "pipeline/CaseModels.hpp"
#include "pipeline/Format.hpp"
#include "pipeline/FrequencyScheduler.hpp"
#include "pipeline/TransferSetup.hpp"
#include "solver/fluid/InteriorLid.hpp"
#include "solver/fluid/PanelMesh.hpp"
#include "solver/fluid/PanelSolver.hpp"
#include "solver/response/ModalRecovery.hpp"
#include "solver/response/RigidBodyMotion.hpp"
#include "solver/response/WetFrequencies.hpp"

namespace flexwave {
namespace {

constexpr double kPi = 3.14159265358979323846;
using detail::fmt;
using cd = std::complex<double>;

const char* const kRigidNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

bool is_rotation(int j, int rigid) { return j >= 3 && j < rigid; }
std::string response_unit(int j, int rigid) { return is_rotation(j, rigid) ? "deg/m" : "m/m"; }
double response_scale(int j, int rigid) { return is_rotation(j, rigid) ? 180.0 / kPi : 1.0; }

// The largest fluid-vs-structural difference of one kind of quantity: over every series (one
// quantity at one heading against the period), where the fluid path's magnitude is above
// `threshold` of the series' peak, max |structural - fluid| / |fluid|. Series whose peak is below
// `floor` of the largest peak of the kind (zero by symmetry, e.g. sway in head seas) are skipped.
template <class Value>
PathDifferenceRecord path_difference(const std::vector<ResponseFrequency>& f,
                                     const std::vector<double>& headings, int quantities,
                                     Value value,  // value(frequency, heading, quantity, path 0/1)
                                     double threshold = 0.05, double floor = 1e-6) {
  PathDifferenceRecord d;
  const int nh = static_cast<int>(headings.size());
  double largest = 0;
  for (const auto& r : f)
    if (r.solved)
      for (int h = 0; h < nh; ++h)
        for (int i = 0; i < quantities; ++i)
          largest = std::max(largest, std::abs(value(r, h, i, 0)));
  for (int h = 0; h < nh; ++h)
    for (int i = 0; i < quantities; ++i) {
      double peak = 0;
      for (const auto& r : f)
        if (r.solved) peak = std::max(peak, std::abs(value(r, h, i, 0)));
      if (peak <= floor * largest) {
        ++d.series_below_floor;
        continue;
      }
      ++d.series;
      for (const auto& r : f) {
        if (!r.solved) continue;
        const cd a = value(r, h, i, 0), b = value(r, h, i, 1);
        if (std::abs(a) < threshold * peak) continue;
        const double e = std::abs(b - a) / std::abs(a);
        if (e > d.worst_relative) {
          d.worst_relative = e;
          d.period_s = r.period;
          d.heading_deg = headings[static_cast<std::size_t>(h)];
          d.index = i + 1;
        }
      }
    }
  return d;
}

// The equations of motion of one path at omega.
MotionResult solve_path(const ResponseInput& in, double w, const PathResult& p) {
  MotionEquation eq;
  eq.omega = w;
  eq.mass = in.mass;
  eq.added_mass = p.added_mass;
  eq.damping = p.damping + in.structural_damping;
  eq.restoring = in.stiffness + in.restoring;
  eq.excitation = p.excitation;
  return solve_motion(eq);
}

// Throws InputError for a case without periods or modal matrices of the wrong size.
void check_response_input(const CaseSpec& c, const ModesOutcome& m, const ResponseInput& in) {
  if (c.periods.empty())
    throw InputError(c.file.string(), "the case has no wave periods",
                     "add [waves] periods = [...] (s) or { start, stop, step }");
  const int nm = static_cast<int>(m.modes.shapes.cols());
  if (in.mass.rows() != nm || in.stiffness.rows() != nm || in.restoring.rows() != nm ||
      in.structural_damping.rows() != nm)
    throw InputError("response",
                     "the modal matrices do not match the " + std::to_string(nm) + " modes");
}

// The recovery of the case's [[output.points]] from the modal coordinates (flexible cases).
ModalRecovery output_point_recovery(const CaseSpec& c, const ModesOutcome& m) {
  std::vector<RecoveryPointSpec> specs;
  for (const OutputPoint& o : c.output_points) specs.push_back({o.name, o.position, o.sets});
  const double tol = c.structure_element_size > 0 ? 0.5 * c.structure_element_size : 1e-3;
  return modal_recovery(m.model, m.modes.shapes, specs, tol);
}

// a_i = sum_e A_e n_e / (nodes of e) over the wetted elements at structural node i (n out of the
// structure): the load of a constant pressure p at the node is -p a_i.
Eigen::MatrixX3d lumping_areas(const SurfaceMesh& mesh, const std::vector<int>& wetted) {
  Eigen::MatrixX3d a = Eigen::MatrixX3d::Zero(mesh.node_count(), 3);
  for (int e : wetted) {
    const MeshElement& el = mesh.elements[static_cast<std::size_t>(e)];
    const Eigen::RowVector3d an =
        mesh.element_area(e) * mesh.element_normal(e).transpose() / el.node_count();
    for (int k = 0; k < el.node_count(); ++k) a.row(el.nodes[static_cast<std::size_t>(k)]) += an;
  }
  return a;
}

// The pressure at each structural node that its consistent load f_i applies:
// p_i = -f_i . a_i / |a_i|^2 (exact for a constant field, at edges and corners too); zero at
// nodes of no wetted element.
Eigen::VectorXcd nodal_pressure(const Eigen::MatrixX3d& a, const Eigen::VectorXcd& f) {
  const Eigen::Index n = a.rows();
  Eigen::VectorXcd p = Eigen::VectorXcd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double a2 = a.row(i).squaredNorm();
    if (a2 > 0) p(i) = -(f.segment<3>(3 * i).transpose() * a.row(i).transpose().cast<cd>())(0) / a2;
  }
  return p;
}

// What every frequency of the stage reads: the transfers, the panel solver on the fluid mesh,
// the output points' recovery and the nodal areas of nodal_pressure.
struct ResponseContext {
  ResponseContext(const CaseSpec& case_spec, const ModesOutcome& modes, const ResponseInput& input,
                  Log& log);
  const CaseSpec& c;
  const ModesOutcome& m;
  const ResponseInput& in;
  TransferSetup setup;      // modes out, pressures back
  Stopwatch rankine_watch;  // starts after the transfers, just before the solver
  PanelSolver solver;
  double seconds_rankine = 0;
  std::vector<double> headings;  // rad
  int nm = 0, nr = 0, nh = 0, np = 0;
  bool recover = false;  // a flexible case with output points
  ModalRecovery recovery;
  Eigen::MatrixXcd rec_u, rec_s;  // recovery.displacement and .stress
  Eigen::MatrixX3d lump_a;        // lumping_areas of the wetted structural elements
};

// Builds the transfers and the panel solver (timing the Rankine influence matrices), the
// output points' recovery and the nodal areas; throws NumericalError when the solver's mesh is not
// the transfer's.
ResponseContext::ResponseContext(const CaseSpec& case_spec, const ModesOutcome& modes,
                                 const ResponseInput& input, Log& log)
    : c(case_spec),
      m(modes),
      in(input),
      setup(build_transfers(case_spec, modes, log)),
      solver(build_panel_solver(case_spec, setup.fluid)),
      seconds_rankine(rankine_watch.seconds()) {
  nm = static_cast<int>(m.modes.shapes.cols());
  nr = m.modes.rigid_modes;
  np = solver.mesh().panel_count();
  log.info("response", "fluid mesh: " + std::to_string(np) + " panels, " +
                           std::to_string(solver.lid_panel_count()) + " lid panels, symmetry " +
                           solver.symmetry_description() + "; Rankine influence matrices in " +
                           fmt("%.2f", seconds_rankine) + " s");
  for (double h : c.headings_deg) headings.push_back(h * kPi / 180.0);
  nh = static_cast<int>(headings.size());
  recover = !c.rigid && !c.output_points.empty();
  if (recover) recovery = output_point_recovery(c, m);
  rec_u = recovery.displacement.cast<cd>();
  rec_s = recovery.stress.cast<cd>();
  lump_a = lumping_areas(m.model.mesh, setup.wetted_elements);
  if (setup.fluid.element_count() != np)
    throw NumericalError("response: the panel solver's mesh does not match the transfer's");
}

// Which pressure fields are kept (images) and written (VTU), per period and heading, and what
// the frequencies did with them.
struct FieldPlan {
  std::vector<std::vector<char>> keep, write, written;
  std::vector<std::vector<PressureSnapshot>> snapshots;  // per period, the kept ones
  std::filesystem::path dir;                             // out_dir/response/fields
};

// The plan of the options: the kept (period, heading) pairs and the VTU files to write.
FieldPlan plan_fields(const CaseSpec& c, const ResponseStageOptions& opt,
                      const std::filesystem::path& out_dir) {
  const std::size_t n_periods = c.periods.size(), nh = c.headings_deg.size();
  const auto same = [](double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a));
  };
  FieldPlan plan;
  plan.keep.assign(n_periods, std::vector<char>(nh, 0));
  plan.write = plan.written = plan.keep;
  plan.snapshots.resize(n_periods);
  plan.dir = out_dir / "response" / "fields";
  for (std::size_t k = 0; k < n_periods; ++k)
    for (std::size_t h = 0; h < nh; ++h) {
      for (const auto& [t, hd] : opt.keep)
        if (same(t, c.periods[k]) && same(hd, c.headings_deg[h])) plan.keep[k][h] = 1;
      plan.write[k][h] = opt.fields == ResponseStageOptions::Fields::all ||
                         (opt.fields == ResponseStageOptions::Fields::kept && plan.keep[k][h]);
    }
  return plan;
}

// The VTU file name of one mesh's pressure at one heading and period.
std::string field_file(const CaseSpec& c, const char* mesh, int h, double period) {
  return std::string("pressure_") + mesh + "_h" +
         fmt("%g", c.headings_deg[static_cast<std::size_t>(h)]) + "_T" + fmt("%g", period) + ".vtu";
}

// The fluid path's coefficients and exciting forces of the panel solution.
PathResult fluid_path(const FrequencyResult& f) {
  PathResult p;
  p.added_mass = f.added_mass;
  p.damping = f.damping;
  p.excitation = f.excitation_pressure;
  p.excitation_haskind = f.excitation_haskind;
  p.excitation_froude_krylov = f.excitation_froude_krylov;
  return p;
}

// The structural path's coefficients and exciting forces from the transferred fields (the
// radiation fields per unit mode velocity, then the diffraction fields).
void structural_path(int nm, int nh, double w, const PressureMappingResult& tr,
                     ResponseFrequency& r) {
  // F_ij = i omega f_ij with f_ij = A_ij + i B_ij / omega (PanelSolver.hpp).
  const Eigen::MatrixXcd fs = tr.structure_forces.leftCols(nm) / cd(0.0, w);
  r.structure.added_mass = fs.real();
  r.structure.damping = w * fs.imag();
  r.structure.excitation = tr.structure_forces.rightCols(nh);
  r.work_mismatch = tr.work_mismatch.size() ? tr.work_mismatch.maxCoeff() : 0.0;
}

// Both paths' normal coordinates and, with output points, their displacements and stresses.
void solve_motions(const ResponseContext& x, double w, ResponseFrequency& r) {
  if (x.nh == 0) return;
  r.fluid.response = solve_path(x.in, w, r.fluid).response;
  r.structure.response = solve_path(x.in, w, r.structure).response;
  if (!x.recover) return;
  for (PathResult* pr : {&r.fluid, &r.structure}) {
    pr->displacement = x.rec_u * pr->response;
    pr->stress = x.rec_s * pr->response;
  }
}

// The fields of one frequency that the pressures at one heading are made of.
struct FrequencyFields {
  const FrequencyResult& f;
  const Eigen::MatrixXcd& p;        // radiation per unit mode velocity, then diffraction
  const PressureMappingResult& tr;  // p transferred
  const Eigen::MatrixXcd& p_in;     // the incident pressure
  const PressureMappingResult& ti;  // p_in transferred
};

// The total pressure and its parts at one heading on both meshes (ResponseStage.hpp).
PressureSnapshot pressure_snapshot(const ResponseContext& x, const FrequencyTask& t, int h,
                                   const FrequencyFields& ff, const ResponseFrequency& r) {
  const cd iwr(0.0, t.omega * x.c.water_density);
  const cd minus_iw(0.0, -t.omega);  // velocity = -i omega q
  PressureSnapshot ps;
  ps.period = t.period;
  ps.heading_deg = x.c.headings_deg[static_cast<std::size_t>(h)];
  ps.fluid.resize(x.np, 4);
  ps.fluid.col(kPressureIncident) = ff.p_in.col(h);
  ps.fluid.col(kPressureDiffraction) = iwr * ff.f.scattered_potential.col(h);
  ps.fluid.col(kPressureRadiation) = ff.p.leftCols(x.nm) * (minus_iw * r.fluid.response.col(h));
  const Eigen::MatrixXcd& f_s = ff.tr.nodal_forces;
  const Eigen::MatrixXcd& f_in = ff.ti.nodal_forces;
  ps.structure.resize(x.lump_a.rows(), 4);
  ps.structure.col(kPressureIncident) = nodal_pressure(x.lump_a, f_in.col(h));
  ps.structure.col(kPressureDiffraction) =
      nodal_pressure(x.lump_a, f_s.col(x.nm + h) - f_in.col(h));
  ps.structure.col(kPressureRadiation) =
      nodal_pressure(x.lump_a, f_s.leftCols(x.nm) * (minus_iw * r.structure.response.col(h)));
  for (Eigen::MatrixXcd* v : {&ps.fluid, &ps.structure})
    v->col(kPressureTotal) =
        v->col(kPressureIncident) + v->col(kPressureDiffraction) + v->col(kPressureRadiation);
  return ps;
}

// The VTU files of one snapshot's total pressure (p_re, p_im, p_abs) on both meshes.
void write_pressure_fields(const ResponseContext& x, const FieldPlan& plan, int h,
                           const PressureSnapshot& ps) {
  const auto parts = [](const Eigen::VectorXcd& v) {
    return std::vector<VtuField>{{"p_re", v.real()}, {"p_im", v.imag()}, {"p_abs", v.cwiseAbs()}};
  };
  write_vtu(plan.dir / field_file(x.c, "fluid", h, ps.period), x.setup.fluid, {},
            parts(ps.fluid.col(kPressureTotal)));
  write_vtu(plan.dir / field_file(x.c, "structure", h, ps.period), x.m.model.mesh,
            parts(ps.structure.col(kPressureTotal)), {});
}

// The pressures of the headings the plan keeps or writes at this frequency.
void keep_pressure_fields(const ResponseContext& x, const FrequencyTask& t,
                          const FrequencyResult& f, const Eigen::MatrixXcd& p,
                          const PressureMappingResult& tr, const ResponseFrequency& r,
                          FieldPlan& plan) {
  const std::size_t k = static_cast<std::size_t>(t.index);
  std::vector<int> hs;
  for (int h = 0; h < x.nh; ++h)
    if (plan.keep[k][h] || plan.write[k][h]) hs.push_back(h);
  if (hs.empty()) return;
  const Eigen::MatrixXcd p_in = cd(0.0, t.omega * x.c.water_density) * f.incident_potential;
  const PressureMappingResult ti = x.setup.pressure->apply(p_in);
  const FrequencyFields ff{f, p, tr, p_in, ti};
  for (int h : hs) {
    PressureSnapshot ps = pressure_snapshot(x, t, h, ff, r);
    if (plan.write[k][h]) {
      write_pressure_fields(x, plan, h, ps);
      plan.written[k][h] = 1;
    }
    if (plan.keep[k][h]) plan.snapshots[k].push_back(std::move(ps));
  }
}

// The time spent in each part of the frequencies' work, s.
struct FrequencyTimes {
  double fluid = 0, transfer = 0, motion = 0, fields = 0;
};

// One period: the fluid solution, its pressures transferred to the structure, both paths'
// motions (and the output points), then the pressure fields kept or written.
ResponseFrequency solve_frequency(const ResponseContext& x, const FrequencyTask& t, FieldPlan& plan,
                                  FrequencyTimes& times) {
  ResponseFrequency r;
  r.period = t.period;
  r.omega = t.omega;
  const double w = t.omega;
  Stopwatch sw;
  const FrequencyResult f = x.solver.solve(w, x.setup.mode_normals, x.headings);
  times.fluid += sw.seconds();
  r.fluid_rcond = f.reciprocal_condition;
  r.fluid = fluid_path(f);

  // Every radiation (per unit mode velocity) and diffraction field as panel pressure
  // p = i omega rho phi, transferred in one solve.
  sw = Stopwatch();
  const cd iwr(0.0, w * x.c.water_density);
  Eigen::MatrixXcd p(x.np, x.nm + x.nh);
  p.leftCols(x.nm) = iwr * f.radiation_potential;
  if (x.nh > 0) p.rightCols(x.nh) = iwr * (f.incident_potential + f.scattered_potential);
  const PressureMappingResult tr = x.setup.pressure->apply(p);
  structural_path(x.nm, x.nh, w, tr, r);
  times.transfer += sw.seconds();

  sw = Stopwatch();
  solve_motions(x, w, r);
  times.motion += sw.seconds();

  sw = Stopwatch();
  keep_pressure_fields(x, t, f, p, tr, r, plan);
  times.fields += sw.seconds();
  r.solved = true;
  return r;
}

// One PVD series: a mesh's pressure at one heading over the periods written.
struct FieldSeries {
  std::filesystem::path pvd;
  std::vector<PvdEntry> entries;
};

// One PVD per mesh and heading over the periods written, in the case's period order.
std::vector<FieldSeries> field_series(const CaseSpec& c, const FieldPlan& plan,
                                      const std::filesystem::path& out_dir) {
  std::vector<FieldSeries> series;
  for (std::size_t h = 0; h < c.headings_deg.size(); ++h)
    for (const char* mesh : {"fluid", "structure"}) {
      FieldSeries s;
      for (std::size_t k = 0; k < c.periods.size(); ++k)
        if (plan.written[k][h])
          s.entries.push_back(
              {c.periods[k], std::filesystem::path("fields") /
                                 field_file(c, mesh, static_cast<int>(h), c.periods[k])});
      if (s.entries.empty()) continue;
      s.pvd = out_dir / "response" /
              (std::string("pressure_") + mesh + "_h" + fmt("%g", c.headings_deg[h]) + ".pvd");
      series.push_back(std::move(s));
    }
  return series;
}

// The four path differences of the normal coordinates, exciting forces and output points.
ResponsePathDifferences path_differences(const ResponseContext& x,
                                         const std::vector<ResponseFrequency>& f) {
  using RF = ResponseFrequency;
  const std::vector<double>& hd = x.c.headings_deg;
  ResponsePathDifferences d;
  d.normal_coordinates = path_difference(f, hd, x.nm, [](const RF& r, int h, int i, int pth) {
    return (pth == 0 ? r.fluid : r.structure).response(i, h);
  });
  d.excitation = path_difference(f, hd, x.nm, [](const RF& r, int h, int i, int pth) {
    return (pth == 0 ? r.fluid : r.structure).excitation(i, h);
  });
  if (!x.recover) return d;
  const int npts = static_cast<int>(x.recovery.points.size());
  d.displacements = path_difference(f, hd, 3 * npts, [](const RF& r, int h, int i, int pth) {
    return (pth == 0 ? r.fluid : r.structure).displacement(i, h);
  });
  d.stresses =
      path_difference(f, hd, kStressComponents * npts, [](const RF& r, int h, int i, int pth) {
        return (pth == 0 ? r.fluid : r.structure).stress(i, h);
      });
  return d;
}

// A and B of the structural path against the fluid path's, every entry relative to the diagonal
// scale sqrt(|A_ii A_jj|) of the fluid path, floored at 1e-3 of sqrt(m_ii m_jj) (omega times that
// for B) so that modes with almost no hydrodynamic coefficient (yaw of a body of revolution) do
// not divide by round-off; and the transfer's largest energy mismatch.
void diagonal_differences(const ResponseContext& x, const std::vector<ResponseFrequency>& f,
                          ResponsePathDifferences& d) {
  double work = 0, a_diff = 0, b_diff = 0;
  const Eigen::MatrixXd& mass = x.in.mass;
  for (const auto& r : f) {
    if (!r.solved) continue;
    work = std::max(work, r.work_mismatch);
    const PathResult &fl = r.fluid, &st = r.structure;
    for (int i = 0; i < x.nm; ++i)
      for (int j = 0; j < x.nm; ++j) {
        const double floor = 1e-3 * std::sqrt(std::abs(mass(i, i) * mass(j, j)));
        const double sa =
            std::max(floor, std::sqrt(std::abs(fl.added_mass(i, i) * fl.added_mass(j, j))));
        const double sb =
            std::max(r.omega * floor, std::sqrt(std::abs(fl.damping(i, i) * fl.damping(j, j))));
        a_diff = std::max(a_diff, std::abs(st.added_mass(i, j) - fl.added_mass(i, j)) / sa);
        b_diff = std::max(b_diff, std::abs(st.damping(i, j) - fl.damping(i, j)) / sb);
      }
  }
  d.added_mass_over_diagonal = a_diff;
  d.damping_over_diagonal = b_diff;
  d.energy_mismatch_of_the_transfer = work;
}

// The same comparison in the unit of a translation: the rotations (rigid modes 4-6, about the
// origin) per unit displacement at the transfer's rotation arm (the wetted fluid mesh's largest
// half-extent), every entry relative to the period's largest diagonal entry (A, B) or to the
// largest force of the period and heading (F). Moments that vanish on the exact body (about a
// sphere's centre, a cylinder's axis) then count at their size, not against their own
// discretisation residue.
UnitDisplacementDifference unit_displacement_difference(const ResponseContext& x,
                                                        const std::vector<ResponseFrequency>& f) {
  UnitDisplacementDifference u;
  u.rotation_arm_m = x.setup.rotation_arm;
  Eigen::VectorXd sc = Eigen::VectorXd::Ones(x.nm);
  for (int i = 3; i < std::min(x.nr, 6); ++i) sc(i) = 1.0 / u.rotation_arm_m;
  const auto worst = [&](const Eigen::MatrixXd& fl, const Eigen::MatrixXd& st) {
    const Eigen::MatrixXd a = sc.asDiagonal() * fl * sc.asDiagonal();
    const Eigen::MatrixXd b = sc.asDiagonal() * st * sc.asDiagonal();
    const double d = a.diagonal().cwiseAbs().maxCoeff();
    return d > 0 ? (b - a).cwiseAbs().maxCoeff() / d : 0.0;
  };
  for (const auto& r : f) {
    if (!r.solved) continue;
    u.added_mass = std::max(u.added_mass, worst(r.fluid.added_mass, r.structure.added_mass));
    u.damping = std::max(u.damping, worst(r.fluid.damping, r.structure.damping));
    const Eigen::MatrixXcd fa = sc.asDiagonal() * r.fluid.excitation;
    const Eigen::MatrixXcd fb = sc.asDiagonal() * r.structure.excitation;
    for (int h = 0; h < fa.cols(); ++h) {
      const double d = fa.col(h).cwiseAbs().maxCoeff();
      if (d > 0)
        u.excitation = std::max(u.excitation, (fb.col(h) - fa.col(h)).cwiseAbs().maxCoeff() / d);
    }
  }
  return u;
}

// surge .. yaw for six rigid modes, then the modes stage's mode types (else the modes' kinds).
std::vector<std::string> mode_names(const ModesOutcome& m) {
  const int nm = static_cast<int>(m.modes.shapes.cols()), nr = m.modes.rigid_modes;
  std::vector<std::string> names;
  const std::vector<std::string>& types = m.summary.mode_types;
  for (int j = 0; j < nm; ++j)
    names.push_back(j < nr && nr == 6 ? std::string(kRigidNames[j])
                    : j < static_cast<int>(types.size())
                        ? types[static_cast<std::size_t>(j)]
                        : m.modes.kind[static_cast<std::size_t>(j)]);
  return names;
}

// The solved frequencies' fluid-path added mass, sorted by frequency, for the wet frequencies.
WetFrequencyInput wet_frequency_input(const ResponseContext& x,
                                      const std::vector<ResponseFrequency>& f) {
  std::vector<const ResponseFrequency*> solved;
  for (const auto& r : f)
    if (r.solved) solved.push_back(&r);
  std::sort(solved.begin(), solved.end(),
            [](const auto* a, const auto* b) { return a->omega < b->omega; });
  WetFrequencyInput wi;
  wi.mass = x.in.mass;
  wi.omega.resize(static_cast<Eigen::Index>(solved.size()));
  for (std::size_t k = 0; k < solved.size(); ++k) {
    wi.omega(static_cast<Eigen::Index>(k)) = solved[k]->omega;
    wi.added_mass.push_back(solved[k]->fluid.added_mass);
  }
  wi.dry_omega = x.m.modes.omega;
  return wi;
}

// Wet natural frequencies from the fluid path's added mass, with C and, when given, with C's
// pressure part alone.
std::vector<WetFrequencyRecord> wet_frequencies(const ResponseContext& x,
                                                const std::vector<ResponseFrequency>& f,
                                                const std::vector<std::string>& names) {
  std::vector<WetFrequencyRecord> wet;
  WetFrequencyInput wi = wet_frequency_input(x, f);
  if (wi.added_mass.empty()) return wet;
  WetFrequencyOptions wo;
  wo.symmetry_tolerance = std::numeric_limits<double>::infinity();  // symmetric part of C
  wi.stiffness = x.in.stiffness + x.in.restoring;
  const std::vector<WetFrequency> with = wet_natural_frequencies(wi, wo);
  std::vector<WetFrequency> without;
  if (x.in.restoring_pressure_only.size() > 0) {
    wi.stiffness = x.in.stiffness + x.in.restoring_pressure_only;
    without = wet_natural_frequencies(wi, wo);
  }
  for (const WetFrequency& g : with) {
    double w0 = -1;
    for (const WetFrequency& o : without)
      if (o.mode == g.mode && o.converged) w0 = o.wet_omega;
    WetFrequencyRecord w;
    w.mode = g.mode + 1;
    w.type = names[static_cast<std::size_t>(g.mode)];
    w.dry_hz = g.dry_omega / (2 * kPi);
    w.wet_hz = g.wet_omega / (2 * kPi);
    if (w0 > 0) w.wet_hz_pressure_part_only = w0 / (2 * kPi);
    w.converged = g.converged;
    w.outside_table = g.outside_table;
    w.mac = g.mac;
    wet.push_back(std::move(w));
  }
  return wet;
}

// Peaks of the normal coordinates over periods and headings (fluid path), per mode.
std::vector<ResponsePeakRecord> response_peaks(const ResponseContext& x,
                                               const std::vector<ResponseFrequency>& f) {
  std::vector<ResponsePeakRecord> peaks;
  for (int j = 0; j < x.nm; ++j) {
    double peak = 0, at_t = 0, at_h = 0;
    for (const auto& r : f)
      if (r.solved)
        for (int h = 0; h < x.nh; ++h)
          if (std::abs(r.fluid.response(j, h)) > peak) {
            peak = std::abs(r.fluid.response(j, h));
            at_t = r.period;
            at_h = x.c.headings_deg[static_cast<std::size_t>(h)];
          }
    peaks.push_back({j + 1, response_scale(j, x.nr) * peak, response_unit(j, x.nr), at_t, at_h});
  }
  return peaks;
}

// The output points as recovered (mesh node 1-based).
std::vector<OutputPointRecord> output_point_records(const ModalRecovery& recovery) {
  std::vector<OutputPointRecord> points;
  for (const RecoveryPoint& p : recovery.points)
    points.push_back({p.name, p.node + 1, p.distance, static_cast<long long>(p.elements.size())});
  return points;
}

// The summary's description of the case, the meshes and the transfer.
void describe_case(const ResponseContext& x, ResponseSummary& s) {
  s.periods = static_cast<int>(x.c.periods.size());
  s.headings_deg = x.c.headings_deg;
  s.modes = mode_names(x.m);
  s.panels = x.np;
  s.lid_panels = x.solver.lid_panel_count();
  s.symmetry = x.solver.symmetry_description();
  s.transfer = x.setup.summary;
  s.output_points = output_point_records(x.recovery);
}

// The stage's log line of the path differences.
void log_path_differences(Log& log, const ResponsePathDifferences& d) {
  const PathDifferenceRecord &dq = d.normal_coordinates, &dx = d.excitation;
  const UnitDisplacementDifference& u = d.at_unit_displacement;
  log.info("response",
           "fluid vs structural path: normal coordinates " + fmt("%.3f", 100 * dq.worst_relative) +
               " % (mode " + std::to_string(dq.index) + ", T = " + fmt("%.4g", dq.period_s) +
               " s, heading " + fmt("%.4g", dq.heading_deg) + " deg), exciting forces " +
               fmt("%.3f", 100 * dx.worst_relative) + " %, A " +
               fmt("%.3f", 100 * d.added_mass_over_diagonal) + " %, B " +
               fmt("%.3f", 100 * d.damping_over_diagonal) +
               " % of the diagonal; at unit displacement (rotations at " +
               fmt("%.4g", u.rotation_arm_m) + " m): A " + fmt("%.3f", 100 * u.added_mass) +
               " %, B " + fmt("%.3f", 100 * u.damping) + " %, F " +
               fmt("%.3f", 100 * u.excitation) + " %");
}

// The response as computed, with the PVD series still to write.
struct ResponseComputation {
  ResponseOutcome outcome;
  std::vector<FieldSeries> series;
};

// Every period's fluid solution, transfer and motions (writing the planned VTU pressure fields
// period by period), then the summary of the whole run but its write time.
ResponseComputation compute_response(const CaseSpec& c, const ModesOutcome& m,
                                     const ResponseInput& in, const std::filesystem::path& out_dir,
                                     Log& log, const ResponseStageOptions& opt) {
  Stopwatch total;
  check_response_input(c, m, in);
  const ResponseContext x(c, m, in, log);
  FieldPlan plan = plan_fields(c, opt, out_dir);
  ResponseComputation rc;
  ResponseOutcome& out = rc.outcome;
  out.fluid_mesh = x.setup.fluid;
  out.fluid_node_modes = x.setup.node_modes;
  out.wetted_elements = x.setup.wetted_elements;
  out.frequencies.resize(c.periods.size());
  FrequencyTimes times;
  const std::vector<FrequencyFailure> failures = run_frequency_tasks(
      tasks_for_periods(c.periods),
      [&](const FrequencyTask& t) {
        out.frequencies[static_cast<std::size_t>(t.index)] = solve_frequency(x, t, plan, times);
      },
      log, "response");
  out.failed = static_cast<int>(failures.size());
  for (auto& v : plan.snapshots)
    for (auto& ps : v) out.pressures.push_back(std::move(ps));
  rc.series = field_series(c, plan, out_dir);

  ResponseSummary& s = out.summary;
  describe_case(x, s);
  s.path_difference = path_differences(x, out.frequencies);
  Stopwatch watch;
  s.wet_frequencies = wet_frequencies(x, out.frequencies, s.modes);
  s.timing_s.wet_frequencies = watch.seconds();
  diagonal_differences(x, out.frequencies, s.path_difference);
  s.path_difference.at_unit_displacement = unit_displacement_difference(x, out.frequencies);
  s.peaks = response_peaks(x, out.frequencies);
  for (const auto& f : failures) s.failed_periods.push_back({f.period, f.message});
  for (const FieldSeries& fs : rc.series) {
    out.field_files.push_back(fs.pvd);
    s.pressure_field_files.push_back(fs.pvd.string());
  }
  s.timing_s.rankine_influence = x.seconds_rankine;
  s.timing_s.fluid = times.fluid;
  s.timing_s.pressure_transfer = times.transfer;
  s.timing_s.motions_and_recovery = times.motion;
  s.timing_s.pressure_fields = times.fields;
  s.timing_s.total = total.seconds();
  log_path_differences(log, s.path_difference);
  return rc;
}

// One path's values as the tables' record.
ResponsePathTables path_tables(const PathResult& p) {
  return {p.added_mass, p.damping, p.excitation, p.response, p.displacement, p.stress};
}

// The CSV tables' record of the outcome.
ResponseTablesRecord response_tables_record(const CaseSpec& c, const ModesOutcome& m,
                                            const ResponseOutcome& out) {
  ResponseTablesRecord t;
  t.headings_deg = c.headings_deg;
  const int nm = static_cast<int>(m.modes.shapes.cols()), nr = m.modes.rigid_modes;
  for (int j = 0; j < nm; ++j) {
    t.mode_scales.push_back(response_scale(j, nr));
    t.mode_units.push_back(response_unit(j, nr));
  }
  t.output_points = !c.rigid && !c.output_points.empty();
  for (const OutputPointRecord& p : out.summary.output_points) t.point_names.push_back(p.name);
  for (int k = 0; k < kStressComponents; ++k)
    t.stress_components.emplace_back(stress_component_name(k));
  for (const ResponseFrequency& r : out.frequencies)
    if (r.solved) t.periods.push_back({r.period, path_tables(r.fluid), path_tables(r.structure)});
  t.wet_frequencies = out.summary.wet_frequencies;
  return t;
}

// The PVD series, and with opt.write_tables the CSV tables and summary.json; the write time goes
// into the summary.
void write_response_files(const CaseSpec& c, const ModesOutcome& m, ResponseComputation& rc,
                          const std::filesystem::path& out_dir, const ResponseStageOptions& opt) {
  Stopwatch watch;
  const std::filesystem::path dir = out_dir / "response";
  for (const FieldSeries& s : rc.series) write_pvd(s.pvd, s.entries);
  if (opt.write_tables) write_response_tables(dir, response_tables_record(c, m, rc.outcome));
  ResponseTimings& timing = rc.outcome.summary.timing_s;
  timing.write = watch.seconds();
  timing.total += timing.write;
  if (opt.write_tables) write_response_summary(dir, rc.outcome.summary);
}

}  // namespace

const char* pressure_column_name(int column) {
  static constexpr const char* kNames[4] = {"total", "incident", "diffraction", "radiation"};
  return column >= 0 && column < 4 ? kNames[column] : "?";
}

ResponseOutcome run_response_stage(const CaseSpec& c, const ModesOutcome& m,
                                   const ResponseInput& in, const std::filesystem::path& out_dir,
                                   Log& log, const ResponseStageOptions& opt) {
  ResponseComputation rc = compute_response(c, m, in, out_dir, log, opt);
  write_response_files(c, m, rc, out_dir, opt);
  return std::move(rc.outcome);
}

}  // namespace flexwave
