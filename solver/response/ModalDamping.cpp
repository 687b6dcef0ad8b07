#include "solver/response/ModalDamping.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/Error.hpp"

namespace flexwave {
namespace {

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

Eigen::MatrixXd modal_structural_damping(const Eigen::MatrixXd& modal_mass,
                                         const Eigen::VectorXd& dry_omega,
                                         const Eigen::VectorXd& ratios) {
  const char* where = "structural damping";
  const Eigen::Index n = modal_mass.rows();
  if (modal_mass.cols() != n)
    throw InputError(where, "the modal mass is " + std::to_string(modal_mass.rows()) + " x " +
                                std::to_string(modal_mass.cols()) + ", not square");
  if (dry_omega.size() != n)
    throw InputError(where, "there are " + std::to_string(dry_omega.size()) +
                                " dry frequencies for " + std::to_string(n) + " modes");
  if (ratios.size() != n)
    throw InputError(where,
                     "there are " + std::to_string(ratios.size()) + " damping ratios for " +
                         std::to_string(n) + " modes",
                     "give one damping ratio per mode (0 for the rigid modes)");
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const std::string mode = "mode " + std::to_string(j + 1);
    const double z = ratios(j), w = dry_omega(j), m = modal_mass(j, j);
    if (!std::isfinite(z) || z < 0.0 || z >= 1.0)
      throw InputError(where, mode + ": damping ratio " + number(z) + " is not in [0, 1)",
                       "give a fraction of critical damping, e.g. 0.02 for 2 %");
    if (!std::isfinite(w) || w < 0.0)
      throw InputError(where, mode + ": dry frequency " + number(w) + " rad/s is not >= 0");
    if (!std::isfinite(m) || m < 0.0)
      throw InputError(where, mode + ": modal mass " + number(m) + " is not >= 0");
    b(j, j) = 2.0 * z * w * m;
  }
  return b;
}

}  // namespace flexwave
