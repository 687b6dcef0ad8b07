#include "io/CaseReader.hpp"

#include <toml++/toml.h>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "core/Error.hpp"

namespace flexwave {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    if (hi_open ? !(v < hi) : !(v <= hi)) return false;
    return true;
  }
  std::string text() const {
    std::ostringstream s;
    s << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    return s.str();
  }
};
const Range kPositive{0.0, kInf, true, false};
const Range kNonNegative{0.0, kInf, false, false};
const Range kAny{};

// One parameter of a generator: name, unit, default, range, help.
struct ParameterSpec {
  const char* name;
  const char* unit;
  double default_value;  // NaN = required
  Range range;
  const char* help;
};
struct GeneratorSpec {
  const char* name;
  const char* help;
  std::vector<ParameterSpec> parameters;
};

const std::vector<GeneratorSpec>& generator_specs() {
  static const std::vector<GeneratorSpec> specs = {
      {"barge",
       "closed rectangular barge with longitudinal and transverse bulkheads (docs/CASES.md)",
       {{"length", "m", 30.48, kPositive, "length, x in [-L/2, L/2]"},
        {"beam", "m", 7.3152, kPositive, "beam, y in [-B/2, B/2]"},
        {"depth", "m", 1.8288, kPositive, "depth, bottom to deck"},
        {"draft", "m", 1.2192, kPositive, "draft, bottom at z = -draft"},
        {"longitudinal_bulkhead_spacing", "m", 1.2192, kNonNegative,
         "spacing across the beam, 0 = none"},
        {"transverse_bulkhead_spacing", "m", 1.524, kNonNegative,
         "spacing along the length, 0 = none"}}},
      {"cylinder",
       "half-cylinder barge: semicircular section under a flat deck, bulkheads (docs/CASES.md)",
       {{"length", "m", 30.48, kPositive, "length along x"},
        {"radius", "m", 3.6576, kPositive, "radius of the section"},
        {"draft", "m", 1.9507, kPositive, "draft (deck at z = radius - draft)"},
        {"longitudinal_bulkhead_spacing", "m", 1.2192, kNonNegative, "0 = none"},
        {"transverse_bulkhead_spacing", "m", 1.524, kNonNegative, "0 = none"}}},
      {"box",
       "rigid rectangular box, wetted surface",
       {{"length", "m", 90.0, kPositive, "length along x"},
        {"beam", "m", 90.0, kPositive, "beam along y"},
        {"draft", "m", 40.0, kPositive, "draft"}}},
      {"halfcylinder",
       "rigid horizontal half-cylinder, axis on the waterline along x",
       {{"length", "m", 90.0, kPositive, "length"}, {"radius", "m", 10.0, kPositive, "radius"}}},
      {"hemisphere",
       "rigid floating hemisphere, centre at the origin",
       {{"radius", "m", 45.0, kPositive, "radius"},
        {"waterline_grading", "-", 0.0, Range{0.0, 0.9, false, false},
         "0 = uniform latitude rows; g: the top row (1 - g) times as deep (short waves)"},
        {"volume_preserving", "-", 0.0, Range{0.0, 1.0, false, false},
         "1 = nodes moved out so that the faceted mesh displaces 2/3 pi R^3; 0 = nodes on R"},
        {"area_preserving", "-", 0.0, Range{0.0, 1.0, false, false},
         "1 = nodes moved out so that the faceted mesh's area is 2 pi R^2 (not with "
         "volume_preserving)"},
        {"n_longitude", "-", 0.0, Range{0.0, 10000.0, false, false},
         "panels round the waterline; 0 = from the element/panel size"},
        {"n_latitude", "-", 0.0, Range{0.0, 10000.0, false, false},
         "rows from the waterline to the pole; 0 = from the size"}}},
  };
  return specs;
}

const GeneratorSpec* find_generator(const std::string& name) {
  for (const auto& g : generator_specs())
    if (name == g.name) return &g;
  return nullptr;
}

