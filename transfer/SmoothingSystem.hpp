// The assembled and factorised SEA system for one set of data points (Huang 2004, eqs. 2.10,
// 2.13-2.16; docs/FORMULATION.md 1.1-1.4):
//   K = (1/N) S^T S + sum_e sum_{t in e} [alpha c_a^e int B^T B + beta c_b^e A C^T D C] + K_extra,
//   K^ = T^T K T (appendix I), factorised once (CHOLMOD); each column of data is one more
//   right-hand side T^T (1/N) S^T p^f.
// S (N x n_dofs) holds the interpolation rows at the data points. K_extra is an optional
// symmetric positive semidefinite term on the full dofs (the LF-S penalty of section 3.4.1.4).
#pragma once

#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

#include "solver/linalg/SparseCholesky.hpp"
#include "transfer/InterfaceConstraints.hpp"
#include "transfer/NodalConstraints.hpp"
#include "transfer/SmoothingMesh.hpp"

namespace flexwave {

// c_a^e and c_b^e of (2.10), lost in the seed ([R] in FORMULATION.md 1.1).
enum class PenaltyWeights {
  area_fraction,  // c_a = Omega_e / Omega, c_b = Omega_e^2 / Omega (mesh-independent)
  unit,           // c_a = 1, c_b = Omega_e
};

struct SmoothingOptions {
  double alpha = 1.0;  // dimensionless gradient penalty, > 0 (seed: 1; insensitive in 0.1..1e4)
  double beta = 0.0;   // dimensionless curvature penalty, >= 0 (seed: 0 for pressure)
  PenaltyWeights weights = PenaltyWeights::area_fraction;
  void validate() const;  // InputError naming the option
};

struct SmoothingSummary {
  int data_points = 0, elements = 0, dofs = 0, independent_dofs = 0, relations = 0;
  InterfaceReport interface;
  double max_constraint_residual = 0;  // of T applied to random dofs (should be ~1e-16)
  double rcond = 0;                    // reciprocal condition estimate of K^ (CHOLMOD)
  double seconds = 0;                  // assembly and factorisation
  std::string text() const;
};

class SmoothingSystem {
 public:
  // InputError for bad options, for a macroelement that no data point touches (beta = 0, no
  // K_extra), naming it, and for data that leave K^ numerically singular (reciprocal condition
  // estimate < 1e-12). NumericalError if the factorisation fails.
  SmoothingSystem(SmoothingMesh mesh, const ParametricPoints& data, const SmoothingOptions& options,
                  const Eigen::SparseMatrix<double>& extra_stiffness = {});

  const SmoothingMesh& mesh() const { return mesh_; }
  const SmoothingSummary& summary() const { return summary_; }
  const NodalConstraints& constraints() const { return *constraints_; }
  const std::vector<LinearRelation>& relations() const { return relations_; }
  const Eigen::SparseMatrix<double>& data_matrix() const { return s_; }

  // Full nodal dofs (n_dofs x m) of the smoothed fields of the columns of values (N x m).
  Eigen::MatrixXd smooth(const Eigen::MatrixXd& values) const;
  // Full nodal dofs solving K d = rhs (rhs on the full dofs, n_dofs x m), with d = T d^.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const;

 private:
  SmoothingMesh mesh_;
  Eigen::SparseMatrix<double> s_;
  std::vector<LinearRelation> relations_;
  std::unique_ptr<NodalConstraints> constraints_;
  std::unique_ptr<SparseCholesky> factor_;
  SmoothingSummary summary_;
};

// E (n_points x n_dofs) with p(points) = E d.
Eigen::SparseMatrix<double> evaluation_matrix(const SmoothingMesh& mesh,
                                              const ParametricPoints& points);

}  // namespace flexwave
