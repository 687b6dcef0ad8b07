// Input checks shared by the pressure mappings' set-up and application.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/Error.hpp"

namespace flexwave {

// InputError "<what> contain NaN or Inf" unless every entry of m is finite.
inline void check_finite(const Eigen::MatrixXd& m, const char* what) {
  if (!m.allFinite())
    throw InputError("pressure transfer", std::string(what) + " contain NaN or Inf",
                     "give finite values");
}

}  // namespace flexwave