std::string generator_names() {
  std::string s;
  for (const auto& g : generator_specs()) s += (s.empty() ? "" : ", ") + std::string(g.name);
  return s;
}

// Reads one TOML table and remembers which keys were used, so that finish() can reject the rest.
class TableReader {
 public:
  TableReader(const toml::table& t, std::string section, const std::filesystem::path& file)
      : t_(t), section_(std::move(section)), file_(file) {}

  std::string where(const toml::node* n = nullptr) const {
    const toml::source_region& r = n ? n->source() : t_.source();
    std::string s = file_.string();
    if (r.begin.line > 0) s += ":" + std::to_string(r.begin.line);
    return s;
  }
  std::string key_name(const std::string& key) const {
    return section_.empty() ? "key '" + key + "'" : "[" + section_ + "] key '" + key + "'";
  }
  bool has(const std::string& key) const { return t_.contains(key); }
  const toml::node* node(const std::string& key) {
    allowed_.insert(key);
    return t_.get(key);
  }
  [[noreturn]] void missing(const std::string& key, const std::string& fix) const {
    throw InputError(where(), key_name(key) + " is missing", fix);
  }

  double number(const std::string& key, std::optional<double> def, const Range& range,
                const std::string& unit) {
    const toml::node* n = node(key);
    if (!n) {
      if (def) return *def;
      missing(key, "give a number in " + range.text() + " " + unit);
    }
    std::optional<double> v = n->value<double>();
    if (!v)
      throw InputError(where(n), key_name(key) + " must be a number", "give a number in " + unit);
    if (!range.contains(*v)) {
      std::ostringstream s;
      s << key_name(key) << " = " << *v << " is out of range";
      throw InputError(where(n), s.str(), "give a value in " + range.text() + " " + unit);
    }
    return *v;
  }
  int integer(const std::string& key, std::optional<int> def, int lo, int hi) {
    const toml::node* n = node(key);
    if (!n) {
      if (def) return *def;
      missing(key, "give an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    std::optional<int64_t> v = n->value_exact<int64_t>();
    if (!v) throw InputError(where(n), key_name(key) + " must be an integer");
    if (*v < lo || *v > hi)
      throw InputError(
          where(n), key_name(key) + " = " + std::to_string(*v) + " is out of range",
          "give an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(*v);
  }
  bool boolean(const std::string& key, bool def) {
    const toml::node* n = node(key);
    if (!n) return def;
    std::optional<bool> v = n->value_exact<bool>();
    if (!v) throw InputError(where(n), key_name(key) + " must be true or false");
    return *v;
  }
  std::string string(const std::string& key, std::optional<std::string> def,
                     const std::vector<std::string>& allowed = {}) {
    const toml::node* n = node(key);
    if (!n) {
      if (def) return *def;
      missing(key, allowed.empty() ? "give a string" : "give one of: " + join(allowed));
    }
    std::optional<std::string> v = n->value_exact<std::string>();
    if (!v) throw InputError(where(n), key_name(key) + " must be a string");
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), *v) == allowed.end())
      throw InputError(where(n), key_name(key) + " = \"" + *v + "\" is not allowed",
                       "give one of: " + join(allowed));
    return *v;
  }
  std::vector<double> numbers(const std::string& key, const Range& range, const std::string& unit) {
    const toml::node* n = node(key);
    if (!n) missing(key, "give an array of numbers");
    const toml::array* a = n->as_array();
    if (!a) throw InputError(where(n), key_name(key) + " must be an array of numbers");
    std::vector<double> out;
    for (const toml::node& e : *a) {
      std::optional<double> v = e.value<double>();
      if (!v) throw InputError(where(&e), key_name(key) + " has an entry that is not a number");
      if (!range.contains(*v)) {
        std::ostringstream s;
        s << key_name(key) << " has the value " << *v << ", out of range";
        throw InputError(where(&e), s.str(), "give values in " + range.text() + " " + unit);
      }
      out.push_back(*v);
    }
    return out;
  }
  Eigen::Vector3d vec3(const std::string& key, std::optional<Eigen::Vector3d> def) {
    if (!has(key) && def) {
      allowed_.insert(key);
      return *def;
    }
    const toml::node* n = t_.get(key);
    std::vector<double> v = numbers(key, kAny, "m");
    if (v.size() != 3)
      throw InputError(where(n), key_name(key) + " must have 3 numbers (x, y, z)",
                       "write it as [x, y, z]");
    return {v[0], v[1], v[2]};
  }
  std::vector<std::string> strings(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) missing(key, "give an array of strings");
    const toml::array* a = n->as_array();
    if (!a) throw InputError(where(n), key_name(key) + " must be an array of strings");
    std::vector<std::string> out;
    for (const toml::node& e : *a) {
      std::optional<std::string> v = e.value_exact<std::string>();
      if (!v) throw InputError(where(&e), key_name(key) + " has an entry that is not a string");
      out.push_back(*v);
    }
    return out;
  }
  const toml::table* table(const std::string& key, bool required) {
    const toml::node* n = node(key);
    if (!n) {
      if (required)
        missing(key, "add a [" + (section_.empty() ? key : section_ + "." + key) + "] table");
      return nullptr;
    }
    const toml::table* t = n->as_table();
    if (!t) throw InputError(where(n), key_name(key) + " must be a table");
    return t;
  }
  const toml::array* array_of_tables(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return nullptr;
    const toml::array* a = n->as_array();
    if (!a || !a->is_array_of_tables())
      throw InputError(
          where(n), key_name(key) + " must be an array of tables",
          "write each entry as [[" + (section_.empty() ? key : section_ + "." + key) + "]]");
    return a;
  }
  void allow(const std::string& key) { allowed_.insert(key); }
  // Rejects every key that was not read.
  void finish() const {
    for (const auto& [k, v] : t_) {
      const std::string key(k.str());
      if (!allowed_.count(key)) {
        std::vector<std::string> a(allowed_.begin(), allowed_.end());
        throw InputError(where(&v), key_name(key) + " is unknown",
                         a.empty() ? "remove it" : "remove it or use one of: " + join(a));
      }
    }
  }
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  }

 private:
  const toml::table& t_;
  std::string section_;
  const std::filesystem::path& file_;
  std::set<std::string> allowed_;
};

