#include "cli/commands/HydroCommand.hpp"

#include <cstdio>
#include <vector>

#include "io/AtomicFile.hpp"
#include "pipeline/HydroExport.hpp"
#include "pipeline/HydroStage.hpp"
#include "pipeline/ImagesStage.hpp"

namespace flexwave {
namespace {

constexpr const char* kStage = "hydro";

// The printed summary of `flexwave hydro`.
void print_hydro_summary(const CaseSpec& c, const HydroOutcome& h,
                         const std::vector<std::filesystem::path>& plots,
                         const std::filesystem::path& dir, const Log& log) {
  const HydroSummary& s = h.summary;
  std::printf("\n== flexwave hydro: %s\n", c.name.c_str());
  std::printf("   %d panels, %d lid panels, %d periods, %zu headings\n", h.panels, h.lid_panels,
              static_cast<int>(c.periods.size()), c.headings_deg.size());
  std::printf("   mass %.6g kg, displaced mass %.6g kg: equilibrium %s\n", s.mass,
              c.water_density * s.displaced.volume, h.equilibrium_passed ? "PASSED" : "FAILED");
  std::printf("   C33 %.6g N/m, C44 %.6g N m, C55 %.6g N m\n", h.restoring(2, 2), h.restoring(3, 3),
              h.restoring(4, 4));
  std::printf("   Haskind vs pressure: worst %.3f %% (mode %d, T = %.3g s)\n",
              100.0 * s.haskind.value, s.haskind.i, s.haskind.period);
  std::printf("   asymmetry: added mass %.3f %%, damping %.3f %%\n",
              100.0 * s.added_mass_asymmetry.value, 100.0 * s.damping_asymmetry.value);
  for (std::size_t hh = 0; hh < s.long_period_heave_rao.size(); ++hh)
    std::printf("   T = %.4g s, heading %.4g deg: heave RAO %.4f m/m, X3 / (rho g Awp) %.4f\n",
                s.long_period, c.headings_deg[hh], s.long_period_heave_rao[hh],
                s.long_period_heave_excitation[hh]);
  for (const FrequencyFailure& f : h.failures)
    std::printf("   period T = %.6g s FAILED (left out of the results): %s\n", f.period,
                f.message.c_str());
  for (const auto& f : plots) std::printf("   plot %s\n", f.string().c_str());
  std::printf("   results in %s (%.1f s)\n", (dir / "hydro").string().c_str(), log.elapsed());
}

}  // namespace

int run_hydro(const CaseSpec& c, const RunOptions& opt) {
  Log log(opt.quiet);
  const std::filesystem::path dir = output_directory(c, opt);
  log.info(kStage, "case '" + c.name + "' from " + c.file.string() + " -> " + dir.string());
  write_atomically(dir / "case_used.toml", [&](std::ostream& os) { os << c.effective_settings; });
  const HydroOutcome h = run_hydro_stage(c, dir, log);
  write_hydro_exports(database_of_hydro(c, h), dir / "hydro" / "wamit",
                      dir / "hydro" / (c.name + ".nc"), {}, log, kStage);
  std::vector<double> periods;
  std::vector<Eigen::MatrixXcd> motions;
  for (const HydroPeriodResult& p : h.frequencies)
    if (p.solved) {
      periods.push_back(p.period);
      motions.push_back(p.motion);
    }
  const std::vector<std::filesystem::path> plots = write_rao_plots(c, periods, motions, dir, log);
  print_hydro_summary(c, h, plots, dir, log);
  return h.equilibrium_passed && h.failures.empty() ? 0 : 1;
}

}  // namespace flexwave
