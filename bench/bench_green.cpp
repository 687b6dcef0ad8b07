// Timed evaluation of the wave part of the infinite-depth Green function (value + gradient):
// nanoseconds per call of flexwave::wave_green over a spread of nondimensional distances, the
// median of several runs, overall and per region of the fast algorithm; and per point of the
// batched form (wave_green_nondimensional on arrays of X, Y: F and F_X only).
//
//   build/bench/bench_green [--runs 9] [--points 65536]
//
// Prints the machine (kernel, OPENBLAS_CORETYPE) and one line per point set.
#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solver/fluid/DeepWaterKernel.hpp"

namespace {

struct PointSet {
  std::string name;
  std::vector<Eigen::Vector3d> p, q;
};

// Field and source points with K = 1, so that X = horizontal distance and Y = z + zeta, X drawn
// log-uniformly in [x_lo, x_hi] and a = -Y in [a_lo, a_hi].
PointSet make_points(const std::string& name, int n, double x_lo, double x_hi, double a_lo,
                     double a_hi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PointSet s{name, {}, {}};
  for (int i = 0; i < n; ++i) {
    const double x = x_lo * std::pow(x_hi / x_lo, u(rng));
    const double a = a_lo * std::pow(a_hi / a_lo, u(rng));
    const double angle = 2.0 * 3.141592653589793 * u(rng);
    const double zp = -a * u(rng);
    s.p.emplace_back(x * std::cos(angle), x * std::sin(angle), zp);
    s.q.emplace_back(0.0, 0.0, -a - zp);
  }
  return s;
}

// Panel-solver order: every field point against every source point of a mesh of the wetted
// surface of a 40 x 20 x 5 (1/K) box, K = 1 (a body of about 6 x 3 wavelengths), so that
// consecutive calls see neighbouring (X, Y).
PointSet make_box_sweep(int per_side) {
  std::vector<Eigen::Vector3d> nodes;
  const double length = 40.0, beam = 20.0, draft = 5.0;
  for (int i = 0; i < per_side; ++i) {
    for (int j = 0; j < per_side; ++j) {
      const double u = (i + 0.5) / per_side, w = (j + 0.5) / per_side;
      nodes.emplace_back(length * (u - 0.5), beam * (w - 0.5), -draft);  // bottom
      nodes.emplace_back(length * (u - 0.5), beam / 2, -draft * w);      // side
      nodes.emplace_back(length / 2, beam * (u - 0.5), -draft * w);      // end
    }
  }
  PointSet s{"box sweep (field x source, panel order)", {}, {}};
  for (const auto& p : nodes) {
    for (const auto& q : nodes) {
      if ((p - q).norm() == 0.0) continue;
      s.p.push_back(p);
      s.q.push_back(q);
    }
  }
  return s;
}

double time_once(const PointSet& s, double& sink) {
  const auto t0 = std::chrono::steady_clock::now();
  std::complex<double> acc = 0.0;
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    const flexwave::GreenValue g = flexwave::wave_green(s.p[i], s.q[i], 1.0);
    acc += g.value + g.gradient.x() + g.gradient.y() + g.gradient.z();
  }
  const auto t1 = std::chrono::steady_clock::now();
  sink += acc.real() + acc.imag();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() /
         static_cast<double>(s.p.size());
}

// The batched form (F and F_X at X = K R, Y = K (z + zeta), K = 1) in chunks of 256 points, as
// the panel solver calls it for its one-point pairs.
double time_batched(const PointSet& s, double& sink) {
  const Eigen::Index n = static_cast<Eigen::Index>(s.p.size());
  Eigen::ArrayXd x(n), y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = s.p[static_cast<std::size_t>(i)];
    const Eigen::Vector3d& q = s.q[static_cast<std::size_t>(i)];
    x(i) = std::hypot(p.x() - q.x(), p.y() - q.y());
    y(i) = p.z() + q.z();
  }
  constexpr Eigen::Index kChunk = 256;
  Eigen::ArrayXcd f(kChunk), f_x(kChunk);
  std::complex<double> acc = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (Eigen::Index start = 0; start < n; start += kChunk) {
    const Eigen::Index len = std::min(kChunk, n - start);
    flexwave::wave_green_nondimensional(x.segment(start, len), y.segment(start, len), f.head(len),
                                        f_x.head(len));
    acc += f.head(len).sum() + f_x.head(len).sum();
  }
  const auto t1 = std::chrono::steady_clock::now();
  sink += acc.real() + acc.imag();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(n);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 9, points = 65536;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--runs") == 0) runs = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--points") == 0) points = std::atoi(argv[i + 1]);
  }
  utsname un{};
  uname(&un);
  const char* core = std::getenv("OPENBLAS_CORETYPE");
  std::printf("kernel: %s %s %s; OPENBLAS_CORETYPE=%s\n", un.sysname, un.release, un.machine,
              core ? core : "(unset)");

  const auto t0 = std::chrono::steady_clock::now();
  (void)flexwave::wave_green_nondimensional(1.0, -1.0);  // builds the tables
  const auto t1 = std::chrono::steady_clock::now();
  std::printf("table construction: %.1f ms (first call)\n",
              std::chrono::duration<double, std::milli>(t1 - t0).count());

  const std::vector<PointSet> sets = {
      make_box_sweep(16),
      make_points("mixed   X in [1e-3, 100], -Y in [1e-3, 50]", points, 1e-3, 100.0, 1e-3, 50.0, 1),
      make_points("series  max(X,-Y) < 2^-9", points, 1e-5, 1.9e-3, 1e-5, 1.9e-3, 2),
      make_points("table   X in [0.01, 30], -Y in [0.01, 30]", points, 0.01, 30.0, 0.01, 30.0, 3),
      make_points("far     X in [32, 300], -Y in [1e-3, 30]", points, 32.0, 300.0, 1e-3, 30.0, 4),
      make_points("far     X in [1e-3, 30], -Y in [32, 100]", points, 1e-3, 30.0, 32.0, 100.0, 5),
  };
  double sink = 0.0;
  for (const PointSet& s : sets) {
    time_once(s, sink);  // warm-up
    std::vector<double> t;
    for (int r = 0; r < runs; ++r) t.push_back(time_once(s, sink));
    std::sort(t.begin(), t.end());
    std::printf("%-46s  median %6.1f ns/eval  (min %6.1f, max %6.1f, %d runs of %zu)\n",
                s.name.c_str(), t[t.size() / 2], t.front(), t.back(), runs, s.p.size());
    time_batched(s, sink);
    t.clear();
    for (int r = 0; r < runs; ++r) t.push_back(time_batched(s, sink));
    std::sort(t.begin(), t.end());
    std::printf("%-46s  median %6.1f ns/eval  (min %6.1f, max %6.1f)\n", "  batched (F, F_X)",
                t[t.size() / 2], t.front(), t.back());
  }
  std::printf("(checksum %g)\n", sink);
  return 0;
}
