#include "io/MeshReader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "core/Error.hpp"
#include "io/MeshBuild.hpp"
#include "io/StructuralModelReader.hpp"
#include "io/TextParse.hpp"

namespace flexwave {
namespace {

using meshbuild::MeshBuilder;
using meshbuild::mirror_append;
using namespace textparse;

constexpr const char* kFixCount = "make the count match the data that follows";

SurfaceMesh finish_or_throw(const MeshBuilder& b, const std::string& filename,
                            const std::string& what) {
  SurfaceMesh m = b.finish();
  if (m.elements.empty()) throw InputError(filename, "has no " + what, "is this the right file?");
  return m;
}

int flag_01(const std::string& token, const std::string& where, const std::string& what) {
  const long long v = to_integer(token, where, what);
  if (v != 0 && v != 1) throw InputError(where, what + " is " + token + "", "write 0 or 1");
  return static_cast<int>(v);
}

// ---------------------------------------------------------------------------------------------
// WAMIT .gdf
// scaled: the caller converts the units, so GRAV in feet is no error.
SurfaceMesh read_gdf(std::istream& in, const std::string& filename, bool scaled) {
  LineReader r(in, filename);
  std::string line;
  if (!r.next(line)) throw InputError(filename, "is empty", "a .gdf starts with a title line");
  if (!r.next_nonblank(line))
    throw InputError(r.where(), "the file ends before the 'ULEN GRAV' line", "add it");
  const auto ug = split_ws(line);
  if (ug.size() < 2)
    throw InputError(r.where(), "the second line needs ULEN and GRAV", "write e.g. '1.0 9.80665'");
  const double ulen = to_double(ug[0], r.where(), "ULEN");
  const double grav = to_double(ug[1], r.where(), "GRAV");
  if (!(ulen > 0.0) || !(grav > 0.0))
    throw InputError(r.where(), "ULEN and GRAV must be positive", "write e.g. '1.0 9.80665'");
  const int grav_line = r.line_number();
  if (!r.next_nonblank(line))
    throw InputError(r.where(), "the file ends before the 'ISX ISY' line", "add it");
  const auto sym = split_ws(line);
  if (sym.size() < 2)
    throw InputError(r.where(), "the third line needs ISX and ISY", "write '0 0'");
  const int isx = flag_01(sym[0], r.where(), "ISX");
  const int isy = flag_01(sym[1], r.where(), "ISY");
  if (!r.next_nonblank(line))
    throw InputError(r.where(), "the file ends before the 'NPAN' line", "add it");
  const auto np = split_ws(line);
  const long long npan = to_integer(np[0], r.where(), "NPAN");
  if (npan < 1) throw InputError(r.where(), "NPAN is " + np[0], "give the number of panels");
  if (np.size() > 1 && to_integer(np[1], r.where(), "IGDEF") != 0)
    throw InputError(r.where(), "IGDEF = " + np[1] + " (a higher-order geometry) is not supported",
                     "export low-order panels (IGDEF = 0)");
  MeshBuilder b;
  const int g = b.group("body");
  std::vector<double> values;  // coordinates of the current panel
  long long panel = 0;
  while (panel < npan) {
    if (!r.next(line))
      throw InputError(r.where(),
                       "the file ends after " + std::to_string(panel) +
                           " of NPAN = " + std::to_string(npan) + " panels",
                       kFixCount);
    for (const std::string& t : split_ws(line)) {
      if (panel >= npan)
        throw InputError(r.where(),
                         "more vertex data than NPAN = " + std::to_string(npan) + " panels",
                         kFixCount);
      values.push_back(to_double(t, r.where(), "coordinate"));
      if (values.size() == 12) {
        std::array<int, 4> ids{};
        for (int k = 0; k < 4; ++k)
          ids[static_cast<std::size_t>(k)] = b.add_welded_node(Eigen::Vector3d(
              values[3 * static_cast<std::size_t>(k)], values[3 * static_cast<std::size_t>(k) + 1],
              values[3 * static_cast<std::size_t>(k) + 2]));
        if (!b.add_element(ids, 4, g))
          throw InputError(
              r.where(),
              "panel " + std::to_string(panel + 1) + " has fewer than 3 distinct vertices",
              "remove the degenerate panel and lower NPAN");
        values.clear();
        ++panel;
      }
    }
  }
  while (r.next(line))
    if (!trim(line).empty())
      throw InputError(r.where(), "data after the NPAN = " + std::to_string(npan) + " panels",
                       kFixCount);
  if (!scaled && std::abs(grav - 32.174) < 0.1)
    throw InputError(filename + ":" + std::to_string(grav_line),
                     "GRAV = " + ug[1] + " says the coordinates are in feet",
                     "give the mesh a scale of 0.3048 (feet to metres)");
  SurfaceMesh m = finish_or_throw(b, filename, "panels");
  if (isx) mirror_append(m, 0);
  if (isy) mirror_append(m, 1);
  return m;
}

// ---------------------------------------------------------------------------------------------
// NEMOH .dat / .mar
SurfaceMesh read_nemoh(std::istream& in, const std::string& filename) {
  LineReader r(in, filename);
  std::string line;
  if (!r.next_nonblank(line)) throw InputError(filename, "is empty", "a NEMOH mesh starts '2 0'");
  const auto head = split_ws(line);
  if (head.size() < 2 || head[0] != "2")
    throw InputError(r.where(), "the first line is not '2 ISYM'", "write '2 0' or '2 1'");
  const int isym = flag_01(head[1], r.where(), "ISYM");
  MeshBuilder b;
  const int g = b.group("body");
  std::unordered_map<long long, int> ids;
  while (true) {
    if (!r.next_nonblank(line))
      throw InputError(r.where(), "the file ends inside the node list",
                       "end the nodes with a line '0 0. 0. 0.'");
    const auto f = split_ws(line);
    const long long id = to_integer(f[0], r.where(), "node id");
    if (id == 0) break;
    if (f.size() != 4)
      throw InputError(
          r.where(), "a node line needs 'id x y z', found " + std::to_string(f.size()) + " fields",
          "fix the line");
    const Eigen::Vector3d p(to_double(f[1], r.where(), "x"), to_double(f[2], r.where(), "y"),
                            to_double(f[3], r.where(), "z"));
    if (!ids.emplace(id, b.add_node(p)).second)
      throw InputError(r.where(), "node " + f[0] + " is defined twice", "number nodes uniquely");
  }
  while (true) {
    if (!r.next_nonblank(line))
      throw InputError(r.where(), "the file ends inside the panel list",
                       "end the panels with a line '0 0 0 0'");
    const auto f = split_ws(line);
    if (f.size() != 4)
      throw InputError(r.where(),
                       "a panel line needs 4 node ids, found " + std::to_string(f.size()),
                       "write n1 n2 n3 n4 (a triangle repeats one node)");
    std::array<long long, 4> v{};
    for (std::size_t k = 0; k < 4; ++k) v[k] = to_integer(f[k], r.where(), "node id");
    if (v == std::array<long long, 4>{0, 0, 0, 0}) break;
    std::array<int, 4> idx{};
    for (std::size_t k = 0; k < 4; ++k) {
      const auto it = ids.find(v[k]);
      if (it == ids.end())
        throw InputError(r.where(), "the panel names node " + f[k] + ", which is not defined",
                         "fix the node id");
      idx[k] = it->second;
    }
    if (!b.add_element(idx, 4, g))
      throw InputError(r.where(), "the panel has fewer than 3 distinct nodes",
                       "remove the degenerate panel");
  }
  SurfaceMesh m = finish_or_throw(b, filename, "panels");
  if (isym) mirror_append(m, 1);
  return m;
}

// ---------------------------------------------------------------------------------------------
// HAMS .pnl
bool pnl_comment(const std::string& t) { return t.empty() || t[0] == '#' || t[0] == '-'; }

SurfaceMesh read_pnl(std::istream& in, const std::string& filename) {
  LineReader r(in, filename);
  std::string line;
  auto next_data = [&](const char* what) {
    while (r.next(line))
      if (!pnl_comment(trim(line))) return split_ws(line);
    throw InputError(r.where(), std::string("the file ends before ") + what, kFixCount);
  };
  auto f = next_data("the 'NPanels NNodes XSym YSym' line");
  if (f.size() < 4)
    throw InputError(r.where(), "the counts line needs NPanels NNodes XSym YSym",
                     "write e.g. '256 289 0 0'");
  const long long npan = to_integer(f[0], r.where(), "NPanels");
  const long long nnode = to_integer(f[1], r.where(), "NNodes");
  const int xsym = flag_01(f[2], r.where(), "XSym");
  const int ysym = flag_01(f[3], r.where(), "YSym");
  if (npan < 1 || nnode < 3)
    throw InputError(r.where(), "NPanels = " + f[0] + ", NNodes = " + f[1],
                     "give the numbers of panels and nodes");
  MeshBuilder b;
  const int g = b.group("body");
  std::unordered_map<long long, int> ids;
  for (long long i = 0; i < nnode; ++i) {
    f = next_data(
        ("node " + std::to_string(i + 1) + " of NNodes = " + std::to_string(nnode)).c_str());
    if (f.size() != 4)
      throw InputError(
          r.where(), "a node line needs 'id x y z', found " + std::to_string(f.size()) + " fields",
          "fix the line, or NNodes");
    const long long id = to_integer(f[0], r.where(), "node id");
    const Eigen::Vector3d p(to_double(f[1], r.where(), "x"), to_double(f[2], r.where(), "y"),
                            to_double(f[3], r.where(), "z"));
    if (!ids.emplace(id, b.add_node(p)).second)
      throw InputError(r.where(), "node " + f[0] + " is defined twice", "number nodes uniquely");
  }
  for (long long i = 0; i < npan; ++i) {
    f = next_data(
        ("panel " + std::to_string(i + 1) + " of NPanels = " + std::to_string(npan)).c_str());
    if (f.size() < 2)
      throw InputError(r.where(), "a panel line needs 'id nv v1 v2 v3 [v4]'", "fix the line");
    const long long nv = to_integer(f[1], r.where(), "vertex count");
    if ((nv != 3 && nv != 4) || f.size() != static_cast<std::size_t>(nv) + 2)
      throw InputError(r.where(), "a panel line needs 'id nv' and nv = 3 or 4 vertex ids",
                       "fix the line, or NPanels");
    std::array<int, 4> idx{};
    for (std::size_t k = 0; k < static_cast<std::size_t>(nv); ++k) {
      const auto it = ids.find(to_integer(f[k + 2], r.where(), "vertex id"));
      if (it == ids.end())
        throw InputError(r.where(), "the panel names node " + f[k + 2] + ", which is not defined",
                         "fix the vertex id");
      idx[k] = it->second;
    }
    if (!b.add_element(idx, static_cast<int>(nv), g))
      throw InputError(r.where(), "the panel has fewer than 3 distinct nodes",
                       "remove the degenerate panel");
  }
  while (r.next(line))
    if (!pnl_comment(trim(line)))
      throw InputError(r.where(), "data after the NPanels = " + std::to_string(npan) + " panels",
                       kFixCount);
  SurfaceMesh m = finish_or_throw(b, filename, "panels");
  if (xsym) mirror_append(m, 0);
  if (ysym) mirror_append(m, 1);
  return m;
}

// ---------------------------------------------------------------------------------------------
// Gmsh .msh (ASCII 2.2 and 4.1)
enum class GmshKind { surface, skipped, high_order, unknown };
GmshKind gmsh_kind(long long type, int& nodes) {
  nodes = 0;
  if (type == 2) return nodes = 3, GmshKind::surface;
  if (type == 3) return nodes = 4, GmshKind::surface;
  static const long long skipped[] = {1,  4,  5,  6,  7,  8,  11, 12, 13, 14, 15,
                                      17, 18, 19, 26, 27, 28, 29, 30, 31, 92, 93};
  static const long long high[] = {9, 10, 16, 20, 21, 22, 23, 24, 25};
  if (std::find(std::begin(skipped), std::end(skipped), type) != std::end(skipped))
    return GmshKind::skipped;
  if (std::find(std::begin(high), std::end(high), type) != std::end(high))
    return GmshKind::high_order;
  return GmshKind::unknown;
}

class GmshReader {
 public:
  GmshReader(std::istream& in, const std::string& filename) : r_(in, filename), file_(filename) {}

