// The parametric description of a case's wetted surface (transfer, Huang 2004 ch. 3-4): the
// patches both meshes are mapped onto for smoothing. From the case's [[patches]] and the
// structure generator's dimensions.
#pragma once

#include "core/CaseSpec.hpp"
#include "transfer/ParametricDomain.hpp"

namespace flexwave {

// Throws InputError naming the case file when the case's patches do not describe a surface the
// program can build (the fix: the patch types of docs/CASES.md for the generator).
ParametricDomain build_parametric_domain(const CaseSpec& c);

}  // namespace flexwave
