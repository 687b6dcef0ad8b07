// Timed run of the fluid solver at one frequency (docs/PERFORMANCE.md, issue 3): a hemisphere of
// radius 1 m with n_longitude = 2 n_latitude (about --panels panels), K a = 1. Per run: the
// PanelSolver constructor (frequency-independent Rankine matrices), then one solve() with the 6
// rigid modes and 4 headings (assembly, factorisation, right-hand sides), then the bare LAPACK LU
// (LAPACKE_zgetrf) of a random well-conditioned complex matrix of the same size, in the same
// process with the same threads. Prints one JSON line per run and one with the medians; next to
// the wall times, the process CPU seconds of solve() and of the bare LU and the load average,
// since the machine is shared (docs/PERFORMANCE.md).
//
//   build/bench/bench_panel_solver --panels 4000 [--repeat 3] [--rotate 0.1234] [--lid]
//       [--lid-rings 0] [--no-symmetry] [--no-lu] [--double-lu] [--ka 1] [--profile]
//
// --rotate: angle (rad) by which the hemisphere's nodes are turned about z; the default 0.1234
// (irrational against the panel spacing) leaves no plane of symmetry, 0 keeps the planes y = 0
// and x = 0. --no-symmetry (only when PanelOptions has use_symmetry) turns their use off.
// --double-lu: the solver's factorisation in double precision (zgetrf) instead of its default,
// single precision with refinement in double (PanelOptions::mixed_precision_lu).
// --profile: counts the wave-part quadrature points per tier (one-point, far rule, subdivided)
// as PanelSolver chooses them and times wave_green on a sample of those very point pairs, one
// thread, to split the assembly into Green-function work and the rest.
#include <dlfcn.h>
#include <lapacke.h>
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "BenchSupport.hpp"
#include "core/generators/HemisphereGenerator.hpp"
#include "solver/fluid/DeepWaterKernel.hpp"
#include "solver/fluid/InteriorLid.hpp"
#include "solver/fluid/PanelMesh.hpp"
#include "solver/fluid/PanelSolver.hpp"

