#include <Eigen/Geometry>

#include "pipeline/ModesStage.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/Error.hpp"
#include "io/JsonWriter.hpp"
#include "io/TableWriter.hpp"
#include "io/VtuWriter.hpp"
#include "pipeline/CaseModels.hpp"
#include "pipeline/Format.hpp"
#include "solver/structure/ModeClassification.hpp"
#include "solver/structure/StressRecovery.hpp"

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

namespace {

nlohmann::json mat3(const Eigen::Matrix3d& m) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) a.push_back(detail::json_array(m.row(i).transpose()));
  return a;
}

}  // namespace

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

ModesOutcome run_modes_stage(const CaseSpec& c, const std::filesystem::path& out_dir, Log& log,
                             const ModesStageOptions& opt) {
  const std::string stage = "modes";
  ModesOutcome out;
  Stopwatch watch;
  SurfaceMesh smesh = build_structural_mesh(c);
  log.info(stage, "structural mesh: " + std::to_string(smesh.node_count()) + " nodes, " +
                      std::to_string(smesh.element_count()) + " elements, " +
                      std::to_string(smesh.group_names.size()) + " element sets");
  if (!c.fluid.generator.empty() || !c.fluid.file.empty()) {
    out.displaced = displaced_volume(build_fluid_mesh(c));
  }
  const std::filesystem::path dir = out_dir / "modes";

  if (c.rigid) {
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
  } else {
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
      log.warning(
          stage, "the six rigid eigenvalues are not clearly zero: check the model for a mechanism");
  }

  // Mass, CoG, inertia and the equilibrium check.
  const MassProperties& mp = out.mass;
  std::ostringstream ms;
  ms.precision(6);
  ms << "mass " << mp.mass << " kg, centre of gravity (" << mp.centre_of_gravity.x() << ", "
     << mp.centre_of_gravity.y() << ", " << mp.centre_of_gravity.z()
     << ") m, inertia about G (Ixx, Iyy, Izz) (" << mp.inertia_cog(0, 0) << ", "
     << mp.inertia_cog(1, 1) << ", " << mp.inertia_cog(2, 2) << ") kg m^2";
  log.info(stage, ms.str());
  out.equilibrium =
      check_equilibrium(mp, out.displaced, c.water_density, mesh_length_scale(out.model.mesh));
  if (out.equilibrium.available && !out.equilibrium.passed)
    log.warning(stage, out.equilibrium.text());
  else
    log.info(stage, out.equilibrium.text());

  // Mode types along the body (mesh nodes only).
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

  // frequencies.csv
  CsvTable freq({"mode", "kind", "type", "frequency_hz", "omega_rad_s", "period_s", "modal_mass",
                 "modal_stiffness", "normalisation"});
  for (int j = 0; j < n_modes; ++j) {
    const double w = out.modes.omega(j);
    freq.add_row({static_cast<long long>(j + 1),
                  j < out.modes.rigid_modes ? std::string("rigid") : std::string("flexible"),
                  type[static_cast<std::size_t>(j)], w / (2 * kPi), w, w > 0 ? 2 * kPi / w : 0.0,
                  out.modes.modal_mass(j, j), out.modes.modal_stiffness(j, j),
                  out.modes.normalisation[static_cast<std::size_t>(j)]});
  }
  freq.write(dir / "frequencies.csv");
  for (int j = out.modes.rigid_modes; j < n_modes; ++j)
    log.info(stage, "mode " + std::to_string(j + 1) + ": " +
                        fmt("%.4f", out.modes.omega(j) / (2 * kPi)) + " Hz, " +
                        type[static_cast<std::size_t>(j)]);

  // Modal mass and stiffness matrices (rigid block not diagonal).
  CsvTable mm({"i", "j", "modal_mass", "modal_stiffness"});
  for (int i = 0; i < n_modes; ++i)
    for (int j = 0; j < n_modes; ++j)
      mm.add_row({static_cast<long long>(i + 1), static_cast<long long>(j + 1),
                  out.modes.modal_mass(i, j), out.modes.modal_stiffness(i, j)});
  mm.write(dir / "modal_matrices.csv");

  if (opt.write_mode_shapes) {
    CsvTable shapes({"mode", "node", "x", "y", "z", "ux", "uy", "uz", "rx", "ry", "rz"});
    std::vector<VtuField> fields;
    for (int j = 0; j < n_modes; ++j) {
      Eigen::MatrixXd u(n_mesh, 3), r(n_mesh, 3);
      for (int i = 0; i < n_mesh; ++i) {
        const Eigen::Matrix<double, 6, 1> d = out.modes.shapes.col(j).segment<6>(6 * i);
        u.row(i) = d.head<3>().transpose();
        r.row(i) = d.tail<3>().transpose();
        const Eigen::RowVector3d x = out.model.mesh.nodes.row(i);
        shapes.add_row({static_cast<long long>(j + 1), static_cast<long long>(i + 1), x(0), x(1),
                        x(2), d(0), d(1), d(2), d(3), d(4), d(5)});
      }
      char name[32];
      std::snprintf(name, sizeof name, "mode_%02d", j + 1);
      fields.push_back({std::string(name) + "_displacement", u});
      fields.push_back({std::string(name) + "_rotation", r});
    }
    shapes.write(dir / "mode_shapes.csv");
    std::vector<VtuField> cell_fields;
    if (!c.rigid) {
      // Modal stresses (flexible modes), kept for stress recovery by modal superposition.
      CsvTable st({"mode", "element", "fibre", "s11", "s22", "s12", "sxx", "syy", "szz", "sxy",
                   "syz", "sxz"});
      for (int j = out.modes.rigid_modes; j < n_modes; ++j) {
        const std::vector<ElementStress> s = element_stresses(out.model, out.modes.shapes.col(j));
        Eigen::MatrixXd vm(out.model.mesh.element_count(), 3);
        for (int e = 0; e < out.model.mesh.element_count(); ++e) {
          const ElementStress& es = s[static_cast<std::size_t>(e)];
          for (int f = 0; f < 2; ++f) {
            const Eigen::Vector3d& l = f == 0 ? es.top : es.bottom;
            const Eigen::Matrix3d& g = f == 0 ? es.top_global : es.bottom_global;
            st.add_row({static_cast<long long>(j + 1), static_cast<long long>(e + 1),
                        std::string(f == 0 ? "top" : "bottom"), l(0), l(1), l(2), g(0, 0), g(1, 1),
                        g(2, 2), g(0, 1), g(1, 2), g(0, 2)});
          }
          vm.row(e) = es.top.transpose();
        }
        char name[40];
        std::snprintf(name, sizeof name, "mode_%02d_stress_top", j + 1);
        cell_fields.push_back({name, vm});
      }
      st.write(dir / "modal_stresses.csv");
    }
    write_vtu(dir / "modes.vtu", out.model.mesh, fields, cell_fields);
  }

  // summary.json "modes" part
  nlohmann::json& s = out.summary;
  Eigen::VectorXd fhz = out.modes.omega / (2 * kPi);
  s["frequencies_hz"] = detail::json_array(fhz);
  nlohmann::json types = nlohmann::json::array();
  for (const auto& t : type) types.push_back(t);
  s["mode_types"] = types;
  s["mass_kg"] = mp.mass;
  s["cg_m"] = detail::json_array(mp.centre_of_gravity);
  s["inertia_cog_kg_m2"] = mat3(mp.inertia_cog);
  if (out.equilibrium.available) {
    s["displaced_mass_kg"] = out.equilibrium.displaced_mass;
    s["displaced_volume_m3"] = out.displaced.volume;
    s["centre_of_buoyancy_m"] = detail::json_array(out.displaced.centre_of_buoyancy);
    s["equilibrium"] = {
        {"mass_error", out.equilibrium.mass_error},
        {"horizontal_offset_m", detail::json_array(out.equilibrium.horizontal_offset)},
        {"gm_transverse_m", out.equilibrium.gm_transverse},
        {"gm_longitudinal_m", out.equilibrium.gm_longitudinal},
        {"passed", out.equilibrium.passed}};
  }
  s["dofs"] = out.model.dof_count();
  s["elements"] = out.model.mesh.element_count();
  if (!c.rigid) {
    s["solver"] = {{"converged", out.modes.summary.converged},
                   {"iterations", out.modes.summary.iterations},
                   {"max_residual", out.modes.summary.max_residual},
                   {"max_orthogonality_error", out.modes.summary.max_orthogonality_error},
                   {"rigid_to_flexible_ratio", out.modes.summary.rigid_to_flexible_ratio},
                   {"shift", out.modes.summary.shift},
                   {"seconds", out.modes.summary.seconds}};
  }
  s["seconds"] = watch.seconds();
  return out;
}

}  // namespace flexwave