  SurfaceMesh read() {
    std::string line;
    if (!r_.next_nonblank(line) || trim(line) != "$MeshFormat")
      throw InputError(r_.where(), "a .msh file starts with $MeshFormat", "is this a Gmsh file?");
    auto f = fields(1, "the format line 'version file-type data-size'");
    if (f.size() < 2) throw InputError(r_.where(), "the format line needs version and file-type");
    const double version = to_double(f[0], r_.where(), "version");
    if (f[1] != "0")
      throw InputError(r_.where(), "binary .msh files are not read",
                       "save the mesh as ASCII (Gmsh: Mesh.Binary = 0)");
    if (version >= 2.0 && version < 3.0) {
      v4_ = false;
    } else if (version == 4.1) {
      v4_ = true;
    } else {
      throw InputError(r_.where(), "mesh format version " + f[0] + " is not read",
                       "save as version 4.1 or 2.2 (Gmsh: Mesh.MshFileVersion)");
    }
    expect_end("$EndMeshFormat");
    bool nodes_seen = false, elements_seen = false;
    while (r_.next_nonblank(line)) {
      const std::string s = trim(line);
      if (s == "$PhysicalNames") {
        physical_names();
      } else if (s == "$Entities" && v4_) {
        entities();
      } else if (s == "$Nodes") {
        v4_ ? nodes_v4() : nodes_v2();
        nodes_seen = true;
      } else if (s == "$Elements") {
        if (!nodes_seen) throw InputError(r_.where(), "$Elements comes before $Nodes");
        v4_ ? elements_v4() : elements_v2();
        elements_seen = true;
      } else if (s.size() > 1 && s[0] == '$') {
        skip_section(s.substr(1));
      } else {
        throw InputError(r_.where(), "'" + s + "' is outside any $Section", "fix the file");
      }
    }
    if (!elements_seen) throw InputError(file_, "has no $Elements section", "is the mesh saved?");
    return finish_or_throw(b_, file_, "triangles or quadrangles (element types 2 and 3)");
  }

