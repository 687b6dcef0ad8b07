#include <Eigen/Geometry>

#include "solver/structure/ModalAnalysis.hpp"

#include <Spectra/SymEigsSolver.h>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/Error.hpp"
#include "solver/structure/ShiftInvertOperator.hpp"

namespace flexwave {

void ModalOptions::validate() const {
  if (flexible_modes < 0)
    throw InputError("modal options", "flexible_modes < 0", "give 0 or more flexible modes");
  if (rigid_modes < 0 || rigid_modes > 6)
    throw InputError("modal options", "rigid_modes outside 0..6", "give 6 for a free structure");
  if (rigid_modes + flexible_modes == 0)
    throw InputError("modal options", "no modes requested", "ask for at least one mode");
  if (reference_direction < 0 || reference_direction > 2)
    throw InputError("modal options", "reference_direction outside 0..2",
                     "use 0 (x), 1 (y), 2 (z)");
  if (!(tolerance > 0.0 && tolerance < 1e-2))
    throw InputError("modal options", "tolerance outside (0, 1e-2)", "use about 1e-10");
  if (max_iterations < 1) throw InputError("modal options", "max_iterations < 1", "use about 1000");
  if (shift > 0.0)
    throw InputError("modal options", "shift > 0", "give a negative shift or 0 (automatic)");
  if (!reference_point.allFinite())
    throw InputError("modal options", "reference point is not finite", "give three numbers");
}

Eigen::MatrixXd rigid_body_modes(const ShellModel& model) {
  const Eigen::Index n = model.fe_nodes.rows();
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(6 * n, 6);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d x = model.fe_nodes.row(i).transpose();
    for (int a = 0; a < 3; ++a) {
      r(6 * i + a, a) = 1.0;  // translation along axis a
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(a);
      const Eigen::Vector3d u = axis.cross(x);  // small rotation about axis a through the origin
      r.block<3, 1>(6 * i, 3 + a) = u;
      r(6 * i + 3 + a, 3 + a) = 1.0;
    }
  }
  return r;
}

namespace {

const char* const kRigidNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// Submatrix of A on the free dofs (index map free[i] -> full dof).
SparseMatrix restrict_to(const SparseMatrix& a, const std::vector<int>& full_to_free, int n_free) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(a.nonZeros()));
  for (int c = 0; c < a.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(a, c); it; ++it) {
      const int i = full_to_free[static_cast<std::size_t>(it.row())];
      const int j = full_to_free[static_cast<std::size_t>(it.col())];
      if (i >= 0 && j >= 0) t.emplace_back(i, j, it.value());
    }
  SparseMatrix r(n_free, n_free);
  r.setFromTriplets(t.begin(), t.end());
  return r;
}

// Automatic shift: a small negative fraction of the mean stiffness-to-mass ratio of the diagonal,
// which is of the order of the highest element eigenvalue. |sigma| well below the lowest flexible
// eigenvalue keeps the wanted mu = 1/(lambda - sigma) well separated; the fraction 1e-7 keeps the
// condition number of K - sigma M near 1e7, harmless in double precision.
double automatic_shift(const SparseMatrix& k, const SparseMatrix& m) {
  double tk = 0.0, tm = 0.0;
  for (int i = 0; i < k.rows(); ++i) {
    const double mi = m.coeff(i, i);
    if (mi > 0.0) {
      tk += k.coeff(i, i);
      tm += mi;
    }
  }
  if (!(tm > 0.0))
    throw InputError("structural model", "has no mass",
                     "give a density to at least one element set");
  return -1e-7 * tk / tm;
}

// The problem on the free dofs: K and M without the rows and columns of the fixed dofs.
struct FreeSystem {
  std::vector<int> full_to_free;  // per dof: its index among the free dofs, -1 if fixed
  int n_free = 0;
  bool constrained = false;  // some dofs are fixed
  SparseMatrix k, m;         // n_free x n_free
};

FreeSystem free_system(const ShellModel& model, const ModalOptions& options) {
  const int n_dof = model.dof_count();
  FreeSystem s;
  s.full_to_free.assign(static_cast<std::size_t>(n_dof), 0);
  for (int d : options.fixed_dofs) {
    if (d < 0 || d >= n_dof)
      throw InputError("modal options", "fixed dof " + std::to_string(d) + " does not exist");
    s.full_to_free[static_cast<std::size_t>(d)] = -1;
  }
  for (int& f : s.full_to_free) f = (f < 0) ? -1 : s.n_free++;
  s.constrained = !options.fixed_dofs.empty();
  s.k = s.constrained ? restrict_to(model.stiffness, s.full_to_free, s.n_free) : model.stiffness;
  s.m = s.constrained ? restrict_to(model.mass, s.full_to_free, s.n_free) : model.mass;
  return s;
}

