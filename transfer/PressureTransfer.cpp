#include "transfer/PressureTransfer.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "core/Error.hpp"
#include "core/Log.hpp"

namespace flexwave {

namespace {

// Integration points of one structural element: weight * |Jacobian|, unit normal out of the
// structure, position and the element's shape-function values.
struct GaussPoint {
  int element = 0;
  double weight = 0;
  Eigen::Vector3d x, normal;
  std::array<double, 4> n{};
};

// Quadrilaterals: bilinear map, 3 x 3 Gauss-Legendre. Triangles: linear map, the 6-point degree-4
// rule (Dunavant 1985, table for p = 4).
std::vector<GaussPoint> gauss_points(const SurfaceMesh& mesh, const std::vector<int>& elements) {
  std::vector<GaussPoint> out;
  const double g3[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double w3[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const double a1 = 0.445948490915965, w1 = 0.223381589678011;
  const double a2 = 0.091576213509771, w2 = 0.109951743655322;
  const std::array<std::array<double, 3>, 6> tri{{{a1, a1, 1 - 2 * a1},
                                                  {a1, 1 - 2 * a1, a1},
                                                  {1 - 2 * a1, a1, a1},
                                                  {a2, a2, 1 - 2 * a2},
                                                  {a2, 1 - 2 * a2, a2},
                                                  {1 - 2 * a2, a2, a2}}};
  for (int e : elements) {
    const MeshElement& el = mesh.elements[static_cast<std::size_t>(e)];
    const auto x = [&](int a) -> Eigen::Vector3d {
      return mesh.nodes.row(el.nodes[static_cast<std::size_t>(a)]).transpose();
    };
    if (el.is_triangle()) {
      const Eigen::Vector3d c = (x(1) - x(0)).cross(x(2) - x(0));
      const double area = 0.5 * c.norm();
      for (int q = 0; q < 6; ++q) {
        GaussPoint g;
        g.element = e;
        g.weight = (q < 3 ? w1 : w2) * area;
        g.normal = c.normalized();
        for (int a = 0; a < 3; ++a) g.n[static_cast<std::size_t>(a)] = tri[q][a];
        g.x = tri[q][0] * x(0) + tri[q][1] * x(1) + tri[q][2] * x(2);
        out.push_back(g);
      }
      continue;
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double s = g3[i], t = g3[j];
        GaussPoint g;
        g.element = e;
        g.n = {0.25 * (1 - s) * (1 - t), 0.25 * (1 + s) * (1 - t), 0.25 * (1 + s) * (1 + t),
               0.25 * (1 - s) * (1 + t)};
        const Eigen::Vector3d xs =
            0.25 * (-(1 - t) * x(0) + (1 - t) * x(1) + (1 + t) * x(2) - (1 + t) * x(3));
        const Eigen::Vector3d xt =
            0.25 * (-(1 - s) * x(0) - (1 + s) * x(1) + (1 + s) * x(2) + (1 - s) * x(3));
        const Eigen::Vector3d c = xs.cross(xt);
        g.weight = w3[i] * w3[j] * c.norm();
        g.normal = c.normalized();
        g.x = g.n[0] * x(0) + g.n[1] * x(1) + g.n[2] * x(2) + g.n[3] * x(3);
        out.push_back(g);
      }
  }
  return out;
}

// A share of a fluid panel's area that belongs to one LF-S energy patch.
struct PanelShare {
  int patch = 0, panel = 0;
  double fraction = 1;
};
struct EnergyPatches {
  int count = 0;
  std::vector<int> gauss_patch;  // per structural Gauss point
  std::vector<PanelShare> panel_shares;
};

EnergyPatches smoothing_element_patches(const SmoothingMesh& mesh, const ParametricPoints& panels,
                                        const ParametricPoints& gauss) {
  EnergyPatches ep;
  ep.count = mesh.element_count();
  for (int c = 0; c < panels.size(); ++c)
    ep.panel_shares.push_back({mesh.element_at(panels.patch[static_cast<std::size_t>(c)],
                                               panels.uv[static_cast<std::size_t>(c)]),
                               c, 1.0});
  for (int g = 0; g < gauss.size(); ++g)
    ep.gauss_patch.push_back(mesh.element_at(gauss.patch[static_cast<std::size_t>(g)],
                                             gauss.uv[static_cast<std::size_t>(g)]));
  return ep;
}

// Squared distance from p to the triangle abc (closest point by the Voronoi regions of the
// triangle's features).
double distance2_to_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (ap - (d1 / (d1 - d3)) * ab).squaredNorm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (ap - (d2 / (d2 - d6)) * ac).squaredNorm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return (bp - ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b)).squaredNorm();
  const double den = 1 / (va + vb + vc);
  return (ap - (vb * den) * ab - (vc * den) * ac).squaredNorm();
}

// Nearest element of a set of surface elements, by a uniform grid of cells of the largest
// element's size (each element listed in the cells its box, grown by one cell, touches).
class NearestElement {
 public:
  NearestElement(const SurfaceMesh& mesh, const std::vector<int>& elements)
      : mesh_(mesh), elements_(elements) {
    lo_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
    Eigen::Vector3d hi = -lo_;
    double size = 0;
    for (int e : elements_) {
      const auto [a, b] = box(e);
      lo_ = lo_.cwiseMin(a);
      hi = hi.cwiseMax(b);
      size = std::max(size, (b - a).maxCoeff());
    }
    h_ = std::max(size, 1e-9 * std::max(1.0, (hi - lo_).maxCoeff()));
    lo_ -= Eigen::Vector3d::Constant(2 * h_);
    for (int k = 0; k < 3; ++k) n_[k] = static_cast<int>((hi(k) - lo_(k)) / h_) + 3;
    for (std::size_t q = 0; q < elements_.size(); ++q) {
      const auto [a, b] = box(elements_[q]);
      const Eigen::Array3i i0 = cell(a - Eigen::Vector3d::Constant(h_)),
                           i1 = cell(b + Eigen::Vector3d::Constant(h_));
      for (int i = i0(0); i <= i1(0); ++i)
        for (int j = i0(1); j <= i1(1); ++j)
          for (int k = i0(2); k <= i1(2); ++k) cells_[key(i, j, k)].push_back(static_cast<int>(q));
    }
  }
  // The element nearest to p (an index into elements).
  int nearest(const Eigen::Vector3d& p) const {
    const Eigen::Array3i c = cell(p);
    const auto it = cells_.find(key(c(0), c(1), c(2)));
    double best = std::numeric_limits<double>::max();
    int out = -1;
    const auto test = [&](int q) {
      const double d = distance2(elements_[static_cast<std::size_t>(q)], p);
      if (d < best) best = d, out = q;
    };
    if (it != cells_.end())
      for (int q : it->second) test(q);
    // Farther than one cell from every listed element (or outside the grid): all of them.
    if (out < 0 || best > h_ * h_)
      for (int q = 0; q < static_cast<int>(elements_.size()); ++q) test(q);
    return out;
  }