 private:
  std::vector<std::string> fields(std::size_t minimum, const std::string& what) {
    std::string line;
    if (!r_.next_nonblank(line))
      throw InputError(r_.where(), "the file ends before " + what, "the file is truncated");
    auto f = split_ws(line);
    if (f.size() < minimum)
      throw InputError(
          r_.where(),
          what + " needs " + std::to_string(minimum) + " fields, found " + std::to_string(f.size()),
          "fix the line");
    return f;
  }
  long long count(const std::string& token, const char* what) {
    const long long n = to_integer(token, r_.where(), what);
    if (n < 0) throw InputError(r_.where(), std::string(what) + " is negative", kFixCount);
    return n;
  }
  void expect_end(const std::string& marker) {
    std::string line;
    if (!r_.next_nonblank(line))
      throw InputError(r_.where(), "the file ends before " + marker, "the file is truncated");
    if (trim(line) != marker)
      throw InputError(r_.where(), "expected " + marker + ", found '" + trim(line) + "'",
                       kFixCount);
  }
  void skip_section(const std::string& name) {
    std::string line;
    while (r_.next(line))
      if (trim(line) == "$End" + name) return;
    throw InputError(r_.where(), "the file ends inside $" + name, "the file is truncated");
  }
  void physical_names() {
    const long long n = count(fields(1, "the number of physical names")[0], "number of names");
    for (long long i = 0; i < n; ++i) {
      auto f = fields(3, "a physical name line 'dim tag \"name\"'");
      const long long dim = to_integer(f[0], r_.where(), "dimension");
      const long long tag = to_integer(f[1], r_.where(), "physical tag");
      std::string line_rest;
      for (std::size_t k = 2; k < f.size(); ++k) line_rest += (k > 2 ? " " : "") + f[k];
      if (line_rest.size() < 2 || line_rest.front() != '"' || line_rest.back() != '"')
        throw InputError(r_.where(), "the physical name is not in double quotes", "fix the line");
      if (dim == 2) names_[tag] = line_rest.substr(1, line_rest.size() - 2);
    }
    expect_end("$EndPhysicalNames");
  }
  void entities() {
    const auto f = fields(4, "the entity counts line");
    long long n[4];
    for (int d = 0; d < 4; ++d) n[d] = count(f[static_cast<std::size_t>(d)], "entity count");
    for (int d = 0; d < 4; ++d)
      for (long long i = 0; i < n[d]; ++i) {
        const std::size_t coords = d == 0 ? 3 : 6;
        const auto e = fields(coords + 2, "an entity line");
        const long long tag = to_integer(e[0], r_.where(), "entity tag");
        const long long nphys = count(e[coords + 1], "number of physical tags");
        if (e.size() < coords + 2 + static_cast<std::size_t>(nphys))
          throw InputError(r_.where(), "the entity line lists fewer physical tags than it says",
                           kFixCount);
        if (d == 2)
          surface_physical_[tag] =
              nphys > 0 ? to_integer(e[coords + 2], r_.where(), "physical tag") : 0;
      }
    expect_end("$EndEntities");
  }
  void add_node(long long id, const Eigen::Vector3d& p) {
    if (!ids_.emplace(id, b_.add_node(p)).second)
      throw InputError(r_.where(), "node " + std::to_string(id) + " is defined twice",
                       "number nodes uniquely");
  }
  Eigen::Vector3d point(const std::vector<std::string>& f, std::size_t at) {
    return {to_double(f[at], r_.where(), "x"), to_double(f[at + 1], r_.where(), "y"),
            to_double(f[at + 2], r_.where(), "z")};
  }
  void nodes_v2() {
    const long long n = count(fields(1, "the number of nodes")[0], "number of nodes");
    for (long long i = 0; i < n; ++i) {
      const auto f = fields(4, "a node line 'id x y z'");
      add_node(to_integer(f[0], r_.where(), "node id"), point(f, 1));
    }
    expect_end("$EndNodes");
  }
  void nodes_v4() {
    const auto h = fields(4, "the nodes header 'numEntityBlocks numNodes min max'");
    const long long blocks = count(h[0], "number of entity blocks");
    for (long long k = 0; k < blocks; ++k) {
      const auto bh = fields(4, "a node block header 'dim tag parametric numNodes'");
      to_integer(bh[2], r_.where(), "parametric flag");
      const long long n = count(bh[3], "number of nodes in the block");
      std::vector<long long> tags;
      for (long long i = 0; i < n; ++i)
        tags.push_back(to_integer(fields(1, "a node tag")[0], r_.where(), "node tag"));
      for (long long i = 0; i < n; ++i) {
        // x y z, then u [v] for parametric nodes
        const auto f = fields(3, "a node coordinate line 'x y z'");
        add_node(tags[static_cast<std::size_t>(i)], point(f, 0));
      }
    }
    expect_end("$EndNodes");
  }
  int group_of(long long physical) {
    if (physical == 0) return b_.group("default");
    const auto it = names_.find(physical);
    return b_.group(it != names_.end() ? it->second : "physical_" + std::to_string(physical));
  }
  void element(long long type, const std::vector<std::string>& f, std::size_t first_node,
               long long physical) {
    int n = 0;
    switch (gmsh_kind(type, n)) {
      case GmshKind::skipped:
        return;
      case GmshKind::high_order:
        throw InputError(r_.where(),
                         "element type " + std::to_string(type) + " is a second-order element",
                         "mesh first-order triangles or quads (Gmsh: Mesh.ElementOrder = 1)");
      case GmshKind::unknown:
        throw InputError(r_.where(), "element type " + std::to_string(type) + " is unknown",
                         "use 3-node triangles (type 2) or 4-node quads (type 3)");
      case GmshKind::surface:
        break;
    }
    if (f.size() != first_node + static_cast<std::size_t>(n))
      throw InputError(r_.where(),
                       "a type " + std::to_string(type) + " element needs " + std::to_string(n) +
                           " nodes, found " +
                           std::to_string(f.size() >= first_node ? f.size() - first_node : 0),
                       "fix the line");
    std::array<int, 4> idx{};
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
      const auto it = ids_.find(to_integer(f[first_node + k], r_.where(), "node id"));
      if (it == ids_.end())
        throw InputError(r_.where(),
                         "the element names node " + f[first_node + k] + ", which is not defined",
                         "fix the node id");
      idx[k] = it->second;
    }
    if (!b_.add_element(idx, n, group_of(physical)))
      throw InputError(r_.where(), "the element has a repeated node", "fix the connectivity");
  }
  void elements_v2() {
    const long long n = count(fields(1, "the number of elements")[0], "number of elements");
    for (long long i = 0; i < n; ++i) {
      const auto f = fields(3, "an element line 'id type ntags ...'");
      const long long type = to_integer(f[1], r_.where(), "element type");
      const long long ntags = count(f[2], "number of tags");
      if (f.size() < 3 + static_cast<std::size_t>(std::min<long long>(ntags, 1 << 20)))
        throw InputError(r_.where(), "the element line has fewer tags than it says", kFixCount);
      const long long physical = ntags > 0 ? to_integer(f[3], r_.where(), "physical tag") : 0;
      element(type, f, 3 + static_cast<std::size_t>(ntags), physical);
    }
    expect_end("$EndElements");
  }
  void elements_v4() {
    const auto h = fields(4, "the elements header 'numEntityBlocks numElements min max'");
    const long long blocks = count(h[0], "number of entity blocks");
    for (long long k = 0; k < blocks; ++k) {
      const auto bh = fields(4, "an element block header 'dim tag type numElements'");
      const long long dim = to_integer(bh[0], r_.where(), "entity dimension");
      const long long tag = to_integer(bh[1], r_.where(), "entity tag");
      const long long type = to_integer(bh[2], r_.where(), "element type");
      const long long n = count(bh[3], "number of elements in the block");
      long long physical = 0;
      if (dim == 2) {
        const auto it = surface_physical_.find(tag);
        if (it != surface_physical_.end()) physical = it->second;
      }
      for (long long i = 0; i < n; ++i) element(type, fields(1, "an element line"), 1, physical);
    }
    expect_end("$EndElements");
  }