namespace {

using flexwave::bench::median;
using flexwave::bench::peak_rss_mb;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU seconds of the whole process (all threads, OpenBLAS's spinning workers included): against
// the wall time it tells how much of the machine the run got while other jobs ran.
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double load_average() {
  double l[1] = {0.0};
  return getloadavg(l, 1) == 1 ? l[0] : -1.0;
}

// OpenBLAS's own report of its kernel and threads, looked up at run time so that the bench also
// links against another BLAS (then: the OPENBLAS_CORETYPE variable, if any).
std::string blas_core() {
  using Fn = char* (*)();
  if (auto f = reinterpret_cast<Fn>(dlsym(RTLD_DEFAULT, "openblas_get_corename"))) return f();
  const char* env = std::getenv("OPENBLAS_CORETYPE");
  return std::string("unknown (OPENBLAS_CORETYPE=") + (env ? env : "unset") + ")";
}
int blas_threads() {
  using Fn = int (*)();
  if (auto f = reinterpret_cast<Fn>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"))) return f();
  return -1;
}

// The solver's own account of the planes it uses, where this version of PanelSolver has one.
template <class S>
std::string symmetry_in_use(const S& solver) {
  if constexpr (requires { solver.symmetry_description(); })
    return solver.symmetry_description();
  else
    return "n/a";
}

// PanelOptions::use_symmetry, where this version of PanelSolver has it.
template <class O>
bool set_symmetry(O& o, bool on) {
  if constexpr (requires { o.use_symmetry; }) {
    o.use_symmetry = on;
    return true;
  } else {
    return false;
  }
}

// Seconds of LAPACKE_zgetrf on an n x n matrix with entries uniform in the unit square (real and
// imaginary parts in [-1, 1]) plus 2 sqrt(n) on the diagonal: condition number O(1), partial
// pivoting still searches every column.
// norm_seconds, gecon_seconds: the 1-norm by std::abs and LAPACKE_zgecon afterwards (what
// ComplexLu adds to zgetrf for the summary's condition estimate), not in the returned time.
double bare_lu_seconds(int n, unsigned seed, double& cpu_seconds, double& norm_seconds,
                       double& gecon_seconds) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXcd a(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) a(i, j) = {u(rng), u(rng)};
  a.diagonal().array() += 2.0 * std::sqrt(static_cast<double>(n));
  std::vector<lapack_int> piv(static_cast<std::size_t>(n));
  const double c0 = process_cpu_seconds();
  const auto t0 = Clock::now();
  const lapack_int info = LAPACKE_zgetrf(
      LAPACK_COL_MAJOR, n, n, reinterpret_cast<lapack_complex_double*>(a.data()), n, piv.data());
  const double t = seconds_since(t0);
  cpu_seconds = process_cpu_seconds() - c0;
  auto t1 = Clock::now();
  const double anorm = a.cwiseAbs().colwise().sum().maxCoeff();  // of the factors: same cost
  norm_seconds = seconds_since(t1);
  t1 = Clock::now();
  double rcond = 0.0;
  LAPACKE_zgecon(LAPACK_COL_MAJOR, '1', n, reinterpret_cast<const lapack_complex_double*>(a.data()),
                 n, anorm, &rcond);
  gecon_seconds = seconds_since(t1);
  if (info != 0) std::fprintf(stderr, "bare zgetrf: info %d\n", static_cast<int>(info));
  return t;
}

// Wave-part work of one assembly, by the rule PanelSolver::solve applies to each pair (i, j):
// the centroid beyond far_factor diameters (if K d <= one_point_max_kd), the panel's far rule
// beyond near_factor, else the subdivided rule. Plus the measured single-thread cost of
// wave_green on a random sample of the pairs, in the tiers' proportions.
struct Profile {
  double pairs_one = 0, pairs_far = 0, pairs_near = 0;  // pairs per tier
  // One-point pairs (i, j) whose transpose (j, i) is one-point too: G_w(c_i, c_j) = G_w(c_j, c_i)
  // (it depends on the horizontal distance and z + zeta only), so one call could serve both.
  double pairs_one_both = 0;
  double evals = 0;        // wave_green calls in all
  double ns_per_eval = 0;  // one thread, sampled pairs
};

Profile profile_assembly(const std::vector<flexwave::PanelGeometry>& panels,
                         const flexwave::PanelOptions& o, double k) {
  Profile pr;
  const int nt = static_cast<int>(panels.size());
  const int n_near = 4 * o.near_subdivision * o.near_subdivision;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> sp, sq;  // sampled (field, source) points
  const double keep = std::min(1.0, 400000.0 / (static_cast<double>(nt) * nt));
  for (int i = 0; i < nt; ++i) {
    const Eigen::Vector3d x = panels[static_cast<std::size_t>(i)].centroid;
    for (int j = 0; j < nt; ++j) {
      const flexwave::PanelGeometry& p = panels[static_cast<std::size_t>(j)];
      const double dist = (x - p.centroid).norm() / p.diameter;
      int m;
      if (dist > o.far_factor && k * p.diameter <= o.one_point_max_kd) {
        pr.pairs_one += 1;
        const double di = panels[static_cast<std::size_t>(i)].diameter;
        if ((x - p.centroid).norm() / di > o.far_factor && k * di <= o.one_point_max_kd)
          pr.pairs_one_both += 1;
        m = 1;
      } else if (dist > o.near_factor) {
        pr.pairs_far += 1;
        m = p.n_far;
      } else {
        pr.pairs_near += 1;
        m = n_near;
      }
      pr.evals += m;
      if (u(rng) < keep) {
        // A source point of the rule actually used (the centroid stands for the others: the
        // cost of wave_green depends on the point pair's region, not on the weight).
        sp.push_back(x);
        sq.push_back(m == 1 ? p.centroid : p.far_points[0]);
        for (int r = 1; r < m; ++r) {  // the pair's other points, same region
          sp.push_back(x);
          sq.push_back(p.far_points[static_cast<std::size_t>(r % std::max(1, p.n_far))]);
        }
      }
    }
  }
  std::complex<double> sink = 0.0;
  std::vector<double> ns;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = Clock::now();
    for (std::size_t s = 0; s < sp.size(); ++s) {
      const flexwave::GreenValue g = flexwave::wave_green(sp[s], sq[s], k);
      sink += g.value + g.gradient.z();
    }
    ns.push_back(seconds_since(t0) * 1e9 / static_cast<double>(sp.size()));
  }
  pr.ns_per_eval = median(ns);
  if (std::abs(sink) < 0) std::printf("%g\n", sink.real());
  return pr;
}

}  // namespace

