// The built-in mesh generators, one entry each: the structural and fluid meshes it builds from the
// case's parameters, the parametric description of its wetted surface for the transfers (the
// [[patches]] a case may give for it, and the domain), and its wetted element sets. The
// parameters themselves (name, unit, default, range, help) are part of the case schema,
// io/GeneratorParameters.cpp; tests/unit/test_generator_registry.cpp checks that both list the
// same generators.
//
// To add a generator: its mesh functions in src/core/generators/<Name>Generator.{hpp,cpp}, its
// parameters in io/GeneratorParameters.cpp, its entry here (GeneratorRegistry.cpp), a test.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/CaseSpec.hpp"
#include "core/SurfaceMesh.hpp"
#include "transfer/ParametricDomain.hpp"

namespace flexwave {

// One [[patches]] entry that a generator's wetted surface needs. Plane entries stand for the
// unfolded box and carry no geometry; curved ones are checked against the generator's axis point
// (origin), axis direction (any sign) and radius.
struct NeededPatch {
  std::string type;
  std::vector<std::string> groups;
  bool curved = false;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> axis;  // absent: not checked (the sphere)
  double radius = 0;
};

struct GeneratorSurface {
  std::vector<NeededPatch> patches;
  ParametricDomain domain;
};

struct GeneratorEntry {
  std::string name;
  // The mesh of `m` (generator and parameters) at element or panel size `size` (m): the
  // structural shell mesh, or the wetted fluid surface.
  SurfaceMesh (*structure)(const MeshSource& m, double size);
  SurfaceMesh (*fluid)(const MeshSource& m, double size);
  // The wetted surface's parametric description, from the structure's parameters.
  GeneratorSurface (*surface)(const MeshSource& structure);
  // The element sets facing the water; empty = every set.
  std::vector<std::string> wetted_sets;
};

const std::vector<GeneratorEntry>& generator_registry();
// The entry of `name`; InputError naming `where` when the generator has none.
const GeneratorEntry& generator_entry(const std::string& name, const std::string& where);

}  // namespace flexwave
