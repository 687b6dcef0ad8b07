// Abaqus/CalculiX .inp subset (io/StructuralModelReader.hpp; docs/FORMATS.md section 3).
#include <algorithm>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>

#include "core/Error.hpp"
#include "io/MeshBuild.hpp"
#include "io/MeshReader.hpp"
#include "io/StructuralModelReader.hpp"
#include "io/TextParse.hpp"

namespace flexwave {
namespace {

using namespace textparse;

constexpr int kMaxIncludeDepth = 16;

std::string no_spaces(std::string s) {
  s.erase(std::remove_if(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\t'; }),
          s.end());
  return s;
}

struct Keyword {
  std::string name;                           // upper case, no spaces: "*SHELLSECTION"
  std::map<std::string, std::string> params;  // upper-case key -> value as written
  bool has(const std::string& k) const { return params.count(k) > 0; }
  std::string get(const std::string& k) const {
    const auto it = params.find(k);
    return it == params.end() ? std::string() : it->second;
  }
};

Keyword parse_keyword(const std::string& line) {
  const auto parts = split_commas(line);
  Keyword k;
  k.name = upper(no_spaces(parts[0]));
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const auto eq = parts[i].find('=');
    std::string key = upper(no_spaces(parts[i].substr(0, eq)));
    std::string value = eq == std::string::npos ? std::string() : trim(parts[i].substr(eq + 1));
    if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
      value = value.substr(1, value.size() - 2);
    if (!key.empty()) k.params[key] = value;
  }
  return k;
}

struct RawElement {
  long long id = 0;
  std::array<long long, 4> nodes{};
  int n = 0;
  std::string elset;  // from *ELEMENT, ELSET= (upper case), empty if none
  std::string where;
};

struct IdSet {
  std::string name;  // as first written
  std::vector<long long> ids;
  std::vector<std::string> id_where;
  std::vector<std::array<long long, 3>> ranges;  // GENERATE a, b, step
  std::vector<std::string> subsets;              // upper-case names of other sets
  std::string where;
};

struct RawMaterial {
  std::string name;
  std::optional<double> youngs, poisson, density;
  std::string where;
};

struct RawSection {
  std::string elset;  // upper case
  std::string material;
  std::optional<double> thickness;
  std::string where;
};

class AbaqusDeck {
 public:
  void read(std::istream& in, const std::string& filename, const std::filesystem::path& dir,
            int depth) {
    LineReader r(in, filename);
    enum class Block { none, node, element, nset, elset, elastic, density, section, skip, step };
    Block block = Block::none;
    int nodes_per_element = 0;
    std::string element_elset, node_nset;
    IdSet* current_set = nullptr;
    bool generate = false;
    int data_lines = 0;
    std::string line;
    std::string pending;  // an element line ending in ',' waits for its continuation
    int step_depth = 0;
    while (r.next(line)) {
      const std::string t = trim(line);
      if (t.empty() || t.rfind("**", 0) == 0) continue;
      const bool is_keyword = t[0] == '*';
      if (step_depth > 0) {  // inside *STEP ... *END STEP
        if (is_keyword) {
          const Keyword k = parse_keyword(t);
          if (k.name == "*ENDSTEP") step_depth = 0;
        }
        continue;
      }
      if (is_keyword) {
        if (!pending.empty())
          throw InputError(r.where(), "the element line before this keyword ends with ','",
                           "give all node ids of the element");
        finish_block(block == Block::section, r.where());
        const Keyword k = parse_keyword(t);
        data_lines = 0;
        block = Block::skip;
        if (k.name != "*ELASTIC" && k.name != "*DENSITY" && k.name.rfind("*", 0) == 0 &&
            k.name != "*EXPANSION" && k.name != "*CONDUCTIVITY" && k.name != "*SPECIFICHEAT" &&
            k.name != "*DAMPING")
          material_ = nullptr;
        if (k.name == "*NODE") {
          block = Block::node;
          node_nset = upper(k.get("NSET"));
          if (!node_nset.empty()) set_of(nsets_, k.get("NSET"), r.where());
        } else if (k.name == "*ELEMENT") {
          nodes_per_element = element_nodes(upper(k.get("TYPE")), r.where());
          element_elset = upper(k.get("ELSET"));
          if (!element_elset.empty()) {
            set_of(elsets_, k.get("ELSET"), r.where());
            if (std::find(element_sets_.begin(), element_sets_.end(), element_elset) ==
                element_sets_.end())
              element_sets_.push_back(element_elset);
          }
          block = Block::element;
        } else if (k.name == "*NSET" || k.name == "*ELSET") {
          const std::string key = k.name == "*NSET" ? "NSET" : "ELSET";
          if (k.get(key).empty())
            throw InputError(r.where(), k.name.substr(1) + " needs " + key + "=name",
                             "name the set");
          current_set = &set_of(k.name == "*NSET" ? nsets_ : elsets_, k.get(key), r.where());
          generate = k.has("GENERATE");
          block = k.name == "*NSET" ? Block::nset : Block::elset;
        } else if (k.name == "*MATERIAL") {
          const std::string name = k.get("NAME");
          if (name.empty())
            throw InputError(r.where(), "*MATERIAL needs NAME=", "name the material");
          if (materials_.count(upper(name)))
            throw InputError(r.where(), "material '" + name + "' is defined twice",
                             "give each *MATERIAL its own name");
          material_ = &materials_[upper(name)];
          material_->name = name;
          material_->where = r.where();
        } else if (k.name == "*ELASTIC") {
          if (!material_)
            throw InputError(r.where(), "*ELASTIC is not inside a *MATERIAL",
                             "put it after *MATERIAL, NAME=...");
          const std::string type = upper(k.get("TYPE"));
          if (!type.empty() && type != "ISO" && type != "ISOTROPIC")
            throw InputError(r.where(), "*ELASTIC, TYPE=" + k.get("TYPE") + " is not supported",
                             "give an isotropic material (E, nu)");
          block = Block::elastic;
        } else if (k.name == "*DENSITY") {
          if (!material_)
            throw InputError(r.where(), "*DENSITY is not inside a *MATERIAL",
                             "put it after *MATERIAL, NAME=...");
          block = Block::density;
        } else if (k.name == "*SHELLSECTION" || k.name == "*SHELLGENERALSECTION") {
          section(k, r.where());
          block = Block::section;
        } else if (k.name == "*INCLUDE") {
          include(k, r.where(), dir, depth);
        } else if (k.name == "*STEP") {
          step_depth = 1;
          warn("*STEP ... *END STEP skipped (" + r.where() +
               "): flexwave sets up its own analysis");
        } else if (k.name == "*HEADING" || k.name == "*PREPRINT") {
        } else {
          warn("keyword " + k.name + " skipped (first at " + r.where() + ")", k.name);
        }
        continue;
      }
      ++data_lines;
      switch (block) {
        case Block::none:
          throw InputError(r.where(), "a data line before any *KEYWORD",
                           "is this an Abaqus/CalculiX .inp file?");
        case Block::node:
          node_line(t, node_nset, r.where());
          break;
        case Block::element: {
          const std::string full = pending.empty() ? t : pending + t;
          if (full.back() == ',' &&
              static_cast<int>(split_commas(full).size()) < nodes_per_element + 1) {
            pending = full;
            break;
          }
          pending.clear();
          element_line(full, nodes_per_element, element_elset, r.where());
          break;
        }
        case Block::nset:
        case Block::elset:
          set_line(*current_set, t, generate, r.where());
          break;
        case Block::elastic: {
          if (data_lines > 1)
            throw InputError(r.where(), "temperature-dependent *ELASTIC data is not supported",
                             "give one line E, nu");
          const auto f = split_commas(t);
          if (f.size() < 2 || f[1].empty())
            throw InputError(r.where(), "*ELASTIC needs E, nu", "write e.g. 2.1e11, 0.3");
          material_->youngs = to_double(f[0], r.where(), "Young's modulus");
          material_->poisson = to_double(f[1], r.where(), "Poisson's ratio");
          break;
        }
        case Block::density: {
          if (data_lines > 1)
            throw InputError(r.where(), "temperature-dependent *DENSITY is not supported",
                             "give one density");
          material_->density = to_double(split_commas(t)[0], r.where(), "density");
          break;
        }
        case Block::section: {
          if (data_lines == 1)
            sections_.back().thickness =
                to_double(split_commas(t)[0], r.where(), "shell thickness");
          break;
        }
        case Block::skip:
        case Block::step:
          break;
      }
    }
    if (!pending.empty())
      throw InputError(r.where(), "the file ends inside an element line",
                       "give all node ids of the element");
    finish_block(block == Block::section, r.where());
  }