// The reading options of a mesh or model file: format, scale, up, mirror_x, mirror_y,
// merge_triangles (models:
// format only; a structural model's thicknesses and masses are in the file's units).
void read_mesh_file_options(TableReader& r, MeshSource& m, bool model) {
  const std::vector<std::string> formats =
      model
          ? std::vector<std::string>{"abaqus", "nastran"}
          : std::vector<std::string>{"gdf", "nemoh", "pnl", "gmsh", "abaqus", "nastran", "assimp"};
  m.format = r.string("format", std::string{}, formats);
  if (model) return;
  m.scale = r.number("scale", 1.0, kPositive, "(metres per file unit)");
  m.up = r.string("up", std::string("+z"), {"+x", "-x", "+y", "-y", "+z", "-z", "x", "y", "z"});
  m.mirror_x = r.boolean("mirror_x", false);
  m.mirror_y = r.boolean("mirror_y", false);
  m.merge_triangles = r.boolean("merge_triangles", false);
}

// [structure] or [fluid]: exactly one of generator = NAME, mesh = FILE and (structure only)
// model = FILE. Relative paths start at base_dir.
MeshSource read_mesh_source(TableReader& r, const std::filesystem::path& base_dir,
                            const std::string& section, bool allow_generator_params) {
  MeshSource m;
  const bool structure = section == "structure";
  const int given = int(r.has("generator")) + int(r.has("mesh")) + int(structure && r.has("model"));
  if (given != 1)
    throw InputError(
        r.where(),
        "[" + section + "] needs exactly one of " +
            (structure ? std::string("'generator', 'mesh' and 'model'")
                       : std::string("'generator' and 'mesh'")),
        "give generator = \"" + generator_names() + "\" (one of them), mesh = \"FILE\"" +
            (structure ? std::string(" (geometry; sections from [[structure.sets]]) or model = "
                                     "\"FILE.inp|.bdf\" (materials and sections from the file)")
                       : std::string()));
  for (const char* key : {"mesh", "model"}) {
    if (!r.has(key) || (!structure && std::string(key) == "model")) continue;
    const std::string f = r.string(key, std::nullopt);
    m.file = std::filesystem::path(f).is_absolute() ? std::filesystem::path(f) : base_dir / f;
    m.is_model = std::string(key) == "model";
    if (!std::filesystem::exists(m.file))
      throw InputError(r.where(r.node(key)),
                       std::string(m.is_model ? "model" : "mesh") + " file '" + m.file.string() +
                           "' does not exist",
                       "check the path (relative paths start at the case directory)");
    read_mesh_file_options(r, m, m.is_model);
    return m;
  }
  std::vector<std::string> names;
  for (const auto& g : generator_specs()) names.emplace_back(g.name);
  m.generator = r.string("generator", std::nullopt, names);
  if (allow_generator_params) {
    const GeneratorSpec* g = find_generator(m.generator);
    for (const ParameterSpec& p : g->parameters)
      m.parameters[p.name] = r.number(p.name, p.default_value, p.range, p.unit);
  }
  return m;
}

