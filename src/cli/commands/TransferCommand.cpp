#include "cli/commands/TransferCommand.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <exception>
#include <memory>
#include <vector>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/JsonWriter.hpp"
#include "io/TransferWriter.hpp"
#include "pipeline/CaseModels.hpp"
#include "pipeline/Format.hpp"
#include "pipeline/FrequencyScheduler.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/TransferSetup.hpp"

namespace flexwave {
namespace {

constexpr double kPi = 3.14159265358979323846;
using cd = std::complex<double>;

// One pressure-transfer method: its mapping (null when it cannot be set up) and its results.
struct Method {
  std::unique_ptr<PressureMapping> pressure;
  TransferMethodRecord result;
  std::vector<double> worst;  // per period: max over fields of the generalized-force difference
};

// One pressure transfer per method on the one mode transfer. A method that cannot be set up on
// these meshes (GF-S with beta = 0 on a 4:1 mesh is singular, for one) is reported and the others
// go on.
std::vector<Method> set_up_methods(const CaseSpec& c, const ModesOutcome& m, TransferSetup& base,
                                   Log& log) {
  std::vector<Method> methods;
  for (const PressureMethodName& method : pressure_methods()) {
    Method me;
    me.result.name = method.key;
    CaseSpec cm = c;
    cm.smoothing.method = method.method;
    try {
      add_pressure_transfer(cm, m, base, log);
      me.pressure = std::move(base.pressure);
      me.result.set_up = true;
      me.result.setup = me.pressure->summary().text();
    } catch (const std::exception& e) {
      me.result.failure = e.what();
      log.warning("transfer", std::string(method.key) + " cannot be set up: " + e.what());
    }
    me.result.fluid_forces.resize(c.periods.size());
    me.result.structure_forces.resize(c.periods.size());
    me.worst.assign(c.periods.size(), 0.0);
    methods.push_back(std::move(me));
  }
  return methods;
}

// Every period: the fluid solution, its radiation and diffraction pressures carried to the
// structure by every method, the generalized forces on both meshes (into each method's result).
std::vector<FrequencyFailure> solve_periods(const CaseSpec& c, const TransferSetup& base,
                                            std::vector<Method>& methods, Log& log) {
  const int nm = static_cast<int>(base.mode_normals.cols()), np = base.fluid.element_count();
  const PanelSolver solver = build_panel_solver(c, base.fluid);
  std::vector<double> headings;
  for (double h : c.headings_deg) headings.push_back(h * kPi / 180.0);
  const int nh = static_cast<int>(headings.size());
  return run_frequency_tasks(
      tasks_for_periods(c.periods),
      [&](const FrequencyTask& t) {
        const FrequencyResult f = solver.solve(t.omega, base.mode_normals, headings);
        const cd iwr(0.0, t.omega * c.water_density);
        Eigen::MatrixXcd p(np, nm + nh);
        p.leftCols(nm) = iwr * f.radiation_potential;
        if (nh > 0) p.rightCols(nh) = iwr * (f.incident_potential + f.scattered_potential);
        const auto k = static_cast<std::size_t>(t.index);
        for (Method& me : methods) {
          if (!me.pressure) continue;
          const PressureMappingResult r = me.pressure->apply(p);
          me.worst[k] = r.work_mismatch.maxCoeff();
          me.result.fluid_forces[k] = r.fluid_forces;
          me.result.structure_forces[k] = r.structure_forces;
        }
      },
      log, "transfer");
}

// transfer/summary.json's and generalized_forces.csv's record (moves the methods' results).
TransferComparisonRecord comparison_record(const CaseSpec& c, const TransferSummary& modes,
                                           const TransferSetup& base, std::vector<Method>& methods,
                                           const std::vector<FrequencyFailure>& failures) {
  TransferComparisonRecord r;
  r.case_name = c.name;
  r.panels = base.fluid.element_count();
  r.modes = static_cast<int>(base.mode_normals.cols());
  r.periods = c.periods;
  r.headings_deg = c.headings_deg;
  for (const auto& f : failures) r.failed_periods.push_back({f.period, f.message});
  for (Method& me : methods) {
    for (double w : me.worst) me.result.worst = std::max(me.result.worst, w);
    r.methods.push_back(std::move(me.result));
  }
  r.transfer = modes;
  return r;
}

// The printed summary's lines of each method.
void print_methods(const TransferComparisonRecord& r) {
  std::printf("\n== flexwave transfer: %s (%d panels, %d modes, %zu periods)\n",
              r.case_name.c_str(), r.panels, r.modes, r.periods.size());
  for (const TransferMethodRecord& me : r.methods)
    if (me.set_up)
      std::printf("   %-5s structural vs fluid generalized forces: worst %.3f %%\n",
                  me.name.c_str(), 100 * me.worst);
    else
      std::printf("   %-5s not set up: %s\n", me.name.c_str(), me.failure.c_str());
}

}  // namespace

int run_transfer(const CaseSpec& c, const RunOptions& opt) {
  Log log(opt.quiet);
  const std::filesystem::path dir = output_directory(c, opt);
  log.info("transfer", "case '" + c.name + "' from " + c.file.string() + " -> " + dir.string());
  write_atomically(dir / "case_used.toml", [&](std::ostream& os) { os << c.effective_settings; });
  if (c.periods.empty())
    throw InputError(c.file.string(), "the case has no wave periods",
                     "add [waves] periods = [...] (s) or { start, stop, step }");
  ModesStageOptions mo;
  mo.write_mode_shapes = false;
  const ModesOutcome m = run_modes_stage(c, dir, log, mo);
  TransferSetup base = build_mode_transfer(c, m, log);
  const TransferSummary mode_summary = base.summary;  // before any method adds its own part
  std::vector<Method> methods = set_up_methods(c, m, base, log);
  bool any = false;
  for (const Method& me : methods) any = any || me.pressure != nullptr;
  if (!any) {
    log.warning("transfer", "no pressure-transfer method could be set up");
    return 1;
  }
  write_fluid_modes_vtu(dir / "transfer" / "fluid_modes.vtu", base.fluid, base.node_modes,
                        base.mode_normals);
  const std::vector<FrequencyFailure> failures = solve_periods(c, base, methods, log);
  TransferComparisonRecord record = comparison_record(c, mode_summary, base, methods, failures);
  write_transfer_forces(dir / "transfer" / "generalized_forces.csv", record);
  print_methods(record);
  record.seconds = log.elapsed();
  write_json(dir / "transfer" / "summary.json", transfer_comparison_json(record));
  std::printf("   results in %s (%.1f s)\n", (dir / "transfer").string().c_str(), log.elapsed());
  return 0;
}

}  // namespace flexwave