  SurfaceMesh geometry(const std::string& filename) const {
    check_nonempty(filename);
    meshbuild::MeshBuilder b;
    for (std::size_t i = 0; i < xyz_.size(); ++i) b.add_node(xyz_[i]);
    for (const RawElement& e : elements_) {
      const std::string group = e.elset.empty() ? "default" : elsets_.at(e.elset).name;
      add_element(b, e, b.group(group));
    }
    return b.finish();
  }

  StructuralModel model(const std::string& filename) const {
    check_nonempty(filename);
    StructuralModel m;
    m.warnings = warnings_;
    std::vector<int> section_of(elements_.size(), -1);
    std::set<std::string> seen;
    for (std::size_t s = 0; s < sections_.size(); ++s) {
      const RawSection& sec = sections_[s];
      if (!seen.insert(sec.elset).second)
        throw InputError(sec.where, "element set '" + sec.elset + "' has two shell sections",
                         "give each element set one *SHELL SECTION");
      const auto it = elsets_.find(sec.elset);
      if (it == elsets_.end())
        throw InputError(
            sec.where, "*SHELL SECTION names element set '" + sec.elset + "', which is not defined",
            "define it with *ELEMENT, ELSET= or *ELSET, ELSET=");
      for (int e : resolve(it->second, elements_index_, elements_.size(), 0)) {
        if (section_of[static_cast<std::size_t>(e)] >= 0)
          throw InputError(
              sec.where,
              "element " + std::to_string(elements_[static_cast<std::size_t>(e)].id) +
                  " is in two sectioned sets, '" +
                  sections_[static_cast<std::size_t>(section_of[static_cast<std::size_t>(e)])]
                      .elset +
                  "' and '" + sec.elset + "'",
              "give every element one *SHELL SECTION");
        section_of[static_cast<std::size_t>(e)] = static_cast<int>(s);
      }
    }
    for (std::size_t e = 0; e < elements_.size(); ++e)
      if (section_of[e] < 0) {
        const RawElement& el = elements_[e];
        if (!el.elset.empty())
          throw InputError(el.where,
                           "element set '" + elsets_.at(el.elset).name + "' has no *SHELL SECTION",
                           "add *SHELL SECTION, ELSET=" + elsets_.at(el.elset).name +
                               ", MATERIAL=... with the thickness on the next line");
        throw InputError(
            el.where,
            "element " + std::to_string(el.id) + " is in no element set with a *SHELL SECTION",
            "put it in an ELSET and give that set a *SHELL SECTION");
      }
    meshbuild::MeshBuilder b;
    for (std::size_t i = 0; i < xyz_.size(); ++i) b.add_node(xyz_[i]);
    std::vector<int> group_of_section(sections_.size());
    for (std::size_t s = 0; s < sections_.size(); ++s) {
      const RawSection& sec = sections_[s];
      const std::string name = elsets_.at(sec.elset).name;
      group_of_section[s] = b.group(name);
      const auto mit = materials_.find(upper(sec.material));
      if (mit == materials_.end())
        throw InputError(sec.where, "material '" + sec.material + "' is not defined",
                         "add *MATERIAL, NAME=" + sec.material + " with *ELASTIC and *DENSITY");
      const RawMaterial& mat = mit->second;
      if (!mat.youngs)
        throw InputError(mat.where, "material '" + mat.name + "' has no *ELASTIC",
                         "add *ELASTIC with E, nu");
      if (!(*mat.youngs > 0.0) || !(*mat.poisson >= 0.0 && *mat.poisson < 0.5))
        throw InputError(mat.where, "material '" + mat.name + "' needs E > 0 and 0 <= nu < 0.5",
                         "fix the *ELASTIC line");
      if (!mat.density)
        throw InputError(mat.where, "material '" + mat.name + "' has no *DENSITY",
                         "add *DENSITY with the density in kg/m^3");
      if (*mat.density < 0.0)
        throw InputError(mat.where, "material '" + mat.name + "' has a negative density",
                         "fix the *DENSITY line");
      if (!(*sec.thickness > 0.0))
        throw InputError(sec.where, "the shell thickness must be positive", "fix the thickness");
      MaterialSpec ms{mat.name, *mat.youngs, *mat.poisson, *mat.density};
      m.materials[mat.name] = ms;
      ElementSetSpec es;
      es.name = name;
      es.thickness = *sec.thickness;
      es.material = mat.name;
      es.massless = *mat.density == 0.0;
      m.sets.push_back(es);
    }
    for (std::size_t e = 0; e < elements_.size(); ++e)
      add_element(b, elements_[e], group_of_section[static_cast<std::size_t>(section_of[e])]);
    std::vector<int> new_index;
    m.mesh = b.finish(&new_index);
    for (const auto& [key, set] : nsets_) {
      std::vector<int> nodes;
      for (int i : resolve(set, nodes_index_, xyz_.size(), 1))
        if (new_index[static_cast<std::size_t>(i)] >= 0)
          nodes.push_back(new_index[static_cast<std::size_t>(i)]);
      m.node_sets[set.name] = nodes;
    }
    return m;
  }