// One [[patches]] entry; the extents (length, beam, draft) only where the type uses them.
PatchSpec read_patch(TableReader& r) {
  PatchSpec p;
  p.type = r.string("type", std::nullopt, {"plane", "cylinder", "polar", "sphere", "wigley"});
  p.groups = r.strings("groups");
  p.origin = r.vec3("origin", Eigen::Vector3d::Zero());
  p.axis = r.vec3("axis", Eigen::Vector3d::UnitZ());
  if (!(p.axis.norm() > 0.0))
    throw InputError(r.where(r.node("axis")), "[patches] axis must not be zero");
  p.axis.normalize();
  const bool curved = p.type == "cylinder" || p.type == "polar" || p.type == "sphere";
  p.radius = r.number("radius", curved ? std::nullopt : std::optional<double>(0.0),
                      curved ? kPositive : kNonNegative, "m");
  const bool box_like = p.type == "plane" || p.type == "wigley";
  const auto extent = [&](const char* key, bool used) {
    if (!r.has(key)) return 0.0;
    if (!used)
      throw InputError(
          r.where(r.node(key)),
          "[patches] key '" + std::string(key) + "' is not used by a '" + p.type + "' patch",
          "plane and wigley patches take length, beam, draft; a cylinder patch "
          "takes length and draft; remove it");
    return r.number(key, std::nullopt, kPositive, "m");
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

// [render] (issue 7): the default images of `flexwave run`. Self-contained: reads the table into
// c.render after [waves], so that image periods and headings can be checked against the case's.
const std::vector<std::string> kCameraPresets{"iso_below", "iso_above", "side", "bottom", "top"};

CameraSpec read_camera(TableReader& r, const std::string& key, const std::filesystem::path& file,
                       const std::string& section) {
  CameraSpec cam;
  const toml::node* n = r.node(key);
  if (n->is_string()) {
    cam.preset = r.string(key, std::nullopt, kCameraPresets);
    return cam;
  }
  const toml::table* t = n->as_table();
  if (!t)
    throw InputError(r.where(n), r.key_name(key) + " must be a preset name or a table",
                     "give one of " + TableReader::join(kCameraPresets) +
                         ", or { eye = [x, y, z], target = [x, y, z], up = [x, y, z] } (m)");
  TableReader c(*t, section + "." + key, file);
  cam.preset.clear();
  cam.eye = c.vec3("eye", std::nullopt);
  cam.target = c.vec3("target", Eigen::Vector3d::Zero());
  cam.up = c.vec3("up", Eigen::Vector3d::UnitZ());
  c.finish();
  const Eigen::Vector3d d = cam.target - cam.eye;
  if (!(d.norm() > 0))
    throw InputError(r.where(n), r.key_name(key) + ": eye and target coincide",
                     "put the eye away from the target");
  const Eigen::Vector3d across = cam.up - (cam.up.dot(d) / d.squaredNorm()) * d;
  if (!(across.norm() > 1e-9 * cam.up.norm()))
    throw InputError(r.where(n), r.key_name(key) + ": up is zero or along the view direction",
                     "give an up vector across the line from eye to target");
  return cam;
}

void read_render(TableReader& top, CaseSpec& c, const std::filesystem::path& file) {
  const toml::table* t = top.table("render", false);
  if (!t) return;
  TableReader r(*t, "render", file);
  RenderSpec& s = c.render;
  s.given = true;
  s.width = r.integer("width", s.width, 64, 8192);
  s.height = r.integer("height", s.height, 64, 8192);
  s.pressure_fields = r.string("pressure_fields", s.pressure_fields, {"images", "all", "none"});
  if (r.has("camera")) s.camera = read_camera(r, "camera", file, "render");
  const int n_modes = (c.rigid ? 6 : 6 + c.flexible_modes);
  const auto num = [](double x) {
    std::ostringstream o;
    o << x;
    return o.str();
  };
  const auto near = [](const std::vector<double>& v, double x) {
    for (double y : v)
      if (std::abs(y - x) <= 1e-9 * std::max(1.0, std::abs(x))) return true;
    return false;
  };
  if (const toml::array* images = r.array_of_tables("images")) {
    for (const toml::node& n : *images) {
      TableReader e(*n.as_table(), "render.images", file);
      ImageSpec im;
      im.field =
          e.string("field", im.field, {"total", "incident", "diffraction", "radiation", "mode"});
      im.meshes = e.string("meshes", im.meshes, {"both", "fluid", "structure"});
      if (e.has("camera")) im.camera = read_camera(e, "camera", file, "render.images");
      if (im.field == "mode") {
        im.mode = e.integer("mode", std::nullopt, 1, n_modes);
      } else {
        im.part = e.string("part", im.part, {"real", "imag", "abs"});
        im.period = e.number("period", std::nullopt, kPositive, "s");
        im.heading_deg =
            e.number("heading", std::nullopt, Range{-360.0, 360.0, false, false}, "deg");
        if (!near(c.periods, im.period))
          throw InputError(e.where(e.node("period")),
                           "[render.images] period " + num(im.period) +
                               " s is not one of the case's [waves] periods",
                           "use a period of [waves] periods, or add it there");
        if (!near(c.headings_deg, im.heading_deg))
          throw InputError(e.where(e.node("heading")),
                           "[render.images] heading " + num(im.heading_deg) +
                               " deg is not one of the case's [waves] headings",
                           "use a heading of [waves] headings, or add it there");
      }
      e.finish();
      s.images.push_back(im);
    }
  }
  r.finish();
}

}  // namespace

std::string describe_generators() {
  std::ostringstream s;
  for (const auto& g : generator_specs()) {
    s << "  " << g.name << ": " << g.help << "\n";
    for (const auto& p : g.parameters)
      s << "      " << p.name << " (" << p.unit << ", default " << p.default_value << ", "
        << p.range.text() << "): " << p.help << "\n";
  }
  return s.str();
}

CaseSpec parse_case(const std::string& text, const std::filesystem::path& source_name,
                    const std::filesystem::path& base_dir) {
  toml::table root;
  try {
    root = toml::parse(text, source_name.string());
  } catch (const toml::parse_error& e) {
    throw InputError(source_name.string() + ":" + std::to_string(e.source().begin.line),
                     "is not valid TOML: " + std::string(e.description()), "fix the syntax there");
  }
  CaseSpec c;
  c.file = source_name;
  const std::filesystem::path& file = c.file;
  TableReader top(root, "", file);
  c.name = top.string("name", std::nullopt);
  if (c.name.empty() || c.name.find_first_of("/\\ ") != std::string::npos)
    throw InputError(top.where(top.node("name")),
                     "name must be a non-empty word (no spaces or slashes)",
                     "it names the output folder out/<name>/");
  c.description = top.string("description", std::string{});

  if (const toml::table* env = top.table("environment", false)) {
    TableReader r(*env, "environment", file);
    c.water_density = r.number("water_density", 1025.0, kPositive, "kg/m^3");
    c.gravity = r.number("gravity", 9.80665, kPositive, "m/s^2");
    r.finish();
  }

  // Materials first: sets refer to them.
  if (const toml::table* mats = top.table("materials", false)) {
    for (const auto& [k, v] : *mats) {
      const std::string name(k.str());
      const toml::table* mt = v.as_table();
      if (!mt)
        throw InputError(file.string() + ":" + std::to_string(v.source().begin.line),
                         "[materials." + name + "] must be a table");
      TableReader r(*mt, "materials." + name, file);
      MaterialSpec m;
      m.name = name;
      m.youngs_modulus = r.number("youngs_modulus", std::nullopt, kPositive, "Pa");
      m.poisson_ratio = r.number("poisson_ratio", 0.3, Range{0.0, 0.5, false, true}, "");
      if (r.has("density")) m.density = r.number("density", std::nullopt, kNonNegative, "kg/m^3");
      r.finish();
      c.materials[name] = m;
    }
  }

  {
    const toml::table* st = top.table("structure", true);
    TableReader r(*st, "structure", file);
    c.rigid = r.boolean("rigid", false);
    c.structure = read_mesh_source(r, base_dir, "structure", true);
    if (!c.structure.generator.empty())
      c.structure_element_size = r.number("element_size", std::nullopt, kPositive, "m");
    if (const toml::array* sets = r.array_of_tables("sets")) {
      for (const toml::node& n : *sets) {
        TableReader s(*n.as_table(), "[structure.sets]", file);
        ElementSetSpec e;
        e.name = s.string("name", std::nullopt);
        e.thickness = s.number("thickness", std::nullopt, kPositive, "m");
        e.massless = s.boolean("massless", false);
        e.material = s.string("material", std::nullopt);
        auto it = c.materials.find(e.material);
        if (it == c.materials.end())
          throw InputError(s.where(s.node("material")),
                           "element set '" + e.name + "' uses material '" + e.material +
                               "' which is not defined",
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
        c.sets.push_back(e);
      }
    }
    if (!c.rigid && c.sets.empty() && !c.structure.is_model)
      throw InputError(r.where(), "[structure] has no [[structure.sets]]",
                       "give thickness and material for each element set of the mesh");
    r.finish();
  }

  if (const toml::table* rb = top.table("rigid_body", c.rigid)) {
    if (!c.rigid)
      throw InputError(file.string(), "[rigid_body] is given but [structure] rigid is false",
                       "set rigid = true, or remove [rigid_body] (the shell model gives the mass)");
    TableReader r(*rb, "rigid_body", file);
    if (r.has("mass")) c.rigid_body.mass = r.number("mass", std::nullopt, kPositive, "kg");
    c.rigid_body.centre_of_gravity = r.vec3("centre_of_gravity", std::nullopt);
    c.rigid_body.radii_of_gyration = r.vec3("radii_of_gyration", std::nullopt);
    for (int i = 0; i < 3; ++i)
      if (!(c.rigid_body.radii_of_gyration(i) > 0.0))
        throw InputError(r.where(r.node("radii_of_gyration")),
                         "[rigid_body] radii_of_gyration must be positive",
                         "give three lengths > 0 (m)");
    r.finish();
  }

  if (const toml::table* md = top.table("modes", false)) {
    TableReader r(*md, "modes", file);
    c.flexible_modes = r.integer("flexible", c.rigid ? 0 : 4, 0, 500);
    if (c.rigid && c.flexible_modes > 0)
      throw InputError(r.where(r.node("flexible")), "a rigid case has no flexible modes",
                       "set flexible = 0 or rigid = false");
    c.reference_point = r.vec3("reference_point", Eigen::Vector3d::Zero());
    const std::string dir = r.string("reference_direction", std::string("z"), {"x", "y", "z"});
    c.reference_direction = dir == "x" ? 0 : dir == "y" ? 1 : 2;
    r.finish();
  } else if (!c.rigid) {
    c.flexible_modes = 4;
  }

  if (const toml::table* out = top.table("output", false)) {
    TableReader r(*out, "output", file);
    if (const toml::array* pts = r.array_of_tables("points")) {
      for (const toml::node& n : *pts) {
        TableReader p(*n.as_table(), "[output.points]", file);
        OutputPoint op;
        op.name = p.string("name", std::nullopt);
        op.position = p.vec3("position", std::nullopt);
        if (p.has("sets")) op.sets = p.strings("sets");
        p.finish();
        c.output_points.push_back(op);
      }
    }
    r.finish();
  }

  if (const toml::table* fl = top.table("fluid", false)) {
    TableReader r(*fl, "fluid", file);
    c.fluid = read_mesh_source(r, base_dir, "fluid", false);
    if (!c.fluid.generator.empty()) {
      if (c.fluid.generator != c.structure.generator)
        throw InputError(r.where(r.node("generator")),
                         "[fluid] generator '" + c.fluid.generator +
                             "' differs from [structure] generator '" + c.structure.generator + "'",
                         "one body: the fluid mesh is generated from the structure's geometry");
      c.fluid.parameters = c.structure.parameters;
      c.fluid_panel_size = r.number("panel_size", std::nullopt, kPositive, "m");
      // Mesh-resolution parameters (not geometry) may differ between the two meshes.
      for (const ParameterSpec& p : find_generator(c.fluid.generator)->parameters) {
        const std::string name = p.name;
        if ((name == "waterline_grading" || name == "volume_preserving" ||
             name == "area_preserving" || name == "n_longitude" || name == "n_latitude") &&
            r.has(name))
          c.fluid.parameters[name] = r.number(name, p.default_value, p.range, p.unit);
      }
    }
    c.fluid_lid = r.boolean("lid", true);
    c.fluid_lid_rings = r.integer("lid_rings", 0, 0, 1000);
    if (!c.fluid_lid && r.has("lid_rings"))
      throw InputError(r.where(r.node("lid_rings")), "[fluid] lid_rings is given but lid = false",
                       "remove lid_rings, or set lid = true");
    c.fluid_mixed_precision_lu =
        r.string("lu_precision", std::string("mixed"), {"mixed", "double"}) == "mixed";
    r.finish();
  }

  if (const toml::table* wv = top.table("waves", false)) {
    TableReader r(*wv, "waves", file);
    if (r.has("periods") && r.node("periods")->is_table()) {
      TableReader p(*r.node("periods")->as_table(), "waves.periods", file);
      const double a = p.number("start", std::nullopt, kPositive, "s");
      const double b = p.number("stop", std::nullopt, kPositive, "s");
      const double h = p.number("step", std::nullopt, kPositive, "s");
      p.finish();
      if (b < a) throw InputError(p.where(), "[waves.periods] stop < start", "give start <= stop");
      const int n = static_cast<int>(std::floor((b - a) / h + 1e-9)) + 1;
      if (n > 100000) throw InputError(p.where(), "[waves.periods] gives more than 100000 periods");
      for (int i = 0; i < n; ++i) c.periods.push_back(a + h * i);
    } else {
      c.periods = r.numbers("periods", kPositive, "s");
    }
    c.headings_deg = r.numbers("headings", Range{-360.0, 360.0, false, false}, "deg");
    r.finish();
  }

  if (const toml::array* patches = top.array_of_tables("patches")) {
    for (const toml::node& n : *patches) {
      TableReader r(*n.as_table(), "[patches]", file);
      const PatchSpec p = read_patch(r);
      c.patches.push_back(p);
    }
  }

  if (const toml::table* sm = top.table("smoothing", false)) {
    TableReader r(*sm, "smoothing", file);
    SmoothingSpec& s = c.smoothing;
    s.displacement_alpha = r.number("displacement_alpha", s.displacement_alpha, kNonNegative, "");
    s.displacement_beta = r.number("displacement_beta", s.displacement_beta, kNonNegative, "");
    s.pressure_alpha = r.number("pressure_alpha", s.pressure_alpha, kNonNegative, "");
    s.pressure_beta = r.number("pressure_beta", s.pressure_beta, kNonNegative, "");
    s.lambda = r.number("lambda", s.lambda, kNonNegative, "");
    s.method = *pressure_method_named(
        r.string("method", std::string(case_name(s.method)), pressure_method_keys()));
    s.smoothing_element_size = r.number("element_size", 0.0, kNonNegative, "m");
    s.energy_patch_elements =
        r.integer("energy_patch_elements", s.energy_patch_elements, 1, 100000);
    s.energy_rank_tolerance = r.number("energy_rank_tolerance", s.energy_rank_tolerance,
                                       Range{0.0, 1.0, false, true}, "");
    s.transfer_rigid_modes =
        r.string("rigid_modes", std::string("exact"), {"exact", "transferred"}) == "transferred";
    r.finish();
  }
  if (const toml::table* rs = top.table("response", false)) {
    TableReader r(*rs, "response", file);
    if (r.has("structural_damping")) {
      const Range ratio{0.0, 1.0, false, true};
      auto& z = c.response.structural_damping;
      if (r.node("structural_damping")->is_array())
        z = r.numbers("structural_damping", ratio, "");
      else
        z = {r.number("structural_damping", std::nullopt, ratio, "")};
      if (z.size() != 1 && static_cast<int>(z.size()) != c.flexible_modes)
        throw InputError(r.where(r.node("structural_damping")),
                         "[response] structural_damping has " + std::to_string(z.size()) +
                             " ratios for " + std::to_string(c.flexible_modes) + " flexible modes",
                         "give one ratio for every flexible mode, or one number for all");
    }
    r.finish();
  }
  if (const toml::table* hs = top.table("hydrostatics", false)) {
    TableReader r(*hs, "hydrostatics", file);
    HydrostaticsSpec& h = c.hydrostatics;
    h.formulation =
        r.string("formulation", h.formulation, {"complete", "newman", "price_wu", "riggs"});
    if (r.has("wetted_sets")) {
      h.wetted_sets = r.strings("wetted_sets");
      if (h.wetted_sets.empty())
        throw InputError(r.where(r.node("wetted_sets")), "[hydrostatics] wetted_sets is empty",
                         "name the element sets that face the water, or remove the key");
    }
    h.face_offset = r.number("face_offset", 0.0, Range{-0.5, 0.5, false, false}, "");
    h.accept_imbalance = r.boolean("accept_imbalance", false);
    r.finish();
  }
  read_render(top, c, file);
  top.finish();
  return c;
}

CaseSpec read_case(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path))
    throw InputError(path.string(), "does not exist",
                     "give a case directory that contains case.toml, or the .toml file itself");
  std::filesystem::path file = path;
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