// Throws InputError for a massless model, or for nev modes asked of no more mass-carrying dofs.
void check_mass(const SparseMatrix& m, int nev) {
  double mass_trace = 0.0;
  for (int i = 0; i < m.rows(); ++i) mass_trace += m.coeff(i, i);
  if (!(mass_trace > 0.0))
    throw InputError("structural model", "has no mass (every element set is massless)",
                     "give a density to at least one element set");
  int n_massive = 0;
  for (int i = 0; i < m.rows(); ++i) n_massive += m.coeff(i, i) > 0.0 ? 1 : 0;
  if (nev >= n_massive)
    throw InputError("modal options",
                     std::to_string(nev) + " modes asked of a model with " +
                         std::to_string(n_massive) + " mass-carrying dofs",
                     "ask for fewer modes or refine the mesh");
}

// Eigenpairs as the solver returns them: x n_dof x n, lambda = omega^2 in rad^2/s^2, ascending.
struct EigenPairs {
  Eigen::MatrixXd x;
  Eigen::VectorXd lambda;
};

// Shift-invert Lanczos on C = L^-1 P M P^T L^-T (ShiftInvertOperator.hpp): largest
// mu = 1/(lambda - sigma)  <=>  lowest lambda. For a free structure the six rigid modes R are
// known exactly (K R = 0): given as `rigid` (else empty) they are deflated, so that the solver
// never meets their six-fold eigenvalue and looks for flexible modes only. Returns the n_solve
// lowest pairs on all dofs (zero on the fixed ones); fills the solver's part of the summary.
EigenPairs lowest_eigenpairs(const FreeSystem& s, const Eigen::MatrixXd& rigid, int n_solve,
                             const ModalOptions& options, ModalSummary& summary) {
  const double sigma = summary.shift;
  ShiftInvertOperator op(s.k, s.m, sigma);
  if (rigid.size() > 0) op.deflate(rigid);
  Eigen::MatrixXd x_free(s.n_free, n_solve);
  EigenPairs pairs;
  pairs.lambda.resize(n_solve);
  if (n_solve > 0) {
    const int ncv =
        std::min(s.n_free, options.subspace > 0 ? std::max(options.subspace, n_solve + 2)
                                                : std::max(4 * n_solve, n_solve + 30));
    Spectra::SymEigsSolver<ShiftInvertOperator> solver(op, n_solve, ncv);
    solver.init();
    const Eigen::Index n_conv =
        solver.compute(Spectra::SortRule::LargestAlge, options.max_iterations, options.tolerance,
                       Spectra::SortRule::LargestAlge);
    summary.iterations = static_cast<int>(solver.num_iterations());
    summary.converged_pairs = static_cast<int>(n_conv);
    if (solver.info() != Spectra::CompInfo::Successful || n_conv < n_solve)
      throw NumericalError("the eigen solver did not converge: " + std::to_string(n_conv) + " of " +
                           std::to_string(n_solve) + " modes after " +
                           std::to_string(solver.num_iterations()) +
                           " restarts (raise max_iterations or loosen the tolerance)");
    const Eigen::VectorXd mu = solver.eigenvalues();  // descending
    x_free = op.to_physical(solver.eigenvectors());
    for (int i = 0; i < n_solve; ++i) pairs.lambda(i) = sigma + 1.0 / mu(i);
  }
  summary.converged = true;

  const int n_dof = static_cast<int>(s.full_to_free.size());
  pairs.x = Eigen::MatrixXd::Zero(n_dof, n_solve);
  for (int d = 0; d < n_dof; ++d)
    if (s.full_to_free[static_cast<std::size_t>(d)] >= 0)
      pairs.x.row(d) = x_free.row(s.full_to_free[static_cast<std::size_t>(d)]);
  return pairs;
}

