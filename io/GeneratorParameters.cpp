#include "io/GeneratorParameters.hpp"

#include <limits>
#include <sstream>

namespace flexwave {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Bounds kPositive{0.0, kInf, true, false};
const Bounds kNonNegative{0.0, kInf, false, false};

GeneratorParameter length(std::string name, double def, std::string help,
                          const Bounds& range = kPositive) {
  return {std::move(name), "m", def, range, std::move(help), false};
}
GeneratorParameter resolution(std::string name, double hi, std::string help) {
  return {std::move(name), "-", 0.0, Bounds{0.0, hi, false, false}, std::move(help), true};
}

std::vector<GeneratorDecl> build() {
  return {
      {"barge",
       "closed rectangular barge with longitudinal and transverse bulkheads (docs/CASES.md)",
       {length("length", 30.48, "length, x in [-L/2, L/2]"),
        length("beam", 7.3152, "beam, y in [-B/2, B/2]"),
        length("depth", 1.8288, "depth, bottom to deck"),
        length("draft", 1.2192, "draft, bottom at z = -draft"),
        length("longitudinal_bulkhead_spacing", 1.2192, "spacing across the beam, 0 = none",
               kNonNegative),
        length("transverse_bulkhead_spacing", 1.524, "spacing along the length, 0 = none",
               kNonNegative)}},
      {"cylinder",
       "half-cylinder barge: semicircular section under a flat deck, bulkheads (docs/CASES.md)",
       {length("length", 30.48, "length along x"),
        length("radius", 3.6576, "radius of the section"),
        length("draft", 1.9507, "draft (deck at z = radius - draft)"),
        length("longitudinal_bulkhead_spacing", 1.2192, "0 = none", kNonNegative),
        length("transverse_bulkhead_spacing", 1.524, "0 = none", kNonNegative)}},
      {"box",
       "rigid rectangular box, wetted surface",
       {length("length", 90.0, "length along x"), length("beam", 90.0, "beam along y"),
        length("draft", 40.0, "draft")}},
      {"halfcylinder",
       "rigid horizontal half-cylinder, axis on the waterline along x",
       {length("length", 90.0, "length"), length("radius", 10.0, "radius")}},
      {"hemisphere",
       "rigid floating hemisphere, centre at the origin",
       {length("radius", 45.0, "radius"),
        resolution("waterline_grading", 0.9,
                   "0 = uniform latitude rows; g: the top row (1 - g) times as deep (short "
                   "waves)"),
        resolution("volume_preserving", 1.0,
                   "1 = nodes moved out so that the faceted mesh displaces 2/3 pi R^3; 0 = "
                   "nodes on R"),
        resolution("area_preserving", 1.0,
                   "1 = nodes moved out so that the faceted mesh's area is 2 pi R^2 (not with "
                   "volume_preserving)"),
        resolution("n_longitude", 10000.0,
                   "panels round the waterline; 0 = from the element/panel size"),
        resolution("n_latitude", 10000.0,
                   "rows from the waterline to the pole; 0 = from the size")}},
  };
}

}  // namespace

const std::vector<GeneratorDecl>& generator_decls() {
  static const std::vector<GeneratorDecl> g = build();
  return g;
}

const GeneratorDecl* find_generator_decl(const std::string& name) {
  for (const GeneratorDecl& g : generator_decls())
    if (g.name == name) return &g;
  return nullptr;
}

std::vector<std::string> generator_names() {
  std::vector<std::string> names;
  for (const GeneratorDecl& g : generator_decls()) names.push_back(g.name);
  return names;
}

std::string describe_generators() {
  std::ostringstream s;
  for (const GeneratorDecl& g : generator_decls()) {
    s << "  " << g.name << ": " << g.help << "\n";
    for (const GeneratorParameter& p : g.parameters)
      s << "      " << p.name << " (" << p.unit << ", default " << p.default_value << ", "
        << p.range.text() << "): " << p.help << "\n";
  }
  return s.str();
}

}  // namespace flexwave