 private:
  Eigen::Vector3d node(int e, int a) const {
    const MeshElement& el = mesh_.elements[static_cast<std::size_t>(e)];
    return mesh_.nodes.row(el.nodes[static_cast<std::size_t>(a)]).transpose();
  }
  std::pair<Eigen::Vector3d, Eigen::Vector3d> box(int e) const {
    Eigen::Vector3d a = node(e, 0), b = a;
    for (int k = 1; k < mesh_.elements[static_cast<std::size_t>(e)].node_count(); ++k) {
      a = a.cwiseMin(node(e, k));
      b = b.cwiseMax(node(e, k));
    }
    return {a, b};
  }
  double distance2(int e, const Eigen::Vector3d& p) const {
    double d = distance2_to_triangle(p, node(e, 0), node(e, 1), node(e, 2));
    if (!mesh_.elements[static_cast<std::size_t>(e)].is_triangle())
      d = std::min(d, distance2_to_triangle(p, node(e, 0), node(e, 2), node(e, 3)));
    return d;
  }
  Eigen::Array3i cell(const Eigen::Vector3d& p) const {
    Eigen::Array3i c;
    for (int k = 0; k < 3; ++k)
      c(k) = std::clamp(static_cast<int>(std::floor((p(k) - lo_(k)) / h_)), 0, n_[k] - 1);
    return c;
  }
  long long key(int i, int j, int k) const {
    return (static_cast<long long>(i) * n_[1] + j) * n_[2] + k;
  }
  const SurfaceMesh& mesh_;
  const std::vector<int>& elements_;
  Eigen::Vector3d lo_;
  double h_ = 1;
  std::array<int, 3> n_{};
  std::unordered_map<long long, std::vector<int>> cells_;
};

// Each wetted structural element joins the cell of its centroid on the smoothing mesh's grid
// coarsened c times along u and v, c the smallest integer with c^2 (elements per macroelement) >=
// patch_elements rounded (so a patch holds several non-coplanar facets of a curved body and can
// take up a force in every direction: a single flat facet cannot, int p n dA being parallel to its
// normal); the patches are the cells that hold an element, numbered in order. Each panel is cut
// into subdivision x subdivision bilinear sub-panels whose centres go to the nearest element.
EnergyPatches structural_element_patches(const SmoothingMesh& mesh, const FluidPanels& fluid,
                                         const SurfaceMesh& sm, const std::vector<int>& wetted,
                                         const std::vector<GaussPoint>& gp, double tolerance,
                                         int subdivision, int patch_elements) {
  EnergyPatches ep;
  const double per_macro =
      static_cast<double>(wetted.size()) / static_cast<double>(mesh.element_count());
  const int coarsening =
      std::max(1, static_cast<int>(std::lround(std::sqrt(patch_elements / per_macro))));
  Eigen::MatrixX3d xc(static_cast<Eigen::Index>(wetted.size()), 3);
  for (std::size_t k = 0; k < wetted.size(); ++k)
    xc.row(static_cast<Eigen::Index>(k)) = sm.element_centroid(wetted[k]).transpose();
  const ParametricPoints where = mesh.domain().locate(xc, tolerance, "structural element centroid");
  std::vector<int> macro_patch(static_cast<std::size_t>(mesh.element_count()), -1);
  std::vector<int> element_patch(static_cast<std::size_t>(sm.element_count()), -1);
  for (std::size_t k = 0; k < wetted.size(); ++k) {
    // The macroelement of the centroid on a grid coarser by `coarsening` along u and v.
    const int pk = where.patch[k];
    const PatchGrid& grid = mesh.grids()[static_cast<std::size_t>(pk)];
    const Eigen::Vector2d lo = mesh.domain().patch(pk).lower(),
                          hi = mesh.domain().patch(pk).upper();
    const int cu = std::max(1, grid.nu / coarsening), cv = std::max(1, grid.nv / coarsening);
    const int iu = std::clamp(
        static_cast<int>(std::floor((where.uv[k].x() - lo.x()) / (hi.x() - lo.x()) * cu)), 0,
        cu - 1);
    const int iv = std::clamp(
        static_cast<int>(std::floor((where.uv[k].y() - lo.y()) / (hi.y() - lo.y()) * cv)), 0,
        cv - 1);
    const int m = mesh.element_at(pk, lo + Eigen::Vector2d((iu + 0.5) / cu * (hi.x() - lo.x()),
                                                           (iv + 0.5) / cv * (hi.y() - lo.y())));
    int& id = macro_patch[static_cast<std::size_t>(m)];
    if (id < 0) id = ep.count++;
    element_patch[static_cast<std::size_t>(wetted[k])] = id;
  }
  for (const GaussPoint& g : gp)
    ep.gauss_patch.push_back(element_patch[static_cast<std::size_t>(g.element)]);
  const NearestElement finder(sm, wetted);
  const int np = static_cast<int>(fluid.centroids.rows());
  const bool whole = fluid.corners.rows() != np;
  const int n = whole ? 1 : subdivision;
  std::vector<double> share(static_cast<std::size_t>(ep.count), 0.0);
  std::vector<int> touched;
  for (int c = 0; c < np; ++c) {
    touched.clear();
    double total = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        Eigen::Vector3d x = fluid.centroids.row(c).transpose();
        double w = 1;
        if (!whole) {
          const double s = -1 + (2 * i + 1.0) / n, t = -1 + (2 * j + 1.0) / n;
          const auto corner = [&](int a) -> Eigen::Vector3d {
            return fluid.corners.block<1, 3>(c, 3 * a).transpose();
          };
          x = 0.25 * ((1 - s) * (1 - t) * corner(0) + (1 + s) * (1 - t) * corner(1) +
                      (1 + s) * (1 + t) * corner(2) + (1 - s) * (1 + t) * corner(3));
          const Eigen::Vector3d xs = 0.25 * (-(1 - t) * corner(0) + (1 - t) * corner(1) +
                                             (1 + t) * corner(2) - (1 + t) * corner(3));
          const Eigen::Vector3d xt = 0.25 * (-(1 - s) * corner(0) - (1 + s) * corner(1) +
                                             (1 + s) * corner(2) + (1 - s) * corner(3));
          w = xs.cross(xt).norm();
        }
        const int e = wetted[static_cast<std::size_t>(finder.nearest(x))];
        const int id = element_patch[static_cast<std::size_t>(e)];
        if (share[static_cast<std::size_t>(id)] == 0) touched.push_back(id);
        share[static_cast<std::size_t>(id)] += w;
        total += w;
      }
    for (int id : touched) {
      ep.panel_shares.push_back({id, c, share[static_cast<std::size_t>(id)] / total});
      share[static_cast<std::size_t>(id)] = 0;
    }
  }
  return ep;
}

void check_finite(const Eigen::MatrixXd& m, const char* what) {
  if (!m.allFinite())
    throw InputError("pressure transfer", std::string(what) + " contain NaN or Inf",
                     "give finite values");
}

}  // namespace

