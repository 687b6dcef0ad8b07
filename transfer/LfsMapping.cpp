#include "transfer/LfsMapping.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <vector>

#include "transfer/EnergyPatches.hpp"

namespace flexwave {

namespace {

// Scale of mode i's work per patch (n_patches x n_modes), whose RMS over the patches is Fbar_i:
// the work a unit pressure does (fluid side, sum |z_ic| A_c) with GammaScale::normal_work, or the
// modal displacement's magnitude (sum w_g |psi_i(g)| on the structural side) with
// GammaScale::displacement.
Eigen::MatrixXd work_scales(const EnergyPatches& ep, const std::vector<GaussPoint>& gp,
                            const StructuralSurface& st, const Eigen::MatrixXd& fluid_weights,
                            GammaScale scale) {
  const Eigen::Index nm = st.modes.cols();
  Eigen::MatrixXd fbar = Eigen::MatrixXd::Zero(ep.count, nm);
  if (scale == GammaScale::normal_work) {
    for (const PanelShare& s : ep.panel_shares)
      fbar.row(s.patch) += s.fraction * fluid_weights.col(s.panel).cwiseAbs().transpose();
    return fbar;
  }
  for (std::size_t g = 0; g < gp.size(); ++g) {
    const GaussPoint& q = gp[g];
    const MeshElement& el = st.mesh.elements[static_cast<std::size_t>(q.element)];
    for (Eigen::Index i = 0; i < nm; ++i) {
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      for (int a = 0; a < el.node_count(); ++a)
        u += q.n[static_cast<std::size_t>(a)] *
             st.modes.block<3, 1>(3 * el.nodes[static_cast<std::size_t>(a)], i);
      fbar(ep.gauss_patch[g], i) += q.weight * u.norm();
    }
  }
  return fbar;
}

// gamma_i = min(gamma_max / Fbar_max^2, 1 / Fbar_i^2) (3.12). Modes whose scale is below
// constraint_tolerance of the largest get no penalty: with the normal-work scale those that do no
// work on the fluid mesh; with the displacement scale only modes that do not move the wetted
// surface, so a mode that does (nearly) no work on the fluid mesh but some on the faceted
// structure (roll of the half-cylinder about its axis) is held to the fluid's (nearly) zero.
Eigen::VectorXd mode_scaling(const Eigen::MatrixXd& fbar, const PressureMappingOptions& o) {
  const Eigen::Index nm = fbar.cols();
  Eigen::VectorXd f2(nm), gamma = Eigen::VectorXd::Zero(nm);
  for (Eigen::Index i = 0; i < nm; ++i)
    f2(i) = fbar.col(i).squaredNorm() / static_cast<double>(fbar.rows());
  const double f2max = f2.maxCoeff();
  const double tol2 = o.constraint_tolerance * o.constraint_tolerance;
  for (Eigen::Index i = 0; i < nm; ++i)
    if (f2(i) > tol2 * f2max) gamma(i) = std::min(o.gamma_max / f2max, 1.0 / f2(i));
  return gamma;
}

// Each patch's kept directions (n_modes x n_kept): the eigenvectors of the Gram matrix of its
// scaled work functions, G^e_ik = sum_g w_g zt_i(g) zt_k(g) with zt_i = sqrt(gamma_i) z_i (the
// rows of scaled_work are w_g zt(g)), whose eigenvalue is above rank_tolerance^2 of the patch's
// largest. Combinations of modes that (nearly) do not move the patch's surface normally (the
// barge's bending modes over one patch of its bottom are almost a plane, so they and heave, roll
// and pitch are nearly dependent there) cannot take up the patch's small work mismatch without a
// large local distortion of the field. The rotation alone changes nothing (the penalty is a sum
// of squares per patch). dropped: the directions left out, over all patches.
std::vector<Eigen::MatrixXd> patch_bases(const EnergyPatches& ep, const std::vector<GaussPoint>& gp,
                                         const Eigen::MatrixXd& scaled_work, double rank_tolerance,
                                         int& dropped) {
  const int nm = static_cast<int>(scaled_work.cols());
  std::vector<std::vector<int>> patch_gauss(static_cast<std::size_t>(ep.count));
  for (std::size_t g = 0; g < gp.size(); ++g)
    patch_gauss[static_cast<std::size_t>(ep.gauss_patch[g])].push_back(static_cast<int>(g));
  std::vector<Eigen::MatrixXd> basis(static_cast<std::size_t>(ep.count));
  const double rank_tol2 = rank_tolerance * rank_tolerance;
  dropped = 0;
  for (std::size_t e = 0; e < basis.size(); ++e) {
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(nm, nm);
    for (int g : patch_gauss[e]) {
      const double w = gp[static_cast<std::size_t>(g)].weight;
      if (!(w > 0)) continue;
      const Eigen::VectorXd z = scaled_work.row(g).transpose();
      gram.noalias() += z * z.transpose() / w;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(gram);
    const Eigen::VectorXd lam = es.eigenvalues();
    const double top = lam.size() ? lam.maxCoeff() : 0.0;
    std::vector<int> keep;
    for (int k = 0; k < nm; ++k)
      if (top > 0 && lam(k) > rank_tol2 * top) keep.push_back(k);
    dropped += nm - static_cast<int>(keep.size());
    basis[e].resize(nm, static_cast<Eigen::Index>(keep.size()));
    for (std::size_t k = 0; k < keep.size(); ++k)
      basis[e].col(static_cast<Eigen::Index>(k)) = es.eigenvectors().col(keep[k]);
  }
  return basis;
}

// The nonzero entries of b^T (scale v) as rows patch * n_modes + k of column `col` (the scale
// is applied to the product, as Eigen folds a scalar factor of a product's operand).
void add_rotated(std::vector<Eigen::Triplet<double>>& t, const Eigen::MatrixXd& b,
                 const Eigen::VectorXd& v, double scale, int patch, int modes, int col) {
  const Eigen::VectorXd c = b.transpose() * (scale * v);
  for (int k = 0; k < c.size(); ++k)
    if (c(k) != 0) t.emplace_back(patch * modes + k, col, c(k));
}

}  // namespace

LfsMapping::LfsMapping(SmoothingMesh mesh, FluidPanels fluid, StructuralSurface structure,
                       const PressureMappingOptions& options)
    : SmoothedPressureMapping(PressureMethod::lf_s, std::move(mesh), std::move(fluid),
                              std::move(structure), options) {
  Eigen::SparseMatrix<double> extra;
  if (mode_count() > 0) extra = penalty();
  factorise(extra);
  finish_setup();
}

Eigen::SparseMatrix<double> LfsMapping::penalty() {
  const MappingSetup& s = setup();
  const PressureMappingOptions& o = options();
  const std::vector<GaussPoint>& gp = s.points;
  const int nm = mode_count(), ng = static_cast<int>(gp.size());
  const int np = static_cast<int>(fluid().centroids.rows());
  const EnergyPatches ep = o.energy_patches == EnergyPatchKind::smoothing_elements
                               ? smoothing_element_patches(s.mesh, s.panels, s.gauss)
                               : structural_element_patches(
                                     s.mesh, fluid(), structure().mesh, structure().wetted_elements,
                                     gp, s.tolerance, o.panel_subdivision, o.patch_elements);
  const int ne = ep.count;
  const Eigen::VectorXd gamma =
      mode_scaling(work_scales(ep, gp, structure(), fluid_weights(), o.gamma_scale), o);
  PressureMappingSummary& summary = mutable_summary();
  summary.gamma.assign(gamma.data(), gamma.data() + nm);
  summary.energy_patches = ne;
  const Eigen::VectorXd sg = gamma.cwiseSqrt();
  // Rows w_g sqrt(gamma_i) z_i(g) of the structural work per Gauss point (n_gauss x n_modes).
  const Eigen::MatrixXd lt_psi = Eigen::MatrixXd(s.l.transpose() * structure().modes);
  Eigen::MatrixXd scaled(ng, nm);
  for (int g = 0; g < ng; ++g) scaled.row(g) = sg.cwiseProduct(lt_psi.row(g).transpose());
  const std::vector<Eigen::MatrixXd> basis =
      patch_bases(ep, gp, scaled, o.patch_rank_tolerance, summary.energy_directions_dropped);
  // P (ne nm x ng) so that W^e = P_e p(gauss); Q (ne nm x np) so that F^e_f = Q_e p.
  std::vector<Eigen::Triplet<double>> tp, tq;
  for (int g = 0; g < ng; ++g) {
    const int e = ep.gauss_patch[static_cast<std::size_t>(g)];
    add_rotated(tp, basis[static_cast<std::size_t>(e)], scaled.row(g).transpose(), 1.0, e, nm, g);
  }
  for (const PanelShare& p : ep.panel_shares)
    add_rotated(tq, basis[static_cast<std::size_t>(p.patch)],
                sg.cwiseProduct(fluid_weights().col(p.panel)), p.fraction, p.patch, nm, p.panel);
  Eigen::SparseMatrix<double> pm(ne * nm, ng), q(ne * nm, np);
  pm.setFromTriplets(tp.begin(), tp.end());
  q.setFromTriplets(tq.begin(), tq.end());
  const Eigen::SparseMatrix<double> pe = pm * s.e_g;
  rhs_ = o.lambda * Eigen::SparseMatrix<double>(pe.transpose() * q);
  return o.lambda * Eigen::SparseMatrix<double>(pe.transpose() * pe);
}

Eigen::MatrixXd LfsMapping::dofs(const Eigen::MatrixXd& pressures) const {
  Eigen::MatrixXd rhs = data_rhs(pressures);
  if (rhs_.nonZeros() > 0) rhs += rhs_ * pressures;
  return system().solve(rhs);
}

}  // namespace flexwave
