// The built-in mesh generators a case may name and their parameters, declared once (part of the
// case schema, io/CaseSchema.hpp): name, unit, default, range and help of each parameter. The
// generators themselves are in src/core/generators; the case reader checks the parameters here.
#pragma once

#include <string>
#include <vector>

#include "io/CaseSchema.hpp"

namespace flexwave {

struct GeneratorParameter {
  std::string name;
  std::string unit;
  double default_value = 0.0;
  Bounds range;
  std::string help;
  // A resolution parameter (not geometry): may also be given in [fluid], for the fluid mesh only.
  bool resolution = false;
};

struct GeneratorDecl {
  std::string name;
  std::string help;
  std::vector<GeneratorParameter> parameters;
};

const std::vector<GeneratorDecl>& generator_decls();
const GeneratorDecl* find_generator_decl(const std::string& name);  // nullptr when unknown
std::vector<std::string> generator_names();
// "name: help" and "    parameter (unit, default, range): help" lines, for `flexwave generators`.
std::string describe_generators();

}  // namespace flexwave
