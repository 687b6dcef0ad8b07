#include "pipeline/ResponseStage.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "core/Error.hpp"
#include "io/JsonWriter.hpp"
#include "io/TableWriter.hpp"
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
struct PathDifference {
  double worst = 0;
  double period = 0, heading_deg = 0;
  int index = 0;  // 1-based quantity (mode, point, ...)
  int series = 0, skipped = 0;
  nlohmann::json json(const std::string& what) const {
    return {{"worst_relative", worst},    {what, index},      {"period_s", period},
            {"heading_deg", heading_deg}, {"series", series}, {"series_below_floor", skipped}};
  }
};

template <class Value>
PathDifference path_difference(const std::vector<ResponseFrequency>& f,
                               const std::vector<double>& headings, int quantities,
                               Value value,  // value(frequency, heading, quantity, path 0/1)
                               double threshold = 0.05, double floor = 1e-6) {
  PathDifference d;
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
        ++d.skipped;
        continue;
      }
      ++d.series;
      for (const auto& r : f) {
        if (!r.solved) continue;
        const cd a = value(r, h, i, 0), b = value(r, h, i, 1);
        if (std::abs(a) < threshold * peak) continue;
        const double e = std::abs(b - a) / std::abs(a);
        if (e > d.worst) {
          d.worst = e;
          d.period = r.period;
          d.heading_deg = headings[static_cast<std::size_t>(h)];
          d.index = i + 1;
        }
      }
    }
  return d;
}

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

}  // namespace

const char* pressure_column_name(int column) {
  static constexpr const char* kNames[4] = {"total", "incident", "diffraction", "radiation"};
  return column >= 0 && column < 4 ? kNames[column] : "?";
}

