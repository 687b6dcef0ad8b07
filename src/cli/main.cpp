// flexwave: frequency-domain linear hydroelastic analysis of floating structures.
// Only this file turns exceptions into exit codes: 0 ok, 1 a check failed, 2 bad input,
// 3 numerical failure, 4 internal error.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "core/Error.hpp"
#include "core/Version.hpp"
#include "io/CaseReader.hpp"
#include "io/CaseSchema.hpp"
#include "pipeline/CheckCommand.hpp"
#include "pipeline/CompareCommand.hpp"
#include "pipeline/DefaultCase.hpp"
#include "pipeline/HydroStage.hpp"
#include "pipeline/HydrostaticsStage.hpp"
#include "pipeline/Pipeline.hpp"
#include "pipeline/RenderCommand.hpp"
#include "pipeline/TransferStage.hpp"

namespace {

struct CaseArgs {
  std::string case_path;
  std::string out_dir;
  bool quiet = false;
};

void add_case_args(CLI::App* cmd, CaseArgs& a) {
  cmd->add_option(
      "CASE", a.case_path,
      "case directory (with case.toml) or .toml file; default: the embedded barge case");
  cmd->add_option("--out", a.out_dir, "write results into this directory instead of out/<case>/");
  cmd->add_flag("-q,--quiet", a.quiet, "no progress messages");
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

  CaseArgs run_args, modes_args, hydro_args, hydrostatics_args, render_args, check_args,
      transfer_args, compare_args;
  CLI::App* run = app.add_subcommand(
      "run",
      "run the whole pipeline on a case (no CASE: the embedded barge): dry modes, hydrostatic "
      "stiffness, transfer, fluid solution, response on the fluid and the structural path, "
      "images; into out/<case>/");
  add_case_args(run, run_args);
  CLI::App* modes = app.add_subcommand(
      "modes",
      "dry modal analysis: frequencies, mode shapes (CSV, VTU), modal stresses, mass, CoG, "
      "inertia and the weight/buoyancy check, into out/<case>/modes/");
  add_case_args(modes, modes_args);
  CLI::App* hydro = app.add_subcommand(
      "hydro",
      "rigid-body hydrodynamics on the fluid mesh alone: added mass, damping, exciting forces "
      "(pressure and Haskind), classical restoring, RAOs, into out/<case>/hydro/");
  add_case_args(hydro, hydro_args);
  CLI::App* hydrostatics = app.add_subcommand(
      "hydrostatics",
      "hydrostatic stiffness of a flexible structure on its modes (rigid and dry flexible): static "
      "equilibrium under weight and still-water pressure, K^p + K^g, C = Psi^T K Psi, the "
      "classical matrix, into out/<case>/hydrostatics/");
  add_case_args(hydrostatics, hydrostatics_args);
  CLI::App* transfer = app.add_subcommand(
      "transfer",
      "the transfer step alone: modes to the fluid mesh, and every pressure field back to the "
      "structure by pure smoothing, GF-S, GF-F and LF-S, with the generalized forces on both "
      "meshes, into out/<case>/transfer/");
  add_case_args(transfer, transfer_args);
  CLI::App* render = app.add_subcommand(
      "render",
      "pressure-contour image of one period and heading on the fluid mesh, the structural mesh or "
      "both side by side, into out/<case>/images/");
  add_case_args(render, render_args);
  flexwave::RenderRequest rr;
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
  CLI::App* compare = app.add_subcommand(
      "compare",
      "our results (out/<case>/response or hydro) against a reference (CSV of "
      "docs/REFERENCE_FORMAT.md, or WAMIT .1/.3/.4): differences.csv and overlay plots, into "
      "out/<case>/compare/");
  add_case_args(compare, compare_args);
  flexwave::CompareRequest cr;
  compare->add_option("--reference", cr.reference, "reference file (.csv, or a WAMIT .1/.3/.4)")
      ->required();
  compare->add_option("--results", cr.results, "auto, hydro or response")->capture_default_str();
  CLI::App* check = app.add_subcommand(
      "check",
      "validate a case without solving: fluid mesh (normals, waterline, closure, quality, panels "
      "per wavelength), structural mesh (connectivity, quality, sets), patch coverage, "
      "weight/buoyancy; print the effective settings; exit 1 when a check fails");
  add_case_args(check, check_args);
  CLI::App* show =
      app.add_subcommand("default-case", "print the embedded default case (a commented case.toml)");
  CLI::App* defaults = app.add_subcommand(
      "print-defaults", "print a commented case template with every key and its default");
  bool markdown = false;
  defaults->add_flag("--markdown", markdown,
                     "print the key tables of docs/CASE_FORMAT.md instead (from the same schema)");
  CLI::App* gens =
      app.add_subcommand("generators", "list the built-in mesh generators and their parameters");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  try {
    if (show->parsed()) {
      std::fputs(flexwave::default_case_toml().c_str(), stdout);
      return 0;
    }
    if (defaults->parsed()) {
      std::fputs(markdown ? flexwave::case_key_tables_markdown().c_str()
                          : flexwave::case_template().c_str(),
                 stdout);
      return 0;
    }
    if (gens->parsed()) {
      std::fputs(flexwave::describe_generators().c_str(), stdout);
      return 0;
    }
    CaseArgs& a = run->parsed()            ? run_args
                  : modes->parsed()        ? modes_args
                  : hydro->parsed()        ? hydro_args
                  : hydrostatics->parsed() ? hydrostatics_args
                  : transfer->parsed()     ? transfer_args
                  : render->parsed()       ? render_args
                  : compare->parsed()      ? compare_args
                                           : check_args;
    const flexwave::CaseSpec c = flexwave::load_case(a.case_path);
    flexwave::RunOptions opt;
    opt.out_dir = a.out_dir;
    opt.quiet = a.quiet;
    if (check->parsed()) return flexwave::run_check(c);
    if (hydro->parsed()) return flexwave::run_hydro(c, opt);
    if (hydrostatics->parsed()) return flexwave::run_hydrostatics(c, opt);
    if (transfer->parsed()) return flexwave::run_transfer(c, opt);
    if (render->parsed()) return flexwave::run_render(c, rr, opt);
    if (compare->parsed()) return flexwave::run_compare(c, cr, opt);
    return run->parsed() ? flexwave::run_all(c, opt) : flexwave::run_modes(c, opt);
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
