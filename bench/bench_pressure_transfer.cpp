// Timed transfer of many pressure fields through one factorised LF-S system (issue 5's benchmark,
// docs/PERFORMANCE.md): the case's dry modes and transfers are set up once (not timed here beyond
// their own log lines), then --fields smooth complex fields on the fluid panels (plane waves of
// several wavenumbers and headings times e^{kz}) go to the structure, all in one apply() call and
// in batches of --batch (the fields of one frequency), --repeat times each. Prints JSON lines.
//
//   build/bench/bench_pressure_transfer [CASE (default cases/barge)] [--fields 1000]
//       [--batch 14] [--repeat 3]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "BenchSupport.hpp"
#include "io/CaseReader.hpp"
#include "pipeline/ModesStage.hpp"
#include "pipeline/TransferSetup.hpp"

namespace {

using flexwave::bench::median;
using flexwave::bench::peak_rss_mb;

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path case_dir = "cases/barge";
  int fields = 1000, batch = 14, repeat = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--fields" && i + 1 < argc)
      fields = std::max(1, std::atoi(argv[++i]));
    else if (a == "--batch" && i + 1 < argc)
      batch = std::max(1, std::atoi(argv[++i]));
    else if (a == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else if (!a.empty() && a[0] != '-')
      case_dir = a;
    else {
      std::fprintf(stderr,
                   "usage: bench_pressure_transfer [CASE] [--fields N] [--batch B] [--repeat R]\n");
      return 2;
    }
  }
  const flexwave::CaseSpec c = flexwave::read_case(case_dir);
  flexwave::Log log(true);
  flexwave::ModesStageOptions mo;
  mo.write_mode_shapes = false;
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "flexwave-bench-pressure-transfer";
  std::filesystem::create_directories(out);
  auto t0 = std::chrono::steady_clock::now();
  const flexwave::ModesOutcome m = flexwave::run_modes_stage(c, out, log, mo);
  const double t_modes =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t0 = std::chrono::steady_clock::now();
  const flexwave::TransferSetup setup = flexwave::build_transfers(c, m, log);
  const double t_setup =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double rss_setup = peak_rss_mb();

  // Smooth fields: e^{k z} e^{i k (x cos b + y sin b)}, k from 0.02 to 2 1/m, b over the circle.
  const flexwave::SurfaceMesh& fluid = setup.fluid;
  const int np = fluid.element_count();
  Eigen::MatrixXcd p(np, fields);
  for (int f = 0; f < fields; ++f) {
    const double k = 0.02 + 1.98 * (f % 50) / 49.0;
    const double b = 2.0 * M_PI * (f / 50) / std::max(1, (fields + 49) / 50);
    for (int e = 0; e < np; ++e) {
      const Eigen::Vector3d x = fluid.element_centroid(e);
      p(e, f) =
          1e4 * std::exp(k * x.z()) *
          std::exp(std::complex<double>(0.0, k * (x.x() * std::cos(b) + x.y() * std::sin(b))));
    }
  }
  std::vector<double> t_all, t_batches;
  double mismatch = 0.0;
  for (int r = 0; r < repeat; ++r) {
    t0 = std::chrono::steady_clock::now();
    const flexwave::PressureMappingResult all = setup.pressure->apply(p);
    t_all.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    mismatch = all.work_mismatch.maxCoeff();
    t0 = std::chrono::steady_clock::now();
    for (int f = 0; f < fields; f += batch) {
      const int nb = std::min(batch, fields - f);
      const flexwave::PressureMappingResult part = setup.pressure->apply(p.middleCols(f, nb));
      if (part.structure_forces.cols() != nb) return 3;
    }
    t_batches.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::printf(
      "{\"case\": \"%s\", \"panels\": %d, \"structural_nodes\": %d, \"modes\": %d, \"fields\": %d, "
      "\"modes_s\": %.2f, \"transfer_setup_s\": %.2f, \"all_at_once_s\": %.3f, \"batch\": %d, "
      "\"in_batches_s\": %.3f, \"per_field_ms\": %.3f, \"worst_work_mismatch\": %.3g, "
      "\"peak_rss_setup_mb\": %.0f, \"peak_rss_mb\": %.0f, \"repeat\": %d}\n",
      c.name.c_str(), np, m.model.mesh.node_count(), static_cast<int>(setup.mode_normals.cols()),
      fields, t_modes, t_setup, median(t_all), batch, median(t_batches),
      1e3 * median(t_all) / fields, mismatch, rss_setup, peak_rss_mb(), repeat);
  return 0;
}
