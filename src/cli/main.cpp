// flexwave: frequency-domain linear hydroelastic analysis of floating structures.
// Only this file turns exceptions into exit codes: 0 ok, 1 a check failed, 2 bad input,
// 3 numerical failure, 4 internal error.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands/CheckCommand.hpp"
#include "cli/commands/CompareCommand.hpp"
#include "cli/commands/HydroCommand.hpp"
#include "cli/commands/HydrostaticsCommand.hpp"
#include "cli/commands/RenderCommand.hpp"
#include "cli/commands/RunCommand.hpp"
#include "cli/commands/TransferCommand.hpp"
#include "core/Error.hpp"
#include "core/NearestName.hpp"
#include "core/Version.hpp"
#include "io/CaseReader.hpp"
#include "io/CaseSchema.hpp"
#include "pipeline/DefaultCase.hpp"
#include "pipeline/Pipeline.hpp"
#include "pipeline/SizeEstimate.hpp"

namespace {

using flexwave::CaseSpec;
using flexwave::RunOptions;

// A command that reads a case: its sub-app, its arguments and what it runs.
struct CaseCommand {
  CLI::App* app = nullptr;
  std::string case_path, out_dir;
  bool quiet = false;
  bool solves = false;  // checks the case's size against the machine before it runs
  std::function<int(const CaseSpec&, const RunOptions&)> run;
};
using CaseCommands = std::vector<std::unique_ptr<CaseCommand>>;

// Adds the command `name` with the arguments every case command takes (CASE, --out, --quiet).
CaseCommand& add_case_command(CLI::App& app, CaseCommands& all, const char* name, const char* help,
                              std::function<int(const CaseSpec&, const RunOptions&)> run) {
  auto& cmd = *all.emplace_back(std::make_unique<CaseCommand>());
  cmd.app = app.add_subcommand(name, help);
  cmd.run = std::move(run);
  cmd.app->add_option(
      "CASE", cmd.case_path,
      "case directory (with case.toml) or .toml file; default: the embedded barge case");
  cmd.app->add_option("--out", cmd.out_dir,
                      "write results into this directory instead of out/<case>/");
  cmd.app->add_flag("-q,--quiet", cmd.quiet, "no progress messages");
  return cmd;
}

// The options of `flexwave render` beyond the case's.
void add_render_options(CLI::App* render, flexwave::RenderRequest& rr) {
  render->add_option("--field", rr.field, "total, incident, diffraction or radiation")
      ->capture_default_str();
  render->add_option("--part", rr.part, "real, imag or abs")->capture_default_str();
  render->add_option("--period", rr.period, "wave period, s (default: the case's first)");
  render->add_option("--heading", rr.heading_deg, "wave heading, deg")->capture_default_str();
  render->add_option("--mesh", rr.mesh, "fluid, structure or both (side by side)")
      ->capture_default_str();
  render->add_option("--camera", rr.camera,
                     "iso_below, iso_above, side, bottom or top (default: the case's [render] "
                     "camera)");
  render->add_option("--width", rr.width, "image width, pixels (default: the case's)");
  render->add_option("--height", rr.height, "image height, pixels (default: the case's)");
}

// The commands that solve: run, modes, hydro, hydrostatics, transfer.
void add_solve_commands(CLI::App& app, CaseCommands& all) {
  const std::size_t first = all.size();
  add_case_command(app, all, "run",
                   "run the whole pipeline on a case (no CASE: the embedded barge): dry modes, "
                   "hydrostatic stiffness, transfer, fluid solution, response on the fluid and "
                   "the structural path, images; into out/<case>/",
                   flexwave::run_all);
  add_case_command(app, all, "modes",
                   "dry modal analysis: frequencies, mode shapes (CSV, VTU), modal stresses, "
                   "mass, CoG, inertia and the weight/buoyancy check, into out/<case>/modes/",
                   flexwave::run_modes);
  add_case_command(app, all, "hydro",
                   "rigid-body hydrodynamics on the fluid mesh alone: added mass, damping, "
                   "exciting forces (pressure and Haskind), classical restoring, RAOs, into "
                   "out/<case>/hydro/",
                   flexwave::run_hydro);
  add_case_command(app, all, "hydrostatics",
                   "hydrostatic stiffness of a flexible structure on its modes (rigid and dry "
                   "flexible): static equilibrium under weight and still-water pressure, K^p + "
                   "K^g, C = Psi^T K Psi, the classical matrix, into out/<case>/hydrostatics/",
                   flexwave::run_hydrostatics);
  add_case_command(app, all, "transfer",
                   "the transfer step alone: modes to the fluid mesh, and every pressure field "
                   "back to the structure by pure smoothing, GF-S, GF-F and LF-S, with the "
                   "generalized forces on both meshes, into out/<case>/transfer/",
                   flexwave::run_transfer);
  for (std::size_t i = first; i < all.size(); ++i) all[i]->solves = true;
}

// The commands that look at a case or its results: render, compare, check.
void add_inspect_commands(CLI::App& app, CaseCommands& all, flexwave::RenderRequest& rr,
                          flexwave::CompareRequest& cr) {
  CaseCommand& render = add_case_command(
      app, all, "render",
      "pressure-contour image of one period and heading on the fluid mesh, the structural mesh "
      "or both side by side, into out/<case>/images/",
      [&rr](const CaseSpec& c, const RunOptions& o) { return flexwave::run_render(c, rr, o); });
  add_render_options(render.app, rr);
  render.solves = true;
  CaseCommand& compare = add_case_command(
      app, all, "compare",
      "our results (out/<case>/response or hydro) against a reference (CSV of "
      "docs/REFERENCE_FORMAT.md, or WAMIT .1/.3/.4): differences.csv and overlay plots, into "
      "out/<case>/compare/",
      [&cr](const CaseSpec& c, const RunOptions& o) { return flexwave::run_compare(c, cr, o); });
  compare.app->add_option("--reference", cr.reference, "reference file (.csv, or a WAMIT .1/.3/.4)")
      ->required();
  compare.app->add_option("--results", cr.results, "auto, hydro or response")
      ->capture_default_str();
  add_case_command(app, all, "check",
                   "validate a case without solving: fluid mesh (normals, waterline, closure, "
                   "quality, panels per wavelength), structural mesh (connectivity, quality, "
                   "sets), patch coverage, weight/buoyancy; print the effective settings; exit 1 "
                   "when a check fails",
                   [](const CaseSpec& c, const RunOptions&) { return flexwave::run_check(c); });
}

// The commands that only print (no case): their output, chosen after parsing.
struct PrintCommands {
  CLI::App *default_case = nullptr, *defaults = nullptr, *generators = nullptr;
  bool markdown = false;
};

void add_print_commands(CLI::App& app, PrintCommands& p) {
  p.default_case =
      app.add_subcommand("default-case", "print the embedded default case (a commented case.toml)");
  p.defaults = app.add_subcommand("print-defaults",
                                  "print a commented case template with every key and its default");
  p.defaults->add_flag(
      "--markdown", p.markdown,
      "print the key tables of docs/CASE_FORMAT.md instead (from the same schema)");
  p.generators =
      app.add_subcommand("generators", "list the built-in mesh generators and their parameters");
}

// The text of the print command that was given; empty when none was.
std::string printed_text(const PrintCommands& p) {
  if (p.default_case->parsed()) return flexwave::default_case_toml();
  if (p.defaults->parsed())
    return p.markdown ? flexwave::case_key_tables_markdown() : flexwave::case_template();
  if (p.generators->parsed()) return flexwave::describe_generators();
  return {};
}

// Runs the case command that was parsed.
int run_case_command(const CaseCommands& all) {
  for (const auto& cmd : all) {
    if (!cmd->app->parsed()) continue;
    const CaseSpec c = flexwave::load_case(cmd->case_path);
    if (cmd->solves)
      for (const std::string& w : flexwave::require_case_fits(c))
        std::fprintf(stderr, "flexwave: warning: %s\n", w.c_str());
    RunOptions opt;
    opt.out_dir = cmd->out_dir;
    opt.quiet = cmd->quiet;
    return cmd->run(c, opt);
  }
  return 0;
}

// The names of the commands of app.
std::vector<std::string> command_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  return names;
}