int main(int argc, char** argv) {
  int target = 4000, repeat = 3, lid_rings = 0;
  double rotate = 0.1234, ka = 1.0;
  bool lid = false, no_symmetry = false, profile = false, lu = true, double_lu = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--panels" && i + 1 < argc)
      target = std::atoi(argv[++i]);
    else if (a == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--rotate" && i + 1 < argc)
      rotate = std::atof(argv[++i]);
    else if (a == "--ka" && i + 1 < argc)
      ka = std::atof(argv[++i]);
    else if (a == "--lid")
      lid = true;
    else if (a == "--lid-rings" && i + 1 < argc) {
      lid = true;
      lid_rings = std::atoi(argv[++i]);
    } else if (a == "--no-symmetry")
      no_symmetry = true;
    else if (a == "--no-lu")
      lu = false;
    else if (a == "--double-lu")
      double_lu = true;
    else if (a == "--profile")
      profile = true;
    else {
      std::fprintf(
          stderr,
          "usage: bench_panel_solver --panels N [--repeat R] [--rotate RAD] [--lid] "
          "[--lid-rings L] [--no-symmetry] [--no-lu] [--double-lu] [--ka KA] [--profile]\n");
      return 2;
    }
  }

  // Hemisphere R = 1, n_longitude = 2 n_latitude: 2 n_latitude^2 panels, the nearest to target
  // with n_latitude even (n_longitude a multiple of 4: unrotated, the mesh is then its own
  // mirror image in both y = 0 and x = 0, with no panel on a plane).
  const int n_lat = std::max(2, 2 * static_cast<int>(std::lround(std::sqrt(target / 2.0) / 2.0)));
  flexwave::SurfaceMesh s =
      flexwave::generate_hemisphere_surface(flexwave::HemisphereGeometry{1.0}, 2 * n_lat, n_lat);
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(rotate, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.nodes = (s.nodes * rz.transpose()).eval();
  const flexwave::PanelMesh mesh0 = flexwave::make_panel_mesh(s, "hemisphere");
  const int n = mesh0.panel_count();
  const bool sym_y = flexwave::has_symmetry_plane(mesh0, 0, 1e-9);
  const bool sym_x = flexwave::has_symmetry_plane(mesh0, 1, 1e-9);

  flexwave::PanelOptions o;
  o.mixed_precision_lu = !double_lu;
  const bool has_sym_option = set_symmetry(o, !no_symmetry);
  if (no_symmetry && !has_sym_option)
    std::fprintf(stderr, "note: this PanelOptions has no use_symmetry; --no-symmetry ignored\n");
  const bool symmetry_on = has_sym_option && !no_symmetry;
  const double k = ka / 1.0, omega = std::sqrt(o.gravity * k);
  const std::vector<double> headings = {0.0, 0.25 * M_PI, 0.5 * M_PI, 0.75 * M_PI};

  std::printf(
      "# hemisphere R = 1 m, %d x %d -> %d panels, rotate %.4f rad, planes y=0 %s x=0 %s, "
      "symmetry option %s; K a = %.3g (omega %.4f rad/s); 6 modes + %zu headings\n",
      2 * n_lat, n_lat, n, rotate, sym_y ? "yes" : "no", sym_x ? "yes" : "no",
      has_sym_option ? (symmetry_on ? "on" : "off") : "absent", ka, omega, headings.size());
  std::printf("# OpenMP threads %d, OpenBLAS core %s, OpenBLAS threads %d, OPENBLAS_CORETYPE=%s\n",
              omp_get_max_threads(), blas_core().c_str(), blas_threads(),
              std::getenv("OPENBLAS_CORETYPE") ? std::getenv("OPENBLAS_CORETYPE") : "unset");
  // The Green function's tables are built on first use, once per process (not per frequency).
  {
    const auto t0 = Clock::now();
    (void)flexwave::wave_green(Eigen::Vector3d(0.3, 0.0, -0.2), Eigen::Vector3d(0.0, 0.1, -0.4), k);
    std::printf("# Green-function tables built in %.3f s (once per process, not timed below)\n",
                seconds_since(t0));
  }
  std::fflush(stdout);

  std::vector<double> t_pre, t_asm, t_fac, t_sol, t_tot, t_lu, c_tot, c_lu, t_norm, t_gecon, loads;
  double rss_solver = 0.0;
  int n_lid = 0;
  std::string planes_used;
  for (int r = 0; r < repeat; ++r) {
    {
      flexwave::PanelMesh mesh = mesh0;
      std::vector<flexwave::PanelGeometry> lid_panels;
      if (lid) lid_panels = flexwave::make_interior_lid(mesh, lid_rings);
      n_lid = static_cast<int>(lid_panels.size());
      auto t0 = Clock::now();
      const flexwave::PanelSolver solver(std::move(mesh), o, std::move(lid_panels));
      t_pre.push_back(seconds_since(t0));
      const Eigen::MatrixXd modes = solver.rigid_mode_normals(Eigen::Vector3d::Zero());
      loads.push_back(load_average());
      t0 = Clock::now();
      const double c0 = process_cpu_seconds();
      const flexwave::FrequencyResult fr = solver.solve(omega, modes, headings);
      t_tot.push_back(seconds_since(t0));
      c_tot.push_back(process_cpu_seconds() - c0);
      t_asm.push_back(fr.seconds_assembly);
      t_fac.push_back(fr.seconds_factorisation);
      t_sol.push_back(fr.seconds_solution);
      rss_solver = std::max(rss_solver, peak_rss_mb());
      if (r == 0) planes_used = symmetry_in_use(solver);
      if (r == 0)
        std::printf(
            "# check: A33 = %.9g kg, B33 = %.9g N s/m, rcond %.3g; LU %s, refinement sweeps %d, "
            "double fall-backs %d\n",
            fr.added_mass(2, 2), fr.damping(2, 2), fr.reciprocal_condition,
            double_lu ? "double" : "mixed", fr.refinement_sweeps, fr.double_factorisations);
    }
    double lu_cpu = 0.0, norm = 0.0, gecon = 0.0;
    t_lu.push_back(lu ? bare_lu_seconds(n, 1234u + static_cast<unsigned>(r), lu_cpu, norm, gecon)
                      : 0.0);
    c_lu.push_back(lu_cpu);
    t_norm.push_back(norm);
    t_gecon.push_back(gecon);
    std::printf(
        "{\"run\": %d, \"panels\": %d, \"lid_panels\": %d, \"precompute_s\": %.3f, "
        "\"assembly_s\": %.3f, \"factorisation_s\": %.3f, \"solution_s\": %.3f, "
        "\"total_s\": %.3f, \"bare_lu_s\": %.3f, \"norm_s\": %.3f, \"gecon_s\": %.3f, "
        "\"total_cpu_s\": %.3f, "
        "\"bare_lu_cpu_s\": %.3f, \"load\": %.2f, \"peak_rss_mb\": %.0f}\n",
        r + 1, n, n_lid, t_pre.back(), t_asm.back(), t_fac.back(), t_sol.back(), t_tot.back(),
        t_lu.back(), t_norm.back(), t_gecon.back(), c_tot.back(), c_lu.back(), loads.back(),
        peak_rss_mb());
    std::fflush(stdout);
  }
  const double lu_med = median(t_lu), tot_med = median(t_tot);
  std::printf(
      "{\"median_of\": %d, \"panels\": %d, \"lid_panels\": %d, \"symmetry\": \"%s\", "
      "\"planes_used\": \"%s\", \"precompute_s\": %.3f, \"assembly_s\": %.3f, \"factorisation_s\": "
      "%.3f, "
      "\"solution_s\": %.3f, \"total_s\": %.3f, \"bare_lu_s\": %.3f, \"total_over_lu\": %.2f, "
      "\"norm_s\": %.3f, \"gecon_s\": %.3f, \"total_cpu_s\": %.3f, \"bare_lu_cpu_s\": %.3f, "
      "\"load\": %.2f, "
      "\"solver_peak_rss_mb\": %.0f, \"omp_threads\": %d, \"blas_core\": \"%s\", \"lu\": \"%s\"}\n",
      repeat, n, n_lid, has_sym_option ? (symmetry_on ? "on" : "off") : "absent",
      planes_used.c_str(), median(t_pre), median(t_asm), median(t_fac), median(t_sol), tot_med,
      lu_med, lu_med > 0 ? tot_med / lu_med : 0.0, median(t_norm), median(t_gecon), median(c_tot),
      median(c_lu), median(loads), rss_solver, omp_get_max_threads(), blas_core().c_str(),
      double_lu ? "double" : "mixed");

  if (profile) {
    std::vector<flexwave::PanelGeometry> all = mesh0.panels;
    if (lid) {
      const std::vector<flexwave::PanelGeometry> l = flexwave::make_interior_lid(mesh0, lid_rings);
      all.insert(all.end(), l.begin(), l.end());
    }
    const Profile p = profile_assembly(all, o, k);
    const double pairs = p.pairs_one + p.pairs_far + p.pairs_near;
    const double green_cpu = p.evals * p.ns_per_eval * 1e-9;
    std::printf(
        "{\"profile\": true, \"pairs\": %.0f, \"one_point_share\": %.4f, "
        "\"one_point_reciprocal_share\": %.4f, \"far_rule_share\": "
        "%.4f, \"near_share\": %.4f, \"green_evals\": %.0f, \"evals_per_pair\": %.3f, "
        "\"near_evals_share\": %.3f, \"ns_per_eval_1thread\": %.1f, "
        "\"green_cpu_s\": %.3f, \"green_wall_s_at_threads\": %.3f, \"assembly_wall_s\": %.3f}\n",
        pairs, p.pairs_one / pairs, p.pairs_one_both / pairs, p.pairs_far / pairs,
        p.pairs_near / pairs, p.evals, p.evals / pairs,
        p.pairs_near * 4 * o.near_subdivision * o.near_subdivision / p.evals, p.ns_per_eval,
        green_cpu, green_cpu / omp_get_max_threads(), median(t_asm));
  }
  return 0;
}
