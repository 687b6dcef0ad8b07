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

}  // namespace

HydrostaticsOutcome run_hydrostatics_stage(const CaseSpec& c, const ModesOutcome& m,
                                           const std::filesystem::path& out_dir, Log& log) {
  const std::string stage = "hydrostatics";
  if (c.rigid)
    throw InputError(c.file.string(),
                     "flexwave hydrostatics needs a shell model ([structure] rigid = true here)",
                     "the classical restoring matrix of a rigid case is in `flexwave hydro` "
                     "(hydro/restoring.csv)");
  Stopwatch total;
  HydrostaticsOutcome out;
  const HydrostaticsSpec& hs = c.hydrostatics;
  const ShellModel& model = m.model;

  PressureStiffnessOptions po;
  po.water_density = c.water_density;
  po.gravity = c.gravity;
  po.wetted_sets = wetted_sets(c);
  po.face_offset = hs.face_offset;
  po.formulation = hs.formulation == "price_wu" ? PressureFormulation::price_wu
                   : (hs.formulation == "newman" || hs.formulation == "riggs")
                       ? PressureFormulation::newman
                       : PressureFormulation::complete;
  const WettedSurface wetted = wetted_surface(model, po);
  const DisplacedVolume dv = displaced_volume(wetted.mesh);
  std::string sets;
  for (const auto& s : po.wetted_sets) sets += (sets.empty() ? "" : ", ") + s;
  log.info(stage, "wetted surface (sets " + (sets.empty() ? std::string("all") : sets) +
                      "): " + std::to_string(wetted.triangles.size()) + " triangles, " +
                      fmt("%.6g", wetted.area) + " m^2, displaced volume " +
                      fmt("%.6g", dv.volume) + " m^3");

  // Weight against buoyancy.
  const double mass = m.mass.mass, displaced_mass = c.water_density * dv.volume;
  out.mass_error = (mass - displaced_mass) / displaced_mass;
  const bool balanced = std::abs(out.mass_error) <= 1e-3;
  {
    std::ostringstream s;
    s.precision(8);
    s << "weight m g = " << mass * c.gravity << " N (mass " << mass
      << " kg) and buoyancy rho g V = " << displaced_mass * c.gravity << " N (V = " << dv.volume
      << " m^3) differ by " << fmt("%+.4f", 100.0 * out.mass_error) << " %";
    if (!balanced && !hs.accept_imbalance)
      throw InputError(c.file.string(),
                       s.str() +
                           " (limit 0.1 %): the structure does not float "
                           "in equilibrium at this draft",
                       "adjust the densities or the draft, or set [hydrostatics] "
                       "accept_imbalance = true (inertia relief then balances the rest)");
    if (balanced)
      log.info(stage, s.str() + " (limit 0.1 %)");
    else
      log.warning(stage, s.str() +
                             ": accepted ([hydrostatics] accept_imbalance), inertia relief "
                             "balances the rest");
  }

  // Static equilibrium and its stresses.
  Stopwatch watch;
  PressureStiffnessOptions complete = po;
  complete.formulation = PressureFormulation::complete;
  const StaticEquilibrium eq = static_equilibrium(model, wetted, complete, true);
  out.reaction_ratio = eq.reaction_ratio;
  // Stress recovery against the carried load (exact by virtual work), and against the continuum
  // resultant of weight and pressure (equal when the body floats in equilibrium).
  const double resultant_error = (eq.resultant - eq.load_resultant).cwiseAbs().maxCoeff() /
                                 eq.load_resultant.cwiseAbs().maxCoeff();
  const Eigen::Matrix3d s_exact = equilibrium_stress_resultant(model, wetted, complete);
  const double resultant_vs_hydrostatic =
      (eq.resultant - s_exact).cwiseAbs().maxCoeff() / s_exact.cwiseAbs().maxCoeff();
  const double length =
      (model.fe_nodes.colwise().maxCoeff() - model.fe_nodes.colwise().minCoeff()).norm();
  const Eigen::Matrix<double, 6, 1>& res = eq.statics.load_resultant;
  const double force_imbalance = res.head<3>().norm() / eq.weight;
  const double moment_imbalance = res.tail<3>().norm() / (eq.weight * length);
  const double seconds_static = watch.seconds();
  log.info(stage, "static equilibrium (" + fmt("%.2f", seconds_static) +
                      " s): load resultant / weight: force " + fmt("%.2e", force_imbalance) +
                      ", moment / (weight L) " + fmt("%.2e", moment_imbalance) +
                      "; support reactions after inertia relief / weight " +
                      fmt("%.2e", eq.reaction_ratio) + "; stress resultant vs load " +
                      fmt("%.2e", resultant_error) + ", vs weight and pressure alone " +
                      fmt("%.2e", resultant_vs_hydrostatic));
  if (eq.reaction_ratio > 1e-6)
    log.warning(stage, "the support reactions do not vanish: the static solution is inaccurate");

  // C = Psi^T (K^p + K^g) Psi.
  watch = Stopwatch();
  const Eigen::MatrixXd& psi = m.modes.shapes;
  const Eigen::MatrixXd cp = modal_pressure_stiffness(model, wetted, psi, po);
  Eigen::MatrixXd cg = Eigen::MatrixXd::Zero(psi.cols(), psi.cols());
  std::string second = "none";
  if (hs.formulation == "complete") {
    cg = modal_geometric_stiffness(model, eq, psi);
    second = "geometric stiffness of the equilibrium stresses (6.16)";
  } else if (hs.formulation == "riggs") {
    cg = modal_weight_stiffness(model, psi, c.gravity);
    second = "Riggs's weight term (6.8)";
  }
  out.stiffness = cp + cg;
  out.pressure_part = cp;
  out.second_part = cg;
  const double seconds_stiffness = watch.seconds();
  out.asymmetry = asymmetry(out.stiffness);

  ClassicalRestoringInput ri;
  ri.displaced = dv;
  ri.mass = mass;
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
  relieved.mass = displaced_mass;
  const Matrix6d classical_relieved = classical_restoring(relieved);
  const double rigid_vs_relieved = (rigid - classical_relieved.transpose()).cwiseAbs().maxCoeff() /
                                   classical_relieved.cwiseAbs().maxCoeff();
  const int n = static_cast<int>(psi.cols()), nr = m.modes.rigid_modes;
  const double flexible_asymmetry =
      n > nr ? asymmetry(Eigen::MatrixXd(out.stiffness.bottomRightCorner(n - nr, n - nr))) : 0.0;
  log.info(stage, "C (" + std::to_string(n) + " modes, " + hs.formulation + ", " +
                      fmt("%.2f", seconds_stiffness) + " s): asymmetry " +
                      fmt("%.2e", out.asymmetry) + ", rigid block vs classical " +
                      fmt("%.2e", out.rigid_block_error) + " (vs classical with m = rho V " +
                      fmt("%.2e", rigid_vs_relieved) + ")");

  // Frequencies with the dry modal mass (no added mass: not the wet frequencies).
  const Eigen::MatrixXd km = m.modes.modal_stiffness;
  const Eigen::VectorXd f_with = frequencies_hz(m.modes.modal_mass, km + out.stiffness);
  const Eigen::VectorXd f_without = frequencies_hz(m.modes.modal_mass, km + cp);

  // Tables.
  watch = Stopwatch();
  const std::filesystem::path dir = out_dir / "hydrostatics";
  CsvTable stiffness({"i", "j", "value"}), parts({"i", "j", "pressure", "geometric"}),
      classical({"i", "j", "value"});
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      stiffness.add_row(
          {static_cast<long long>(i + 1), static_cast<long long>(j + 1), out.stiffness(i, j)});
      parts.add_row(
          {static_cast<long long>(i + 1), static_cast<long long>(j + 1), cp(i, j), cg(i, j)});
    }
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      classical.add_row(
          {static_cast<long long>(i + 1), static_cast<long long>(j + 1), out.classical(i, j)});
  const std::vector<Eigen::Vector3d> nf = element_membrane_forces(model, eq);
  CsvTable stresses({"element", "set", "n11", "n22", "n12"});
  for (int e = 0; e < model.mesh.element_count(); ++e) {
    const int g = model.mesh.elements[static_cast<std::size_t>(e)].group;
    const Eigen::Vector3d& v = nf[static_cast<std::size_t>(e)];
    stresses.add_row({static_cast<long long>(e + 1),
                      model.mesh.group_names[static_cast<std::size_t>(g)], v(0), v(1), v(2)});
  }
  stiffness.write(dir / "stiffness.csv");
  parts.write(dir / "stiffness_parts.csv");
  classical.write(dir / "classical.csv");
  stresses.write(dir / "equilibrium_stresses.csv");

  nlohmann::json& s = out.summary;
  s["case"] = c.name;
  s["command"] = "hydrostatics";
  s["formulation"] = hs.formulation;
  s["second_part"] = second;
  s["wetted_sets"] = po.wetted_sets;
  s["face_offset"] = po.face_offset;
  s["wetted_triangles"] = static_cast<long long>(wetted.triangles.size());
  s["wetted_area_m2"] = wetted.area;
  s["modes"] = n;
  s["rigid_modes"] = nr;
  s["displaced_volume_m3"] = dv.volume;
  s["centre_of_buoyancy_m"] = detail::json_array(dv.centre_of_buoyancy);
  s["waterplane_area_m2"] = dv.waterplane_area;
  s["mass_kg"] = mass;
  s["cg_m"] = detail::json_array(m.mass.centre_of_gravity);
  s["equilibrium"] = {
      {"weight_N", eq.weight},
      {"buoyancy_N", eq.buoyancy},
      {"mass_error", out.mass_error},
      {"balanced", balanced},
      {"imbalance_accepted", !balanced && hs.accept_imbalance},
      {"load_resultant", detail::json_array(res)},
      {"force_resultant_over_weight", force_imbalance},
      {"moment_resultant_over_weight_length", moment_imbalance},
      {"inertia_relief_acceleration", detail::json_array(eq.statics.acceleration)},
      {"support_dofs", eq.statics.support},
      {"reactions_N", detail::json_array(eq.statics.reactions)},
      {"reactions_over_weight", eq.reaction_ratio},
      {"stress_resultant_vs_load", resultant_error},
      {"stress_resultant_vs_weight_and_pressure", resultant_vs_hydrostatic},
      {"definition",
       "static solve under weight and still-water pressure on a 3-2-1 support after inertia "
       "relief; reactions_over_weight = max |reaction| / (m g); stress_resultant_vs_load = max "
       "|sum A S - S_f| / max |S_f|, S_f from the carried load (weight, pressure, relief); "
       "stress_resultant_vs_weight_and_pressure: the same against int sigma dO of weight and "
       "pressure alone (differs by the relief of an imbalance)"}};
  s["checks"] = {
      {"asymmetry", out.asymmetry},
      {"flexible_block_asymmetry", flexible_asymmetry},
      {"rigid_block_vs_classical", out.rigid_block_error},
      {"rigid_block_vs_classical_relieved", rigid_vs_relieved},
      {"definition",
       "asymmetry = max |C - C^T| / max |C|; rigid_block_vs_classical = max |C_rigid - "
       "classical^T| / max |classical| (classical.csv is in WAMIT order, row = force); "
       "_relieved: against the classical matrix with m = rho V (the weight the structure carries "
       "after inertia relief; the two agree when weight balances buoyancy)"}};
  s["frequencies_dry_mass_hz"] = {
      {"with_hydrostatic_stiffness", detail::json_array(f_with)},
      {"without_geometric_part", detail::json_array(f_without)},
      {"note",
       "eigenvalues of Psi^T M Psi with Psi^T K_structure Psi + C: the dry modal mass, no added "
       "mass (the wet frequencies need the generalized added mass of the flexible modes)"}};
  s["timing_s"] = {{"static_equilibrium", seconds_static},
                   {"stiffness", seconds_stiffness},
                   {"write", watch.seconds()},
                   {"total", total.seconds()}};
  write_json(dir / "summary.json", s);
  return out;
}

