// The generator registry (pipeline/GeneratorRegistry.hpp) and the case schema's generator
// parameters (io/GeneratorParameters.hpp) list the same generators, and every entry builds both
// meshes and a parametric domain on which its own wetted structural nodes lie.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/Error.hpp"
#include "io/GeneratorParameters.hpp"
#include "pipeline/GeneratorRegistry.hpp"

namespace flexwave {
namespace {

TEST(GeneratorRegistry, ListsTheSchemasGenerators) {
  std::set<std::string> schema, registry;
  for (const GeneratorDecl& g : generator_decls()) schema.insert(g.name);
  for (const GeneratorEntry& e : generator_registry()) registry.insert(e.name);
  EXPECT_EQ(schema, registry);
  EXPECT_THROW(generator_entry("wigley", "case.toml"), InputError);
}

TEST(GeneratorRegistry, EveryEntryBuildsItsMeshesAndDomain) {
  for (const GeneratorDecl& g : generator_decls()) {
    MeshSource m;
    m.generator = g.name;
    for (const GeneratorParameter& p : g.parameters) m.parameters[p.name] = p.default_value;
    const GeneratorEntry& e = generator_entry(g.name, "test");
    double size = 1e300;  // half the smallest dimension (bulkhead spacings aside)
    for (const GeneratorParameter& p : g.parameters)
      if (p.unit == "m" && p.name.find("spacing") == std::string::npos)
        size = std::min(size, 0.5 * p.default_value);
    const SurfaceMesh fluid = e.fluid(m, size);
    const SurfaceMesh structure = e.structure(m, size);
    EXPECT_GT(fluid.element_count(), 0) << g.name;
    EXPECT_GE(structure.element_count(), fluid.element_count() / 4) << g.name;
    const GeneratorSurface s = e.surface(m);
    EXPECT_FALSE(s.patches.empty()) << g.name;
    // Every fluid node lies on the domain (the transfer's projection finds it).
    const ParametricPoints p = s.domain.locate(fluid.nodes, 1e-3 * s.domain.size(), "fluid node");
    EXPECT_LT(p.max_distance(), 1e-6 * s.domain.size()) << g.name;
  }
}

}  // namespace
}  // namespace flexwave
