#include "solver/fluid/PanelSolver.hpp"

#include <omp.h>
#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "core/Error.hpp"
#include "solver/fluid/RankineIntegrals.hpp"
#include "solver/linalg/ComplexLu.hpp"

namespace flexwave {
namespace {

constexpr double kPi = 3.14159265358979323846;
using cd = std::complex<double>;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Character chi_c(e) = (-1)^popcount(c & e) of symmetry class c at group element e.
double chi(int c, int e) { return (std::popcount(static_cast<unsigned>(c & e)) & 1) ? -1.0 : 1.0; }

// Throws InputError for a frequency omega (rad/s) that is not positive and finite, or mode
// normal velocities with other than n (panels) rows.
void check_frequency_and_modes(double omega, const Eigen::MatrixXd& mode_normals, int n) {
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw InputError("fluid solver",
                     "frequency " + std::to_string(omega) + " rad/s is not positive",
                     "give periods > 0");
  if (mode_normals.rows() != n)
    throw InputError("fluid solver", "mode normal velocities have " +
                                         std::to_string(mode_normals.rows()) + " rows for " +
                                         std::to_string(n) + " panels");
}

// Gauss-Legendre 2-point nodes on [0, 1].
constexpr double kG2[2] = {0.5 - 0.28867513459481287, 0.5 + 0.28867513459481287};

// A bilinear (quadrilateral) or collapsed (triangle) map of the flat panel, subdivided m x m,
// 2 x 2 Gauss points per sub-cell; weights are the exact Jacobians.
void subdivided_rule(const PanelGeometry& p, int m, std::vector<Eigen::Vector3d>& pts,
                     std::vector<double>& w) {
  const Eigen::Vector3d a = p.vertices[0], b = p.vertices[1], c = p.vertices[2];
  const Eigen::Vector3d d =
      p.n_vertices == 4 ? p.vertices[3] : p.vertices[0];  // triangle: d = a (collapsed edge)
  for (int iu = 0; iu < m; ++iu)
    for (int iv = 0; iv < m; ++iv)
      for (double gu : kG2)
        for (double gv : kG2) {
          const double u = (iu + gu) / m, v = (iv + gv) / m;
          const Eigen::Vector3d x =
              (1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * c + (1 - u) * v * d;
          const Eigen::Vector3d xu = (1 - v) * (b - a) + v * (c - d);
          const Eigen::Vector3d xv = (1 - u) * (d - a) + u * (c - b);
          pts.push_back(x);
          w.push_back(xu.cross(xv).norm() * 0.25 / (m * m));
        }
}

// Ask for transparent huge pages for a large matrix before its first touch (Linux, THP in
// "madvise" mode): the first touch of A at N = 4000 (240 MB) otherwise takes some 60 000 page
// faults, and zgetrf sees fewer TLB misses. Only advice: nothing changes if the kernel declines.
void advise_huge_pages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t kMinBytes = std::size_t{8} << 20;
  if (bytes < kMinBytes) return;
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / page * page;
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace

void PanelOptions::validate() const {
  if (!(water_density > 0.0)) throw InputError("panel options", "water_density must be > 0");
  if (!(gravity > 0.0)) throw InputError("panel options", "gravity must be > 0");
  if (!(near_factor > 0.0 && far_factor >= near_factor))
    throw InputError("panel options", "need 0 < near_factor <= far_factor");
  if (near_subdivision < 1 || near_subdivision > 16)
    throw InputError("panel options", "near_subdivision outside 1..16");
  if (!(one_point_max_kd >= 0.0))
    throw InputError("panel options", "one_point_max_kd must be >= 0");
  if (!(lid_self != 0.0) || !std::isfinite(lid_self))
    throw InputError("panel options", "lid_self must be finite and non-zero");
  if (!(rankine_far_factor >= 2.0))
    throw InputError("panel options", "rankine_far_factor must be >= 2");
  if (!green_function) throw InputError("panel options", "no Green function");
}

PanelSolver::PanelSolver(PanelMesh mesh, PanelOptions options, std::vector<PanelGeometry> lid)
    : mesh_(std::move(mesh)), options_(options) {
  options_.validate();
  all_panels_ = mesh_.panels;
  n_lid_ = static_cast<int>(lid.size());
  all_panels_.insert(all_panels_.end(), lid.begin(), lid.end());
  const int n = static_cast<int>(all_panels_.size());
  quadrature_.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const PanelGeometry& p = all_panels_[static_cast<std::size_t>(j)];
    Quadrature& q = quadrature_[static_cast<std::size_t>(j)];
    subdivided_rule(p, options_.near_subdivision, q.near_points, q.near_weights);
    for (int k = 0; k < p.n_far; ++k) {
      q.far_points.push_back(p.far_points[static_cast<std::size_t>(k)]);
      q.far_weights.push_back(p.far_weights[static_cast<std::size_t>(k)]);
    }
  }
  find_symmetry();
  // Rankine parts: 1/r (panel j at x_i) and the images s_m / r_m (panel j at the images
  // x_m = (x, y, z_sign (z - z_offset)) of x_i, GreenFunction.hpp), at the representatives'
  // collocation points only.
  const std::vector<RankineImage> images = options_.green_function->rankine_images();
  const int nr = static_cast<int>(reps_.size());
  rankine_source_.resize(nr, n);
  rankine_dipole_.resize(nr, n);
  const double far = options_.rankine_far_factor;
#pragma omp parallel for schedule(dynamic, 16)
  for (int ri = 0; ri < nr; ++ri) {
    const Eigen::Vector3d x = all_panels_[static_cast<std::size_t>(reps_[ri])].centroid;
    for (int j = 0; j < n; ++j) {
      const RankineIntegrals direct =
          rankine_integrals(all_panels_[static_cast<std::size_t>(j)], x, far);
      rankine_source_(ri, j) = direct.source;
      rankine_dipole_(ri, j) = direct.dipole;
    }
    for (const RankineImage& m : images) {
      const Eigen::Vector3d xm(x.x(), x.y(), m.z_sign * (x.z() - m.z_offset));
      for (int j = 0; j < n; ++j) {
        const RankineIntegrals image =
            rankine_integrals(all_panels_[static_cast<std::size_t>(j)], xm, far);
        rankine_source_(ri, j) += m.strength * image.source;
        rankine_dipole_(ri, j) += m.strength * image.dipole;
      }
    }
  }
}

void PanelSolver::find_symmetry() {
  const int n = static_cast<int>(all_panels_.size()), nb = mesh_.panel_count();
  const double tol = 1e-6 * std::max(mesh_.body_size, 1e-300);
  std::vector<std::vector<int>> maps;
  planes_.clear();
  if (options_.use_symmetry) {
    for (int axis = 0; axis < 2; ++axis) {
      std::vector<int> m = mirror_panel_map(all_panels_, axis, tol);
      bool ok = !m.empty();
      for (int i = 0; ok && i < n; ++i) ok = m[i] != i && ((m[i] < nb) == (i < nb));
      if (!ok) continue;
      // With two planes every orbit must have four distinct members (no panel its own image
      // under the half turn about the z axis either).
      if (maps.size() == 1)
        for (int i = 0; ok && i < n; ++i) ok = m[maps[0][i]] != i;
      if (!ok) continue;
      planes_.push_back(axis);
      maps.push_back(std::move(m));
    }
  }
  group_size_ = 1 << planes_.size();
  rep_of_.assign(n, -1);
  elem_of_.assign(n, -1);
  reps_.clear();
  image_.clear();
  // Body representatives first, then the lid's.
  for (int pass = 0; pass < 2; ++pass)
    for (int p = pass == 0 ? 0 : nb; p < (pass == 0 ? nb : n); ++p) {
      if (rep_of_[p] >= 0) continue;
      const int r = static_cast<int>(reps_.size());
      reps_.push_back(p);
      for (int e = 0; e < group_size_; ++e) {
        int q = p;
        for (std::size_t k = 0; k < planes_.size(); ++k)
          if (e & (1 << k)) q = maps[k][q];
        rep_of_[q] = r;
        elem_of_[q] = e;
        image_.push_back(q);
      }
      if (pass == 0) n_body_reps_ = r + 1;
    }
}

std::string PanelSolver::symmetry_description() const {
  if (planes_.empty()) return "none";
  std::string d;
  for (std::size_t k = 0; k < planes_.size(); ++k)
    d += (k ? " and " : "") + std::string(planes_[k] == 0 ? "y = 0" : "x = 0");
  return d;
}

Eigen::MatrixXd PanelSolver::rigid_mode_normals(const Eigen::Vector3d& origin) const {
  const int n = mesh_.panel_count();
  Eigen::MatrixXd v(n, 6);
  for (int i = 0; i < n; ++i) {
    const PanelGeometry& p = mesh_.panels[static_cast<std::size_t>(i)];
    v.block<1, 3>(i, 0) = p.normal.transpose();
    v.block<1, 3>(i, 3) = (p.centroid - origin).cross(p.normal).transpose();
  }
  return v;
}

// Wave part of S and D of panel j at the field point x: the subdivided near rule within
// near_factor diameters, the panel's far rule within far_factor (or where the panel is long
// against the wave), the centroid beyond.
void PanelSolver::wave_part(const Eigen::Vector3d& x, int j, const FrequencyGreenFunction& green,
                            std::complex<double>& sw, std::complex<double>& dw) const {
  const PanelGeometry& p = all_panels_[static_cast<std::size_t>(j)];
  const Quadrature& q = quadrature_[static_cast<std::size_t>(j)];
  const double dist = (x - p.centroid).norm() / p.diameter;
  sw = 0.0;
  dw = 0.0;
  if (!green.has_wave_part()) return;
  if (dist > options_.far_factor && green.wavenumber() * p.diameter <= options_.one_point_max_kd) {
    const WavePartValue v = green.wave_part(x, p.centroid);
    const Eigen::Vector3cd& gs = v.source_gradient;
    sw += p.area * v.value;
    dw += p.area * (gs.x() * p.normal.x() + gs.y() * p.normal.y() + gs.z() * p.normal.z());
    return;
  }
  // The panel's far or subdivided near rule: all its points in one call.
  const bool far = dist > options_.near_factor;
  green.wave_part_integrals(x, far ? q.far_points : q.near_points,
                            far ? q.far_weights : q.near_weights, p.normal, sw, dw);
}

// The work space of one thread of assemble_without_symmetry: the frequency's constants (whether
// the Green function has a wave part, the wavenumber k, the free-surface parameter nu) and the
// shared one-point pairs of a row, waiting for their wave part in one batched call (horizontal
// distance h, source depth zeta; the results value, radial, dz, dzeta).
struct PanelSolver::RowWork {
  bool waves;
  double k, nu;
  static constexpr int kSize = 256;
  std::vector<int> j = std::vector<int>(kSize);
  Eigen::ArrayXd h = Eigen::ArrayXd(kSize), zeta = Eigen::ArrayXd(kSize);
  Eigen::ArrayXcd value = Eigen::ArrayXcd(kSize), radial = Eigen::ArrayXcd(kSize),
                  dz = Eigen::ArrayXcd(kSize), dzeta = Eigen::ArrayXcd(kSize);
  int count = 0;
};

// No symmetry (reps = all panels in order): A^T and S V in one pass. A pair whose wave part takes
// the one-point rule both ways is evaluated once for (i, j) and (j, i): by reciprocity
// G_w(x_j, c_i) = G_w(x_i, c_j), and the source-point gradient of the one is the field-point
// gradient of the other (FrequencyGreenFunction.hpp). Each entry is written by one thread (the
// pair's smaller index for the shared pairs, the row's otherwise); S V is summed per thread.
void PanelSolver::assemble_without_symmetry(const FrequencyGreenFunction& green,
                                            const Eigen::MatrixXcd& vt, Eigen::MatrixXcd& at,
                                            Eigen::MatrixXcd& rhs) const {
  const int nt = mesh_.panel_count() + n_lid_;
  const int nrhs = static_cast<int>(vt.rows());
#pragma omp parallel for schedule(static)
  for (int c = 0; c < nt; ++c) at.col(c).setZero();
  const int n_threads = omp_get_max_threads();
  std::vector<Eigen::MatrixXcd> acc(static_cast<std::size_t>(n_threads));
#pragma omp parallel
  {
    Eigen::MatrixXcd& sv = acc[static_cast<std::size_t>(omp_get_thread_num())];
    sv = Eigen::MatrixXcd::Zero(nrhs, nt);
    RowWork work{green.has_wave_part(), green.wavenumber(), green.free_surface_parameter()};
#pragma omp for schedule(dynamic, 8)
    for (int i = 0; i < nt; ++i) assemble_row(green, i, vt, at, sv, work);
  }
  rhs = acc[0];
  for (int t = 1; t < n_threads; ++t) rhs += acc[static_cast<std::size_t>(t)];
}

// Row i of A^T and S V (no symmetry): the pairs (i, j >= i) that take the one-point rule both
// ways go through `batch` (and also give (j, i)); the others are evaluated here.
void PanelSolver::assemble_row(const FrequencyGreenFunction& green, int i,
                               const Eigen::MatrixXcd& vt, Eigen::MatrixXcd& at,
                               Eigen::MatrixXcd& sv, RowWork& work) const {
  const int n = mesh_.panel_count(), nt = n + n_lid_;
  const PanelGeometry& pi = all_panels_[static_cast<std::size_t>(i)];
  const Eigen::Vector3d& x = pi.centroid;
  cd* col_i = at.col(i).data();
  work.count = 0;
  for (int j = 0; j < nt; ++j) {
    const PanelGeometry& p = all_panels_[static_cast<std::size_t>(j)];
    const double dist = (x - p.centroid).norm();
    if (one_point(work, dist, p) && one_point(work, dist, pi)) {
      if (j < i) continue;  // done with row j
      const double dx = x.x() - p.centroid.x(), dy = x.y() - p.centroid.y();
      const double h = std::sqrt(dx * dx + dy * dy);
      work.j[static_cast<std::size_t>(work.count)] = j;
      work.h(work.count) = h;
      work.zeta(work.count) = p.centroid.z();
      if (++work.count == RowWork::kSize) flush_pairs(green, i, vt, at, sv, work);
      continue;
    }
    cd sw, dw;
    wave_part(x, j, green, sw, dw);
    cd a_ij, s_ij;
    entries(work, i, j, sw, dw, a_ij, s_ij);
    col_i[j] += a_ij;
    if (j < n) sv.col(i) += s_ij * vt.col(j);
  }
  flush_pairs(green, i, vt, at, sv, work);
}

// Whether the pair at distance dist takes the one-point rule of the wave part on panel p.
inline bool PanelSolver::one_point(const RowWork& work, double dist, const PanelGeometry& p) const {
  return work.waves && dist > options_.far_factor * p.diameter &&
         work.k * p.diameter <= options_.one_point_max_kd;
}

// Entry of A (a_ij) and S (s_ij) for collocation i, panel j, from the wave part's sw, dw.
inline void PanelSolver::entries(const RowWork& work, int i, int j, cd sw, cd dw, cd& a_ij,
                                 cd& s_ij) const {
  const int n = mesh_.panel_count();
  if (j < n) {
    s_ij = rankine_source_(i, j) + sw;
    a_ij = rankine_dipole_(i, j) + dw;
  } else {
    s_ij = 0.0;
    a_ij = options_.lid_coupling * work.nu * (rankine_source_(i, j) + sw);
  }
  if (j == i) a_ij += i < n ? -2.0 * kPi : options_.lid_self;
}

// The batched one-point pairs (i, j) of row i: their wave part in one call, then the entries
// (i, j) and, by reciprocity, (j, i) of A^T and S V. Empties the batch.
void PanelSolver::flush_pairs(const FrequencyGreenFunction& green, int i,
                              const Eigen::MatrixXcd& vt, Eigen::MatrixXcd& at,
                              Eigen::MatrixXcd& sv, RowWork& work) const {
  const int nb = work.count, n = mesh_.panel_count();
  if (nb == 0) return;
  const PanelGeometry& pi = all_panels_[static_cast<std::size_t>(i)];
  const Eigen::Vector3d& x = pi.centroid;
  cd* col_i = at.col(i).data();
  green.wave_part(x.z(), work.h.head(nb), work.zeta.head(nb), work.value.head(nb),
                  work.radial.head(nb), work.dz.head(nb), work.dzeta.head(nb));
  for (int b = 0; b < nb; ++b) {
    const int j = work.j[static_cast<std::size_t>(b)];
    const PanelGeometry& p = all_panels_[static_cast<std::size_t>(j)];
    // grad_x G_w = (radial dx, radial dy, dG/dz), grad_xi G_w = (-radial dx, -radial dy,
    // dG/dzeta) at (x_i, c_j); reciprocity swaps them for (x_j, c_i).
    const cd value = work.value(b), radial = work.radial(b);
    const double dx = x.x() - p.centroid.x(), dy = x.y() - p.centroid.y();
    const cd gx = radial * dx, gy = radial * dy;
    const cd dn_ij = -gx * p.normal.x() - gy * p.normal.y() + work.dzeta(b) * p.normal.z();
    const cd dn_ji = gx * pi.normal.x() + gy * pi.normal.y() + work.dz(b) * pi.normal.z();
    cd a_ij, s_ij, a_ji, s_ji;
    entries(work, i, j, p.area * value, p.area * dn_ij, a_ij, s_ij);
    entries(work, j, i, pi.area * value, pi.area * dn_ji, a_ji, s_ji);
    col_i[j] += a_ij;
    at(i, j) += a_ji;
    if (j < n) sv.col(i) += s_ij * vt.col(j);
    if (i < n) sv.col(j) += s_ji * vt.col(i);
  }
  work.count = 0;
}

// phi_I and dphi_I/dn of every heading at the body centroids (FrequencyResult's incident fields).
void PanelSolver::incident_waves(const FrequencyGreenFunction& green,
                                 const std::vector<double>& headings, FrequencyResult& r) const {
  const int n = mesh_.panel_count(), nh = static_cast<int>(headings.size());
  r.incident_potential.resize(n, nh);
  r.incident_normal_derivative.resize(n, nh);
  Eigen::Matrix3Xd centroids(3, n), normals(3, n);
  for (int p = 0; p < n; ++p) {
    centroids.col(p) = mesh_.panels[static_cast<std::size_t>(p)].centroid;
    normals.col(p) = mesh_.panels[static_cast<std::size_t>(p)].normal;
  }
  for (int h = 0; h < nh; ++h)
    green.incident_wave(centroids, normals, headings[static_cast<std::size_t>(h)],
                        r.incident_potential.col(h), r.incident_normal_derivative.col(h));
}

// With symmetry: one row of every class system per representative, A_c(r, r') =
// sum_e chi_c(e) A(r, image(r', e)) into the stored transposes at[c], (S_c V_c)(r) into rhs[c] from
// the class right-hand sides vc[c] (nrhs x body representatives).
void PanelSolver::assemble_with_symmetry(const FrequencyGreenFunction& green,
                                         const std::vector<Eigen::MatrixXcd>& vc,
                                         std::vector<Eigen::MatrixXcd>& at,
                                         std::vector<Eigen::MatrixXcd>& rhs) const {
  const int n = mesh_.panel_count(), nt = n + n_lid_, nr = static_cast<int>(reps_.size());
  const int ng = group_size_, nrhs = static_cast<int>(vc[0].rows());
  const double nu = green.free_surface_parameter();
#pragma omp parallel for schedule(dynamic, 8)
  for (int ri = 0; ri < nr; ++ri) {
    const int i = reps_[ri];
    const Eigen::Vector3d x = all_panels_[static_cast<std::size_t>(i)].centroid;
    std::vector<cd*> col(static_cast<std::size_t>(ng));
    Eigen::MatrixXcd sv = Eigen::MatrixXcd::Zero(nrhs, ng);  // (S_c V_c)(ri) for every class
    for (int c = 0; c < ng; ++c) {
      at[static_cast<std::size_t>(c)].col(ri).setZero();
      col[static_cast<std::size_t>(c)] = at[static_cast<std::size_t>(c)].col(ri).data();
    }
    for (int j = 0; j < nt; ++j) {
      cd sw, dw;
      wave_part(x, j, green, sw, dw);
      cd a_ij, s_ij = 0.0;
      if (j < n) {
        s_ij = rankine_source_(ri, j) + sw;
        a_ij = rankine_dipole_(ri, j) + dw;
      } else {
        a_ij = options_.lid_coupling * nu * (rankine_source_(ri, j) + sw);
      }
      if (j == i) a_ij += i < n ? -2.0 * kPi : options_.lid_self;
      const int rj = rep_of_[j], e = elem_of_[j];
      for (int c = 0; c < ng; ++c) {
        const double sign = chi(c, e);
        col[static_cast<std::size_t>(c)][rj] += sign * a_ij;
        if (j < n) sv.col(c) += (sign * s_ij) * vc[static_cast<std::size_t>(c)].col(rj);
      }
    }
    for (int c = 0; c < ng; ++c) rhs[static_cast<std::size_t>(c)].col(ri) = sv.col(c);
  }
}

// The right-hand sides split into the symmetry classes, V_c(r) = (1/|G|) sum_e chi_c(e)
// V(image(r, e)), transposed (nrhs x body representatives) so that a row is contiguous.
std::vector<Eigen::MatrixXcd> PanelSolver::class_right_hand_sides(const Eigen::MatrixXcd& v) const {
  const int ng = group_size_, nbr = n_body_reps_, nrhs = static_cast<int>(v.cols());
  std::vector<Eigen::MatrixXcd> vc(static_cast<std::size_t>(ng));
  for (int c = 0; c < ng; ++c) {
    Eigen::MatrixXcd& w = vc[static_cast<std::size_t>(c)];
    w = Eigen::MatrixXcd::Zero(nrhs, nbr);
    for (int rb = 0; rb < nbr; ++rb)
      for (int e = 0; e < ng; ++e)
        w.col(rb) +=
            (chi(c, e) / ng) * v.row(image_[static_cast<std::size_t>(rb * ng + e)]).transpose();
  }
  return vc;
}

// Influence matrices: Rankine parts plus the wave part by quadrature. With a lid (extended
// equation): unknowns (phi_body, phi_lid); body rows  (D_bb - 2 pi I) phi_b + c nu S_bl phi_l =
// S_bb V, lid rows  D_lb phi_b + (lid_self I + c nu S_ll) phi_l = S_lb V, using dG/dzeta = nu G
// on zeta = 0. One system per symmetry class c: A_c(r, r') = sum_e chi_c(e) A(r, image(r', e)),
// returned transposed (row r of A_c is column r of the stored matrix: contiguous writes, zeroed
// and first touched by the thread that fills it); (S_c V_c)^T into rhs[c], accumulated on the fly.
std::vector<Eigen::MatrixXcd> PanelSolver::assemble(const FrequencyGreenFunction& green,
                                                    const std::vector<Eigen::MatrixXcd>& vc,
                                                    std::vector<Eigen::MatrixXcd>& rhs) const {
  const int ng = group_size_, nr = static_cast<int>(reps_.size());
  const int nrhs = static_cast<int>(vc[0].rows());
  rhs.assign(static_cast<std::size_t>(ng), Eigen::MatrixXcd());
  for (Eigen::MatrixXcd& m : rhs) m.resize(nrhs, nr);
  std::vector<Eigen::MatrixXcd> at(static_cast<std::size_t>(ng));
  for (int c = 0; c < ng; ++c) {
    Eigen::MatrixXcd& m = at[static_cast<std::size_t>(c)];
    m.resize(nr, nr);
    advise_huge_pages(m.data(), static_cast<std::size_t>(m.size()) * sizeof(cd));
  }
  if (ng == 1)
    assemble_without_symmetry(green, vc[0], at[0], rhs[0]);
  else
    assemble_with_symmetry(green, vc, at, rhs);
  return at;
}

// Solves each class system for its right-hand sides rhs[c] and puts the classes back together
// into r's potentials (nm radiation columns, then the diffraction ones); the LU statistics into r.
void PanelSolver::solve_classes(std::vector<ComplexLu>& lu,
                                const std::vector<Eigen::MatrixXcd>& rhs, int nm,
                                FrequencyResult& r) const {
  const int n = mesh_.panel_count(), nt = n + n_lid_, nr = static_cast<int>(reps_.size());
  const int ng = group_size_, nrhs = static_cast<int>(rhs[0].rows()), nh = nrhs - nm;
  Eigen::MatrixXcd phi = Eigen::MatrixXcd::Zero(nt, nrhs);
  for (int c = 0; c < ng; ++c) {
    Eigen::MatrixXcd pc = rhs[static_cast<std::size_t>(c)].transpose();
    lu[static_cast<std::size_t>(c)].solve(pc);
    for (int rr = 0; rr < nr; ++rr)  // body and lid representatives
      for (int e = 0; e < ng; ++e)
        phi.row(image_[static_cast<std::size_t>(rr * ng + e)]) += chi(c, e) * pc.row(rr);
  }
  for (const ComplexLu& l : lu) {
    r.refinement_sweeps = std::max(r.refinement_sweeps, l.refinement_sweeps());
    if (options_.mixed_precision_lu && l.uses_double_factors()) ++r.double_factorisations;
  }
  r.radiation_potential = phi.topLeftCorner(n, nm);
  r.scattered_potential = phi.topRightCorner(n, nh);
  r.lid_radiation_potential = phi.bottomLeftCorner(n_lid_, nm);
  r.lid_scattered_potential = phi.bottomRightCorner(n_lid_, nh);
}

// Integrals over the panels (one-point rule, consistent with the constant panels): added mass,
// damping and the excitation forces (pressure, Froude-Krylov, Haskind) into r.
void PanelSolver::panel_integrals(double omega, const Eigen::MatrixXd& mode_normals,
                                  FrequencyResult& r) const {
  const double rho = options_.water_density;
  const cd i1(0.0, 1.0);
  const Eigen::MatrixXcd& dphi_i = r.incident_normal_derivative;
  const Eigen::VectorXd area = mesh_.areas();
  const Eigen::MatrixXd wn = area.asDiagonal() * mode_normals;  // A_k (psi_i . n)_k
  const Eigen::MatrixXcd f = -rho * (wn.transpose().cast<cd>() * r.radiation_potential);
  r.added_mass = f.real();
  r.damping = omega * f.imag();
  r.excitation_pressure =
      -i1 * omega * rho *
      (wn.transpose().cast<cd>() * (r.incident_potential + r.scattered_potential));
  r.excitation_froude_krylov =
      -i1 * omega * rho * (wn.transpose().cast<cd>() * r.incident_potential);
  r.excitation_haskind = -i1 * omega * rho *
                         (wn.transpose().cast<cd>() * r.incident_potential -
                          r.radiation_potential.transpose() * (area.asDiagonal() * dphi_i));
}

FrequencyResult PanelSolver::solve(double omega, const Eigen::MatrixXd& mode_normals,
                                   const std::vector<double>& headings) const {
  check_frequency_and_modes(omega, mode_normals, mesh_.panel_count());
  const int n = mesh_.panel_count();
  FrequencyResult r;
  r.omega = omega;
  r.green = options_.green_function->at_frequency(omega, options_.gravity);
  const FrequencyGreenFunction& green = *r.green;
  r.k = green.wavenumber();
  if (n_lid_ > 0 && !std::isfinite(green.free_surface_parameter()))
    throw InputError("fluid solver",
                     "the interior lid needs a finite free-surface condition, which the " +
                         options_.green_function->name() + " Green function does not have",
                     "solve without a lid (this Green function has no irregular frequencies)");

  // Right-hand sides first: radiation (V = psi . n) and diffraction (V = -dphi_I/dn), split into
  // the symmetry classes so that the assembly can accumulate S_c V_c row by row without storing S.
  const int nm = static_cast<int>(mode_normals.cols()), nh = static_cast<int>(headings.size());
  Eigen::MatrixXcd v(n, nm + nh);
  v.leftCols(nm) = mode_normals.cast<cd>();
  incident_waves(green, headings, r);
  v.rightCols(nh) = -r.incident_normal_derivative;
  const std::vector<Eigen::MatrixXcd> vc = class_right_hand_sides(v);

  auto t0 = std::chrono::steady_clock::now();
  std::vector<Eigen::MatrixXcd> rhs;
  std::vector<Eigen::MatrixXcd> at = assemble(green, vc, rhs);
  r.seconds_assembly = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  std::vector<ComplexLu> lu;
  lu.reserve(at.size());
  r.reciprocal_condition = 1.0;
  for (Eigen::MatrixXcd& m : at) {
    lu.emplace_back(
        std::move(m), true,
        options_.mixed_precision_lu ? LuPrecision::mixed : LuPrecision::double_precision);
    r.reciprocal_condition = std::min(r.reciprocal_condition, lu.back().reciprocal_condition());
  }
  r.seconds_factorisation = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  solve_classes(lu, rhs, nm, r);
  panel_integrals(omega, mode_normals, r);
  r.seconds_solution = seconds_since(t0);
  return r;
}

}  // namespace flexwave
