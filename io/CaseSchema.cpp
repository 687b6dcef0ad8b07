#include "io/CaseSchema.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/Error.hpp"

#include "core/PressureMethod.hpp"
#include "io/GeneratorParameters.hpp"

namespace flexwave {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Bounds kPositive{0.0, kInf, true, false};
const Bounds kNonNegative{0.0, kInf, false, false};
const Bounds kAnyNumber{};
const Bounds kHeading{-360.0, 360.0, false, false};
const Bounds kRatio{0.0, 1.0, false, true};

using V3 = std::array<double, 3>;

KeyDecl key(std::string section, std::string name, KeyType type, std::string unit, DefaultValue def,
            std::string help) {
  KeyDecl k;
  k.section = std::move(section);
  k.key = std::move(name);
  k.type = type;
  k.unit = std::move(unit);
  k.default_value = std::move(def);
  k.help = std::move(help);
  return k;
}
KeyDecl with_range(KeyDecl k, Bounds b) {
  k.range = b;
  return k;
}
KeyDecl with_choices(KeyDecl k, std::vector<std::string> c) {
  k.choices = std::move(c);
  return k;
}
KeyDecl with_example(KeyDecl k, std::string e) {
  k.example = std::move(e);
  return k;
}
KeyDecl number(std::string s, std::string n, std::string unit, DefaultValue d, Bounds b,
               std::string help) {
  return with_range(key(std::move(s), std::move(n), KeyType::number, std::move(unit), std::move(d),
                        std::move(help)),
                    b);
}
KeyDecl choice(std::string s, std::string n, DefaultValue d, std::vector<std::string> c,
               std::string help) {
  return with_choices(
      key(std::move(s), std::move(n), KeyType::choice, "", std::move(d), std::move(help)),
      std::move(c));
}
KeyDecl flag(std::string s, std::string n, bool d, std::string help) {
  return key(std::move(s), std::move(n), KeyType::boolean, "", d, std::move(help));
}
KeyDecl integer(std::string s, std::string n, DefaultValue d, Bounds b, std::string help) {
  return with_range(
      key(std::move(s), std::move(n), KeyType::integer, "", std::move(d), std::move(help)), b);
}

const std::vector<std::string> kMeshFormats{"gdf",    "nemoh",   "pnl",   "gmsh",
                                            "abaqus", "nastran", "assimp"};

// The reading options of a mesh file, the same in [structure] and [fluid].
void add_mesh_file_keys(std::vector<KeyDecl>& v, const std::string& s) {
  v.push_back(with_example(
      key(s, "mesh", KeyType::path, "", Absent{},
          "a mesh file (relative to the case directory): the wetted surface z <= 0 with normals "
          "into the water for [fluid]; geometry only for [structure] (sections from "
          "[[structure.sets]]); exactly one of generator, mesh" +
              std::string(s == "structure" ? " and model" : "")),
      "\"hull.stl\""));
  KeyDecl format = choice(s, "format", std::string(), kMeshFormats,
                          "mesh or model reader; \"\" = chosen by content, then by extension "
                          "(assimp: STL, OBJ, PLY, OFF, glTF); a model: abaqus or nastran");
  format.template_commented = true;
  v.push_back(format);
  for (KeyDecl k :
       {number(s, "scale", "m per file unit", 1.0, kPositive,
               "mesh files: metres per file unit (0.001 for mm), applied after turning"),
        choice(s, "up", std::string("+z"), {"+x", "-x", "+y", "-y", "+z", "-z", "x", "y", "z"},
               "mesh files: the file's up axis, turned onto +z by a proper rotation"),
        flag(s, "mirror_x", false,
             "mesh files: the file holds the half x >= 0; mirror it about x = 0"),
        flag(s, "mirror_y", false,
             "mesh files: the file holds the half y >= 0; mirror it about y = 0"),
        flag(s, "merge_triangles", false,
             "mesh files: join triangle pairs that form a planar convex quad back into quads "
             "(a quad mesh saved as STL)")}) {
    k.template_commented = true;
    v.push_back(k);
  }
}

void add_top_and_environment(std::vector<KeyDecl>& v) {
  v.push_back(with_example(key("", "name", KeyType::string, "", Required{},
                               "case name, one word (no spaces or slashes): the output folder "
                               "out/<name>/"),
                           "\"barge\""));
  v.push_back(key("", "description", KeyType::string, "", std::string(), "one line for reports"));
  v.push_back(number("environment", "water_density", "kg/m^3", 1025.0, kPositive, "rho"));
  v.push_back(number("environment", "gravity", "m/s^2", 9.80665, kPositive, "g"));
  v.push_back(with_example(
      number("materials.*", "youngs_modulus", "Pa", Required{}, kPositive, "Young's modulus E"),
      "7.9e7"));
  v.push_back(number("materials.*", "poisson_ratio", "", 0.3, Bounds{0.0, 0.5, false, true},
                     "Poisson's ratio nu"));
  v.push_back(with_example(
      number("materials.*", "density", "kg/m^3", Absent{}, kNonNegative,
             "mass density; required by the element sets that carry mass, absent = none"),
      "7850.0"));
}

void add_structure(std::vector<KeyDecl>& v) {
  v.push_back(flag("structure", "rigid", false,
                   "a rigid-body case: no shell model, mass properties from [rigid_body]"));
  v.push_back(with_example(
      choice("structure", "generator", Absent{}, generator_names(),
             "a built-in mesh generator (`flexwave generators` lists their parameters, which are "
             "keys of this table); exactly one of generator, mesh and model"),
      "\"barge\""));
  add_mesh_file_keys(v, "structure");
  v.push_back(with_example(
      key("structure", "model", KeyType::path, "", Absent{},
          "a structural model: Abaqus/CalculiX .inp or Nastran bulk data (.bdf, .nas, .dat): "
          "materials, shell sections, element sets and CONM2 point masses from the file; "
          "[[structure.sets]] optional (an entry overrides the file's set)"),
      "\"model.inp\""));
  v.push_back(
      with_example(number("structure", "element_size", "m", Required{}, kPositive,
                          "required with a generator: target element edge; each bay between plate "
                          "intersections is cut into ceil(bay / size) equal cells"),
                   "0.762"));
  v.push_back(with_example(key("structure.sets", "name", KeyType::string, "", Required{},
                               "element set (mesh group); every set of the mesh needs one entry "
                               "and every entry a set"),
                           "\"bottom\""));
  v.push_back(with_example(
      number("structure.sets", "thickness", "m", Required{}, kPositive, "shell thickness"),
      "0.03048"));
  v.push_back(with_example(
      key("structure.sets", "material", KeyType::string, "", Required{}, "a table of [materials]"),
      "\"plate\""));
  v.push_back(flag("structure.sets", "massless", false,
                   "the set stiffens but carries no mass (the seed's bulkheads)"));
}

void add_rigid_body_modes_output(std::vector<KeyDecl>& v) {
  v.push_back(with_example(number("rigid_body", "mass", "kg", Absent{}, kPositive,
                                  "absent = the displaced mass rho V of the fluid mesh"),
                           "1.0"));
  v.push_back(with_example(
      key("rigid_body", "centre_of_gravity", KeyType::vec3, "m", Required{}, "[x, y, z] of G"),
      "[0.0, 0.0, 0.0]"));
  v.push_back(with_example(with_range(key("rigid_body", "radii_of_gyration", KeyType::vec3, "m",
                                          Required{}, "[k_xx, k_yy, k_zz] about G"),
                                      kPositive),
                           "[1.0, 1.0, 1.0]"));
  v.push_back(integer("modes", "flexible", 4, Bounds{0, 500},
                      "flexible modes after the six rigid ones; 0 when rigid (the default "
                      "there)"));
  v.push_back(key("modes", "reference_point", KeyType::vec3, "m", V3{0.0, 0.0, 0.0},
                  "flexible modes are scaled to unit displacement at the nearest node"));
  v.push_back(choice("modes", "reference_direction", std::string("z"), {"x", "y", "z"},
                     "the component set to 1 there; a mode that does not move that way is "
                     "scaled by its largest component there (`normalisation` in "
                     "frequencies.csv)"));
  v.push_back(with_example(key("output.points", "name", KeyType::string, "", Required{},
                               "the point's name in response/displacements.csv, stresses.csv"),
                           "\"bow\""));
  v.push_back(with_example(key("output.points", "position", KeyType::vec3, "m", Required{},
                               "the structural node nearest to it (an input error beyond half "
                               "an element)"),
                           "[-15.24, 0.0, -1.2192]"));
  v.push_back(with_example(key("output.points", "sets", KeyType::strings, "", Absent{},
                               "element sets whose stresses are averaged there (area-weighted); "
                               "absent = every element at the node"),
                           "[\"bottom\"]"));
}

void add_fluid_and_waves(std::vector<KeyDecl>& v) {
  v.push_back(with_example(choice("fluid", "generator", Absent{}, generator_names(),
                                  "the structure's generator (its geometry parameters are the "
                                  "structure's; the resolution parameters of the generator may "
                                  "be given here for the fluid mesh only); exactly one of "
                                  "generator and mesh"),
                           "\"barge\""));
  add_mesh_file_keys(v, "fluid");
  v.push_back(with_example(number("fluid", "panel_size", "m", Required{}, kPositive,
                                  "required with a generator: target panel edge"),
                           "0.762"));
  v.push_back(flag("fluid", "lid", true,
                   "interior free-surface lid that removes the irregular frequencies (extended "
                   "boundary integral equation)"));
  v.push_back(integer("fluid", "lid_rings", 0, Bounds{0, 1000},
                      "rings of lid panels from the waterplane centroid to the waterline; 0 = "
                      "from the waterline edge length; not with lid = false"));
  v.push_back(choice("fluid", "lu_precision", std::string("mixed"), {"mixed", "double"},
                     "mixed: single-precision LU (cgetrf) with every solution refined to double "
                     "accuracy, falling back to zgetrf where refinement does not converge; "
                     "double: zgetrf throughout"));
  v.push_back(with_example(with_range(key("waves", "periods", KeyType::numbers, "s", Required{},
                                          "wave periods: an array, or a table { start, stop, "
                                          "step } ([waves.periods]); each once (no two within "
                                          "1e-6 relative), at most 100000"),
                                      kPositive),
                           "{ start = 2.0, stop = 18.0, step = 1.0 }"));
  v.push_back(
      with_example(with_range(key("waves", "headings", KeyType::numbers, "deg", Required{},
                                  "wave headings: 0 = waves towards +x, counter-clockwise about "
                                  "z; each once (0 and 360 are one heading)"),
                              kHeading),
                   "[0.0, 30.0, 45.0, 90.0]"));
  for (const char* k : {"start", "stop", "step"})
    v.push_back(
        with_example(number("waves.periods", k, "s", Required{}, kPositive,
                            std::string(k) + " of the evenly spaced periods (start <= stop)"),
                     "1.0"));
}

void add_patches(std::vector<KeyDecl>& v) {
  const std::string s = "patches";
  v.push_back(
      with_example(choice(s, "type", Required{}, {"plane", "cylinder", "polar", "sphere", "wigley"},
                          "the patch's parametric surface (seed chapters 3-4)"),
                   "\"plane\""));
  v.push_back(with_example(
      key(s, "groups", KeyType::strings, "", Required{}, "fluid and structural groups it covers"),
      "[\"bottom\"]"));
  v.push_back(key(s, "origin", KeyType::vec3, "m", V3{0.0, 0.0, 0.0},
                  "a point of the axis (cylinder, polar), the centre (sphere)"));
  v.push_back(key(s, "axis", KeyType::vec3, "", V3{0.0, 0.0, 1.0},
                  "axis direction (normalised); cylinder and polar along x: [1, 0, 0]"));
  v.push_back(
      number(s, "radius", "m", 0.0, kNonNegative, "required (> 0) for cylinder, polar and sphere"));
  for (const char* k : {"length", "beam", "draft"}) {
    KeyDecl e = number(s, k, "m", Absent{}, kPositive,
                       "extent of a structure read from a file: plane and wigley take length "
                       "(x), beam (y), draft; cylinder length (x) and draft (default: the "
                       "radius); an error on a generator's patches");
    e.template_commented = true;
    v.push_back(with_example(e, "1.0"));
  }
}

void add_smoothing(std::vector<KeyDecl>& v) {
  const std::string s = "smoothing";
  v.push_back(choice(s, "method", std::string(case_name(PressureMethod::lf_s)),
                     pressure_method_keys(),
                     "the pressure transfer to the structure: local energy penalty (LF-S), "
                     "global exact energy (GF-S), global fluid-fluid (GF-F), pure smoothing"));
  v.push_back(number(s, "lambda", "", 1000.0, kPositive,
                     "LF-S energy penalty (dimensionless); large (1e5-1e7) where both meshes "
                     "describe the same wetted surface (barge 1e7, cylinder 1e5)"));
  v.push_back(number(s, "displacement_alpha", "", 100.0, kPositive,
                     "SEA smoothing penalty alpha of the mode transfer"));
  v.push_back(number(s, "displacement_beta", "", 1e-7, kNonNegative,
                     "SEA penalty beta of the mode transfer"));
  v.push_back(number(s, "pressure_alpha", "", 1.0, kPositive,
                     "SEA smoothing penalty alpha of the pressure transfer"));
  v.push_back(number(s, "pressure_beta", "", 0.0, kNonNegative,
                     "SEA penalty beta of the pressure transfer (the seed: 0)"));
  v.push_back(number(s, "element_size", "m", 0.0, kNonNegative,
                     "smoothing element size of the mode transfer; 0 = one per wetted "
                     "structural element (1:1); the pressure transfer takes 4 panels per "
                     "smoothing element"));
  v.push_back(integer(s, "energy_patch_elements", 16, Bounds{1, 100000},
                      "LF-S: wetted structural elements per energy patch, at least (seed "
                      "hemisphere, 96 facets: 9 gives 3.6 %, 16 gives 0.12 %)"));
  v.push_back(number(s, "energy_rank_tolerance", "", 0.0, kRatio,
                     "LF-S: in each energy patch, the combinations of modes whose normal "
                     "displacement has an RMS below this fraction of the strongest one's get no "
                     "work equality (0 keeps all, the seed's LF-S)"));
  v.push_back(choice(s, "rigid_modes", std::string("exact"), {"exact", "transferred"},
                     "the six rigid modes on the fluid panels: exact (from the panel geometry) "
                     "or transferred from the structural nodes like the flexible modes (seed "
                     "section 4.4)"));
}

void add_response_hydrostatics(std::vector<KeyDecl>& v) {
  v.push_back(with_example(
      with_range(key("response", "structural_damping", KeyType::number_or_numbers, "", Absent{},
                     "modal damping ratio zeta of the flexible modes, B_s,jj = 2 zeta_j omega_j "
                     "m_jj: one number for all, or one per flexible mode; absent = none"),
                 kRatio),
      "0.0"));
  v.push_back(choice("hydrostatics", "formulation", std::string("complete"),
                     {"complete", "newman", "price_wu", "riggs"},
                     "complete: Huang (6.14) K^p + K^g of the equilibrium stresses (6.16); "
                     "newman (6.7); price_wu (6.6); riggs: Newman (6.7) + Riggs's weight term "
                     "(6.8)"));
  v.push_back(with_example(key("hydrostatics", "wetted_sets", KeyType::strings, "", Absent{},
                               "element sets that face the water; absent = the generator's hull "
                               "(barge: bottom, side, end; cylinder: shell, end), or every set "
                               "of a mesh file"),
                           "[\"bottom\", \"side\", \"end\"]"));
  v.push_back(number("hydrostatics", "face_offset", "", 0.0, Bounds{-0.5, 0.5},
                     "wetted face off the meshed surface, fraction of the thickness"));
  v.push_back(flag("hydrostatics", "accept_imbalance", false,
                   "run although weight and buoyancy differ by more than 0.1 % (the static "
                   "solve then balances the rest by inertia relief)"));
}

const std::vector<std::string> kCameraPresets{"iso_below", "iso_above", "side", "bottom", "top"};

void add_camera(std::vector<KeyDecl>& v, const std::string& s) {
  v.push_back(with_example(
      key(s, "eye", KeyType::vec3, "m", Required{},
          "eye point; the projection is orthographic, so eye - target sets the direction"),
      "[60.0, -80.0, -40.0]"));
  v.push_back(key(s, "target", KeyType::vec3, "m", V3{0.0, 0.0, 0.0}, "the point looked at"));
  v.push_back(key(s, "up", KeyType::vec3, "", V3{0.0, 0.0, 1.0}, "the image's up direction"));
}

void add_render(std::vector<KeyDecl>& v) {
  v.push_back(integer("render", "width", 900, Bounds{64, 8192}, "image width, pixels"));
  v.push_back(integer("render", "height", 500, Bounds{64, 8192}, "image height, pixels"));
  v.push_back(choice("render", "pressure_fields", std::string("images"), {"images", "all", "none"},
                     "total-pressure VTU/PVD fields of `flexwave run`: the periods and headings "
                     "of the images, every period and heading, or none"));
  v.push_back(with_choices(key("render", "camera", KeyType::camera, "", std::string("iso_below"),
                               "view of every image and of `flexwave render`: a preset, or a "
                               "table [render.camera]"),
                           kCameraPresets));
  add_camera(v, "render.camera");
  const std::string s = "render.images";
  v.push_back(choice(s, "field", std::string("total"),
                     {"total", "incident", "diffraction", "radiation", "mode"},
                     "pressure field (diffraction: the scattered part; radiation: every mode's, "
                     "weighted by its normal coordinate), or a mode shape"));
  v.push_back(choice(s, "meshes", std::string("both"), {"both", "fluid", "structure"},
                     "the fluid mesh beside the structural mesh on one colour scale, or one"));
  v.push_back(
      choice(s, "part", std::string("real"), {"real", "imag", "abs"}, "pressure fields: part"));
  v.push_back(with_example(
      number(s, "period", "s", Required{}, kPositive, "pressure fields: one of [waves] periods"),
      "5.0"));
  v.push_back(with_example(
      number(s, "heading", "deg", Required{}, kHeading, "pressure fields: one of [waves] headings"),
      "30.0"));
  v.push_back(with_example(integer(s, "mode", Required{}, Bounds{1, 506},
                                   "field = \"mode\": 1-based mode number (7 = the first "
                                   "flexible mode), at most the case's mode count"),
                           "7"));
  v.push_back(with_choices(key(s, "camera", KeyType::camera, "", Absent{},
                               "this image's view, as [render] camera; absent = [render] camera"),
                           kCameraPresets));
  add_camera(v, "render.images.camera");
}

std::vector<KeyDecl> build_keys() {
  std::vector<KeyDecl> v;
  add_top_and_environment(v);
  add_structure(v);
  add_rigid_body_modes_output(v);
  add_fluid_and_waves(v);
  add_patches(v);
  add_smoothing(v);
  add_response_hydrostatics(v);
  add_render(v);
  return v;
}

std::vector<SectionDecl> build_sections() {
  using Entry = std::vector<std::pair<std::string, std::string>>;
  std::vector<SectionDecl> s;
  s.push_back({"", false, "top level", {}, {}});
  s.push_back({"environment", false, "the water", {}, {}});
  s.push_back({"materials.*",
               false,
               "one table per material, any name",
               {{{"youngs_modulus", "7.9e7"}, {"density", "10068.0"}},
                {{"youngs_modulus", "7.9e7"}, {"density", "30897.0"}},
                {{"youngs_modulus", "7.9e7"}, {"density", ""}}},
               {"plate", "deck", "bulkhead"}});
  s.push_back({"structure",
               false,
               "the structural model",
               {{{"generator", "\"barge\""},
                 {"length", "30.48"},
                 {"beam", "7.3152"},
                 {"depth", "1.8288"},
                 {"draft", "1.2192"},
                 {"longitudinal_bulkhead_spacing", "1.2192"},
                 {"transverse_bulkhead_spacing", "1.524"}}},
               {}});
  Entry massless{{"material", "\"bulkhead\""}, {"massless", "true"}};
  std::vector<Entry> sets{{}};
  for (const char* n : {"side", "end", "long_bulkhead", "trans_bulkhead"}) {
    Entry e{{"name", toml_string(n)}, {"thickness", "0.03048"}};
    e.insert(e.end(), massless.begin(), massless.end());
    sets.push_back(e);
  }
  sets.push_back({{"name", "\"deck\""}, {"thickness", "0.03048"}, {"material", "\"deck\""}});
  s.push_back({"structure.sets",
               true,
               "one per element set of the mesh; required unless rigid or a model file gives "
               "the sections",
               sets,
               {}});
  s.push_back({"rigid_body", false, "required when rigid = true, not allowed otherwise", {}, {}});
  s.push_back(
      {"modes", false, "the dry modes", {{{"reference_point", "[-15.24, 0.0, -1.2192]"}}}, {}});
  s.push_back({"output", false, "result points (the table holds only [[output.points]])", {}, {}});
  s.push_back({"output.points", true, "displacements and stresses reported here", {{}}, {}});
  s.push_back({"fluid", false, "the fluid panel mesh", {{{"generator", "\"barge\""}}}, {}});
  s.push_back({"waves", false, "periods and headings", {}, {}});
  s.push_back(
      {"waves.periods", false, "evenly spaced periods, in place of a periods array", {}, {}});
  s.push_back({"patches",
               true,
               "parametric patches of the wetted surface for the transfer; generators have a "
               "default, a structure from a file needs them",
               {},
               {}});
  s.push_back({"smoothing", false, "the transfers between the meshes", {}, {}});
  s.push_back({"hydrostatics", false, "the hydrostatic stiffness of a flexible structure", {}, {}});
  s.push_back({"response", false, "the equations of motion", {}, {}});
  s.push_back({"render",
               false,
               "the default images of `flexwave run`; absent = the first four flexible dry "
               "modes on the structural mesh",
               {},
               {}});
  s.push_back({"render.camera", false, "an explicit camera, in place of a preset", {}, {}});
  s.push_back({"render.images", true, "one image per entry", {}, {}});
  s.push_back({"render.images.camera", false, "an image's explicit camera", {}, {}});
  return s;
}

}  // namespace