const char* to_string(PressureMethod m) {
  switch (m) {
    case PressureMethod::pure:
      return "pure smoothing";
    case PressureMethod::gf_s:
      return "GF-S";
    case PressureMethod::gf_f:
      return "GF-F";
    case PressureMethod::lf_s:
      return "LF-S";
  }
  return "?";
}

void PressureTransferOptions::validate() const {
  smoothing.validate();
  if (!(lambda > 0) || !std::isfinite(lambda))
    throw InputError("pressure transfer options", "lambda must be positive and finite",
                     "give the LF-S penalty lambda > 0 (e.g. 1e4)");
  if (!(gamma_max > 0) || !std::isfinite(gamma_max))
    throw InputError("pressure transfer options", "gamma_max must be positive and finite");
  if (!(constraint_tolerance > 0 && constraint_tolerance < 1))
    throw InputError("pressure transfer options", "constraint_tolerance must lie in (0, 1)");
  if (panel_subdivision < 1 || panel_subdivision > 64)
    throw InputError("pressure transfer options", "panel_subdivision must lie in 1..64");
  if (patch_elements < 1)
    throw InputError("pressure transfer options", "patch_elements must be >= 1");
  if (!(patch_rank_tolerance >= 0 && patch_rank_tolerance < 1))
    throw InputError("pressure transfer options", "patch_rank_tolerance must lie in [0, 1)");
  if (!(projection_tolerance >= 0))
    throw InputError("pressure transfer options", "projection_tolerance must be >= 0");
}