int run_hydrostatics(const CaseSpec& c, const RunOptions& opt) {
  Log log(opt.quiet);
  const std::filesystem::path dir = output_directory(c, opt);
  log.info("hydrostatics", "case '" + c.name + "' from " + c.file.string() + " -> " + dir.string());
  if (c.rigid)
    throw InputError(c.file.string(),
                     "flexwave hydrostatics needs a shell model ([structure] rigid = true here)",
                     "the classical restoring matrix of a rigid case is in `flexwave hydro` "
                     "(hydro/restoring.csv)");
  write_atomically(dir / "case_used.toml", [&](std::ostream& os) { os << c.effective_settings; });
  ModesStageOptions mo;
  mo.write_mode_shapes = false;
  const ModesOutcome m = run_modes_stage(c, dir, log, mo);
  const HydrostaticsOutcome h = run_hydrostatics_stage(c, m, dir, log);

  nlohmann::json summary = read_json_or_empty(dir / "summary.json");
  summary["case"] = c.name;
  summary["description"] = c.description;
  summary["command"] = "hydrostatics";
  summary["modes"] = m.summary;
  summary["hydrostatics"] = h.summary;
  summary["timing_s"]["modes"] = m.summary["seconds"];
  summary["timing_s"]["hydrostatics"] = h.summary["timing_s"]["total"];
  summary["timing_s"]["total"] = log.elapsed();
  write_json(dir / "summary.json", summary);

  const nlohmann::json& s = h.summary;
  std::printf("\n== flexwave hydrostatics: %s (%s)\n", c.name.c_str(),
              c.hydrostatics.formulation.c_str());
  std::printf("   weight %.8g N, buoyancy %.8g N (%+.4f %%); reactions / weight %.2e\n",
              s["equilibrium"]["weight_N"].get<double>(),
              s["equilibrium"]["buoyancy_N"].get<double>(), 100.0 * h.mass_error, h.reaction_ratio);
  std::printf("   C: %d modes, asymmetry %.2e, rigid block vs classical %.2e\n",
              static_cast<int>(h.stiffness.rows()), h.asymmetry, h.rigid_block_error);
  std::printf("   C33 %.6g N/m, C44 %.6g N m, C55 %.6g N m (classical %.6g, %.6g, %.6g)\n",
              h.stiffness(2, 2), h.stiffness(3, 3), h.stiffness(4, 4), h.classical(2, 2),
              h.classical(3, 3), h.classical(4, 4));
  for (Eigen::Index j = 6; j < h.stiffness.rows(); ++j)
    std::printf("   mode %2d: C_jj %.6g\n", static_cast<int>(j + 1), h.stiffness(j, j));
  std::printf("   results in %s (%.1f s)\n", (dir / "hydrostatics").string().c_str(),
              log.elapsed());
  return h.reaction_ratio <= 1e-6 ? 0 : 1;
}

}  // namespace flexwave