// For a command-line mistake: the unknown command or option that argv holds, with the nearest
// valid one ("" when argv's command and options are all known).
std::string unknown_argument_hint(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return {};
  const std::string given = argv[1];
  const std::vector<std::string> commands = command_names(app);
  if (std::find(commands.begin(), commands.end(), given) == commands.end()) {
    const std::string meant = flexwave::nearest_name(given, commands);
    std::string all;
    for (const auto& c : commands) all += (all.empty() ? "" : ", ") + c;
    return "unknown command '" + given + "'" +
           (meant.empty() ? "" : "; did you mean '" + meant + "'?") + " (the commands: " + all +
           ")";
  }
  std::vector<std::string> options;
  for (const CLI::Option* o : app.get_subcommand(given)->get_options())
    for (const std::string& n : o->get_lnames()) options.push_back("--" + n);
  for (int i = 2; i < argc; ++i) {
    const std::string a(argv[i]);
    const std::string name = a.substr(0, a.find('='));
    if (a.rfind("--", 0) != 0 || name == "--help" ||
        std::find(options.begin(), options.end(), name) != options.end())
      continue;
    const std::string meant = flexwave::nearest_name(name, options);
    return "unknown option '" + name + "' of 'flexwave " + given + "'" +
           (meant.empty() ? "" : "; did you mean '" + meant + "'?");
  }
  return {};
}

