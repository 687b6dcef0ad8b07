#include "transfer/EnergyPatches.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace flexwave {

namespace {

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
}  // namespace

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

}  // namespace flexwave
