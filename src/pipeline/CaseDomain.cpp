#include "pipeline/CaseDomain.hpp"

#include "core/Error.hpp"

namespace flexwave {

ParametricDomain build_parametric_domain(const CaseSpec& c) {
  const MeshSource& s = c.structure;
  const auto param = [&](const char* key) { return s.parameters.at(key); };
  const std::string& g = s.generator;
  if (g == "barge" || g == "box") return box_domain(param("length"), param("beam"), param("draft"));
  if (g == "halfcylinder") return half_cylinder_domain(param("length"), param("radius"));
  if (g == "hemisphere") return hemisphere_domain(param("radius"));
  throw InputError(c.file.string(),
                   "no parametric description of the wetted surface for the structure '" +
                       (g.empty() ? s.file.string() : g) + "'",
                   "the transfer supports the barge, box, half-cylinder and hemisphere generators");
}

}  // namespace flexwave
