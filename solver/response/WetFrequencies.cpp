#include "solver/response/WetFrequencies.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/Error.hpp"

namespace flexwave {
namespace {

constexpr const char* kWhere = "wet natural frequencies";

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string size_text(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

void check_square(const Eigen::MatrixXd& m, Eigen::Index n, const std::string& name) {
  if (m.rows() != n || m.cols() != n)
    throw InputError(kWhere, name + " is " + size_text(m) + ", expected " + std::to_string(n) +
                                 " x " + std::to_string(n) + " (one row and column per mode)");
  if (!m.allFinite()) throw InputError(kWhere, name + " has non-finite entries");
}

Eigen::MatrixXd symmetric_part(const Eigen::MatrixXd& m) { return 0.5 * (m + m.transpose()); }

// The wet mode (column of mac) matched to unit vector j when the n unit vectors and the n wet
// modes are paired one to one, greedily by the largest remaining MAC (mac(i, k) = MAC of e_i with
// wet mode k). Where the dry modes are not the eigenvectors of (k + C, m) (e.g. the rigid block:
// surge-pitch mass coupling, heave-pitch hydrostatic coupling) two unit vectors may both resemble
// one wet mode most; the pairing gives each its own.
Eigen::Index assign_by_mac(Eigen::MatrixXd mac, Eigen::Index j) {
  const Eigen::Index n = mac.rows();
  for (Eigen::Index step = 0; step < n; ++step) {
    Eigen::Index i = 0, k = 0;
    mac.maxCoeff(&i, &k);
    if (i == j) return k;
    mac.row(i).setConstant(-1.0);
    mac.col(k).setConstant(-1.0);
  }
  return 0;  // not reached: every row is assigned within n steps
}

}  // namespace

void WetFrequencyInput::validate() const {
  const Eigen::Index n = mass.rows();
  if (n == 0) throw InputError(kWhere, "the modal mass matrix is empty");
  check_square(mass, n, "the modal mass matrix");
  check_square(stiffness, n, "the stiffness matrix (k + C)");
  if (omega.size() < 1)
    throw InputError(kWhere, "the added-mass table has no frequency",
                     "give A(omega) at one frequency at least");
  for (Eigen::Index k = 0; k < omega.size(); ++k) {
    if (!std::isfinite(omega(k)) || omega(k) <= 0.0)
      throw InputError(kWhere, "table frequency " + std::to_string(k + 1) + " = " +
                                   number(omega(k)) + " rad/s is not > 0");
    if (k > 0 && omega(k) <= omega(k - 1))
      throw InputError(kWhere,
                       "table frequencies " + std::to_string(k) + " and " + std::to_string(k + 1) +
                           " (" + number(omega(k - 1)) + ", " + number(omega(k)) +
                           " rad/s) are not strictly increasing",
                       "sort the added-mass table by frequency and drop repeated frequencies");
  }
  if (added_mass.size() != static_cast<std::size_t>(omega.size()))
    throw InputError(kWhere, "the added-mass table has " + std::to_string(added_mass.size()) +
                                 " matrices for " + std::to_string(omega.size()) + " frequencies");
  for (std::size_t k = 0; k < added_mass.size(); ++k)
    check_square(added_mass[k], n, "the added-mass matrix " + std::to_string(k + 1));
  if (dry_omega.size() != n)
    throw InputError(kWhere, "there are " + std::to_string(dry_omega.size()) +
                                 " dry frequencies for " + std::to_string(n) + " modes");
  for (Eigen::Index j = 0; j < n; ++j)
    if (!std::isfinite(dry_omega(j)) || dry_omega(j) < 0.0)
      throw InputError(kWhere, "dry frequency of mode " + std::to_string(j + 1) + " = " +
                                   number(dry_omega(j)) + " rad/s is not >= 0");
  std::vector<int> seen(static_cast<std::size_t>(n), 0);
  for (int j : modes) {
    if (j < 0 || j >= n)
      throw InputError(kWhere, "tracked mode " + std::to_string(j) + " is not a mode (0 .. " +
                                   std::to_string(n - 1) + ", 0-based)");
    if (seen[static_cast<std::size_t>(j)]++)
      throw InputError(kWhere, "tracked mode " + std::to_string(j) + " is listed twice");
  }
}

void WetFrequencyOptions::validate() const {
  if (!(tolerance > 0.0) || !std::isfinite(tolerance))
    throw InputError(kWhere, "tolerance " + number(tolerance) + " is not > 0");
  if (max_iterations < 1)
    throw InputError(kWhere, "max_iterations " + std::to_string(max_iterations) + " is not >= 1");
  if (!(symmetry_tolerance >= 0.0))
    throw InputError(kWhere, "symmetry_tolerance " + number(symmetry_tolerance) + " is not >= 0");
  if (!(min_relative_stiffness >= 0.0) || !std::isfinite(min_relative_stiffness))
    throw InputError(kWhere,
                     "min_relative_stiffness " + number(min_relative_stiffness) + " is not >= 0");
}

Eigen::MatrixXd interpolate_added_mass(const Eigen::VectorXd& omega,
                                       const std::vector<Eigen::MatrixXd>& a, double w) {
  if (omega.size() < 1 || a.size() != static_cast<std::size_t>(omega.size()))
    throw InputError(kWhere, "the added-mass table has " + std::to_string(a.size()) +
                                 " matrices for " + std::to_string(omega.size()) + " frequencies");
  for (const Eigen::MatrixXd& m : a)
    if (m.rows() != a.front().rows() || m.cols() != a.front().cols())
      throw InputError(kWhere, "the added-mass matrices differ in size (" + size_text(a.front()) +
                                   " and " + size_text(m) + ")");
  if (!std::isfinite(w))
    throw InputError(kWhere, "added mass wanted at a non-finite frequency " + number(w));
  const Eigen::Index nk = omega.size();
  if (nk == 1 || w <= omega(0)) return a.front();
  if (w >= omega(nk - 1)) return a.back();
  const double* begin = omega.data();
  const Eigen::Index hi = std::upper_bound(begin, begin + nk, w) - begin;  // omega(hi) > w
  const Eigen::Index lo = hi - 1;
  const double t = (w - omega(lo)) / (omega(hi) - omega(lo));
  return (1.0 - t) * a[static_cast<std::size_t>(lo)] + t * a[static_cast<std::size_t>(hi)];
}

namespace {

// Throws InputError when k + C is not symmetric to within symmetry_tolerance of its largest entry.
void check_symmetric(const Eigen::MatrixXd& stiffness, const WetFrequencyOptions& o) {
  const double kmax = stiffness.cwiseAbs().maxCoeff();
  const double asym = (stiffness - stiffness.transpose()).cwiseAbs().maxCoeff();
  if (asym > o.symmetry_tolerance * kmax)
    throw InputError(kWhere,
                     "the stiffness k + C is not symmetric: max |K_ij - K_ji| = " + number(asym) +
                         " is " + number(kmax > 0 ? asym / kmax : 0.0) +
                         " of max |K|, more than symmetry_tolerance " +
                         number(o.symmetry_tolerance),
                     "pass the symmetric part (K + K^T) / 2 or raise symmetry_tolerance: the "
                     "undamped wet modes are defined for a symmetric stiffness");
}

// The symmetric parts of the pencil (k + C, m + A(w)).
struct WetPencil {
  Eigen::MatrixXd k, m;
  const WetFrequencyInput& in;
  Eigen::MatrixXd added(double w) const {
    return symmetric_part(interpolate_added_mass(in.omega, in.added_mass, w));
  }
};

// The modes asked for, else every mode with mass and positive stiffness whose K_jj / m_jj is above
// min_relative_stiffness of the largest.
std::vector<int> tracked_modes(const WetPencil& p, const WetFrequencyOptions& o) {
  std::vector<int> modes = p.in.modes;
  if (!modes.empty()) return modes;
  const Eigen::MatrixXd& k = p.k;
  const Eigen::MatrixXd& m = p.m;
  double top = 0.0;
  for (Eigen::Index j = 0; j < m.rows(); ++j)
    if (m(j, j) > 0.0) top = std::max(top, k(j, j) / m(j, j));
  for (Eigen::Index j = 0; j < m.rows(); ++j)
    if (m(j, j) > 0.0 && k(j, j) > 0.0 && k(j, j) / m(j, j) > o.min_relative_stiffness * top)
      modes.push_back(static_cast<int>(j));
  return modes;
}

// Start: the dry frequency of a flexible mode; for a rigid mode (dry omega 0, e.g. heave, roll,
// pitch) the uncoupled wet estimate w = sqrt(K_jj / (m_jj + A_jj(w))), a few scalar steps. 0 when
// the mode has no positive stiffness or mass.
double starting_frequency(const WetPencil& p, int j, double dry_omega) {
  double w = dry_omega;
  if (w > 0.0) return w;
  w = 0.0;
  if (p.k(j, j) > 0.0 && p.m(j, j) > 0.0) {
    w = std::sqrt(p.k(j, j) / p.m(j, j));
    for (int s = 0; s < 20; ++s) {
      const double b = p.m(j, j) + p.added(w)(j, j);
      if (!(b > 0.0)) break;
      w = std::sqrt(p.k(j, j) / b);
    }
  }
  return w;
}

// The fixed point w = sqrt(lambda(w)), lambda the eigenvalue of (k + C, m + A(w)) whose mode
// resembles mode j (paired by MAC), from w; fills r (frequency, shape, MAC, iterations, message).
void track_mode(const WetPencil& p, int j, double w, const WetFrequencyOptions& o,
                WetFrequency& r) {
  const Eigen::Index n = p.m.rows();
  for (int it = 1; it <= o.max_iterations; ++it) {
    const Eigen::MatrixXd b = p.m + p.added(w);
    Eigen::LLT<Eigen::MatrixXd> llt(b);
    if (llt.info() != Eigen::Success) {
      r.message = "m + A(w) is not positive definite at w = " + number(w) + " rad/s";
      return;
    }
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(
        p.k, b, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
    if (es.info() != Eigen::Success) {
      r.message = "the generalized eigensolver failed at w = " + number(w) + " rad/s";
      return;
    }
    r.iterations = it;
    // Eigenvectors are B-normalized (v^T B v = 1): MAC(e_i, v_k) = (e_i^T B v_k)^2 / B_ii.
    const Eigen::MatrixXd proj = b * es.eigenvectors();  // (i, k): e_i^T B v_k
    Eigen::MatrixXd mac = proj.cwiseAbs2();
    for (Eigen::Index i = 0; i < n; ++i) mac.row(i) /= b(i, i);
    const Eigen::Index best = assign_by_mac(mac, j);
    r.mac = mac(j, best);
    r.shape = es.eigenvectors().col(best);
    if (r.shape(j) < 0.0) r.shape = -r.shape;
    const double lambda = es.eigenvalues()(best);
    if (!(lambda > 0.0)) {
      r.message = "the wet mode that resembles mode " + std::to_string(j + 1) + " has eigenvalue " +
                  number(lambda) + " <= 0 at w = " + number(w) + " rad/s";
      return;
    }
    const double w_new = std::sqrt(lambda);
    const double change = std::abs(w_new - w) / w_new;
    w = w_new;
    r.wet_omega = w;
    if (change < o.tolerance) {
      r.converged = true;
      return;
    }
    if (it == o.max_iterations)
      r.message = "no convergence in " + std::to_string(it) +
                  " iterations (last |dw|/w = " + number(change) +
                  "): A(w) varies too fast for the fixed point (|w A'| > 2 (m + A))";
  }
}

}  // namespace

std::vector<WetFrequency> wet_natural_frequencies(const WetFrequencyInput& in,
                                                  const WetFrequencyOptions& o) {
  in.validate();
  o.validate();
  check_symmetric(in.stiffness, o);
  const WetPencil p{symmetric_part(in.stiffness), symmetric_part(in.mass), in};
  const std::vector<int> modes = tracked_modes(p, o);
  std::vector<WetFrequency> out;
  out.reserve(modes.size());
  for (int j : modes) {
    WetFrequency r;
    r.mode = j;
    r.dry_omega = in.dry_omega(j);
    const double w = starting_frequency(p, j, r.dry_omega);
    if (!(w > 0.0) || !std::isfinite(w)) {
      r.message = "mode " + std::to_string(j + 1) +
                  " has no positive stiffness K_jj = " + number(p.k(j, j)) +
                  ": no wet frequency to track";
      out.push_back(std::move(r));
      continue;
    }
    track_mode(p, j, w, o, r);
    r.outside_table = r.wet_omega > 0.0 &&
                      (r.wet_omega < in.omega(0) || r.wet_omega > in.omega(in.omega.size() - 1));
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace flexwave