std::string PressureTransferSummary::text() const {
  std::ostringstream s;
  s << to_string(method) << ": " << panels << " panels -> " << structural_nodes
    << " structural nodes (" << gauss_points << " Gauss points), " << modes << " modes";
  if (method == PressureMethod::gf_s || method == PressureMethod::gf_f)
    s << ", " << constrained_modes << " constrained (rank " << constraint_rank << ")";
  if (method == PressureMethod::lf_s)
    s << ", " << energy_patches << " energy patches (" << energy_directions_dropped
      << " nearly dependent work directions dropped)";
  s << ", " << factorisations << " factorisation, max distance off the patches " << max_distance
    << " m, set up in " << seconds << " s; " << smoothing.text();
  return s.str();
}

FluidPanels fluid_panels(const SurfaceMesh& fluid, const Eigen::MatrixXd& centroid_modes) {
  const int np = fluid.element_count();
  if (centroid_modes.rows() < 3 * np)
    throw InputError("pressure transfer", "the fluid mode shapes need 3 rows per panel centroid");
  FluidPanels f;
  f.centroids.resize(np, 3);
  f.normals.resize(np, 3);
  f.areas.resize(np);
  f.normal_modes.resize(np, centroid_modes.cols());
  f.corners.resize(np, 12);
  for (int c = 0; c < np; ++c) {
    f.centroids.row(c) = fluid.element_centroid(c).transpose();
    const Eigen::Vector3d n = fluid.element_normal(c);
    f.normals.row(c) = n.transpose();
    f.areas(c) = fluid.element_area(c);
    const MeshElement& el = fluid.elements[static_cast<std::size_t>(c)];
    for (int a = 0; a < 4; ++a)
      f.corners.block<1, 3>(c, 3 * a) =
          fluid.nodes.row(el.nodes[static_cast<std::size_t>(std::min(a, el.node_count() - 1))]);
    for (Eigen::Index i = 0; i < centroid_modes.cols(); ++i)
      f.normal_modes(c, i) = -n.dot(centroid_modes.block<3, 1>(3 * c, i));
  }
  return f;
}

