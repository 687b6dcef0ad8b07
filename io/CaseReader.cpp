#include "io/CaseReader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"
#include "io/CaseSchema.hpp"
#include "io/CaseTableReader.hpp"
#include "io/GeneratorParameters.hpp"

namespace flexwave {
namespace {

using Reader = CaseTableReader;
using Path = std::filesystem::path;

const toml::table& empty_table() {
  static const toml::table t;
  return t;
}

// A sub-table of `parent` (an empty one when absent, so that its defaults are recorded too).
Reader sub(Reader& parent, const toml::table* t, const std::string& name, const Path& file) {
  return Reader(t ? *t : empty_table(), name, name, file, parent.block().child("[" + name + "]"));
}

// The reading options of a mesh or model file: format, scale, up, mirror_x, mirror_y,
// merge_triangles (models: format only; a model's thicknesses and masses are in its units).
void read_mesh_file_options(Reader& r, MeshSource& m) {
  m.format = r.string("format", m.is_model ? std::vector<std::string>{"abaqus", "nastran"}
                                           : case_key("structure", "format").choices);
  if (m.is_model) return;
  m.scale = r.number("scale");
  m.up = r.string("up");
  m.mirror_x = r.boolean("mirror_x");
  m.mirror_y = r.boolean("mirror_y");
  m.merge_triangles = r.boolean("merge_triangles");
}

void require_one_source(Reader& r, const std::string& section) {
  const bool structure = section == "structure";
  const int given = int(r.has("generator")) + int(r.has("mesh")) + int(structure && r.has("model"));
  if (given == 1) return;
  std::string names;
  for (const std::string& n : generator_names()) names += (names.empty() ? "" : ", ") + n;
  throw InputError(
      r.where(),
      "[" + section + "] needs exactly one of " +
          (structure ? std::string("'generator', 'mesh' and 'model'")
                     : std::string("'generator' and 'mesh'")),
      "give generator = \"" + names + "\" (one of them), mesh = \"FILE\"" +
          (structure ? std::string(" (geometry; sections from [[structure.sets]]) or model = "
                                   "\"FILE.inp|.bdf\" (materials and sections from the file)")
                     : std::string()));
}

// [structure] or [fluid]: exactly one of generator = NAME, mesh = FILE and (structure only)
// model = FILE. Relative paths start at base_dir.
MeshSource read_mesh_source(Reader& r, const Path& base_dir, const std::string& section) {
  require_one_source(r, section);
  MeshSource m;
  const bool structure = section == "structure";
  for (const char* key : {"mesh", "model"}) {
    if (!r.has(key) || (!structure && std::string(key) == "model")) continue;
    m.is_model = std::string(key) == "model";
    m.file = r.path(key, base_dir);
    if (!std::filesystem::exists(m.file))
      throw InputError(r.where(r.node(key)),
                       std::string(m.is_model ? "model" : "mesh") + " file '" + m.file.string() +
                           "' does not exist",
                       "check the path (relative paths start at the case directory)");
    read_mesh_file_options(r, m);
    return m;
  }
  m.generator = r.string("generator");
  if (structure)
    for (const GeneratorParameter& p : find_generator_decl(m.generator)->parameters)
      m.parameters[p.name] = r.number(p);
  return m;
}

void read_top(Reader& top, CaseSpec& c) {
  c.name = top.string("name");
  if (c.name.empty() || c.name.find_first_of("/\\ ") != std::string::npos)
    throw InputError(top.where(top.node("name")),
                     "name must be a non-empty word (no spaces or slashes)",
                     "it names the output folder out/<name>/");
  c.description = top.string("description");
  Reader env = sub(top, top.table("environment", false), "environment", c.file);
  c.water_density = env.number("water_density");
  c.gravity = env.number("gravity");
  env.finish();
}

void read_materials(Reader& top, CaseSpec& c) {
  const toml::table* mats = top.table("materials", false);
  if (!mats) return;
  for (const auto& [k, v] : *mats) {
    const std::string name(k.str());
    const toml::table* mt = v.as_table();
    if (!mt)
      throw InputError(c.file.string() + ":" + std::to_string(v.source().begin.line),
                       "[materials." + name + "] must be a table");
    Reader r(*mt, "materials.*", "materials." + name, c.file,
             top.block().child("[materials." + name + "]"));
    MaterialSpec m;
    m.name = name;
    m.youngs_modulus = r.number("youngs_modulus");
    m.poisson_ratio = r.number("poisson_ratio");
    m.density = r.optional_number("density");
    r.finish();
    c.materials[name] = m;
  }
}

ElementSetSpec read_set(Reader& s, const CaseSpec& c) {
  ElementSetSpec e;
  e.name = s.string("name");
  e.thickness = s.number("thickness");
  e.massless = s.boolean("massless");
  e.material = s.string("material");
  auto it = c.materials.find(e.material);
  if (it == c.materials.end())
    throw InputError(
        s.where(s.node("material")),
        "element set '" + e.name + "' uses material '" + e.material + "' which is not defined",
        "add a [materials." + e.material + "] table");
  if (!e.massless && !it->second.density)
    throw InputError(s.where(s.node("material")),
                     "element set '" + e.name + "' carries mass but material '" + e.material +
                         "' has no density",
                     "give [materials." + e.material + "] density, or set massless = true");
  for (const auto& other : c.sets)
    if (other.name == e.name)
      throw InputError(s.where(), "element set '" + e.name + "' is defined twice",
                       "give each set once");
  s.finish();
  return e;
}

void read_structure(Reader& top, CaseSpec& c, const Path& base_dir) {
  Reader r(*top.table("structure", true), "structure", "structure", c.file,
           top.block().child("[structure]"));
  c.rigid = r.boolean("rigid");
  c.structure = read_mesh_source(r, base_dir, "structure");
  if (!c.structure.generator.empty()) c.structure_element_size = r.number("element_size", true);
  if (const toml::array* sets = r.array_of_tables("sets")) {
    for (const toml::node& n : *sets) {
      Reader s(*n.as_table(), "structure.sets", "[structure.sets]", c.file,
               r.block().child("[[structure.sets]]"));
      c.sets.push_back(read_set(s, c));
    }
  }
  if (!c.rigid && c.sets.empty() && !c.structure.is_model)
    throw InputError(r.where(), "[structure] has no [[structure.sets]]",
                     "give thickness and material for each element set of the mesh");
  r.finish();
}

void read_rigid_body(Reader& top, CaseSpec& c) {
  const toml::table* rb = top.table("rigid_body", c.rigid);
  if (!rb) return;
  if (!c.rigid)
    throw InputError(c.file.string(), "[rigid_body] is given but [structure] rigid is false",
                     "set rigid = true, or remove [rigid_body] (the shell model gives the mass)");
  Reader r = sub(top, rb, "rigid_body", c.file);
  c.rigid_body.mass = r.optional_number("mass");
  c.rigid_body.centre_of_gravity = r.vec3("centre_of_gravity");
  c.rigid_body.radii_of_gyration = r.vec3("radii_of_gyration");
  for (int i = 0; i < 3; ++i)
    if (!(c.rigid_body.radii_of_gyration(i) > 0.0))
      throw InputError(r.where(r.node("radii_of_gyration")),
                       "[rigid_body] radii_of_gyration must be positive",
                       "give three lengths > 0 (m)");
  r.finish();
}

void read_modes_and_output(Reader& top, CaseSpec& c) {
  Reader r = sub(top, top.table("modes", false), "modes", c.file);
  c.flexible_modes = r.integer("flexible", c.rigid ? std::optional<int>(0) : std::nullopt);
  if (c.rigid && c.flexible_modes > 0)
    throw InputError(r.where(r.node("flexible")), "a rigid case has no flexible modes",
                     "set flexible = 0 or rigid = false");
  c.reference_point = r.vec3("reference_point");
  const std::string dir = r.string("reference_direction");
  c.reference_direction = dir == "x" ? 0 : dir == "y" ? 1 : 2;
  r.finish();
  const toml::table* out = top.table("output", false);
  if (!out) return;
  Reader o = sub(top, out, "output", c.file);
  if (const toml::array* pts = o.array_of_tables("points")) {
    for (const toml::node& n : *pts) {
      Reader p(*n.as_table(), "output.points", "[output.points]", c.file,
               o.block().child("[[output.points]]"));
      OutputPoint op;
      op.name = p.string("name");
      op.position = p.vec3("position");
      if (p.has("sets")) op.sets = p.strings("sets");
      p.finish();
      c.output_points.push_back(op);
    }
  }
  o.finish();
}

void read_fluid(Reader& top, CaseSpec& c, const Path& base_dir) {
  const toml::table* fl = top.table("fluid", false);
  if (!fl) return;
  Reader r = sub(top, fl, "fluid", c.file);
  c.fluid = read_mesh_source(r, base_dir, "fluid");
  if (!c.fluid.generator.empty()) {
    if (c.fluid.generator != c.structure.generator)
      throw InputError(r.where(r.node("generator")),
                       "[fluid] generator '" + c.fluid.generator +
                           "' differs from [structure] generator '" + c.structure.generator + "'",
                       "one body: the fluid mesh is generated from the structure's geometry");
    c.fluid.parameters = c.structure.parameters;
    c.fluid_panel_size = r.number("panel_size", true);
    // Mesh-resolution parameters (not geometry) may differ between the two meshes.
    for (const GeneratorParameter& p : find_generator_decl(c.fluid.generator)->parameters)
      if (p.resolution && r.has(p.name)) c.fluid.parameters[p.name] = r.number(p);
  }
  c.fluid_lid = r.boolean("lid");
  c.fluid_lid_rings = r.integer("lid_rings");
  if (!c.fluid_lid && r.has("lid_rings"))
    throw InputError(r.where(r.node("lid_rings")), "[fluid] lid_rings is given but lid = false",
                     "remove lid_rings, or set lid = true");
  c.fluid_mixed_precision_lu = r.string("lu_precision") == "mixed";
  r.finish();
}

// A number in a message, as short as it can be (%.10g).
std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::vector<double> read_period_range(Reader& p) {
  const double a = p.number("start");
  const double b = p.number("stop");
  const double h = p.number("step");
  p.finish();
  if (b < a) throw InputError(p.where(), "[waves.periods] stop < start", "give start <= stop");
  // The count in floating point first: a tiny step would overflow an int.
  const double count = std::floor((b - a) / h + 1e-9) + 1;
  if (!(count <= 100000))
    throw InputError(p.where(),
                     "[waves.periods] gives " + short_number(count) + " periods (more than 100000)",
                     "give a larger step");
  const int n = static_cast<int>(count);
  std::vector<double> periods;
  for (int i = 0; i < n; ++i) periods.push_back(a + h * i);
  return periods;
}

// No value of a period or heading list twice, nor two within `tolerance` (relative, and absolute
// below 1) of each other, after reducing by `period` when given (headings 0 and 360 deg are one
// heading): each would be solved twice and the tables' rows would be ambiguous. Sorted
// neighbours are compared (and, with a period, the last against the first).
void reject_repeated(const std::vector<double>& values, double tolerance, double period,
                     const std::string& what, const std::string& where) {
  std::vector<std::pair<double, std::size_t>> v;
  for (std::size_t i = 0; i < values.size(); ++i)
    v.emplace_back(period > 0 ? values[i] - period * std::floor(values[i] / period) : values[i], i);
  std::sort(v.begin(), v.end());
  for (std::size_t k = 0; k + 1 < v.size() + (period > 0 && v.size() > 1 ? 1 : 0); ++k) {
    const auto& [x, i] = v[k];
    const auto& [y, j] = v[(k + 1) % v.size()];
    const double d = k + 1 < v.size() ? y - x : y - x + period;
    if (d > tolerance * std::max(1.0, std::abs(x))) continue;
    const auto [first, second] = std::minmax(i, j);
    throw InputError(where,
                     "[waves] " + what + " " + short_number(values[first]) + " (entry " +
                         std::to_string(first + 1) + ") and " + short_number(values[second]) +
                         " (entry " + std::to_string(second + 1) + ") are the same" +
                         (d > 0 ? " to within " + short_number(tolerance) + " relative" : ""),
                     "give each of the " + what + " once");
  }
}

void read_waves(Reader& top, CaseSpec& c) {
  const toml::table* wv = top.table("waves", false);
  if (!wv) return;
  Reader r = sub(top, wv, "waves", c.file);
  if (r.has("periods") && r.node("periods")->is_table()) {
    Reader p(*r.node("periods")->as_table(), "waves.periods", "waves.periods", c.file,
             r.block().child("[waves.periods]"));
    c.periods = read_period_range(p);
  } else {
    c.periods = r.numbers("periods");
  }
  c.headings_deg = r.numbers("headings");
  reject_repeated(c.periods, 1e-6, 0.0, "periods", r.where(r.node("periods")));
  reject_repeated(c.headings_deg, 1e-6, 360.0, "headings", r.where(r.node("headings")));
  r.finish();
}

// One [[patches]] entry; the extents (length, beam, draft) only where the type uses them.
PatchSpec read_patch(Reader& r) {
  PatchSpec p;
  p.type = r.string("type");
  p.groups = r.strings("groups");
  p.origin = r.vec3("origin");
  p.axis = r.vec3("axis");
  if (!(p.axis.norm() > 0.0))
    throw InputError(r.where(r.node("axis")), "[patches] axis must not be zero");
  p.axis.normalize();
  const bool curved = p.type == "cylinder" || p.type == "polar" || p.type == "sphere";
  p.radius = r.number("radius", curved);
  if (curved && !(p.radius > 0.0))
    throw InputError(r.where(r.node("radius")), "[patches] key 'radius' = 0 is out of range",
                     "give a value in (0, inf) m");
  const bool box_like = p.type == "plane" || p.type == "wigley";
  const auto extent = [&](const char* key, bool used) {
    if (!r.has(key)) return 0.0;
    if (!used)
      throw InputError(
          r.where(r.node(key)),
          "[patches] key '" + std::string(key) + "' is not used by a '" + p.type + "' patch",
          "plane and wigley patches take length, beam, draft; a cylinder patch "
          "takes length and draft; remove it");
    return r.number(key, true);
  };
  p.length = extent("length", box_like || p.type == "cylinder");
  p.beam = extent("beam", box_like);
  p.draft = extent("draft", box_like || p.type == "cylinder");
  if (p.type == "cylinder" && p.draft > p.radius)
    throw InputError(r.where(r.node("draft")),
                     "[patches] a cylinder patch's draft is larger than its radius",
                     "give 0 < draft <= radius (the axis at z = radius - draft)");
  r.finish();
  return p;
}

void read_patches(Reader& top, CaseSpec& c) {
  const toml::array* patches = top.array_of_tables("patches");
  if (!patches) return;
  for (const toml::node& n : *patches) {
    Reader r(*n.as_table(), "patches", "[patches]", c.file, top.block().child("[[patches]]"));
    c.patches.push_back(read_patch(r));
  }
}

void read_smoothing(Reader& top, CaseSpec& c) {
  Reader r = sub(top, top.table("smoothing", false), "smoothing", c.file);
  SmoothingSpec& s = c.smoothing;
  s.method = *pressure_method_named(r.string("method"));
  s.lambda = r.number("lambda");
  s.displacement_alpha = r.number("displacement_alpha");
  s.displacement_beta = r.number("displacement_beta");
  s.pressure_alpha = r.number("pressure_alpha");
  s.pressure_beta = r.number("pressure_beta");
  s.smoothing_element_size = r.number("element_size");
  s.energy_patch_elements = r.integer("energy_patch_elements");
  s.energy_rank_tolerance = r.number("energy_rank_tolerance");
  s.transfer_rigid_modes = r.string("rigid_modes") == "transferred";
  r.finish();
}

void read_response(Reader& top, CaseSpec& c) {
  Reader r = sub(top, top.table("response", false), "response", c.file);
  auto& z = c.response.structural_damping;
  if (!r.has("structural_damping")) {
    r.optional_number("structural_damping");
  } else if (r.node("structural_damping")->is_array()) {
    z = r.numbers("structural_damping");
  } else {
    z = {r.number("structural_damping", true)};
  }
  if (!z.empty() && z.size() != 1 && static_cast<int>(z.size()) != c.flexible_modes)
    throw InputError(r.where(r.node("structural_damping")),
                     "[response] structural_damping has " + std::to_string(z.size()) +
                         " ratios for " + std::to_string(c.flexible_modes) + " flexible modes",
                     "give one ratio for every flexible mode, or one number for all");
  r.finish();
}

void read_hydrostatics(Reader& top, CaseSpec& c) {
  Reader r = sub(top, top.table("hydrostatics", false), "hydrostatics", c.file);
  HydrostaticsSpec& h = c.hydrostatics;
  h.formulation = r.string("formulation");
  if (r.has("wetted_sets")) {
    h.wetted_sets = r.strings("wetted_sets");
    if (h.wetted_sets.empty())
      throw InputError(r.where(r.node("wetted_sets")), "[hydrostatics] wetted_sets is empty",
                       "name the element sets that face the water, or remove the key");
  } else {
    r.allow("wetted_sets");
    r.block().lines.push_back("# wetted_sets: absent (" +
                              case_key("hydrostatics", "wetted_sets").help + ")");
  }
  h.face_offset = r.number("face_offset");
  h.accept_imbalance = r.boolean("accept_imbalance");
  r.finish();
}

}  // namespace

// [render]: in io/CaseRenderReader.cpp.
void read_render(CaseTableReader& top, CaseSpec& c);

CaseSpec parse_case(const std::string& text, const Path& source_name, const Path& base_dir) {
  toml::table root;
  try {
    root = toml::parse(text, source_name.string());
  } catch (const toml::parse_error& e) {
    throw InputError(source_name.string() + ":" + std::to_string(e.source().begin.line),
                     "is not valid TOML: " + std::string(e.description()), "fix the syntax there");
  }
  CaseSpec c;
  c.file = source_name;
  SettingsBlock settings;
  Reader top(root, "", "", c.file, settings);
  read_top(top, c);
  read_materials(top, c);  // before [structure]: its sets refer to them
  read_structure(top, c, base_dir);
  read_rigid_body(top, c);
  read_modes_and_output(top, c);
  read_fluid(top, c, base_dir);
  read_waves(top, c);
  read_patches(top, c);
  read_smoothing(top, c);
  read_response(top, c);
  read_hydrostatics(top, c);
  read_render(top, c);  // after [waves]: images name its periods and headings
  top.finish();
  std::ostringstream s;
  s << "# effective settings of " << c.file.string()
    << " (every key of the case, defaults filled in)\n";
  settings.write(s);
  c.effective_settings = s.str();
  return c;
}

CaseSpec read_case(const Path& path) {
  if (!std::filesystem::exists(path))
    throw InputError(path.string(), "does not exist",
                     "give a case directory that contains case.toml, or the .toml file itself");
  Path file = path;
  if (std::filesystem::is_directory(path)) file = path / "case.toml";
  std::ifstream in(file);
  if (!in)
    throw InputError(file.string(), "cannot be read (no such file, or no permission)",
                     "give a case directory that contains case.toml, or the .toml file itself");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_case(ss.str(), file, file.parent_path());
}

}  // namespace flexwave