  LineReader r_;
  std::string file_;
  bool v4_ = false;
  MeshBuilder b_;
  std::unordered_map<long long, int> ids_;
  std::unordered_map<long long, std::string> names_;
  std::unordered_map<long long, long long> surface_physical_;
};

// ---------------------------------------------------------------------------------------------
// Format detection
std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e.empty() ? e : e.substr(1);
}

bool is_nastran_card(const std::string& t) {
  static const char* cards[] = {"GRID", "CQUAD4", "CTRIA3", "PSHELL", "MAT1", "CONM2"};
  const std::string u = upper(t.substr(0, std::min<std::size_t>(t.size(), 8)));
  for (const char* c : cards) {
    const std::string s(c);
    if (u.rfind(s, 0) == 0 &&
        (u.size() == s.size() || u[s.size()] == ' ' || u[s.size()] == ',' || u[s.size()] == '*'))
      return true;
  }
  return false;
}

}  // namespace

void MeshReadOptions::validate() const {
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw InputError("mesh options", "scale = " + std::to_string(scale) + " is not positive",
                     "give the factor from file units to metres, e.g. 0.001 for mm");
}

UpAxis parse_up_axis(const std::string& text, const std::string& where) {
  const std::string t = textparse::upper(textparse::trim(text));
  if (t == "X" || t == "+X") return UpAxis::plus_x;
  if (t == "-X") return UpAxis::minus_x;
  if (t == "Y" || t == "+Y") return UpAxis::plus_y;
  if (t == "-Y") return UpAxis::minus_y;
  if (t == "Z" || t == "+Z") return UpAxis::plus_z;
  if (t == "-Z") return UpAxis::minus_z;
  throw InputError(where, "up axis '" + text + "' is not an axis",
                   "write +x, -x, +y, -y, +z or -z");
}

