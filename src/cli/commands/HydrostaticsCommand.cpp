#include "cli/commands/HydrostaticsCommand.hpp"

#include <cstdio>

#include "io/AtomicFile.hpp"
#include "io/HydrostaticsWriter.hpp"
#include "io/JsonWriter.hpp"
#include "io/ModesWriter.hpp"
#include "pipeline/HydrostaticsStage.hpp"
#include "pipeline/ModesStage.hpp"

namespace flexwave {
namespace {

// The short printed summary of `flexwave hydrostatics`.
void print_hydrostatics(const CaseSpec& c, const HydrostaticsOutcome& h,
                        const std::filesystem::path& dir, const Log& log) {
  const HydrostaticEquilibriumRecord& e = h.summary.equilibrium;
  std::printf("\n== flexwave hydrostatics: %s (%s)\n", c.name.c_str(),
              c.hydrostatics.formulation.c_str());
  std::printf("   weight %.8g N, buoyancy %.8g N (%+.4f %%); reactions / weight %.2e\n", e.weight,
              e.buoyancy, 100.0 * h.mass_error, h.reaction_ratio);
  std::printf("   C: %d modes, asymmetry %.2e, rigid block vs classical %.2e\n",
              static_cast<int>(h.stiffness.rows()), h.asymmetry, h.rigid_block_error);
  std::printf("   C33 %.6g N/m, C44 %.6g N m, C55 %.6g N m (classical %.6g, %.6g, %.6g)\n",
              h.stiffness(2, 2), h.stiffness(3, 3), h.stiffness(4, 4), h.classical(2, 2),
              h.classical(3, 3), h.classical(4, 4));
  for (Eigen::Index j = 6; j < h.stiffness.rows(); ++j)
    std::printf("   mode %2d: C_jj %.6g\n", static_cast<int>(j + 1), h.stiffness(j, j));
  std::printf("   results in %s (%.1f s)\n", (dir / "hydrostatics").string().c_str(),
              log.elapsed());
}

}  // namespace

int run_hydrostatics(const CaseSpec& c, const RunOptions& opt) {
  Log log(opt.quiet);
  const std::filesystem::path dir = output_directory(c, opt);
  log.info("hydrostatics", "case '" + c.name + "' from " + c.file.string() + " -> " + dir.string());
  require_shell_model(c);
  write_atomically(dir / "case_used.toml", [&](std::ostream& os) { os << c.effective_settings; });
  ModesStageOptions mo;
  mo.write_mode_shapes = false;
  const ModesOutcome m = run_modes_stage(c, dir, log, mo);
  const HydrostaticsOutcome h = run_hydrostatics_stage(c, m, dir, log);

  nlohmann::json summary = read_json_or_empty(dir / "summary.json");
  summary["case"] = c.name;
  summary["description"] = c.description;
  summary["command"] = "hydrostatics";
  summary["modes"] = modes_summary_json(modes_summary_record(m));
  summary["hydrostatics"] = hydrostatics_summary_json(h.summary);
  summary["timing_s"]["modes"] = m.summary.seconds;
  summary["timing_s"]["hydrostatics"] = h.summary.timing.total;
  summary["timing_s"]["total"] = log.elapsed();
  write_json(dir / "summary.json", summary);
  print_hydrostatics(c, h, dir, log);
  return h.reaction_ratio <= 1e-6 ? 0 : 1;
}

}  // namespace flexwave
