#include <Eigen/Geometry>

#include "pipeline/ModesStage.hpp"

#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "pipeline/CaseModels.hpp"
#include "pipeline/Format.hpp"
#include "solver/structure/ModeClassification.hpp"

namespace flexwave {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

using detail::fmt;

EquilibriumCheck check_equilibrium(const MassProperties& m, const DisplacedVolume& v, double rho,
                                   double length_scale) {
  EquilibriumCheck e;
  e.available = v.volume > 0.0;
  if (!e.available) return e;
  e.mass = m.mass;
  e.displaced_mass = rho * v.volume;
  e.mass_error = (m.mass - e.displaced_mass) / e.displaced_mass;
  e.horizontal_offset = m.centre_of_gravity.head<2>() - v.centre_of_buoyancy.head<2>();
  const Eigen::Vector2d f = v.waterplane_centroid;
  const double i11 = v.i11 - v.waterplane_area * f.y() * f.y();
  const double i22 = v.i22 - v.waterplane_area * f.x() * f.x();
  const double bg = m.centre_of_gravity.z() - v.centre_of_buoyancy.z();
  e.gm_transverse = i11 / v.volume - bg;
  e.gm_longitudinal = i22 / v.volume - bg;
  e.passed = std::abs(e.mass_error) <= 1e-3 && e.horizontal_offset.norm() <= 1e-3 * length_scale &&
             e.gm_transverse > 0.0 && e.gm_longitudinal > 0.0;
  return e;
}

double mesh_length_scale(const SurfaceMesh& m) {
  return (m.nodes.colwise().maxCoeff() - m.nodes.colwise().minCoeff()).norm();
}

MassProperties rigid_mass_properties(const CaseSpec& c, const DisplacedVolume& v) {
  MassProperties p;
  if (c.rigid_body.mass) {
    p.mass = *c.rigid_body.mass;
  } else if (v.volume > 0.0) {
    p.mass = c.water_density * v.volume;
  } else {
    throw InputError(c.file.string(), "[rigid_body] has no mass and the case has no fluid mesh",
                     "give [rigid_body] mass or a [fluid] mesh");
  }
  p.centre_of_gravity = c.rigid_body.centre_of_gravity;
  const Eigen::Vector3d k = c.rigid_body.radii_of_gyration;
  p.inertia_cog = p.mass * k.cwiseProduct(k).asDiagonal();
  const Eigen::Vector3d& g = p.centre_of_gravity;
  p.inertia_origin =
      p.inertia_cog + p.mass * (g.squaredNorm() * Eigen::Matrix3d::Identity() - g * g.transpose());
  return p;
}

std::string EquilibriumCheck::text() const {
  if (!available)
    return "equilibrium check: no wetted surface in the case (no [fluid]), not checked";
  std::ostringstream s;
  s.precision(6);
  s << "weight/buoyancy: mass " << mass << " kg, displaced mass " << displaced_mass << " kg, error "
    << fmt("%+.3f", 100.0 * mass_error) << " % (limit 0.1 %); G - B horizontal offset ("
    << horizontal_offset.x() << ", " << horizontal_offset.y() << ") m; GM_T " << gm_transverse
    << " m, GM_L " << gm_longitudinal << " m: " << (passed ? "PASSED" : "FAILED");
  return s.str();
}

namespace {

// A rigid case's six rigid-body modes about the origin and their 6 x 6 mass matrix.
void set_rigid_modes(const CaseSpec& c, const SurfaceMesh& smesh, ModesOutcome& out) {
  out.mass = rigid_mass_properties(c, out.displaced);
  out.model.mesh = smesh;
  out.model.fe_nodes = smesh.nodes;
  out.modes.rigid_modes = 6;
  out.modes.shapes = rigid_body_modes(out.model);
  out.modes.omega = Eigen::VectorXd::Zero(6);
  Eigen::MatrixXd mr = Eigen::MatrixXd::Zero(6, 6);
  const Eigen::Vector3d& g = out.mass.centre_of_gravity;
  Eigen::Matrix3d gx;
  gx << 0, -g.z(), g.y(), g.z(), 0, -g.x(), -g.y(), g.x(), 0;
  mr.topLeftCorner<3, 3>() = out.mass.mass * Eigen::Matrix3d::Identity();
  mr.topRightCorner<3, 3>() = -out.mass.mass * gx;
  mr.bottomLeftCorner<3, 3>() = out.mass.mass * gx;
  mr.bottomRightCorner<3, 3>() = out.mass.inertia_origin;
  out.modes.modal_mass = mr;
  out.modes.modal_stiffness = Eigen::MatrixXd::Zero(6, 6);
  out.modes.kind = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  out.modes.normalisation.assign(6, "rigid");
}

// A flexible case: the shell model, its mass properties and the dry modal analysis.
void solve_flexible_modes(const CaseSpec& c, ModesOutcome& out, Log& log, const Stopwatch& watch) {
  const std::string stage = "modes";
  out.model = build_shell_model(c);
  log.info(stage, "assembled " + std::to_string(out.model.dof_count()) + " dofs (" +
                      std::to_string(out.model.fe_nodes.rows()) +
                      " nodes with the quad centres) in " + fmt("%.2f", watch.seconds()) + " s");
  out.mass = mass_properties(out.model);
  ModalOptions mo;
  mo.flexible_modes = c.flexible_modes;
  mo.reference_point = c.reference_point;
  mo.reference_direction = c.reference_direction;
  out.modes = run_modal_analysis(out.model, mo);
  log.info(stage,
           out.modes.summary.message + " (" + fmt("%.2f", out.modes.summary.seconds) + " s)");
  if (out.modes.summary.rigid_to_flexible_ratio > 1e-6)
    log.warning(stage,
                "the six rigid eigenvalues are not clearly zero: check the model for a mechanism");
}

// Logs the mass, the centre of gravity, the inertia about G and the equilibrium check.
void log_mass_properties(const ModesOutcome& out, Log& log) {
  const MassProperties& mp = out.mass;
  std::ostringstream ms;
  ms.precision(6);
  ms << "mass " << mp.mass << " kg, centre of gravity (" << mp.centre_of_gravity.x() << ", "
     << mp.centre_of_gravity.y() << ", " << mp.centre_of_gravity.z()
     << ") m, inertia about G (Ixx, Iyy, Izz) (" << mp.inertia_cog(0, 0) << ", "
     << mp.inertia_cog(1, 1) << ", " << mp.inertia_cog(2, 2) << ") kg m^2";
  log.info("modes", ms.str());
  if (out.equilibrium.available && !out.equilibrium.passed)
    log.warning("modes", out.equilibrium.text());
  else
    log.info("modes", out.equilibrium.text());
}

// Mode types: the rigid modes' kinds, the flexible modes classified along the body (mesh nodes).
std::vector<std::string> mode_types(const ModesOutcome& out) {
  const int n_modes = static_cast<int>(out.modes.omega.size());
  const int n_mesh = out.model.mesh.node_count();
  std::vector<std::string> type(static_cast<std::size_t>(n_modes));
  for (int j = 0; j < n_modes; ++j) {
    if (j < out.modes.rigid_modes) {
      type[static_cast<std::size_t>(j)] = out.modes.kind[static_cast<std::size_t>(j)];
      continue;
    }
    Eigen::MatrixX3d u(n_mesh, 3);
    for (int i = 0; i < n_mesh; ++i)
      u.row(i) = out.modes.shapes.col(j).segment<3>(6 * i).transpose();
    type[static_cast<std::size_t>(j)] = classify_mode(out.model.mesh.nodes, u).label();
  }
  return type;
}

// The element stresses of the flexible modes, kept for stress recovery by modal superposition.
std::vector<std::vector<ElementStress>> flexible_mode_stresses(const ModesOutcome& out) {
  std::vector<std::vector<ElementStress>> s;
  for (int j = out.modes.rigid_modes; j < out.modes.omega.size(); ++j)
    s.push_back(element_stresses(out.model, out.modes.shapes.col(j)));
  return s;
}

// The modal stresses as io records (modes numbered from 1).
std::vector<ModalStressRecord> modal_stress_records(const ModesOutcome& m) {
  std::vector<ModalStressRecord> records;
  int mode = m.modes.rigid_modes;
  for (const std::vector<ElementStress>& per_mode : m.modal_stresses) {
    ModalStressRecord r;
    r.mode = ++mode;
    for (const ElementStress& es : per_mode)
      r.elements.push_back({es.top, es.bottom, es.top_global, es.bottom_global});
    records.push_back(std::move(r));
  }
  return records;
}

}  // namespace

ModesOutcome compute_modes(const CaseSpec& c, Log& log, const ModesStageOptions& opt) {
  const std::string stage = "modes";
  ModesOutcome out;
  Stopwatch watch;
  SurfaceMesh smesh = build_structural_mesh(c);
  log.info(stage, "structural mesh: " + std::to_string(smesh.node_count()) + " nodes, " +
                      std::to_string(smesh.element_count()) + " elements, " +
                      std::to_string(smesh.group_names.size()) + " element sets");
  if (!c.fluid.generator.empty() || !c.fluid.file.empty())
    out.displaced = displaced_volume(build_fluid_mesh(c));
  out.rigid = c.rigid;
  if (c.rigid)
    set_rigid_modes(c, smesh, out);
  else
    solve_flexible_modes(c, out, log, watch);
  out.equilibrium = check_equilibrium(out.mass, out.displaced, c.water_density,
                                      mesh_length_scale(out.model.mesh));
  log_mass_properties(out, log);
  out.summary.mode_types = mode_types(out);
  for (int j = out.modes.rigid_modes; j < out.modes.omega.size(); ++j)
    log.info(stage, "mode " + std::to_string(j + 1) + ": " +
                        fmt("%.4f", out.modes.omega(j) / (2 * kPi)) + " Hz, " +
                        out.summary.mode_types[static_cast<std::size_t>(j)]);
  if (opt.write_mode_shapes && !c.rigid) out.modal_stresses = flexible_mode_stresses(out);
  return out;
}

void write_modes_files(const ModesOutcome& m, const std::filesystem::path& out_dir,
                       const ModesStageOptions& opt) {
  const std::filesystem::path dir = out_dir / "modes";
  write_mode_tables(dir, {.omega = m.modes.omega,
                          .rigid_modes = m.modes.rigid_modes,
                          .types = m.summary.mode_types,
                          .normalisation = m.modes.normalisation,
                          .modal_mass = m.modes.modal_mass,
                          .modal_stiffness = m.modes.modal_stiffness});
  if (!opt.write_mode_shapes) return;
  const std::vector<ModalStressRecord> stresses = modal_stress_records(m);
  write_mode_shapes(dir, m.model.mesh, m.modes.shapes, m.rigid ? nullptr : &stresses);
}

ModesSummaryRecord modes_summary_record(const ModesOutcome& m) {
  ModesSummaryRecord r;
  r.frequencies_hz = m.modes.omega / (2 * kPi);
  r.mode_types = m.summary.mode_types;
  r.mass = m.mass.mass;
  r.centre_of_gravity = m.mass.centre_of_gravity;
  r.inertia_cog = m.mass.inertia_cog;
  const EquilibriumCheck& e = m.equilibrium;
  if (e.available)
    r.equilibrium = ModesEquilibriumRecord{.displaced_mass = e.displaced_mass,
                                           .displaced_volume = m.displaced.volume,
                                           .centre_of_buoyancy = m.displaced.centre_of_buoyancy,
                                           .mass_error = e.mass_error,
                                           .horizontal_offset = e.horizontal_offset,
                                           .gm_transverse = e.gm_transverse,
                                           .gm_longitudinal = e.gm_longitudinal,
                                           .passed = e.passed};
  r.dofs = m.model.dof_count();
  r.elements = m.model.mesh.element_count();
  const ModalSummary& v = m.modes.summary;
  if (!m.rigid)
    r.solver = ModalSolverRecord{.converged = v.converged,
                                 .iterations = v.iterations,
                                 .max_residual = v.max_residual,
                                 .max_orthogonality_error = v.max_orthogonality_error,
                                 .rigid_to_flexible_ratio = v.rigid_to_flexible_ratio,
                                 .shift = v.shift,
                                 .seconds = v.seconds};
  r.seconds = m.summary.seconds;
  return r;
}

ModesOutcome run_modes_stage(const CaseSpec& c, const std::filesystem::path& out_dir, Log& log,
                             const ModesStageOptions& opt) {
  Stopwatch watch;
  ModesOutcome out = compute_modes(c, log, opt);
  write_modes_files(out, out_dir, opt);
  out.summary.seconds = watch.seconds();
  return out;
}

}  // namespace flexwave