ResponseOutcome run_response_stage(const CaseSpec& c, const ModesOutcome& m,
                                   const ResponseInput& in, const std::filesystem::path& out_dir,
                                   Log& log, const ResponseStageOptions& opt) {
  const std::string stage = "response";
  if (c.periods.empty())
    throw InputError(c.file.string(), "the case has no wave periods",
                     "add [waves] periods = [...] (s) or { start, stop, step }");
  Stopwatch total;
  ResponseOutcome out;
  const int nm = static_cast<int>(m.modes.shapes.cols()), nr = m.modes.rigid_modes;
  if (in.mass.rows() != nm || in.stiffness.rows() != nm || in.restoring.rows() != nm ||
      in.structural_damping.rows() != nm)
    throw InputError("response",
                     "the modal matrices do not match the " + std::to_string(nm) + " modes");

  // Transfers (modes out, pressures back) and the panel solver on the fluid mesh.
  TransferSetup setup = build_transfers(c, m, log);
  Stopwatch watch;
  const PanelSolver solver = build_panel_solver(c, setup.fluid);
  const int n_lid = solver.lid_panel_count();
  const double seconds_rankine = watch.seconds();
  log.info(stage, "fluid mesh: " + std::to_string(solver.mesh().panel_count()) + " panels, " +
                      std::to_string(n_lid) + " lid panels, symmetry " +
                      solver.symmetry_description() + "; Rankine influence matrices in " +
                      fmt("%.2f", seconds_rankine) + " s");

  std::vector<double> headings;
  for (double h : c.headings_deg) headings.push_back(h * kPi / 180.0);
  const int nh = static_cast<int>(headings.size());
  const int np = solver.mesh().panel_count();
  const double rho = c.water_density;

  // Output points (flexible cases: the shell model's nodes and element stresses).
  ModalRecovery recovery;
  const bool recover = !c.rigid && !c.output_points.empty();
  if (recover) {
    std::vector<RecoveryPointSpec> specs;
    for (const OutputPoint& o : c.output_points) specs.push_back({o.name, o.position, o.sets});
    const double tol = c.structure_element_size > 0 ? 0.5 * c.structure_element_size : 1e-3;
    recovery = modal_recovery(m.model, m.modes.shapes, specs, tol);
  }
  const Eigen::MatrixXcd rec_u = recovery.displacement.cast<cd>();
  const Eigen::MatrixXcd rec_s = recovery.stress.cast<cd>();
  const int npts = static_cast<int>(recovery.points.size());

  // Pressure fields kept (images) and written (VTU/PVD), per period and heading.
  const std::size_t n_periods = c.periods.size();
  const auto same = [](double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a));
  };
  std::vector<std::vector<char>> keep(n_periods, std::vector<char>(nh, 0)), write_field = keep;
  for (std::size_t k = 0; k < n_periods; ++k)
    for (int h = 0; h < nh; ++h) {
      for (const auto& [t, hd] : opt.keep)
        if (same(t, c.periods[k]) && same(hd, c.headings_deg[static_cast<std::size_t>(h)]))
          keep[k][h] = 1;
      write_field[k][h] = opt.fields == ResponseStageOptions::Fields::all ||
                          (opt.fields == ResponseStageOptions::Fields::kept && keep[k][h]);
    }
  std::vector<std::vector<PressureSnapshot>> snapshots(n_periods);
  std::vector<std::vector<char>> written(n_periods, std::vector<char>(nh, 0));
  const std::filesystem::path fields_dir = out_dir / "response" / "fields";
  const auto field_file = [&](const char* mesh, int h, double period) {
    return std::string("pressure_") + mesh + "_h" +
           fmt("%g", c.headings_deg[static_cast<std::size_t>(h)]) + "_T" + fmt("%g", period) +
           ".vtu";
  };
  double seconds_fields = 0;
  // The pressure at a structural node that its consistent load applies: with
  // a_i = sum_e A_e n_e / (nodes of e) over the wetted elements at node i (n out of the structure),
  // the load of a constant p is f_i = -p a_i, so p_i = -f_i . a_i / |a_i|^2 (exact for a constant
  // field, at edges and corners too). Zero at nodes of no wetted element.
  const SurfaceMesh& smesh = m.model.mesh;
  const int n_struct = smesh.node_count();
  Eigen::MatrixX3d lump_a = Eigen::MatrixX3d::Zero(n_struct, 3);
  for (int e : setup.wetted_elements) {
    const MeshElement& el = smesh.elements[static_cast<std::size_t>(e)];
    const Eigen::RowVector3d an =
        smesh.element_area(e) * smesh.element_normal(e).transpose() / el.node_count();
    for (int a = 0; a < el.node_count(); ++a)
      lump_a.row(el.nodes[static_cast<std::size_t>(a)]) += an;
  }
  const auto lumped = [&](const Eigen::VectorXcd& f) {
    Eigen::VectorXcd p = Eigen::VectorXcd::Zero(n_struct);
    for (int i = 0; i < n_struct; ++i) {
      const double a2 = lump_a.row(i).squaredNorm();
      if (a2 > 0)
        p(i) = -(f.segment<3>(3 * i).transpose() * lump_a.row(i).transpose().cast<cd>())(0) / a2;
    }
    return p;
  };
  out.fluid_mesh = setup.fluid;
  out.fluid_node_modes = setup.node_modes;
  out.wetted_elements = setup.wetted_elements;
  if (setup.fluid.element_count() != np)
    throw NumericalError("response: the panel solver's mesh does not match the transfer's");

  out.frequencies.resize(c.periods.size());
  double seconds_fluid = 0, seconds_transfer = 0, seconds_motion = 0;
  const std::vector<FrequencyTask> tasks = tasks_for_periods(c.periods);
  const std::vector<FrequencyFailure> failures = run_frequency_tasks(
      tasks,
      [&](const FrequencyTask& t) {
        ResponseFrequency r;
        r.period = t.period;
        r.omega = t.omega;
        const double w = t.omega;
        Stopwatch sw;
        const FrequencyResult f = solver.solve(w, setup.mode_normals, headings);
        seconds_fluid += sw.seconds();
        r.fluid_rcond = f.reciprocal_condition;
        r.fluid.added_mass = f.added_mass;
        r.fluid.damping = f.damping;
        r.fluid.excitation = f.excitation_pressure;
        r.fluid.excitation_haskind = f.excitation_haskind;
        r.fluid.excitation_froude_krylov = f.excitation_froude_krylov;

        // Every radiation (per unit mode velocity) and diffraction field as panel pressure
        // p = i omega rho phi, transferred in one solve.
        sw = Stopwatch();
        const cd iwr(0.0, w * rho);
        Eigen::MatrixXcd p(np, nm + nh);
        p.leftCols(nm) = iwr * f.radiation_potential;
        if (nh > 0) p.rightCols(nh) = iwr * (f.incident_potential + f.scattered_potential);
        const PressureMappingResult tr = setup.pressure->apply(p);
        // F_ij = i omega f_ij with f_ij = A_ij + i B_ij / omega (PanelSolver.hpp).
        const Eigen::MatrixXcd fs = tr.structure_forces.leftCols(nm) / cd(0.0, w);
        r.structure.added_mass = fs.real();
        r.structure.damping = w * fs.imag();
        r.structure.excitation = tr.structure_forces.rightCols(nh);
        r.work_mismatch = tr.work_mismatch.size() ? tr.work_mismatch.maxCoeff() : 0.0;
        seconds_transfer += sw.seconds();

        sw = Stopwatch();
        if (nh > 0) {
          r.fluid.response = solve_path(in, w, r.fluid).response;
          r.structure.response = solve_path(in, w, r.structure).response;
          if (recover)
            for (PathResult* pr : {&r.fluid, &r.structure}) {
              pr->displacement = rec_u * pr->response;
              pr->stress = rec_s * pr->response;
            }
        }
        seconds_motion += sw.seconds();

        // Total pressure on both meshes for the kept and written headings.
        sw = Stopwatch();
        const std::size_t k = static_cast<std::size_t>(t.index);
        std::vector<int> hs;
        for (int h = 0; h < nh; ++h)
          if (keep[k][h] || write_field[k][h]) hs.push_back(h);
        if (!hs.empty()) {
          const Eigen::MatrixXcd p_in = iwr * f.incident_potential;
          const PressureMappingResult ti = setup.pressure->apply(p_in);
          const cd minus_iw(0.0, -w);  // velocity = -i omega q
          for (int h : hs) {
            PressureSnapshot ps;
            ps.period = t.period;
            ps.heading_deg = c.headings_deg[static_cast<std::size_t>(h)];
            ps.fluid.resize(np, 4);
            ps.fluid.col(kPressureIncident) = p_in.col(h);
            ps.fluid.col(kPressureDiffraction) = iwr * f.scattered_potential.col(h);
            ps.fluid.col(kPressureRadiation) =
                p.leftCols(nm) * (minus_iw * r.fluid.response.col(h));
            const Eigen::MatrixXcd& f_s = tr.nodal_forces;
            ps.structure.resize(n_struct, 4);
            ps.structure.col(kPressureIncident) = lumped(ti.nodal_forces.col(h));
            ps.structure.col(kPressureDiffraction) =
                lumped(f_s.col(nm + h) - ti.nodal_forces.col(h));
            ps.structure.col(kPressureRadiation) =
                lumped(f_s.leftCols(nm) * (minus_iw * r.structure.response.col(h)));
            for (Eigen::MatrixXcd* x : {&ps.fluid, &ps.structure})
              x->col(kPressureTotal) = x->col(kPressureIncident) + x->col(kPressureDiffraction) +
                                       x->col(kPressureRadiation);
            if (write_field[k][h]) {
              const auto parts = [](const Eigen::VectorXcd& v) {
                return std::vector<VtuField>{
                    {"p_re", v.real()}, {"p_im", v.imag()}, {"p_abs", v.cwiseAbs()}};
              };
              write_vtu(fields_dir / field_file("fluid", h, t.period), setup.fluid, {},
                        parts(ps.fluid.col(kPressureTotal)));
              write_vtu(fields_dir / field_file("structure", h, t.period), m.model.mesh,
                        parts(ps.structure.col(kPressureTotal)), {});
              written[k][h] = 1;
            }
            if (keep[k][h]) snapshots[k].push_back(std::move(ps));
          }
        }
        seconds_fields += sw.seconds();
        r.solved = true;
        out.frequencies[static_cast<std::size_t>(t.index)] = std::move(r);
      },
      log, stage);
  out.failed = static_cast<int>(failures.size());

  // Tables.
  watch = Stopwatch();
  const std::filesystem::path dir = out_dir / "response";
  CsvTable q({"path", "period_s", "heading_deg", "mode", "abs", "phase_deg", "unit"});
  CsvTable coefficients({"path", "period_s", "i", "j", "added_mass", "damping"});
  CsvTable excitation({"path", "period_s", "heading_deg", "mode", "re", "im"});
  CsvTable displacements(
      {"path", "period_s", "heading_deg", "point", "component", "abs", "phase_deg", "unit"});
  CsvTable stresses(
      {"path", "period_s", "heading_deg", "point", "component", "abs", "phase_deg", "unit"});
  const char* const xyz[3] = {"ux", "uy", "uz"};
  const char* const paths[2] = {"fluid", "structure"};
  for (const auto& r : out.frequencies) {
    if (!r.solved) continue;
    for (int pth = 0; pth < 2; ++pth) {
      const PathResult& pr = pth == 0 ? r.fluid : r.structure;
      for (int i = 0; i < nm; ++i)
        for (int j = 0; j < nm; ++j)
          coefficients.add_row({std::string(paths[pth]), r.period, static_cast<long long>(i + 1),
                                static_cast<long long>(j + 1), pr.added_mass(i, j),
                                pr.damping(i, j)});
      for (int h = 0; h < nh; ++h)
        for (int j = 0; j < nm; ++j) {
          const double hd = c.headings_deg[static_cast<std::size_t>(h)];
          const cd x = pr.excitation(j, h), v = pr.response(j, h);
          excitation.add_row({std::string(paths[pth]), r.period, hd, static_cast<long long>(j + 1),
                              x.real(), x.imag()});
          q.add_row({std::string(paths[pth]), r.period, hd, static_cast<long long>(j + 1),
                     response_scale(j, nr) * std::abs(v), -std::arg(v) * 180.0 / kPi,
                     response_unit(j, nr)});
        }
      if (!recover) continue;
      for (int h = 0; h < nh; ++h)
        for (int pt = 0; pt < npts; ++pt) {
          const double hd = c.headings_deg[static_cast<std::size_t>(h)];
          const std::string& name = recovery.points[static_cast<std::size_t>(pt)].name;
          for (int k = 0; k < 3; ++k) {
            const cd v = pr.displacement(3 * pt + k, h);
            displacements.add_row({std::string(paths[pth]), r.period, hd, name, std::string(xyz[k]),
                                   std::abs(v), -std::arg(v) * 180.0 / kPi, std::string("m/m")});
          }
          for (int k = 0; k < kStressComponents; ++k) {
            const cd v = pr.stress(kStressComponents * pt + k, h);
            stresses.add_row({std::string(paths[pth]), r.period, hd, name,
                              std::string(stress_component_name(k)), std::abs(v),
                              -std::arg(v) * 180.0 / kPi, std::string("Pa/m")});
          }
        }
    }
  }
  for (auto& v : snapshots)
    for (auto& ps : v) out.pressures.push_back(std::move(ps));
  // One PVD per mesh and heading over the periods written, in the case's period order.
  for (int h = 0; h < nh; ++h)
    for (const char* mesh : {"fluid", "structure"}) {
      std::vector<PvdEntry> entries;
      for (std::size_t k = 0; k < n_periods; ++k)
        if (written[k][h])
          entries.push_back(
              {c.periods[k], std::filesystem::path("fields") / field_file(mesh, h, c.periods[k])});
      if (entries.empty()) continue;
      const std::filesystem::path pvd =
          dir / (std::string("pressure_") + mesh + "_h" +
                 fmt("%g", c.headings_deg[static_cast<std::size_t>(h)]) + ".pvd");
      write_pvd(pvd, entries);
      out.field_files.push_back(pvd);
    }
  if (opt.write_tables) {
    q.write(dir / "normal_coordinates.csv");
    coefficients.write(dir / "coefficients.csv");
    excitation.write(dir / "excitation.csv");
  }
  if (recover && opt.write_tables) {
    displacements.write(dir / "displacements.csv");
    stresses.write(dir / "stresses.csv");
  }
  const double seconds_write = watch.seconds();

  // Fluid path against structural path.
  const auto q_of = [](const ResponseFrequency& r, int h, int i, int pth) {
    return (pth == 0 ? r.fluid : r.structure).response(i, h);
  };
  const auto x_of = [](const ResponseFrequency& r, int h, int i, int pth) {
    return (pth == 0 ? r.fluid : r.structure).excitation(i, h);
  };
  const PathDifference dq = path_difference(out.frequencies, c.headings_deg, nm, q_of);
  const PathDifference dx = path_difference(out.frequencies, c.headings_deg, nm, x_of);
  PathDifference du, ds;
  if (recover) {
    du = path_difference(out.frequencies, c.headings_deg, 3 * npts,
                         [](const ResponseFrequency& r, int h, int i, int pth) {
                           return (pth == 0 ? r.fluid : r.structure).displacement(i, h);
                         });
    ds = path_difference(out.frequencies, c.headings_deg, kStressComponents * npts,
                         [](const ResponseFrequency& r, int h, int i, int pth) {
                           return (pth == 0 ? r.fluid : r.structure).stress(i, h);
                         });
  }

  std::vector<std::string> mode_names;
  const std::vector<std::string>& types = m.summary.mode_types;
  for (int j = 0; j < nm; ++j)
    mode_names.push_back(j < nr && nr == 6 ? std::string(kRigidNames[j])
                         : j < static_cast<int>(types.size())
                             ? types[static_cast<std::size_t>(j)]
                             : m.modes.kind[static_cast<std::size_t>(j)]);

  // Wet natural frequencies from the fluid path's added mass (periods sorted by frequency).
  watch = Stopwatch();
  nlohmann::json wet = nlohmann::json::array();
  CsvTable wet_table({"mode", "type", "dry_hz", "wet_hz", "wet_hz_pressure_part_only", "converged",
                      "outside_table"});
  {
    std::vector<const ResponseFrequency*> solved;
    for (const auto& r : out.frequencies)
      if (r.solved) solved.push_back(&r);
    std::sort(solved.begin(), solved.end(),
              [](const auto* a, const auto* b) { return a->omega < b->omega; });
    if (!solved.empty()) {
      WetFrequencyInput wi;
      wi.mass = in.mass;
      wi.omega.resize(static_cast<Eigen::Index>(solved.size()));
      for (std::size_t k = 0; k < solved.size(); ++k) {
        wi.omega(static_cast<Eigen::Index>(k)) = solved[k]->omega;
        wi.added_mass.push_back(solved[k]->fluid.added_mass);
      }
      wi.dry_omega = m.modes.omega;
      WetFrequencyOptions wo;
      wo.symmetry_tolerance = std::numeric_limits<double>::infinity();  // symmetric part of C
      wi.stiffness = in.stiffness + in.restoring;
      const std::vector<WetFrequency> with = wet_natural_frequencies(wi, wo);
      std::vector<WetFrequency> without;
      if (in.restoring_pressure_only.size() > 0) {
        wi.stiffness = in.stiffness + in.restoring_pressure_only;
        without = wet_natural_frequencies(wi, wo);
      }
      for (const WetFrequency& f : with) {
        double w0 = -1;
        for (const WetFrequency& g : without)
          if (g.mode == f.mode && g.converged) w0 = g.wet_omega;
        const std::string type = mode_names[static_cast<std::size_t>(f.mode)];
        wet.push_back({{"mode", f.mode + 1},
                       {"type", type},
                       {"dry_hz", f.dry_omega / (2 * kPi)},
                       {"wet_hz", f.wet_omega / (2 * kPi)},
                       {"wet_hz_pressure_part_only",
                        w0 > 0 ? nlohmann::json(w0 / (2 * kPi)) : nlohmann::json(nullptr)},
                       {"converged", f.converged},
                       {"outside_table", f.outside_table},
                       {"mac", f.mac}});
        wet_table.add_row({static_cast<long long>(f.mode + 1), type, f.dry_omega / (2 * kPi),
                           f.wet_omega / (2 * kPi), w0 > 0 ? w0 / (2 * kPi) : 0.0,
                           std::string(f.converged ? "yes" : "no"),
                           std::string(f.outside_table ? "yes" : "no")});
      }
    }
  }
  if (opt.write_tables) wet_table.write(dir / "wet_frequencies.csv");
  const double seconds_wet = watch.seconds();
  double work = 0, a_diff = 0, b_diff = 0;
  for (const auto& r : out.frequencies) {
    if (!r.solved) continue;
    work = std::max(work, r.work_mismatch);
    // Relative to the diagonal scale sqrt(|A_ii A_jj|) of the fluid path, floored at 1e-3 of
    // sqrt(m_ii m_jj) (omega times that for B) so that modes with almost no hydrodynamic
    // coefficient (yaw of a body of revolution) do not divide by round-off.
    for (int i = 0; i < nm; ++i)
      for (int j = 0; j < nm; ++j) {
        const double floor = 1e-3 * std::sqrt(std::abs(in.mass(i, i) * in.mass(j, j)));
        const double sa = std::max(
            floor, std::sqrt(std::abs(r.fluid.added_mass(i, i) * r.fluid.added_mass(j, j))));
        const double sb = std::max(
            r.omega * floor, std::sqrt(std::abs(r.fluid.damping(i, i) * r.fluid.damping(j, j))));
        a_diff = std::max(a_diff,
                          std::abs(r.structure.added_mass(i, j) - r.fluid.added_mass(i, j)) / sa);
        b_diff = std::max(b_diff, std::abs(r.structure.damping(i, j) - r.fluid.damping(i, j)) / sb);
      }
  }
  // The same comparison in the unit of a translation: the rotations (rigid modes 4-6, about the
  // origin) per unit displacement at the transfer's rotation arm (the wetted fluid mesh's largest
  // half-extent), every entry
  // relative to the period's largest diagonal entry (A, B) or to the largest force of the period
  // and heading (F). Moments that vanish on the exact body (about a sphere's centre, a cylinder's
  // axis) then count at their size, not against their own discretisation residue.
  const double half_extent = setup.rotation_arm;
  double a_unit = 0, b_unit = 0, f_unit = 0;
  {
    Eigen::VectorXd sc = Eigen::VectorXd::Ones(nm);
    for (int i = 3; i < std::min(nr, 6); ++i) sc(i) = 1.0 / half_extent;
    const auto worst = [&](const Eigen::MatrixXd& fl, const Eigen::MatrixXd& st) {
      const Eigen::MatrixXd a = sc.asDiagonal() * fl * sc.asDiagonal();
      const Eigen::MatrixXd b = sc.asDiagonal() * st * sc.asDiagonal();
      const double d = a.diagonal().cwiseAbs().maxCoeff();
      return d > 0 ? (b - a).cwiseAbs().maxCoeff() / d : 0.0;
    };
    for (const auto& r : out.frequencies) {
      if (!r.solved) continue;
      a_unit = std::max(a_unit, worst(r.fluid.added_mass, r.structure.added_mass));
      b_unit = std::max(b_unit, worst(r.fluid.damping, r.structure.damping));
      const Eigen::MatrixXcd fa = sc.asDiagonal() * r.fluid.excitation;
      const Eigen::MatrixXcd fb = sc.asDiagonal() * r.structure.excitation;
      for (int h = 0; h < fa.cols(); ++h) {
        const double d = fa.col(h).cwiseAbs().maxCoeff();
        if (d > 0) f_unit = std::max(f_unit, (fb.col(h) - fa.col(h)).cwiseAbs().maxCoeff() / d);
      }
    }
  }
  nlohmann::json& s = out.summary;
  s["periods"] = static_cast<int>(c.periods.size());
  s["headings_deg"] = c.headings_deg;
  s["modes"] = mode_names;
  s["panels"] = np;
  s["lid_panels"] = n_lid;
  s["symmetry"] = solver.symmetry_description();
  s["transfer"] = transfer_summary_json(setup.summary);
  s["wet_frequencies"] = wet;
  s["output_points"] = nlohmann::json::array();
  for (const RecoveryPoint& p : recovery.points)
    s["output_points"].push_back(
        {{"name", p.name},
         {"node", p.node + 1},
         {"distance_m", p.distance},
         {"elements_averaged", static_cast<long long>(p.elements.size())}});
  // Peaks of the normal coordinates over periods and headings (fluid path).
  s["peaks"] = nlohmann::json::array();
  for (int j = 0; j < nm; ++j) {
    double peak = 0, at_t = 0, at_h = 0;
    for (const auto& r : out.frequencies)
      if (r.solved)
        for (int h = 0; h < nh; ++h)
          if (std::abs(r.fluid.response(j, h)) > peak) {
            peak = std::abs(r.fluid.response(j, h));
            at_t = r.period;
            at_h = c.headings_deg[static_cast<std::size_t>(h)];
          }
    s["peaks"].push_back({{"mode", j + 1},
                          {"abs", response_scale(j, nr) * peak},
                          {"unit", response_unit(j, nr)},
                          {"period_s", at_t},
                          {"heading_deg", at_h}});
  }
  s["failed_periods"] = nlohmann::json::array();
  for (const auto& f : failures)
    s["failed_periods"].push_back({{"period_s", f.period}, {"message", f.message}});
  s["path_difference"] = {
      {"normal_coordinates", dq.json("mode")},
      {"excitation", dx.json("mode")},
      {"displacements", du.json("row")},
      {"stresses", ds.json("row")},
      {"added_mass_over_diagonal", a_diff},
      {"damping_over_diagonal", b_diff},
      {"energy_mismatch_of_the_transfer", work},
      {"at_unit_displacement",
       {{"rotation_arm_m", half_extent},
        {"added_mass", a_unit},
        {"damping", b_unit},
        {"excitation", f_unit},
        {"definition",
         "max over the periods (and headings) of max_ij |structural - fluid| / the largest "
         "diagonal entry of the fluid path (A, B) or its largest force (F), with the rigid "
         "rotations per unit displacement at rotation_arm_m"}}},
      {"definition",
       "max |structural - fluid| / |fluid| over the periods where |fluid| > 5 % of the series' "
       "peak, series (one quantity, one heading) below 1e-6 of the largest peak skipped; A and B "
       "relative to max(sqrt(|X_ii X_jj|), 1e-3 sqrt(m_ii m_jj) (omega for B)) of the fluid "
       "path"}};
  s["conventions"] =
      "modes 1..6 surge, sway, heave, roll, pitch, yaw about the origin, then the dry flexible "
      "modes (unit displacement at the reference point); phasors of exp(-i omega t) per m of wave "
      "amplitude; phase_deg = lead over the incident wave elevation at the origin";
  s["timing_s"] = {{"transfer_setup", transfer_seconds_json(setup.summary)},
                   {"rankine_influence", seconds_rankine},
                   {"fluid", seconds_fluid},
                   {"pressure_transfer", seconds_transfer},
                   {"motions_and_recovery", seconds_motion},
                   {"pressure_fields", seconds_fields},
                   {"wet_frequencies", seconds_wet},
                   {"write", seconds_write},
                   {"total", total.seconds()}};
  s["pressure_field_files"] = nlohmann::json::array();
  for (const auto& f : out.field_files) s["pressure_field_files"].push_back(f.string());
  if (opt.write_tables) write_json(dir / "summary.json", s);
  log.info(stage, "fluid vs structural path: normal coordinates " + fmt("%.3f", 100 * dq.worst) +
                      " % (mode " + std::to_string(dq.index) + ", T = " + fmt("%.4g", dq.period) +
                      " s, heading " + fmt("%.4g", dq.heading_deg) + " deg), exciting forces " +
                      fmt("%.3f", 100 * dx.worst) + " %, A " + fmt("%.3f", 100 * a_diff) +
                      " %, B " + fmt("%.3f", 100 * b_diff) +
                      " % of the diagonal; at unit displacement (rotations at " +
                      fmt("%.4g", half_extent) + " m): A " + fmt("%.3f", 100 * a_unit) + " %, B " +
                      fmt("%.3f", 100 * b_unit) + " %, F " + fmt("%.3f", 100 * f_unit) + " %");
  return out;
}

}  // namespace flexwave