// max |lambda_rigid| / lambda_first_flexible. With deflation the rigid modes' Rayleigh quotients
// against the first flexible eigenvalue; a mechanism (a part with no stiffness) shows as a first
// flexible eigenvalue near zero (ratio at least 1).
double rigid_to_flexible_ratio(const ShellModel& model, const Eigen::MatrixXd& rigid,
                               const Eigen::VectorXd& lambda, const ModalOptions& options,
                               bool deflate, double sigma) {
  const int nr = options.rigid_modes;
  if (nr > 0 && deflate) {
    double worst = 0.0;
    for (int i = 0; i < 6; ++i)
      worst = std::max(worst, std::abs(rigid.col(i).dot(model.stiffness * rigid.col(i))) /
                                  rigid.col(i).dot(model.mass * rigid.col(i)));
    const double lam_flex = options.flexible_modes > 0 ? lambda(0) : 1.0;
    double ratio = worst / std::abs(lam_flex);
    if (options.flexible_modes > 0 && lambda(0) < 1e-6 * std::abs(sigma))
      ratio = std::max(ratio, 1.0);
    return ratio;
  }
  if (nr > 0) {
    const double lam_flex = options.flexible_modes > 0 ? lambda(nr) : 1.0;
    double worst = 0.0;
    for (int i = 0; i < nr; ++i) worst = std::max(worst, std::abs(lambda(i)));
    return worst / std::abs(lam_flex);
  }
  return 0.0;
}

// Canonical rigid modes; flexible ones projected M-orthogonal to them (already so up to
// round-off), then a Rayleigh-Ritz step on the projected space restores K- and M-orthogonality
// among the flexible modes. Fills the rigid modes' kind and normalisation.
EigenPairs with_canonical_rigid_modes(const ShellModel& model, const Eigen::MatrixXd& r,
                                      const EigenPairs& flexible, ModalResult& res) {
  const SparseMatrix& kf = model.stiffness;
  const SparseMatrix& mf = model.mass;
  const int nf = static_cast<int>(flexible.x.cols());
  EigenPairs out;
  out.x.resize(flexible.x.rows(), 6 + nf);
  out.lambda.resize(6 + nf);
  const Eigen::MatrixXd mr = r.transpose() * (mf * r);
  Eigen::MatrixXd xf = flexible.x;
  if (nf > 0) {
    xf -= r * mr.ldlt().solve(r.transpose() * (mf * xf));
    const Eigen::MatrixXd kr = xf.transpose() * (kf * xf);
    const Eigen::MatrixXd mrr = xf.transpose() * (mf * xf);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ritz(0.5 * (kr + kr.transpose()),
                                                                   0.5 * (mrr + mrr.transpose()));
    xf = xf * ritz.eigenvectors();
    out.lambda.tail(nf) = ritz.eigenvalues();
  }
  out.x.leftCols(6) = r;
  out.x.rightCols(nf) = xf;
  out.lambda.head(6).setZero();
  for (int i = 0; i < 6; ++i) {
    res.kind.emplace_back(kRigidNames[i]);
    res.normalisation.emplace_back("rigid");
  }
  return out;
}

// "Unit displacement at the reference point" (seed section 5.2.2): the factor that makes the
// reference direction 1 when the mode moves that way there, else the largest translation
// component there (a twist or a horizontal bending mode at a centreline point), else the largest
// translation anywhere. Appends the choice to `normalisation`.
double reference_scale(const Eigen::VectorXd& v, int reference_node, int reference_direction,
                       std::vector<std::string>& normalisation) {
  double max_t = 0.0;
  int max_i = 0;
  for (int i = 0; i < v.size(); i += 6)
    for (int c = 0; c < 3; ++c)
      if (std::abs(v(i + c)) > max_t) {
        max_t = std::abs(v(i + c));
        max_i = i + c;
      }
  if (reference_node >= 0) {
    const Eigen::Vector3d u_ref = v.segment<3>(6 * reference_node);
    const double ref = u_ref(reference_direction);
    int c_max = 0;
    u_ref.cwiseAbs().maxCoeff(&c_max);
    if (std::abs(ref) > 1e-3 * u_ref.norm() && u_ref.norm() > 1e-6 * max_t) {
      normalisation.emplace_back("reference");
      return 1.0 / ref;
    }
    if (u_ref.norm() > 1e-6 * max_t) {
      normalisation.emplace_back(std::string("reference_") + "xyz"[c_max]);
      return 1.0 / u_ref(c_max);
    }
  }
  normalisation.emplace_back("max");
  return 1.0 / v(max_i);
}

