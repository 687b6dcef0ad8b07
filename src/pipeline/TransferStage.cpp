#include "pipeline/TransferStage.hpp"

#include <cmath>
#include <complex>
#include <cstdio>
#include <exception>
#include <memory>
#include <vector>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/JsonWriter.hpp"
#include "io/TableWriter.hpp"
#include "io/VtuWriter.hpp"
#include "pipeline/CaseModels.hpp"
#include "pipeline/Format.hpp"
#include "pipeline/FrequencyScheduler.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/TransferSetup.hpp"

namespace flexwave {
namespace {

constexpr double kPi = 3.14159265358979323846;
using cd = std::complex<double>;

struct Method {
  const char* name;  // the case file's spelling
  std::unique_ptr<PressureMapping> pressure;
  std::string failure;
  double worst = 0;  // max over fields of max_i |F_struct - F_fluid| / max_i |F_fluid|
};

}  // namespace

int run_transfer(const CaseSpec& c, const RunOptions& opt) {
  Log log(opt.quiet);
  const std::string stage = "transfer";
  const std::filesystem::path dir = output_directory(c, opt);
  log.info(stage, "case '" + c.name + "' from " + c.file.string() + " -> " + dir.string());
  write_atomically(dir / "case_used.toml", [&](std::ostream& os) { os << c.effective_settings; });
  if (c.periods.empty())
    throw InputError(c.file.string(), "the case has no wave periods",
                     "add [waves] periods = [...] (s) or { start, stop, step }");
  ModesStageOptions mo;
  mo.write_mode_shapes = false;
  const ModesOutcome m = run_modes_stage(c, dir, log, mo);

  // One mode transfer; one pressure transfer per method. A method that cannot be set up on these
  // meshes (GF-S with beta = 0 on a 4:1 mesh is singular, for one) is reported and the others go
  // on.
  TransferSetup base = build_mode_transfer(c, m, log);
  const nlohmann::json mode_summary = base.summary;  // before any method adds its own keys
  std::vector<Method> methods;
  for (const PressureMethodName& method : pressure_methods()) {
    Method me{method.key, nullptr, "", 0.0};
    CaseSpec cm = c;
    cm.smoothing.method = method.method;
    try {
      add_pressure_transfer(cm, m, base, log);
      me.pressure = std::move(base.pressure);
    } catch (const std::exception& e) {
      me.failure = e.what();
      log.warning(stage, std::string(method.key) + " cannot be set up: " + e.what());
    }
    methods.push_back(std::move(me));
  }
  bool any = false;
  for (const Method& me : methods) any = any || me.pressure != nullptr;
  if (!any) {
    log.warning(stage, "no pressure-transfer method could be set up");
    return 1;
  }
  const TransferSetup* first = &base;

  // The transferred modes on the fluid mesh.
  const int nm = static_cast<int>(first->mode_normals.cols());
  const int np = first->fluid.element_count(), nn = first->fluid.node_count();
  std::vector<VtuField> points, cells;
  for (int j = 0; j < nm; ++j) {
    char name[32];
    std::snprintf(name, sizeof name, "mode_%02d", j + 1);
    Eigen::MatrixXd u(nn, 3);
    for (int q = 0; q < nn; ++q) u.row(q) = first->node_modes.block<3, 1>(3 * q, j).transpose();
    points.push_back({name, u});
    cells.push_back({std::string(name) + "_normal", first->mode_normals.col(j)});
  }
  write_vtu(dir / "transfer" / "fluid_modes.vtu", first->fluid, points, cells);

  const PanelSolver solver = build_panel_solver(c, first->fluid);
  std::vector<double> headings;
  for (double h : c.headings_deg) headings.push_back(h * kPi / 180.0);
  const int nh = static_cast<int>(headings.size());
  CsvTable table({"method", "field", "period_s", "heading_deg", "mode", "fluid_re", "fluid_im",
                  "structure_re", "structure_im"});
  std::vector<std::vector<std::vector<CsvTable::Cell>>> rows(c.periods.size());
  std::vector<std::vector<double>> worst(c.periods.size(), std::vector<double>(methods.size(), 0));
  const std::vector<FrequencyFailure> failures = run_frequency_tasks(
      tasks_for_periods(c.periods),
      [&](const FrequencyTask& t) {
        const FrequencyResult f = solver.solve(t.omega, first->mode_normals, headings);
        const cd iwr(0.0, t.omega * c.water_density);
        Eigen::MatrixXcd p(np, nm + nh);
        p.leftCols(nm) = iwr * f.radiation_potential;
        if (nh > 0) p.rightCols(nh) = iwr * (f.incident_potential + f.scattered_potential);
        auto& out = rows[static_cast<std::size_t>(t.index)];
        for (std::size_t k = 0; k < methods.size(); ++k) {
          if (!methods[k].pressure) continue;
          const PressureMappingResult r = methods[k].pressure->apply(p);
          worst[static_cast<std::size_t>(t.index)][k] = r.work_mismatch.maxCoeff();
          for (int fld = 0; fld < nm + nh; ++fld) {
            const bool rad = fld < nm;
            char field[48];
            if (rad)
              std::snprintf(field, sizeof field, "radiation_%02d", fld + 1);
            else
              std::snprintf(field, sizeof field, "diffraction_%g",
                            c.headings_deg[static_cast<std::size_t>(fld - nm)]);
            for (int i = 0; i < nm; ++i) {
              const cd a = r.fluid_forces(i, fld), b = r.structure_forces(i, fld);
              out.push_back(
                  {std::string(methods[k].name), std::string(field), t.period,
                   rad ? CsvTable::Cell(std::string())
                       : CsvTable::Cell(c.headings_deg[static_cast<std::size_t>(fld - nm)]),
                   static_cast<long long>(i + 1), a.real(), a.imag(), b.real(), b.imag()});
            }
          }
        }
      },
      log, stage);
  for (auto& per_period : rows)
    for (auto& row : per_period) table.add_row(std::move(row));
  table.write(dir / "transfer" / "generalized_forces.csv");

  nlohmann::json s;
  s["case"] = c.name;
  s["command"] = "transfer";
  s["panels"] = np;
  s["modes"] = nm;
  s["periods"] = static_cast<int>(c.periods.size());
  s["failed_periods"] = nlohmann::json::array();
  for (const auto& f : failures)
    s["failed_periods"].push_back({{"period_s", f.period}, {"message", f.message}});
  s["definition"] =
      "worst_generalized_force_difference: max over periods and fields of max_i |F_structure,i - "
      "F_fluid,i| / max_i |F_fluid,i|";
  std::printf("\n== flexwave transfer: %s (%d panels, %d modes, %zu periods)\n", c.name.c_str(), np,
              nm, c.periods.size());
  for (std::size_t k = 0; k < methods.size(); ++k) {
    Method& me = methods[k];
    nlohmann::json j;
    if (me.pressure) {
      for (const auto& w : worst) me.worst = std::max(me.worst, w[k]);
      j = {{"setup", me.pressure->summary().text()},
           {"worst_generalized_force_difference", me.worst}};
      std::printf("   %-5s structural vs fluid generalized forces: worst %.3f %%\n", me.name,
                  100 * me.worst);
    } else {
      j = {{"failed", me.failure}};
      std::printf("   %-5s not set up: %s\n", me.name, me.failure.c_str());
    }
    s["methods"][me.name] = j;
  }
  s["transfer"] = mode_summary;
  s["timing_s"] = log.elapsed();
  write_json(dir / "transfer" / "summary.json", s);
  std::printf("   results in %s (%.1f s)\n", (dir / "transfer").string().c_str(), log.elapsed());
  return 0;
}

}  // namespace flexwave
