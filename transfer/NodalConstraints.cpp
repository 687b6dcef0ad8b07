#include "transfer/NodalConstraints.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/Error.hpp"

namespace flexwave {

namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

// The clusters of dofs linked by relations (union-find): for each root dof, the indices of its
// relations (by their first dof) and its dofs (ascending); empty for the other dofs. Throws
// InputError for a relation that names a dof outside [0, n).
struct Clusters {
  std::vector<std::vector<int>> relations, dofs;
};
Clusters relation_clusters(int n, const std::vector<LinearRelation>& relations) {
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  for (const LinearRelation& r : relations)
    for (const auto& [dof, c] : r.terms) {
      if (dof < 0 || dof >= n) throw InputError("nodal constraint", "names a dof out of range");
      if (c != 0) {
        const int a = find_root(parent, r.terms.front().first), b = find_root(parent, dof);
        if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
      }
    }
  Clusters cl;
  cl.relations.resize(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < relations.size(); ++k)
    if (!relations[k].terms.empty())
      cl.relations[static_cast<std::size_t>(find_root(parent, relations[k].terms.front().first))]
          .push_back(static_cast<int>(k));
  cl.dofs.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) cl.dofs[static_cast<std::size_t>(find_root(parent, i))].push_back(i);
  return cl;
}

// The coefficients of one cluster's relations rel (rows) over its dofs (columns, in that order),
// each row scaled to a largest magnitude of 1.
Eigen::MatrixXd cluster_matrix(const std::vector<LinearRelation>& relations,
                               const std::vector<int>& rel, const std::vector<int>& dofs) {
  const int m = static_cast<int>(dofs.size());
  const int r = static_cast<int>(rel.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(r, m);
  for (int i = 0; i < r; ++i)
    for (const auto& [dof, c] :
         relations[static_cast<std::size_t>(rel[static_cast<std::size_t>(i)])].terms) {
      const auto it = std::find(dofs.begin(), dofs.end(), dof);
      a(i, static_cast<int>(it - dofs.begin())) += c;
    }
  for (int i = 0; i < r; ++i) {
    const double s = a.row(i).cwiseAbs().maxCoeff();
    if (s > 0) a.row(i) /= s;
  }
  return a;
}

// Gauss-Jordan elimination of a in place with partial pivoting, columns in order (pivots above
// tolerance): returns each column's pivot row, -1 for the free columns.
std::vector<int> gauss_jordan(Eigen::MatrixXd& a, double tolerance) {
  const int r = static_cast<int>(a.rows()), m = static_cast<int>(a.cols());
  std::vector<int> pivot_row_of(static_cast<std::size_t>(m), -1);
  std::vector<char> used(static_cast<std::size_t>(r), 0);
  for (int c = 0; c < m; ++c) {
    int best = -1;
    double best_v = tolerance;
    for (int i = 0; i < r; ++i)
      if (!used[static_cast<std::size_t>(i)] && std::abs(a(i, c)) > best_v) {
        best_v = std::abs(a(i, c));
        best = i;
      }
    if (best < 0) continue;
    used[static_cast<std::size_t>(best)] = 1;
    pivot_row_of[static_cast<std::size_t>(c)] = best;
    a.row(best) /= a(best, c);
    for (int i = 0; i < r; ++i)
      if (i != best && a(i, c) != 0) a.row(i) -= a(i, c) * a.row(best);
  }
  return pivot_row_of;
}

// A constrained dof and its value as a combination of independent dofs (dof, factor).
using Rule = std::pair<int, std::vector<std::pair<int, double>>>;

// The rules of one cluster (its relations rel over its dofs, in order of preference): the pivot
// columns of the eliminated system in terms of the free ones.
void cluster_rules(const std::vector<LinearRelation>& relations, const std::vector<int>& rel,
                   const std::vector<int>& dofs, double tolerance, std::vector<Rule>& rules) {
  Eigen::MatrixXd a = cluster_matrix(relations, rel, dofs);
  const std::vector<int> pivot_row_of = gauss_jordan(a, tolerance);
  const int m = static_cast<int>(dofs.size());
  for (int c = 0; c < m; ++c) {
    const int row = pivot_row_of[static_cast<std::size_t>(c)];
    if (row < 0) continue;
    std::vector<std::pair<int, double>> combo;
    for (int f = 0; f < m; ++f)
      if (pivot_row_of[static_cast<std::size_t>(f)] < 0 && std::abs(a(row, f)) > 1e-14)
        combo.emplace_back(dofs[static_cast<std::size_t>(f)], -a(row, f));
    rules.emplace_back(dofs[static_cast<std::size_t>(c)], std::move(combo));
  }
}

}  // namespace

NodalConstraints::NodalConstraints(int n, const std::vector<LinearRelation>& relations,
                                   double tolerance) {
  const Clusters clusters = relation_clusters(n, relations);
  std::vector<char> first(static_cast<std::size_t>(n), 0);
  for (const LinearRelation& r : relations)
    if (!r.terms.empty()) first[static_cast<std::size_t>(r.terms.front().first)] = 1;
  std::vector<Rule> rules;
  for (int root = 0; root < n; ++root) {
    const auto& rel = clusters.relations[static_cast<std::size_t>(root)];
    if (rel.empty()) continue;
    std::vector<int> dofs = clusters.dofs[static_cast<std::size_t>(root)];
    // Prefer constraining the dof a relation names first, then the larger index.
    std::sort(dofs.begin(), dofs.end(), [&](int l, int r) {
      const bool fl = first[static_cast<std::size_t>(l)], fr = first[static_cast<std::size_t>(r)];
      return fl != fr ? fl : l > r;
    });
    cluster_rules(relations, rel, dofs, tolerance, rules);
  }
  std::vector<char> constrained(static_cast<std::size_t>(n), 0);
  for (const Rule& rule : rules) constrained[static_cast<std::size_t>(rule.first)] = 1;

  independent_index_.assign(static_cast<std::size_t>(n), -1);
  int k = 0;
  for (int i = 0; i < n; ++i)
    if (!constrained[static_cast<std::size_t>(i)])
      independent_index_[static_cast<std::size_t>(i)] = k++;
  std::vector<Eigen::Triplet<double>> trip;
  for (int i = 0; i < n; ++i)
    if (independent_index_[static_cast<std::size_t>(i)] >= 0)
      trip.emplace_back(i, independent_index_[static_cast<std::size_t>(i)], 1.0);
  for (const auto& [dof, combo] : rules)
    for (const auto& [f, u] : combo)
      trip.emplace_back(dof, independent_index_[static_cast<std::size_t>(f)], u);
  t_.resize(n, k);
  t_.setFromTriplets(trip.begin(), trip.end());
}

double NodalConstraints::max_residual(const std::vector<LinearRelation>& relations,
                                      const Eigen::MatrixXd& d) const {
  double worst = 0;
  for (const LinearRelation& r : relations)
    for (Eigen::Index j = 0; j < d.cols(); ++j) {
      double sum = 0, scale = 0;
      for (const auto& [dof, c] : r.terms) {
        sum += c * d(dof, j);
        scale = std::max(scale, std::abs(c * d(dof, j)));
      }
      if (scale > 0) worst = std::max(worst, std::abs(sum) / scale);
    }
  return worst;
}

}  // namespace flexwave