// Residuals ||K x - lambda M x|| (fixed dofs left out) of the modes not replaced by canonical
// rigid ones, and the M-orthogonality error off the rigid block, into the summary.
void check_modes(const ShellModel& model, const ModalOptions& options, const Eigen::VectorXd& lam,
                 bool rigid_replaced, ModalResult& res) {
  const int nev = static_cast<int>(lam.size()), nr = options.rigid_modes;
  for (int j = 0; j < nev; ++j) {
    if (j < nr && rigid_replaced) continue;
    const Eigen::VectorXd kx = model.stiffness * res.shapes.col(j);
    const Eigen::VectorXd mx = model.mass * res.shapes.col(j);
    const double nk = kx.norm();
    Eigen::VectorXd rvec = kx - lam(j) * mx;
    for (int d : options.fixed_dofs) rvec(d) = 0.0;
    const double scale = std::max(nk, std::abs(lam(j)) * mx.norm());
    if (scale > 0.0)
      res.summary.max_residual = std::max(res.summary.max_residual, rvec.norm() / scale);
  }
  for (int i = 0; i < nev; ++i)
    for (int j = 0; j < nev; ++j) {
      if (i == j || (i < nr && j < nr)) continue;
      const double d = std::sqrt(std::abs(res.modal_mass(i, i) * res.modal_mass(j, j)));
      if (d > 0.0)
        res.summary.max_orthogonality_error =
            std::max(res.summary.max_orthogonality_error, std::abs(res.modal_mass(i, j)) / d);
    }
}

std::string summary_message(int nev, int nr, const ModalSummary& s) {
  std::string msg = "converged " + std::to_string(nev) + " modes in " +
                    std::to_string(s.iterations) + " restarts";
  if (nr > 0 && s.rigid_to_flexible_ratio > 1e-6)
    msg += "; WARNING: the " + std::to_string(nr) +
           " lowest eigenvalues are not clearly zero (ratio " +
           std::to_string(s.rigid_to_flexible_ratio) +
           " to the first flexible one): a mechanism or a supported model?";
  return msg;
}

}  // namespace

ModalResult run_modal_analysis(const ShellModel& model, const ModalOptions& options) {
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const FreeSystem sys = free_system(model, options);
  const int nev = options.rigid_modes + options.flexible_modes;
  check_mass(sys.m, nev);

  ModalResult res;
  res.rigid_modes = options.rigid_modes;
  res.summary.shift = options.shift < 0.0 ? options.shift : automatic_shift(sys.k, sys.m);
  const int nr = options.rigid_modes;
  const bool deflate = nr == 6 && options.replace_rigid_modes && !sys.constrained;
  const Eigen::MatrixXd rigid = deflate ? rigid_body_modes(model) : Eigen::MatrixXd();
  EigenPairs modes =
      lowest_eigenpairs(sys, rigid, deflate ? options.flexible_modes : nev, options, res.summary);
  res.summary.rigid_to_flexible_ratio =
      rigid_to_flexible_ratio(model, rigid, modes.lambda, options, deflate, res.summary.shift);
  if (deflate) {
    modes = with_canonical_rigid_modes(model, rigid, modes, res);
  } else {
    for (int i = 0; i < nr; ++i) {
      res.kind.emplace_back("rigid");
      res.normalisation.emplace_back("mass");
    }
  }

  // Flexible modes: unit displacement at the reference point in the reference direction.
  res.reference_node =
      model.mesh.node_count() > 0 ? model.mesh.nearest_node(options.reference_point) : -1;
  for (int j = (deflate ? 6 : nr); j < nev; ++j) {
    modes.x.col(j) *= reference_scale(modes.x.col(j), res.reference_node,
                                      options.reference_direction, res.normalisation);
    res.kind.emplace_back("flexible");
  }

  res.shapes = modes.x;
  res.modal_mass = modes.x.transpose() * (model.mass * modes.x);
  res.modal_stiffness = modes.x.transpose() * (model.stiffness * modes.x);
  res.omega.resize(nev);
  for (int i = 0; i < nev; ++i) res.omega(i) = std::sqrt(std::max(modes.lambda(i), 0.0));
  check_modes(model, options, modes.lambda, deflate, res);
  res.summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.summary.message = summary_message(nev, nr, res.summary);
  return res;
}

}  // namespace flexwave