bool Bounds::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Bounds::text() const {
  std::ostringstream s;
  s << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  return s.str();
}

bool Bounds::is_everything() const { return std::isinf(lo) && std::isinf(hi); }

std::string_view type_name(KeyType t) {
  switch (t) {
    case KeyType::string:
      return "string";
    case KeyType::choice:
      return "string";
    case KeyType::path:
      return "path";
    case KeyType::number:
      return "number";
    case KeyType::integer:
      return "integer";
    case KeyType::boolean:
      return "bool";
    case KeyType::numbers:
      return "numbers";
    case KeyType::number_or_numbers:
      return "number or numbers";
    case KeyType::strings:
      return "strings";
    case KeyType::vec3:
      return "[x, y, z]";
    case KeyType::camera:
      return "preset or table";
  }
  return "?";
}

const std::vector<SectionDecl>& case_sections() {
  static const std::vector<SectionDecl> s = build_sections();
  return s;
}

const std::vector<KeyDecl>& case_keys() {
  static const std::vector<KeyDecl> k = build_keys();
  return k;
}

bool has_case_key(std::string_view section, std::string_view name) {
  for (const KeyDecl& k : case_keys())
    if (k.section == section && k.key == name) return true;
  return false;
}

const KeyDecl& case_key(std::string_view section, std::string_view name) {
  for (const KeyDecl& k : case_keys())
    if (k.section == section && k.key == name) return k;
  FLEXWAVE_CHECK(false, "the case schema declares no key [" + std::string(section) + "] " +
                            std::string(name) + " (io/CaseSchema.cpp)");
  std::abort();  // not reached
}

std::string toml_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string toml_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string default_literal(const KeyDecl& k) {
  struct Visit {
    const KeyDecl& k;
    std::string operator()(Required) const { return ""; }
    std::string operator()(Absent) const { return ""; }
    std::string operator()(double v) const { return toml_number(v); }
    std::string operator()(int v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return toml_string(v); }
    std::string operator()(const std::array<double, 3>& v) const {
      std::string s(1, '[');
      for (int i = 0; i < 3; ++i) (s += i ? ", " : "") += toml_number(v[i]);
      return s += ']';
    }
  };
  return std::visit(Visit{k}, k.default_value);
}

}  // namespace flexwave
