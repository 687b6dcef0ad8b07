#include "cli/commands/RunCommand.hpp"

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "io/AtomicFile.hpp"
#include "io/HydrostaticsWriter.hpp"
#include "io/JsonWriter.hpp"
#include "io/ModesWriter.hpp"
#include "io/ResponseTablesWriter.hpp"
#include "pipeline/ImagesStage.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/ResponseStage.hpp"

namespace flexwave {

namespace {

// The response's lines of the printed summary: the path differences and the wet frequencies.
void print_response_summary(const ResponseSummary& s) {
  const ResponsePathDifferences& d = s.path_difference;
  std::printf(
      "   fluid vs structural path (worst above 5 %% of the peak): normal coordinates "
      "%.2f %%, displacements %.2f %%, stresses %.2f %%\n",
      100 * d.normal_coordinates.worst_relative, 100 * d.displacements.worst_relative,
      100 * d.stresses.worst_relative);
  const UnitDisplacementDifference& u = d.at_unit_displacement;
  std::printf(
      "   fluid vs structural path at unit displacement (rotations at %.4g m): A %.3f %%, B "
      "%.3f %%, exciting forces %.3f %%\n",
      u.rotation_arm_m, 100 * u.added_mass, 100 * u.damping, 100 * u.excitation);
  for (const WetFrequencyRecord& w : s.wet_frequencies)
    if (w.dry_hz > 0)
      std::printf("   mode %2d wet %.4f Hz (dry %.4f Hz) %s\n", w.mode, w.wet_hz, w.dry_hz,
                  w.type.c_str());
}

// What `flexwave run` (or `modes`) produced, for its summary.json and its closing lines.
struct RunProducts {
  ModesOutcome modes;
  std::optional<HydrostaticsSummaryRecord> hydrostatics;
  std::optional<ResponseOutcome> response;
  std::vector<std::filesystem::path> plots, images;
};

// summary.json of the result folder: the stages' parts and their times.
void write_run_summary(const CaseSpec& c, const char* command, const RunProducts& p,
                       const std::filesystem::path& dir, const Log& log) {
  nlohmann::json summary = read_json_or_empty(dir / "summary.json");
  summary["case"] = c.name;
  summary["description"] = c.description;
  summary["command"] = command;
  summary["modes"] = modes_summary_json(modes_summary_record(p.modes));
  summary["timing_s"]["modes"] = p.modes.summary.seconds;
  if (p.hydrostatics) {
    summary["hydrostatics"] = hydrostatics_summary_json(*p.hydrostatics);
    summary["timing_s"]["hydrostatics"] = p.hydrostatics->timing.total;
  }
  if (p.response) {
    summary["response"] = response_summary_json(p.response->summary);
    summary["timing_s"]["response"] = p.response->summary.timing_s.total;
  }
  summary["timing_s"]["total"] = log.elapsed();
  write_json(dir / "summary.json", summary);
}

// The closing lines: mass, equilibrium, the flexible modes, the files, the response's checks.
void print_run_summary(const CaseSpec& c, const char* command, const RunProducts& p,
                       const std::filesystem::path& dir, const Log& log) {
  const ModesOutcome& m = p.modes;
  std::printf("\n== flexwave %s: %s\n", command, c.name.c_str());
  std::printf("   mass %.6g kg, CoG (%.4f, %.4f, %.4f) m\n", m.mass.mass,
              m.mass.centre_of_gravity.x(), m.mass.centre_of_gravity.y(),
              m.mass.centre_of_gravity.z());
  std::printf("   %s\n", m.equilibrium.text().c_str());
  const double two_pi = 2.0 * 3.14159265358979323846;
  const std::vector<std::string>& types = m.summary.mode_types;
  for (int j = m.modes.rigid_modes; j < m.modes.omega.size(); ++j)
    std::printf("   mode %2d  %9.5f Hz  T = %8.4f s  %s\n", j + 1, m.modes.omega(j) / two_pi,
                two_pi / m.modes.omega(j), types[static_cast<std::size_t>(j)].c_str());
  for (const auto& f : p.images) std::printf("   image %s\n", f.string().c_str());
  for (const auto& f : p.plots)
    if (f.extension() == ".png") std::printf("   plot  %s (and .svg)\n", f.string().c_str());
  if (p.response) {
    for (const auto& f : p.response->field_files) std::printf("   field %s\n", f.string().c_str());
    print_response_summary(p.response->summary);
  }
  std::printf("   results in %s (%.1f s)\n", dir.string().c_str(), log.elapsed());
}

// `flexwave modes` and `flexwave run`: the stages, summary.json and the closing lines. Exit 1
// when the equilibrium check or a period failed.
int modes_and_summary(const CaseSpec& c, const RunOptions& opt, const char* command) {
  Log log(opt.quiet);
  const std::filesystem::path dir = output_directory(c, opt);
  log.info(command, "case '" + c.name + "' from " + c.file.string() + " -> " + dir.string());
  write_atomically(dir / "case_used.toml", [&](std::ostream& os) { os << c.effective_settings; });
  RunProducts p{run_modes_stage(c, dir, log), {}, {}, {}, {}};
  const bool run = std::string(command) == "run";
  if (run && !c.periods.empty()) {
    p.response =
        solve_response(c, p.modes, dir, log, response_options_for_images(c), &p.hydrostatics, true);
    p.plots = write_response_plots(c, *p.response, p.response->summary.modes, dir, log);
  }
  // `run` also draws the default images: the case's [render] set, else the dry mode shapes.
  if (run)
    p.images = c.render.given
                   ? write_case_images(c, p.modes, p.response ? &*p.response : nullptr, dir, log)
                   : write_mode_images(c, p.modes, dir, log);
  write_run_summary(c, command, p, dir, log);
  print_run_summary(c, command, p, dir, log);
  const bool failed_period = p.response && p.response->failed > 0;
  return (p.modes.equilibrium.available && !p.modes.equilibrium.passed) || failed_period ? 1 : 0;
}

}  // namespace

int run_modes(const CaseSpec& c, const RunOptions& opt) {
  return modes_and_summary(c, opt, "modes");
}

int run_all(const CaseSpec& c, const RunOptions& opt) { return modes_and_summary(c, opt, "run"); }

}  // namespace flexwave