Eigen::MatrixXd translations_of(const Eigen::MatrixXd& s) {
  if (s.rows() % 6 != 0) throw InputError("mode shapes", "need 6 rows per node");
  const Eigen::Index nn = s.rows() / 6;
  Eigen::MatrixXd t(3 * nn, s.cols());
  for (Eigen::Index m = 0; m < nn; ++m) t.middleRows(3 * m, 3) = s.middleRows(6 * m, 3);
  return t;
}

PressureTransfer::PressureTransfer(SmoothingMesh mesh, FluidPanels fluid,
                                   StructuralSurface structure,
                                   const PressureTransferOptions& options)
    : fluid_(std::move(fluid)), structure_(std::move(structure)), options_(options) {
  options_.validate();
  const Stopwatch clock;
  const int np = static_cast<int>(fluid_.centroids.rows());
  const int nm = static_cast<int>(fluid_.normal_modes.cols());
  const SurfaceMesh& sm = structure_.mesh;
  const int nn = sm.node_count();
  if (np == 0) throw InputError("pressure transfer", "there are no fluid panels");
  if (fluid_.areas.size() != np || fluid_.normals.rows() != np || fluid_.normal_modes.rows() != np)
    throw InputError("pressure transfer",
                     "the panel areas, normals and modal normal displacements need one row per "
                     "panel centroid");
  if (!(fluid_.areas.array() > 0).all())
    throw InputError("pressure transfer", "a panel area is not positive",
                     "remove degenerate panels from the fluid mesh");
  check_finite(fluid_.centroids, "the panel centroids");
  check_finite(fluid_.normal_modes, "the fluid modal normal displacements");
  if (structure_.modes.rows() != 3 * nn || structure_.modes.cols() != nm)
    throw InputError("pressure transfer",
                     "the structural modes need 3 rows per structural node and as many columns as "
                     "the fluid modes",
                     "give the nodal translations (translations_of) of the same modes");
  check_finite(structure_.modes, "the structural modes");
  if (structure_.wetted_elements.empty())
    for (int e = 0; e < sm.element_count(); ++e) structure_.wetted_elements.push_back(e);
  for (int e : structure_.wetted_elements)
    if (e < 0 || e >= sm.element_count())
      throw InputError("pressure transfer", "a wetted element index is not an element of the mesh");

  const ParametricDomain& dom = mesh.domain();
  const double tol =
      options_.projection_tolerance > 0 ? options_.projection_tolerance : 0.02 * dom.size();
  const ParametricPoints panels = dom.locate(fluid_.centroids, tol, "fluid panel centroid");

  // Wetted nodes and Gauss points on the parametric domain.
  std::vector<int> wetted_nodes, is_wetted(static_cast<std::size_t>(nn), 0);
  for (int e : structure_.wetted_elements)
    for (int a = 0; a < sm.elements[static_cast<std::size_t>(e)].node_count(); ++a)
      is_wetted[static_cast<std::size_t>(sm.elements[static_cast<std::size_t>(e)].nodes[a])] = 1;
  for (int m = 0; m < nn; ++m)
    if (is_wetted[static_cast<std::size_t>(m)]) wetted_nodes.push_back(m);
  Eigen::MatrixX3d xw(static_cast<Eigen::Index>(wetted_nodes.size()), 3);
  for (std::size_t k = 0; k < wetted_nodes.size(); ++k)
    xw.row(static_cast<Eigen::Index>(k)) = sm.nodes.row(wetted_nodes[k]);
  const ParametricPoints nodes = dom.locate(xw, tol, "structural node");
  const std::vector<GaussPoint> gp = gauss_points(sm, structure_.wetted_elements);
  const int ng = static_cast<int>(gp.size());
  Eigen::MatrixX3d xg(ng, 3);
  for (int g = 0; g < ng; ++g) xg.row(g) = gp[static_cast<std::size_t>(g)].x.transpose();
  const ParametricPoints gauss = dom.locate(xg, tol, "structural Gauss point");

  const int nd = mesh.dof_count();
  {
    const Eigen::SparseMatrix<double> ew = evaluation_matrix(mesh, nodes);
    std::vector<Eigen::Triplet<double>> t;
    for (std::size_t k = 0; k < wetted_nodes.size(); ++k)
      t.emplace_back(wetted_nodes[k], static_cast<int>(k), 1.0);
    Eigen::SparseMatrix<double> r(nn, static_cast<Eigen::Index>(wetted_nodes.size()));
    r.setFromTriplets(t.begin(), t.end());
    node_eval_ = r * ew;
  }
  const Eigen::SparseMatrix<double> eg = evaluation_matrix(mesh, gauss);
  // L: (3 n_nodes) x n_gauss, f = L p(gauss) with n into the structure.
  Eigen::SparseMatrix<double> l(3 * nn, ng);
  {
    std::vector<Eigen::Triplet<double>> t;
    for (int g = 0; g < ng; ++g) {
      const GaussPoint& q = gp[static_cast<std::size_t>(g)];
      const MeshElement& el = sm.elements[static_cast<std::size_t>(q.element)];
      for (int a = 0; a < el.node_count(); ++a)
        for (int k = 0; k < 3; ++k)
          t.emplace_back(3 * el.nodes[static_cast<std::size_t>(a)] + k, g,
                         -q.weight * q.n[static_cast<std::size_t>(a)] * q.normal(k));
    }
    l.setFromTriplets(t.begin(), t.end());
  }
  load_ = l * eg;
  h_struct_ = structure_.modes.transpose() * load_;  // W = Psi^T f
  fluid_weights_ = (fluid_.normal_modes.array().colwise() * fluid_.areas.array()).transpose();

  summary_.method = options_.method;
  summary_.panels = np;
  summary_.structural_nodes = static_cast<int>(wetted_nodes.size());
  summary_.gauss_points = ng;
  summary_.modes = nm;
  summary_.max_distance =
      std::max({panels.max_distance(), nodes.max_distance(), gauss.max_distance()});

  Eigen::SparseMatrix<double> extra;
  if (options_.method == PressureMethod::lf_s && nm > 0) {
    // Energy patches and the fluid and structural work in each (FORMULATION.md 4; see the
    // header): every structural Gauss point and every share of a fluid panel belongs to one patch.
    const EnergyPatches ep =
        options_.energy_patches == EnergyPatchKind::smoothing_elements
            ? smoothing_element_patches(mesh, panels, gauss)
            : structural_element_patches(mesh, fluid_, sm, structure_.wetted_elements, gp, tol,
                                         options_.panel_subdivision, options_.patch_elements);
    const int ne = ep.count;
    const Eigen::MatrixXd lt_psi = Eigen::MatrixXd(l.transpose() * structure_.modes);  // ng x nm
    // Scale of mode i's work per patch: Fbar_i, the RMS over the patches of the work a unit
    // pressure does (fluid side, sum |z_ic| A_c), or of the modal displacement's magnitude
    // (sum w_g |psi_i(g)| on the structural side) with GammaScale::displacement.
    Eigen::MatrixXd fbar = Eigen::MatrixXd::Zero(ne, nm);
    if (options_.gamma_scale == GammaScale::normal_work) {
      for (const PanelShare& s : ep.panel_shares)
        fbar.row(s.patch) += s.fraction * fluid_weights_.col(s.panel).cwiseAbs().transpose();
    } else {
      for (int g = 0; g < ng; ++g) {
        const GaussPoint& q = gp[static_cast<std::size_t>(g)];
        const MeshElement& el = sm.elements[static_cast<std::size_t>(q.element)];
        for (int i = 0; i < nm; ++i) {
          Eigen::Vector3d u = Eigen::Vector3d::Zero();
          for (int a = 0; a < el.node_count(); ++a)
            u += q.n[static_cast<std::size_t>(a)] *
                 structure_.modes.block<3, 1>(3 * el.nodes[static_cast<std::size_t>(a)], i);
          fbar(ep.gauss_patch[static_cast<std::size_t>(g)], i) += q.weight * u.norm();
        }
      }
    }
    Eigen::VectorXd f2(nm), gamma = Eigen::VectorXd::Zero(nm);
    for (int i = 0; i < nm; ++i) f2(i) = fbar.col(i).squaredNorm() / ne;
    const double f2max = f2.maxCoeff();
    // Modes whose scale is below constraint_tolerance of the largest get no penalty: with the
    // normal-work scale those that do no work on the fluid mesh; with the displacement scale only
    // modes that do not move the wetted surface, so a mode that does (nearly) no work on the fluid
    // mesh but some on the faceted structure (roll of the half-cylinder about its axis) is held
    // to the fluid's (nearly) zero.
    const double tol2 = options_.constraint_tolerance * options_.constraint_tolerance;
    for (int i = 0; i < nm; ++i)
      if (f2(i) > tol2 * f2max) gamma(i) = std::min(options_.gamma_max / f2max, 1.0 / f2(i));
    summary_.gamma.assign(gamma.data(), gamma.data() + nm);
    summary_.energy_patches = ne;
    const Eigen::VectorXd sg = gamma.cwiseSqrt();
    // P (ne nm x ng): sqrt(gamma_i) w_g z_i(g), so W^e = P_e p(gauss); Q likewise for the panels.
    // Each patch's nm rows are first rotated onto the eigenvectors of the Gram matrix of its
    // scaled work functions, G^e_ik = sum_g w_g zt_i(g) zt_k(g) with zt_i = sqrt(gamma_i) z_i, and
    // the directions whose RMS is below patch_rank_tolerance of the patch's strongest are
    // dropped: combinations of modes that (nearly) do not move the patch's surface normally
    // (the barge's bending modes over one patch of its bottom are almost a plane, so they and
    // heave, roll and pitch are nearly dependent there) cannot take up the patch's small work
    // mismatch without a large local distortion of the field. The rotation alone changes
    // nothing (the penalty is a sum of squares per patch).
    std::vector<std::vector<int>> patch_gauss(static_cast<std::size_t>(ne));
    for (int g = 0; g < ng; ++g)
      patch_gauss[static_cast<std::size_t>(ep.gauss_patch[static_cast<std::size_t>(g)])].push_back(
          g);
    std::vector<Eigen::MatrixXd> basis(static_cast<std::size_t>(ne));
    const double rank_tol2 = options_.patch_rank_tolerance * options_.patch_rank_tolerance;
    int dropped = 0;
    for (int e = 0; e < ne; ++e) {
      Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(nm, nm);
      for (int g : patch_gauss[static_cast<std::size_t>(e)]) {
        const double w = gp[static_cast<std::size_t>(g)].weight;
        if (!(w > 0)) continue;
        const Eigen::VectorXd z = sg.cwiseProduct(lt_psi.row(g).transpose());
        gram.noalias() += z * z.transpose() / w;
      }
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(gram);
      const Eigen::VectorXd lam = es.eigenvalues();
      const double top = lam.size() ? lam.maxCoeff() : 0.0;
      std::vector<int> keep;
      for (int k = 0; k < nm; ++k)
        if (top > 0 && lam(k) > rank_tol2 * top) keep.push_back(k);
      dropped += nm - static_cast<int>(keep.size());
      Eigen::MatrixXd& b = basis[static_cast<std::size_t>(e)];
      b.resize(nm, static_cast<Eigen::Index>(keep.size()));
      for (std::size_t k = 0; k < keep.size(); ++k)
        b.col(static_cast<Eigen::Index>(k)) = es.eigenvectors().col(keep[k]);
    }
    summary_.energy_directions_dropped = dropped;
    std::vector<Eigen::Triplet<double>> tp, tq;
    for (int g = 0; g < ng; ++g) {
      const int e = ep.gauss_patch[static_cast<std::size_t>(g)];
      const Eigen::MatrixXd& b = basis[static_cast<std::size_t>(e)];
      const Eigen::VectorXd c = b.transpose() * sg.cwiseProduct(lt_psi.row(g).transpose());
      for (int k = 0; k < c.size(); ++k)
        if (c(k) != 0) tp.emplace_back(e * nm + k, g, c(k));
    }
    for (const PanelShare& s : ep.panel_shares) {
      const Eigen::MatrixXd& b = basis[static_cast<std::size_t>(s.patch)];
      const Eigen::VectorXd c =
          b.transpose() * (s.fraction * sg.cwiseProduct(fluid_weights_.col(s.panel)));
      for (int k = 0; k < c.size(); ++k)
        if (c(k) != 0) tq.emplace_back(s.patch * nm + k, s.panel, c(k));
    }
    Eigen::SparseMatrix<double> pm(ne * nm, ng), q(ne * nm, np);
    pm.setFromTriplets(tp.begin(), tp.end());
    q.setFromTriplets(tq.begin(), tq.end());
    const Eigen::SparseMatrix<double> pe = pm * eg;
    extra = options_.lambda * Eigen::SparseMatrix<double>(pe.transpose() * pe);
    lfs_rhs_ = options_.lambda * Eigen::SparseMatrix<double>(pe.transpose() * q);
  }
  system_ = std::make_unique<SmoothingSystem>(std::move(mesh), panels, options_.smoothing, extra);
  summary_.factorisations = 1;

  if ((options_.method == PressureMethod::gf_s || options_.method == PressureMethod::gf_f) &&
      nm > 0) {
    const Eigen::MatrixXd h = options_.method == PressureMethod::gf_s
                                  ? h_struct_
                                  : Eigen::MatrixXd(fluid_weights_ * system_->data_matrix());
    const double hmax = h.rowwise().norm().maxCoeff();
    for (int i = 0; i < nm; ++i)
      if (hmax > 0 && h.row(i).norm() > options_.constraint_tolerance * hmax) kept_.push_back(i);
    h_.resize(static_cast<Eigen::Index>(kept_.size()), nd);
    for (std::size_t k = 0; k < kept_.size(); ++k)
      h_.row(static_cast<Eigen::Index>(k)) = h.row(kept_[k]);
    if (!kept_.empty()) {
      y_ = system_->solve(h_.transpose());
      const Eigen::MatrixXd s = h_ * y_;
      Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(s);
      cod.setThreshold(options_.constraint_tolerance);
      schur_pinv_ = cod.pseudoInverse();
      summary_.constraint_rank = static_cast<int>(cod.rank());
    }
    summary_.constrained_modes = static_cast<int>(kept_.size());
  }
  summary_.smoothing = system_->summary();
  summary_.seconds = clock.seconds();
}