// A command-line mistake: the parser's message, the unknown command or option with the nearest
// valid one, and exit code 2 (bad input) as for every other input error. Help and --version
// print and exit 0.
int report_parse_error(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
  if (e.get_exit_code() == 0) return app.exit(e);
  const std::string hint = unknown_argument_hint(app, argc, argv);
  std::fprintf(stderr, "flexwave: error: %s\n", hint.empty() ? e.what() : hint.c_str());
  std::fprintf(stderr, "Run 'flexwave --help' or 'flexwave COMMAND --help' for the usage.\n");
  return 2;
}

// The exit code of the exception being handled, after printing it.
int report_current_exception() {
  try {
    throw;
  } catch (const flexwave::InputError& e) {
    std::fprintf(stderr, "flexwave: error: %s\n", e.what());
    return 2;
  } catch (const flexwave::NumericalError& e) {
    std::fprintf(stderr, "flexwave: numerical failure: %s\n", e.what());
    return 3;
  } catch (const flexwave::InternalError& e) {
    std::fprintf(stderr, "flexwave: %s (a bug of flexwave: please report it)\n", e.what());
    return 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flexwave: internal error: %s\n", e.what());
    return 4;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "flexwave: frequency-domain linear hydroelastic analysis of floating structures.\n"
      "Shell-FE dry modes, Green-function panel fluid solution, energy-conserving pressure "
      "transfer\n"
      "(LF-S), complete hydrostatic stiffness, RAOs, displacements and stresses."};
  app.set_version_flag("--version", std::string("flexwave ") + flexwave::kFlexwaveVersion);
  app.require_subcommand(1);
  CaseCommands commands;
  flexwave::RenderRequest rr;
  flexwave::CompareRequest cr;
  PrintCommands print;
  add_solve_commands(app, commands);
  add_inspect_commands(app, commands, rr, cr);
  add_print_commands(app, print);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return report_parse_error(app, e, argc, argv);
  }
  try {
    if (const std::string text = printed_text(print); !text.empty()) {
      std::fputs(text.c_str(), stdout);
      return 0;
    }
    return run_case_command(commands);
  } catch (...) {
    return report_current_exception();
  }
}
