// Timed run of the dry modal analysis: the 20 lowest modes of the barge shell model (bulkheads,
// massless plates) meshed to a target number of dofs, and optionally CalculiX on the same mesh
// (linear S4/S3 shells) for the ratio. One size per process, so that the peak memory is that
// size's.
//
//   build/bench/bench_modal --dofs 200000 [--ccx] [--modes 20]
//
// Prints one JSON line: dofs, element size, seconds of assembly and eigen solution, peak resident
// memory, and CalculiX's wall time and peak memory (measured with /usr/bin/time) when --ccx.
// bench/run_modal_bench.sh runs the sizes several times and reports medians.
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "BenchSupport.hpp"
#include "core/Log.hpp"
#include "core/generators/BargeGenerator.hpp"
#include "io/CalculixDeck.hpp"
#include "solver/structure/ModalAnalysis.hpp"

namespace {

using flexwave::bench::peak_rss_mb;

std::vector<flexwave::ShellSection> barge_sections(const flexwave::SurfaceMesh& m) {
  std::vector<flexwave::ShellSection> s(m.group_names.size(),
                                        flexwave::ShellSection{0.03048, 7.9e7, 0.3, 0.0});
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (m.group_names[i] == "deck") s[i].density = 30897.0;
    if (m.group_names[i] == "bottom") s[i].density = 10068.0;
  }
  return s;
}

// dofs of the model: 6 per mesh node and per quad centre.
long dof_count(const flexwave::SurfaceMesh& m) {
  long n = m.node_count();
  for (const auto& e : m.elements) n += e.is_triangle() ? 0 : 1;
  return 6 * n;
}

}  // namespace

int main(int argc, char** argv) {
  long target = 50000;
  int modes = 20;
  bool ccx = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--dofs" && i + 1 < argc)
      target = std::atol(argv[++i]);
    else if (a == "--modes" && i + 1 < argc)
      modes = std::atoi(argv[++i]);
    else if (a == "--ccx")
      ccx = true;
    else {
      std::fprintf(stderr, "usage: bench_modal --dofs N [--modes M] [--ccx]\n");
      return 2;
    }
  }
  // Element size for the target: the size on a fine log grid whose mesh has the dof count
  // nearest to the target (counts jump, as each bulkhead bay gets a whole number of cells).
  flexwave::BargeGeometry g;
  double h = 1.2192, best = 1e300;
  for (double t = 1.2192; t > 0.05; t *= 0.98) {
    const flexwave::SurfaceMesh trial = flexwave::generate_barge_structure(g, t);
    const double miss =
        std::abs(std::log(static_cast<double>(dof_count(trial)) / static_cast<double>(target)));
    if (miss < best) {
      best = miss;
      h = t;
    }
    if (dof_count(trial) > 2 * target) break;
  }
  const flexwave::SurfaceMesh mesh = flexwave::generate_barge_structure(g, h);
  const auto sections = barge_sections(mesh);

  flexwave::Stopwatch w_asm;
  const flexwave::ShellModel model = flexwave::assemble_shell_model(mesh, sections);
  const double t_asm = w_asm.seconds();
  flexwave::ModalOptions o;
  o.flexible_modes = modes - 6;
  o.reference_point = Eigen::Vector3d(-15.24, 0, -1.2192);
  flexwave::Stopwatch w_eig;
  const flexwave::ModalResult r = flexwave::run_modal_analysis(model, o);
  const double t_eig = w_eig.seconds();
  const double rss = peak_rss_mb();
  const double f7 = r.omega(6) / (2 * 3.14159265358979323846);
  const double f_last = r.omega(r.omega.size() - 1) / (2 * 3.14159265358979323846);

  double ccx_s = -1.0, ccx_mb = -1.0;
  if (ccx) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("flexwave-bench-ccx-" + std::to_string(target));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    {
      std::ofstream deck(dir / "model.inp");
      flexwave::CalculixDeckOptions co;
      co.modes = modes;
      co.quadratic = false;
      co.title = "flexwave benchmark: barge, linear shells";
      flexwave::write_calculix_frequency_deck(deck, mesh, sections, co);
    }
    const std::string cmd = "cd '" + dir.string() +
                            "' && /usr/bin/time -f '%e %M' -o time.txt ccx -i model > ccx.log 2>&1";
    if (std::system(cmd.c_str()) == 0) {
      std::ifstream t(dir / "time.txt");
      double kb = 0;
      t >> ccx_s >> kb;
      ccx_mb = kb / 1024.0;
    } else {
      std::fprintf(stderr, "ccx failed; see %s/ccx.log\n", dir.string().c_str());
    }
  }
  std::printf(
      "{\"dofs\": %d, \"element_size_m\": %.4f, \"modes\": %d, \"assembly_s\": %.3f, \"eigen_s\": "
      "%.3f, "
      "\"total_s\": %.3f, \"peak_rss_mb\": %.1f, \"f7_hz\": %.5f, \"f_last_hz\": %.5f, "
      "\"restarts\": %d, "
      "\"ccx_s\": %.3f, \"ccx_peak_rss_mb\": %.1f}\n",
      model.dof_count(), h, modes, t_asm, t_eig, t_asm + t_eig, rss, f7, f_last,
      r.summary.iterations, ccx_s, ccx_mb);
  return 0;
}