Eigen::MatrixXd PressureTransfer::smooth(const Eigen::MatrixXd& pressures) const {
  if (pressures.rows() != fluid_.centroids.rows())
    throw InputError("pressure transfer", "the pressures need one row per fluid panel");
  check_finite(pressures, "the panel pressures");
  const Eigen::SparseMatrix<double>& s = system_->data_matrix();
  Eigen::MatrixXd rhs = (1.0 / static_cast<double>(s.rows())) * (s.transpose() * pressures);
  if (lfs_rhs_.nonZeros() > 0) rhs += lfs_rhs_ * pressures;
  Eigen::MatrixXd d = system_->solve(rhs);
  if (!kept_.empty()) {
    Eigen::MatrixXd ff(static_cast<Eigen::Index>(kept_.size()), pressures.cols());
    for (std::size_t k = 0; k < kept_.size(); ++k)
      ff.row(static_cast<Eigen::Index>(k)) = fluid_weights_.row(kept_[k]) * pressures;
    d -= y_ * (schur_pinv_ * (h_ * d - ff));
  }
  return d;
}

PressureTransferResult PressureTransfer::apply(const Eigen::MatrixXcd& pressures) const {
  const Eigen::Index nf = pressures.cols();
  Eigen::MatrixXd p(pressures.rows(), 2 * nf);
  p << pressures.real(), pressures.imag();
  const Eigen::MatrixXd d = smooth(p);
  const auto cplx = [nf](const Eigen::MatrixXd& m) {
    Eigen::MatrixXcd c(m.rows(), nf);
    c.real() = m.leftCols(nf);
    c.imag() = m.rightCols(nf);
    return c;
  };
  PressureTransferResult r;
  r.node_pressure = cplx(node_eval_ * d);
  r.nodal_forces = cplx(load_ * d);
  r.structure_forces = cplx(h_struct_ * d);
  r.fluid_forces = fluid_weights_ * pressures;
  const Eigen::Index nn = structure_.mesh.node_count();
  r.total_force = Eigen::MatrixX3cd::Zero(nf, 3);
  for (Eigen::Index m = 0; m < nn; ++m)
    for (int k = 0; k < 3; ++k) r.total_force.col(k) += r.nodal_forces.row(3 * m + k).transpose();
  r.fluid_total_force = Eigen::MatrixX3cd::Zero(nf, 3);
  for (int k = 0; k < 3; ++k)
    r.fluid_total_force.col(k) =
        -(pressures.transpose() * (fluid_.areas.array() * fluid_.normals.col(k).array()).matrix());
  r.work_mismatch.resize(nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const double ref = r.fluid_forces.rows() ? r.fluid_forces.col(f).cwiseAbs().maxCoeff() : 0.0;
    r.work_mismatch(f) =
        ref > 0 ? (r.structure_forces.col(f) - r.fluid_forces.col(f)).cwiseAbs().maxCoeff() / ref
                : 0.0;
  }
  return r;
}

}  // namespace flexwave