void apply_mesh_options(SurfaceMesh& mesh, const MeshReadOptions& options) {
  options.validate();
  for (Eigen::Index i = 0; i < mesh.nodes.rows(); ++i) {
    const double x = mesh.nodes(i, 0), y = mesh.nodes(i, 1), z = mesh.nodes(i, 2);
    Eigen::RowVector3d p(x, y, z);
    switch (options.up) {  // proper rotations taking the file's up axis onto +z
      case UpAxis::plus_z:
        break;
      case UpAxis::minus_z:
        p << x, -y, -z;
        break;
      case UpAxis::plus_y:
        p << x, -z, y;
        break;
      case UpAxis::minus_y:
        p << x, z, -y;
        break;
      case UpAxis::plus_x:
        p << -z, y, x;
        break;
      case UpAxis::minus_x:
        p << z, y, -x;
        break;
    }
    mesh.nodes.row(i) = options.scale * p;
  }
}

const char* mesh_format_name(MeshFormat f) {
  switch (f) {
    case MeshFormat::wamit_gdf:
      return "WAMIT .gdf";
    case MeshFormat::nemoh:
      return "NEMOH .dat";
    case MeshFormat::hams_pnl:
      return "HAMS .pnl";
    case MeshFormat::gmsh:
      return "Gmsh .msh";
    case MeshFormat::abaqus:
      return "Abaqus/CalculiX .inp";
    case MeshFormat::nastran:
      return "Nastran bulk data";
    case MeshFormat::assimp:
      return "STL/OBJ/PLY/OFF/glTF";
  }
  return "?";
}