 private:
  void check_nonempty(const std::string& filename) const {
    if (xyz_.empty())
      throw InputError(filename, "has no *NODE data", "is this an Abaqus/CalculiX .inp file?");
    if (elements_.empty())
      throw InputError(filename, "has no shell elements (*ELEMENT, TYPE=S3/S4)",
                       "add the shell elements");
  }
  void add_element(meshbuild::MeshBuilder& b, const RawElement& e, int group) const {
    std::array<int, 4> idx{};
    for (std::size_t k = 0; k < static_cast<std::size_t>(e.n); ++k) {
      const auto it = nodes_index_.find(e.nodes[k]);
      if (it == nodes_index_.end())
        throw InputError(e.where,
                         "element " + std::to_string(e.id) + " refers to node " +
                             std::to_string(e.nodes[k]) + ", which is not defined",
                         "add the node or fix the connectivity");
      idx[k] = it->second;
    }
    if (!b.add_element(idx, e.n, group))
      throw InputError(e.where, "element " + std::to_string(e.id) + " has a repeated node",
                       "fix the connectivity");
  }
  void warn(const std::string& message, const std::string& kind = {}) {
    if (!kind.empty() && !warned_.insert(kind).second) return;
    warnings_.push_back(message);
  }
  static int element_nodes(const std::string& type, const std::string& where) {
    if (type == "S3" || type == "S3R") return 3;
    if (type == "S4" || type == "S4R") return 4;
    if (type == "S6" || type == "S8" || type == "S8R" || type == "S8R5" || type == "S9R5" ||
        type == "STRI65")
      throw InputError(
          where, "TYPE=" + type + " is a second-order shell; flexwave's shell element is linear",
          "remesh with linear shells TYPE=S4R or S3 (CalculiX cgx: 'elty all qu4' "
          "before meshing)");
    throw InputError(where, "element type '" + type + "' is not a shell element flexwave reads",
                     "use linear shells S3, S3R, S4 or S4R");
  }
  IdSet& set_of(std::map<std::string, IdSet>& sets, const std::string& name,
                const std::string& where) {
    IdSet& s = sets[upper(name)];
    if (s.name.empty()) {
      s.name = name;
      s.where = where;
    }
    return s;
  }
  void node_line(const std::string& t, const std::string& nset, const std::string& where) {
    const auto f = split_commas(t);
    if (f.size() < 4) throw InputError(where, "a *NODE line needs id, x, y, z", "fix the line");
    if (f.size() > 4) throw InputError(where, "a *NODE line has more than id, x, y, z", "fix it");
    const long long id = to_integer(f[0], where, "node id");
    const Eigen::Vector3d p(to_double(f[1], where, "x"), to_double(f[2], where, "y"),
                            to_double(f[3], where, "z"));
    if (!nodes_index_.emplace(id, static_cast<int>(xyz_.size())).second)
      throw InputError(where, "node " + f[0] + " is defined twice", "number nodes uniquely");
    xyz_.push_back(p);
    if (!nset.empty()) {
      nsets_.at(nset).ids.push_back(id);
      nsets_.at(nset).id_where.push_back(where);
    }
  }
  void element_line(const std::string& t, int n, const std::string& elset,
                    const std::string& where) {
    const auto f = split_commas(t);
    if (static_cast<int>(f.size()) != n + 1)
      throw InputError(where,
                       "an element line needs an id and " + std::to_string(n) +
                           " node ids, found " + std::to_string(f.size()) + " fields",
                       "fix the line or the element TYPE");
    RawElement e;
    e.id = to_integer(f[0], where, "element id");
    e.n = n;
    e.elset = elset;
    e.where = where;
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k)
      e.nodes[k] = to_integer(f[k + 1], where, "node id");
    if (!elements_index_.emplace(e.id, static_cast<int>(elements_.size())).second)
      throw InputError(where, "element " + f[0] + " is defined twice", "number elements uniquely");
    elements_.push_back(e);
    if (!elset.empty()) {
      elsets_.at(elset).ids.push_back(e.id);
      elsets_.at(elset).id_where.push_back(where);
    }
  }
  void set_line(IdSet& set, const std::string& t, bool generate, const std::string& where) {
    const auto f = split_commas(t);
    if (generate) {
      if (f.size() < 2 || f.size() > 3)
        throw InputError(where, "a GENERATE line needs first, last [, step]",
                         "write e.g. 1, 100, 1");
      const long long a = to_integer(f[0], where, "first id");
      const long long b = to_integer(f[1], where, "last id");
      const long long c = f.size() == 3 ? to_integer(f[2], where, "step") : 1;
      if (a < 1 || c < 1 || b < a)
        throw InputError(where, "GENERATE needs 1 <= first <= last and step >= 1", "fix the line");
      set.ranges.push_back({a, b, c});
      return;
    }
    for (const std::string& token : f) {
      if (token.empty()) continue;
      long long id = 0;
      if (parse_integer(token, id)) {
        set.ids.push_back(id);
        set.id_where.push_back(where);
      } else {
        set.subsets.push_back(upper(token));
      }
    }
  }
  void section(const Keyword& k, const std::string& where) {
    if (k.has("COMPOSITE"))
      throw InputError(where, "composite shell sections are not supported",
                       "give one isotropic material per element set");
    const std::string elset = k.get("ELSET"), material = k.get("MATERIAL");
    if (elset.empty() || material.empty())
      throw InputError(where, "*SHELL SECTION needs ELSET= and MATERIAL=", "add them");
    const std::string offset = k.get("OFFSET");
    double off = 0.0;
    if (!offset.empty() && (!parse_double(offset, off) || off != 0.0))
      throw InputError(where,
                       "OFFSET=" + offset + " is not supported (shells lie on their mid-surface)",
                       "move the nodes to the mid-surface and drop OFFSET");
    sections_.push_back({upper(elset), material, std::nullopt, where});
  }
  void finish_block(bool section_block, const std::string& where) {
    if (section_block && !sections_.back().thickness)
      throw InputError(
          sections_.back().where, "*SHELL SECTION has no thickness line",
          "give the thickness on the line after *SHELL SECTION (before " + where + ")");
  }
  void include(const Keyword& k, const std::string& where, const std::filesystem::path& dir,
               int depth) {
    const std::string name = k.get("INPUT");
    if (name.empty()) throw InputError(where, "*INCLUDE needs INPUT=file", "name the file");
    if (depth >= kMaxIncludeDepth)
      throw InputError(where, "*INCLUDE is nested more than 16 deep", "is an include cycle?");
    std::filesystem::path p(name);
    if (p.is_relative()) p = dir / p;
    std::ifstream in(p, std::ios::binary);
    if (!in || std::filesystem::is_directory(p))
      throw InputError(where, "*INCLUDE file '" + p.string() + "' cannot be opened",
                       "give the path relative to the including file");
    read(in, p.string(), p.parent_path(), depth + 1);
  }
  // Element (kind 0) or node (kind 1) indices of a set, with subsets and GENERATE ranges.
  std::vector<int> resolve(const IdSet& set, const std::unordered_map<long long, int>& index,
                           std::size_t total, int kind, int depth = 0) const {
    if (depth > 32)
      throw InputError(set.where, "set '" + set.name + "' includes itself", "break the cycle");
    const char* what = kind == 0 ? "element" : "node";
    std::vector<int> out;
    for (std::size_t i = 0; i < set.ids.size(); ++i) {
      const auto it = index.find(set.ids[i]);
      if (it == index.end())
        throw InputError(set.id_where[i],
                         std::string("set '") + set.name + "' names " + what + " " +
                             std::to_string(set.ids[i]) + ", which is not defined",
                         std::string("define the ") + what + " or drop it from the set");
      out.push_back(it->second);
    }
    for (const auto& [a, b, c] : set.ranges) {
      const unsigned long long count =
          static_cast<unsigned long long>(b - a) / static_cast<unsigned long long>(c) + 1;
      if (count <= total) {
        for (long long id = a; id <= b; id += c) {
          const auto it = index.find(id);
          if (it != index.end()) out.push_back(it->second);
          if (b - id < c) break;
        }
      } else {
        for (const auto& [id, i] : index)
          if (id >= a && id <= b && (id - a) % c == 0) out.push_back(i);
      }
    }
    const auto& sets = kind == 0 ? elsets_ : nsets_;
    for (const std::string& s : set.subsets) {
      const auto it = sets.find(s);
      if (it == sets.end())
        throw InputError(set.where,
                         std::string("set '") + set.name + "' names '" + s +
                             "', which is neither an id nor a set",
                         "define the set before use or fix the name");
      const auto sub = resolve(it->second, index, total, kind, depth + 1);
      out.insert(out.end(), sub.begin(), sub.end());
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  std::vector<Eigen::Vector3d> xyz_;
  std::unordered_map<long long, int> nodes_index_;
  std::vector<RawElement> elements_;
  std::unordered_map<long long, int> elements_index_;
  std::map<std::string, IdSet> nsets_, elsets_;
  std::vector<std::string> element_sets_;
  std::map<std::string, RawMaterial> materials_;
  RawMaterial* material_ = nullptr;
  std::vector<RawSection> sections_;
  std::vector<std::string> warnings_;
  std::set<std::string> warned_;
};

AbaqusDeck read_deck(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string(), "cannot be opened (missing file or no permission)",
                     "check the path (relative to the case directory)");
  AbaqusDeck deck;
  deck.read(in, path.string(), path.parent_path(), 0);
  return deck;
}

}  // namespace

SurfaceMesh read_abaqus_mesh(std::istream& in, const std::string& filename) {
  AbaqusDeck deck;
  deck.read(in, filename, std::filesystem::path(filename).parent_path(), 0);
  return deck.geometry(filename);
}

SurfaceMesh read_abaqus_geometry(const std::filesystem::path& path) {
  return read_deck(path).geometry(path.string());
}

StructuralModel read_abaqus_model(std::istream& in, const std::string& filename,
                                  const std::filesystem::path& include_dir) {
  AbaqusDeck deck;
  deck.read(in, filename, include_dir, 0);
  return deck.model(filename);
}

StructuralModel read_abaqus_structural_model(const std::filesystem::path& path) {
  return read_deck(path).model(path.string());
}

}  // namespace flexwave
