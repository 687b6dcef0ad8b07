#include "pipeline/HydrostaticsStage.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/DisplacedVolume.hpp"
#include "core/Error.hpp"
#include "hydrostatics/GeometricStiffness.hpp"
#include "hydrostatics/PressureStiffness.hpp"
#include "hydrostatics/WeightStiffness.hpp"
#include "io/AtomicFile.hpp"
#include "io/JsonWriter.hpp"
#include "io/TableWriter.hpp"
#include "pipeline/CaseModels.hpp"
#include "pipeline/Format.hpp"

namespace flexwave {

void require_shell_model(const CaseSpec& c) {
  if (c.rigid)
    throw InputError(c.file.string(),
                     "flexwave hydrostatics needs a shell model ([structure] rigid = true here)",
                     "the classical restoring matrix of a rigid case is in `flexwave hydro` "
                     "(hydro/restoring.csv)");
}

namespace {

constexpr double kPi = 3.14159265358979323846;

using detail::fmt;

// Natural frequencies (Hz) of Psi^T M Psi x'' + (Psi^T K_s Psi + C) x = 0 (no added mass), sorted;
// a negative eigenvalue gives a negative entry -sqrt(|lambda|) / 2 pi.
Eigen::VectorXd frequencies_hz(const Eigen::MatrixXd& m, const Eigen::MatrixXd& k) {
  const Eigen::MatrixXd a = m.partialPivLu().solve(k);
  Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  Eigen::VectorXd lambda = es.eigenvalues().real();
  std::sort(lambda.data(), lambda.data() + lambda.size());
  Eigen::VectorXd f(lambda.size());
  for (Eigen::Index i = 0; i < lambda.size(); ++i)
    f(i) = (lambda(i) < 0 ? -1.0 : 1.0) * std::sqrt(std::abs(lambda(i))) / (2 * kPi);
  return f;
}

// K^p's options from [hydrostatics]: the water, the wetted sets, the formulation.
PressureStiffnessOptions pressure_options(const CaseSpec& c) {
  const HydrostaticsSpec& hs = c.hydrostatics;
  PressureStiffnessOptions po;
  po.water_density = c.water_density;
  po.gravity = c.gravity;
  po.wetted_sets = wetted_sets(c);
  po.face_offset = hs.face_offset;
  po.formulation = hs.formulation == "price_wu" ? PressureFormulation::price_wu
                   : (hs.formulation == "newman" || hs.formulation == "riggs")
                       ? PressureFormulation::newman
                       : PressureFormulation::complete;
  return po;
}

// The wetted surface's part of the summary, and its log line.
void describe_wetted_surface(const CaseSpec& c, const PressureStiffnessOptions& po,
                             const WettedSurface& wetted, const DisplacedVolume& dv,
                             HydrostaticsSummaryRecord& s, Log& log) {
  std::string sets;
  for (const auto& name : po.wetted_sets) sets += (sets.empty() ? "" : ", ") + name;
  log.info("hydrostatics", "wetted surface (sets " + (sets.empty() ? std::string("all") : sets) +
                               "): " + std::to_string(wetted.triangles.size()) + " triangles, " +
                               fmt("%.6g", wetted.area) + " m^2, displaced volume " +
                               fmt("%.6g", dv.volume) + " m^3");
  s.case_name = c.name;
  s.formulation = c.hydrostatics.formulation;
  s.wetted_sets = po.wetted_sets;
  s.face_offset = po.face_offset;
  s.wetted_triangles = static_cast<long long>(wetted.triangles.size());
  s.wetted_area = wetted.area;
  s.displaced_volume = dv.volume;
  s.centre_of_buoyancy = dv.centre_of_buoyancy;
  s.waterplane_area = dv.waterplane_area;
}

// Weight against buoyancy: throws InputError beyond 0.1 % unless [hydrostatics] accept_imbalance.
void check_weight_balance(const CaseSpec& c, double mass, const DisplacedVolume& dv,
                          HydrostaticsOutcome& out, Log& log) {
  const double displaced_mass = c.water_density * dv.volume;
  out.mass_error = (mass - displaced_mass) / displaced_mass;
  const bool balanced = std::abs(out.mass_error) <= 1e-3;
  out.summary.equilibrium.mass_error = out.mass_error;
  out.summary.equilibrium.balanced = balanced;
  out.summary.equilibrium.imbalance_accepted = !balanced && c.hydrostatics.accept_imbalance;
  std::ostringstream s;
  s.precision(8);
  s << "weight m g = " << mass * c.gravity << " N (mass " << mass
    << " kg) and buoyancy rho g V = " << displaced_mass * c.gravity << " N (V = " << dv.volume
    << " m^3) differ by " << fmt("%+.4f", 100.0 * out.mass_error) << " %";
  if (!balanced && !c.hydrostatics.accept_imbalance)
    throw InputError(c.file.string(),
                     s.str() +
                         " (limit 0.1 %): the structure does not float "
                         "in equilibrium at this draft",
                     "adjust the densities or the draft, or set [hydrostatics] "
                     "accept_imbalance = true (inertia relief then balances the rest)");
  if (balanced)
    log.info("hydrostatics", s.str() + " (limit 0.1 %)");
  else
    log.warning("hydrostatics", s.str() +
                                    ": accepted ([hydrostatics] accept_imbalance), inertia relief "
                                    "balances the rest");
}

// The static equilibrium under weight and still-water pressure and its checks (the summary's
// "equilibrium" record); logs them.
StaticEquilibrium solve_static_equilibrium(const ShellModel& model, const WettedSurface& wetted,
                                           const PressureStiffnessOptions& po,
                                           HydrostaticsOutcome& out, Log& log) {
  Stopwatch watch;
  PressureStiffnessOptions complete = po;
  complete.formulation = PressureFormulation::complete;
  StaticEquilibrium eq = static_equilibrium(model, wetted, complete, true);
  out.reaction_ratio = eq.reaction_ratio;
  HydrostaticEquilibriumRecord& e = out.summary.equilibrium;
  // Stress recovery against the carried load (exact by virtual work), and against the continuum
  // resultant of weight and pressure (equal when the body floats in equilibrium).
  e.stress_resultant_vs_load = (eq.resultant - eq.load_resultant).cwiseAbs().maxCoeff() /
                               eq.load_resultant.cwiseAbs().maxCoeff();
  const Eigen::Matrix3d s_exact = equilibrium_stress_resultant(model, wetted, complete);
  e.stress_resultant_vs_weight_and_pressure =
      (eq.resultant - s_exact).cwiseAbs().maxCoeff() / s_exact.cwiseAbs().maxCoeff();
  const double length =
      (model.fe_nodes.colwise().maxCoeff() - model.fe_nodes.colwise().minCoeff()).norm();
  e.load_resultant = eq.statics.load_resultant;
  e.force_over_weight = e.load_resultant.head<3>().norm() / eq.weight;
  e.moment_over_weight_length = e.load_resultant.tail<3>().norm() / (eq.weight * length);
  e.weight = eq.weight;
  e.buoyancy = eq.buoyancy;
  e.relief_acceleration = eq.statics.acceleration;
  e.support_dofs = eq.statics.support;
  e.reactions = eq.statics.reactions;
  e.reactions_over_weight = eq.reaction_ratio;
  out.summary.timing.static_equilibrium = watch.seconds();
  log.info("hydrostatics",
           "static equilibrium (" + fmt("%.2f", out.summary.timing.static_equilibrium) +
               " s): load resultant / weight: force " + fmt("%.2e", e.force_over_weight) +
               ", moment / (weight L) " + fmt("%.2e", e.moment_over_weight_length) +
               "; support reactions after inertia relief / weight " +
               fmt("%.2e", eq.reaction_ratio) + "; stress resultant vs load " +
               fmt("%.2e", e.stress_resultant_vs_load) + ", vs weight and pressure alone " +
               fmt("%.2e", e.stress_resultant_vs_weight_and_pressure));
  if (eq.reaction_ratio > 1e-6)
    log.warning("hydrostatics",
                "the support reactions do not vanish: the static solution is inaccurate");
  return eq;
}

// C = Psi^T (K^p + K^g) Psi (K^g of the equilibrium stresses, Riggs's weight term or none, as
// the formulation selects).
void modal_hydrostatic_stiffness(const CaseSpec& c, const ModesOutcome& m,
                                 const WettedSurface& wetted, const StaticEquilibrium& eq,
                                 const PressureStiffnessOptions& po, HydrostaticsOutcome& out) {
  Stopwatch watch;
  const Eigen::MatrixXd& psi = m.modes.shapes;
  out.pressure_part = modal_pressure_stiffness(m.model, wetted, psi, po);
  out.second_part = Eigen::MatrixXd::Zero(psi.cols(), psi.cols());
  out.summary.second_part = "none";
  if (c.hydrostatics.formulation == "complete") {
    out.second_part = modal_geometric_stiffness(m.model, eq, psi);
    out.summary.second_part = "geometric stiffness of the equilibrium stresses (6.16)";
  } else if (c.hydrostatics.formulation == "riggs") {
    out.second_part = modal_weight_stiffness(m.model, psi, c.gravity);
    out.summary.second_part = "Riggs's weight term (6.8)";
  }
  out.stiffness = out.pressure_part + out.second_part;
  out.summary.timing.stiffness = watch.seconds();
  out.asymmetry = asymmetry(out.stiffness);
}

// The rigid block of C against the classical matrix (with the mass, and with m = rho V), the
// symmetry checks; logs them.
void check_rigid_block(const CaseSpec& c, const ModesOutcome& m, const DisplacedVolume& dv,
                       HydrostaticsOutcome& out, Log& log) {
  ClassicalRestoringInput ri;
  ri.displaced = dv;
  ri.mass = m.mass.mass;
  ri.centre_of_gravity = m.mass.centre_of_gravity;
  ri.water_density = c.water_density;
  ri.gravity = c.gravity;
  out.classical = classical_restoring(ri);
  const Matrix6d rigid = out.stiffness.topLeftCorner<6, 6>();
  out.rigid_block_error = (rigid - out.classical.transpose()).cwiseAbs().maxCoeff() /
                          out.classical.cwiseAbs().maxCoeff();
  // After inertia relief the structure carries its weight scaled to the buoyancy (a vertical
  // relief when G is over B): the rigid block is then the classical matrix with m = rho V.
  ClassicalRestoringInput relieved = ri;
  relieved.mass = c.water_density * dv.volume;
  const Matrix6d classical_relieved = classical_restoring(relieved);
  HydrostaticChecksRecord& k = out.summary.checks;
  k.rigid_block_vs_classical_relieved =
      (rigid - classical_relieved.transpose()).cwiseAbs().maxCoeff() /
      classical_relieved.cwiseAbs().maxCoeff();
  const int n = static_cast<int>(out.stiffness.cols()), nr = m.modes.rigid_modes;
  k.flexible_block_asymmetry =
      n > nr ? asymmetry(Eigen::MatrixXd(out.stiffness.bottomRightCorner(n - nr, n - nr))) : 0.0;
  k.asymmetry = out.asymmetry;
  k.rigid_block_vs_classical = out.rigid_block_error;
  log.info("hydrostatics", "C (" + std::to_string(n) + " modes, " + c.hydrostatics.formulation +
                               ", " + fmt("%.2f", out.summary.timing.stiffness) +
                               " s): asymmetry " + fmt("%.2e", out.asymmetry) +
                               ", rigid block vs classical " + fmt("%.2e", out.rigid_block_error) +
                               " (vs classical with m = rho V " +
                               fmt("%.2e", k.rigid_block_vs_classical_relieved) + ")");
}

}  // namespace

HydrostaticsOutcome compute_hydrostatics(const CaseSpec& c, const ModesOutcome& m, Log& log) {
  require_shell_model(c);
  HydrostaticsOutcome out;
  const PressureStiffnessOptions po = pressure_options(c);
  const WettedSurface wetted = wetted_surface(m.model, po);
  const DisplacedVolume dv = displaced_volume(wetted.mesh);
  describe_wetted_surface(c, po, wetted, dv, out.summary, log);
  check_weight_balance(c, m.mass.mass, dv, out, log);
  const StaticEquilibrium eq = solve_static_equilibrium(m.model, wetted, po, out, log);
  modal_hydrostatic_stiffness(c, m, wetted, eq, po, out);
  check_rigid_block(c, m, dv, out, log);
  // Frequencies with the dry modal mass (no added mass: not the wet frequencies).
  const Eigen::MatrixXd& km = m.modes.modal_stiffness;
  out.summary.frequencies_with_stiffness = frequencies_hz(m.modes.modal_mass, km + out.stiffness);
  out.summary.frequencies_without_geometric_part =
      frequencies_hz(m.modes.modal_mass, km + out.pressure_part);
  out.membrane_forces = element_membrane_forces(m.model, eq);
  out.summary.modes = static_cast<int>(m.modes.shapes.cols());
  out.summary.rigid_modes = m.modes.rigid_modes;
  out.summary.mass = m.mass.mass;
  out.summary.centre_of_gravity = m.mass.centre_of_gravity;
  return out;
}

HydrostaticsTablesRecord hydrostatics_tables_record(const ModesOutcome& m,
                                                    const HydrostaticsOutcome& h) {
  HydrostaticsTablesRecord t{.stiffness = h.stiffness,
                             .pressure_part = h.pressure_part,
                             .second_part = h.second_part,
                             .classical = h.classical,
                             .membrane_forces = h.membrane_forces,
                             .element_sets = {}};
  for (const MeshElement& e : m.model.mesh.elements)
    t.element_sets.push_back(m.model.mesh.group_names[static_cast<std::size_t>(e.group)]);
  return t;
}

HydrostaticsOutcome run_hydrostatics_stage(const CaseSpec& c, const ModesOutcome& m,
                                           const std::filesystem::path& out_dir, Log& log) {
  require_shell_model(c);
  Stopwatch total;
  HydrostaticsOutcome out = compute_hydrostatics(c, m, log);
  Stopwatch watch;
  const std::filesystem::path dir = out_dir / "hydrostatics";
  write_hydrostatics_tables(dir, hydrostatics_tables_record(m, out));
  out.summary.timing.write = watch.seconds();
  out.summary.timing.total = total.seconds();
  write_json(dir / "summary.json", hydrostatics_summary_json(out.summary));
  return out;
}

}  // namespace flexwave