MeshFormat detect_mesh_format(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string(), "cannot be opened (missing file or no permission)",
                     "check the mesh path (relative to the case directory)");
  const std::string ext = lower_extension(path);
  if (ext == "stl" || ext == "obj" || ext == "ply" || ext == "off" || ext == "gltf" || ext == "glb")
    return MeshFormat::assimp;
  // The first meaningful lines decide.
  std::vector<std::string> lines;
  std::string line;
  for (int k = 0; k < 400 && lines.size() < 6 && std::getline(in, line); ++k) {
    const std::string t = textparse::trim(line);
    if (t.empty() || t.rfind("**", 0) == 0 || t[0] == '$') {
      if (t.rfind("$MeshFormat", 0) == 0) return MeshFormat::gmsh;
      continue;
    }
    lines.push_back(t);
  }
  if (!lines.empty()) {
    const std::string u = textparse::upper(lines[0]);
    if (u[0] == '*') return MeshFormat::abaqus;
    for (const std::string& l : lines) {
      const std::string ul = textparse::upper(l);
      if (ul.rfind("BEGIN BULK", 0) == 0 || ul.rfind("SOL ", 0) == 0 || ul.rfind("CEND", 0) == 0 ||
          is_nastran_card(l))
        return MeshFormat::nastran;
      if (l.find("Hull Mesh File") != std::string::npos ||
          l.find("Number of Panels") != std::string::npos)
        return MeshFormat::hams_pnl;
    }
    const auto f0 = textparse::split_ws(lines[0]);
    if (f0.size() == 2 && f0[0] == "2" && (f0[1] == "0" || f0[1] == "1") && ext != "gdf")
      return MeshFormat::nemoh;
  }
  if (ext == "gdf") return MeshFormat::wamit_gdf;
  if (ext == "pnl") return MeshFormat::hams_pnl;
  if (ext == "msh") return MeshFormat::gmsh;
  if (ext == "inp") return MeshFormat::abaqus;
  if (ext == "bdf" || ext == "nas" || ext == "fem") return MeshFormat::nastran;
  if (ext == "mar") return MeshFormat::nemoh;
  throw InputError(path.string(), "is not a mesh format flexwave reads",
                   "give a WAMIT .gdf, NEMOH .dat ('2 0' first), HAMS .pnl, Gmsh .msh, Abaqus "
                   ".inp, Nastran bulk data (GRID cards), STL, OBJ, PLY, OFF or glTF file");
}

SurfaceMesh read_gdf_mesh(std::istream& in, const std::string& filename) {
  return read_gdf(in, filename, false);
}
SurfaceMesh read_nemoh_mesh(std::istream& in, const std::string& filename) {
  return read_nemoh(in, filename);
}
SurfaceMesh read_pnl_mesh(std::istream& in, const std::string& filename) {
  return read_pnl(in, filename);
}
SurfaceMesh read_gmsh_mesh(std::istream& in, const std::string& filename) {
  return GmshReader(in, filename).read();
}

SurfaceMesh read_surface_mesh(const std::filesystem::path& path, const MeshReadOptions& options) {
  options.validate();
  const MeshFormat format = options.format ? *options.format : detect_mesh_format(path);
  SurfaceMesh mesh;
  if (format == MeshFormat::assimp) {
    mesh = read_assimp_mesh(path);
  } else if (format == MeshFormat::nastran) {
    mesh = read_nastran_geometry(path);
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in)
      throw InputError(path.string(), "cannot be opened (missing file or no permission)",
                       "check the mesh path (relative to the case directory)");
    const std::string name = path.string();
    switch (format) {
      case MeshFormat::wamit_gdf:
        mesh = read_gdf(in, name, options.scale != 1.0);
        break;
      case MeshFormat::nemoh:
        mesh = read_nemoh(in, name);
        break;
      case MeshFormat::hams_pnl:
        mesh = read_pnl(in, name);
        break;
      case MeshFormat::gmsh:
        mesh = GmshReader(in, name).read();
        break;
      case MeshFormat::abaqus:
        mesh = read_abaqus_geometry(path);
        break;
      default:
        break;
    }
  }
  apply_mesh_options(mesh, options);
  if (options.mirror_x) mirror_append(mesh, 0);
  if (options.mirror_y) mirror_append(mesh, 1);
  if (options.merge_triangles) meshbuild::merge_triangle_pairs(mesh);
  return mesh;
}

MeshFormat parse_mesh_format(const std::string& text, const std::string& where) {
  const std::string t = textparse::trim(text);
  if (t == "gdf") return MeshFormat::wamit_gdf;
  if (t == "nemoh") return MeshFormat::nemoh;
  if (t == "pnl") return MeshFormat::hams_pnl;
  if (t == "gmsh") return MeshFormat::gmsh;
  if (t == "abaqus") return MeshFormat::abaqus;
  if (t == "nastran") return MeshFormat::nastran;
  if (t == "assimp") return MeshFormat::assimp;
  throw InputError(where, "mesh format '" + text + "' is not known",
                   "write gdf, nemoh, pnl, gmsh, abaqus, nastran or assimp (STL, OBJ, PLY, OFF, "
                   "glTF), or leave it out to choose by content");
}

SurfaceMesh read_mesh_file(const std::filesystem::path& path) { return read_surface_mesh(path); }

}  // namespace flexwave
