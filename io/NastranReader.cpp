// Nastran bulk data subset (io/StructuralModelReader.hpp; docs/FORMATS.md section 3).
// Field layouts: MSC Nastran Quick Reference Guide, "Bulk Data Entry Format" and the GRID, CTRIA3,
// CQUAD4, PSHELL, MAT1 and CONM2 entries.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

#include "core/Error.hpp"
#include "io/MeshBuild.hpp"
#include "io/StructuralModelReader.hpp"
#include "io/TextParse.hpp"

namespace flexwave {
namespace {

using namespace textparse;

// One bulk data entry: its name and data fields 1.. (field 2 of the first line is data field 1;
// a continuation line adds 8 small or 4 large fields), each with the line it came from.
struct Card {
  std::string name;
  std::vector<std::string> fields;
  std::vector<std::string> where;
  std::string first_where;

  bool blank(std::size_t d) const { return d > fields.size() || fields[d - 1].empty(); }
  std::string at(std::size_t d) const { return d <= where.size() ? where[d - 1] : first_where; }
  std::string label(std::size_t d, const std::string& what) const {
    return name + " field " + std::to_string(d + 1) + " (" + what + ")";
  }
  long long integer(std::size_t d, const std::string& what,
                    std::optional<long long> fallback = std::nullopt) const {
    if (blank(d)) {
      if (fallback) return *fallback;
      throw InputError(at(d), label(d, what) + " is blank", "give an integer");
    }
    long long v = 0;
    if (!parse_integer(fields[d - 1], v))
      throw InputError(at(d), label(d, what) + " '" + fields[d - 1] + "' is not an integer",
                       "give an integer");
    return v;
  }
  std::optional<double> real_or_blank(std::size_t d, const std::string& what) const {
    if (blank(d)) return std::nullopt;
    std::string s = fields[d - 1];
    // Implied exponent (1.-3, 7.9+7) and D exponents.
    for (char& c : s)
      if (c == 'D' || c == 'd') c = 'E';
    for (std::size_t i = 1; i < s.size(); ++i)
      if ((s[i] == '+' || s[i] == '-') && s[i - 1] != 'E' && s[i - 1] != 'e') {
        s.insert(i, 1, 'E');
        break;
      }
    double v = 0.0;
    if (!parse_double(s, v))
      throw InputError(at(d), label(d, what) + " '" + fields[d - 1] + "' is not a number",
                       "write a real such as 7.85-9, 2.1+11 or 0.3");
    return v;
  }
  double real(std::size_t d, const std::string& what,
              std::optional<double> fallback = std::nullopt) const {
    const auto v = real_or_blank(d, what);
    if (v) return *v;
    if (fallback) return *fallback;
    throw InputError(at(d), label(d, what) + " is blank", "give a number");
  }
};

std::string no_comment_trim(const std::string& line) {
  return trim(line.substr(0, line.find('$')));
}

std::string expand_tabs(const std::string& line) {
  std::string out;
  for (char c : line) {
    if (c == '\t') {
      out.append(8 - out.size() % 8, ' ');
    } else {
      out.push_back(c);
    }
  }
  return out;
}

// Splits one physical line into its first field and data fields (padded to the line's width).
void split_line(const std::string& raw, std::string& head, std::vector<std::string>& data,
                const std::string& where) {
  data.clear();
  std::string line = raw;
  const auto dollar = line.find('$');
  if (dollar != std::string::npos) line.resize(dollar);
  if (line.find(',') != std::string::npos) {  // free field
    auto f = split_commas(line);
    head = upper(f[0]);
    const std::size_t width = !head.empty() && head.back() == '*' ? 4 : 8;
    for (std::size_t i = 1; i < f.size(); ++i) {
      if (i > width + 1 && !f[i].empty())
        throw InputError(
            where, "a free-field line has more than " + std::to_string(width) + " data fields",
            "continue the entry on a line starting with '+' or ','");
      if (i <= width) data.push_back(f[i]);
    }
    data.resize(width);
    return;
  }
  line = expand_tabs(line);
  head = upper(trim(line.substr(0, std::min<std::size_t>(8, line.size()))));
  const bool large = !head.empty() && head.back() == '*';
  const std::size_t width = large ? 16 : 8, count = large ? 4 : 8;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t start = 8 + k * width;
    data.push_back(start < line.size() ? trim(line.substr(start, width)) : std::string());
  }
  for (const std::string& d : data)
    if (d.find(' ') != std::string::npos)
      throw InputError(where, "field '" + d + "' has a blank inside or crosses a column boundary",
                       large ? "align large fields on 16 columns after the first 8"
                             : "align small fields on 8 columns");
}

std::vector<Card> read_cards(std::istream& in, const std::string& filename) {
  LineReader r(in, filename);
  std::vector<std::pair<std::string, int>> lines;
  std::string line;
  bool begin_bulk = false;
  std::size_t begin_at = 0;
  while (r.next(line)) {
    lines.emplace_back(line, r.line_number());
    if (!begin_bulk) {
      const std::string u = upper(no_comment_trim(line));
      if (u.rfind("BEGIN", 0) == 0 && u.find("BULK") != std::string::npos) {
        begin_bulk = true;
        begin_at = lines.size();
      }
    }
  }
  std::vector<Card> cards;
  bool ended = false;
  for (std::size_t i = begin_at; i < lines.size() && !ended; ++i) {
    const std::string where = filename + ":" + std::to_string(lines[i].second);
    const std::string t = trim(lines[i].first);
    if (t.empty() || t[0] == '$') continue;
    const std::string u = upper(t);
    if (u.rfind("ENDDATA", 0) == 0) {
      ended = true;
      break;
    }
    if (u.rfind("INCLUDE", 0) == 0)
      throw InputError(where, "INCLUDE is not supported", "paste the included bulk data in");
    std::string head;
    std::vector<std::string> data;
    split_line(lines[i].first, head, data, where);
    const bool continuation = head.empty() || head[0] == '+' || head[0] == '*';
    if (continuation) {
      if (cards.empty())
        throw InputError(where, "a continuation line without an entry before it",
                         "start the entry with its name (GRID, CQUAD4, ...)");
      Card& c = cards.back();
      for (std::string& d : data) {
        c.fields.push_back(d);
        c.where.push_back(where);
      }
      continue;
    }
    Card c;
    c.name = head;
    if (!c.name.empty() && c.name.back() == '*') c.name.pop_back();
    c.first_where = where;
    for (std::string& d : data) {
      c.fields.push_back(d);
      c.where.push_back(where);
    }
    cards.push_back(std::move(c));
  }
  (void)ended;
  return cards;
}

struct RawGrid {
  Eigen::Vector3d x;
  std::string where;
};
struct RawShell {
  long long id, pid;
  std::array<long long, 4> g;
  int n;
  std::string where;
};
struct RawPshell {
  long long mid;
  double t;
  std::string where;
};
struct RawMat1 {
  double e, nu, rho;
  std::string where;
};
struct RawConm2 {
  long long id, grid, cid;
  double m;
  Eigen::Vector3d x;
  Eigen::Matrix3d inertia;
  std::string where;
};

class NastranDeck {
 public:
  NastranDeck(std::istream& in, const std::string& filename) : file_(filename) {
    for (const Card& c : read_cards(in, filename)) card(c);
  }

  SurfaceMesh geometry(std::vector<int>* new_index = nullptr,
                       std::vector<long long>* pids = nullptr) const {
    if (grid_order_.empty())
      throw InputError(file_, "has no GRID entries", "is this Nastran bulk data?");
    if (shells_.empty())
      throw InputError(file_, "has no CQUAD4 or CTRIA3 elements", "add the shell elements");
    meshbuild::MeshBuilder b;
    std::unordered_map<long long, int> index;
    for (long long id : grid_order_) index[id] = b.add_node(grids_.at(id).x);
    std::set<long long> used;
    for (const RawShell& s : shells_) used.insert(s.pid);
    std::map<long long, int> group;
    for (long long pid : used) {
      group[pid] = b.group("pshell_" + std::to_string(pid));
      if (pids) pids->push_back(pid);
    }
    for (const RawShell& s : shells_) {
      std::array<int, 4> idx{};
      for (std::size_t k = 0; k < static_cast<std::size_t>(s.n); ++k) {
        const auto it = index.find(s.g[k]);
        if (it == index.end())
          throw InputError(s.where,
                           "element " + std::to_string(s.id) + " refers to GRID " +
                               std::to_string(s.g[k]) + ", which is not defined",
                           "add the GRID or fix the connectivity");
        idx[k] = it->second;
      }
      if (!b.add_element(idx, s.n, group.at(s.pid)))
        throw InputError(s.where, "element " + std::to_string(s.id) + " has a repeated grid",
                         "fix the connectivity");
    }
    std::vector<int> compact;
    SurfaceMesh m = b.finish(&compact);
    if (new_index) {  // by grid id order -> compact index
      new_index->clear();
      for (std::size_t i = 0; i < grid_order_.size(); ++i) new_index->push_back(compact[i]);
    }
    return m;
  }

  StructuralModel model() const {
    StructuralModel m;
    std::vector<int> new_index;
    std::vector<long long> pids;
    m.mesh = geometry(&new_index, &pids);
    m.warnings = warnings_;
    for (long long pid : pids) {
      const auto p = pshells_.find(pid);
      if (p == pshells_.end()) {
        const auto e = std::find_if(shells_.begin(), shells_.end(),
                                    [&](const RawShell& s) { return s.pid == pid; });
        throw InputError(e->where,
                         "element " + std::to_string(e->id) + " names PSHELL " +
                             std::to_string(pid) + ", which is not defined",
                         "add the PSHELL entry");
      }
      const auto mat = mat1s_.find(p->second.mid);
      if (mat == mat1s_.end())
        throw InputError(p->second.where,
                         "PSHELL " + std::to_string(pid) + " names MAT1 " +
                             std::to_string(p->second.mid) + ", which is not defined",
                         "add the MAT1 entry (other material types are not supported)");
      const std::string mname = "mat1_" + std::to_string(p->second.mid);
      m.materials[mname] = MaterialSpec{mname, mat->second.e, mat->second.nu, mat->second.rho};
      ElementSetSpec es;
      es.name = "pshell_" + std::to_string(pid);
      es.thickness = p->second.t;
      es.material = mname;
      es.massless = mat->second.rho == 0.0;
      m.sets.push_back(es);
    }
    std::unordered_map<long long, std::size_t> order;
    for (std::size_t i = 0; i < grid_order_.size(); ++i) order[grid_order_[i]] = i;
    for (const RawConm2& c : conm2s_) {
      const auto it = order.find(c.grid);
      if (it == order.end())
        throw InputError(c.where,
                         "CONM2 " + std::to_string(c.id) + " is on GRID " + std::to_string(c.grid) +
                             ", which is not defined",
                         "fix the grid id");
      const int node = new_index[it->second];
      if (node < 0)
        throw InputError(c.where,
                         "CONM2 " + std::to_string(c.id) + " is on GRID " + std::to_string(c.grid) +
                             ", which no shell element uses",
                         "put the mass on a grid of the shell model");
      PointMass pm;
      pm.id = c.id;
      pm.node = node;
      pm.mass = c.m;
      pm.offset = c.cid == -1 ? Eigen::Vector3d(c.x - grids_.at(c.grid).x) : c.x;
      pm.inertia = c.inertia;
      m.point_masses.push_back(pm);
    }
    return m;
  }

 private:
  void warn(const std::string& kind, const std::string& message) {
    if (warned_.insert(kind).second) warnings_.push_back(message);
  }
  void card(const Card& c) {
    const std::string& n = c.name;
    if (n == "GRID") {
      const long long id = c.integer(1, "ID");
      const long long cp = c.integer(2, "CP", 0);
      if (cp != 0)
        throw InputError(c.at(2),
                         "GRID " + std::to_string(id) + " uses coordinate system CP = " +
                             std::to_string(cp) + "; only the basic system is read",
                         "export the grids in the basic system (CP blank or 0)");
      const Eigen::Vector3d x(c.real(3, "X1", 0.0), c.real(4, "X2", 0.0), c.real(5, "X3", 0.0));
      if (c.integer(6, "CD", 0) != 0)
        warn("CD", "GRID CD (displacement coordinate system) ignored, first at " + c.at(6) +
                       ": flexwave works in the basic system");
      if (!grids_.emplace(id, RawGrid{x, c.first_where}).second)
        throw InputError(c.first_where, "GRID " + std::to_string(id) + " is defined twice",
                         "number grids uniquely");
      grid_order_.push_back(id);
    } else if (n == "CQUAD4" || n == "CTRIA3") {
      const int nn = n == "CQUAD4" ? 4 : 3;
      RawShell s;
      s.id = c.integer(1, "EID");
      s.pid = c.integer(2, "PID", s.id);
      s.n = nn;
      s.g = {-1, -1, -1, -1};
      for (std::size_t k = 0; k < static_cast<std::size_t>(nn); ++k)
        s.g[k] = c.integer(3 + k, "G" + std::to_string(k + 1));
      s.where = c.first_where;
      const std::size_t zoffs = static_cast<std::size_t>(nn) + 4;  // after THETA/MCID
      c.real_or_blank(zoffs - 1, "THETA or MCID");
      const auto z = c.real_or_blank(zoffs, "ZOFFS");
      if (z && *z != 0.0)
        throw InputError(c.at(zoffs),
                         n + " " + std::to_string(s.id) + " has ZOFFS = " + c.fields[zoffs - 1] +
                             " (offset shells are not supported)",
                         "move the grids to the mid-surface and leave ZOFFS blank");
      for (std::size_t d = 9; d <= 16; ++d)
        if (!c.blank(d))
          throw InputError(c.at(d),
                           n + " " + std::to_string(s.id) + " gives corner thicknesses (TFLAG/Ti)",
                           "leave them blank; the thickness comes from PSHELL T");
      if (!shell_ids_.insert(s.id).second)
        throw InputError(c.first_where, "element " + std::to_string(s.id) + " is defined twice",
                         "number elements uniquely");
      shells_.push_back(s);
    } else if (n == "PSHELL") {
      const long long pid = c.integer(1, "PID");
      const long long mid1 = c.integer(2, "MID1");
      const double t = c.real(3, "T");
      if (!(t > 0.0))
        throw InputError(c.at(3), "PSHELL " + std::to_string(pid) + " thickness T must be > 0",
                         "give the thickness in metres");
      if (c.blank(4))
        throw InputError(
            c.at(4), "PSHELL " + std::to_string(pid) + " has no MID2 (a membrane without bending)",
            "set MID2 = MID1: flexwave's shells bend");
      if (c.integer(4, "MID2") != mid1)
        throw InputError(c.at(4), "PSHELL " + std::to_string(pid) + " has MID2 != MID1",
                         "give one material (MID2 = MID1)");
      if (std::abs(c.real(5, "12I/T**3", 1.0) - 1.0) > 1e-9)
        throw InputError(c.at(5), "PSHELL " + std::to_string(pid) + " has 12I/T**3 != 1",
                         "model a homogeneous plate (12I/T**3 blank or 1.0)");
      if (!c.blank(6) && c.integer(6, "MID3") != mid1)
        throw InputError(c.at(6), "PSHELL " + std::to_string(pid) + " has MID3 != MID1",
                         "give one material (MID3 = MID1 or blank)");
      const double ts = c.real(7, "TS/T", 0.833333);
      if (std::abs(ts - 0.833333) > 1e-3)
        warn("TS/T", "PSHELL TS/T = " + c.fields[6] + " at " + c.at(7) +
                         " ignored: flexwave's shear correction is 5/6");
      if (c.real(8, "NSM", 0.0) != 0.0)
        throw InputError(c.at(8), "PSHELL " + std::to_string(pid) + " has a non-structural mass",
                         "put the mass in the MAT1 density or CONM2 entries");
      if (!c.blank(11))
        throw InputError(c.at(11), "PSHELL " + std::to_string(pid) + " has MID4 (coupling)",
                         "leave MID4 blank");
      if (!pshells_.emplace(pid, RawPshell{mid1, t, c.first_where}).second)
        throw InputError(c.first_where, "PSHELL " + std::to_string(pid) + " is defined twice",
                         "number properties uniquely");
    } else if (n == "MAT1") {
      const long long mid = c.integer(1, "MID");
      auto e = c.real_or_blank(2, "E");
      auto g = c.real_or_blank(3, "G");
      auto nu = c.real_or_blank(4, "NU");
      const double rho = c.real(5, "RHO", 0.0);
      const std::string label = "MAT1 " + std::to_string(mid);
      if ((e ? 1 : 0) + (g ? 1 : 0) + (nu ? 1 : 0) < 2)
        throw InputError(c.first_where, label + " gives fewer than two of E, G, NU",
                         "give E and NU");
      if (!e) e = 2.0 * (1.0 + *nu) * *g;
      if (!nu) nu = *e / (2.0 * *g) - 1.0;
      if (g && std::abs(*g - *e / (2.0 * (1.0 + *nu))) > 1e-4 * *g)
        throw InputError(c.first_where, label + ": G differs from E / (2 (1 + NU))",
                         "give an isotropic material (leave G blank)");
      if (!(*e > 0.0) || !(*nu >= 0.0 && *nu < 0.5) || rho < 0.0)
        throw InputError(c.first_where, label + " needs E > 0, 0 <= NU < 0.5 and RHO >= 0",
                         "fix the entry");
      if (!mat1s_.emplace(mid, RawMat1{*e, *nu, rho, c.first_where}).second)
        throw InputError(c.first_where, label + " is defined twice", "number materials uniquely");
    } else if (n == "CONM2") {
      RawConm2 m;
      m.id = c.integer(1, "EID");
      m.grid = c.integer(2, "G");
      m.cid = c.integer(3, "CID", 0);
      if (m.cid != 0 && m.cid != -1)
        throw InputError(c.at(3),
                         "CONM2 " + std::to_string(m.id) + " uses coordinate system CID = " +
                             std::to_string(m.cid) + "; only 0 and -1 are read",
                         "give the offset in the basic system (CID blank, 0 or -1)");
      m.m = c.real(4, "M");
      if (!(m.m >= 0.0))
        throw InputError(c.at(4), "CONM2 " + std::to_string(m.id) + " has a negative mass",
                         "fix M");
      m.x = Eigen::Vector3d(c.real(5, "X1", 0.0), c.real(6, "X2", 0.0), c.real(7, "X3", 0.0));
      // MSC QRG CONM2: the inertia block is [I11 -I21 -I31; -I21 I22 -I32; -I31 -I32 I33].
      const double i11 = c.real(9, "I11", 0.0), i21 = c.real(10, "I21", 0.0),
                   i22 = c.real(11, "I22", 0.0), i31 = c.real(12, "I31", 0.0),
                   i32 = c.real(13, "I32", 0.0), i33 = c.real(14, "I33", 0.0);
      m.inertia << i11, -i21, -i31, -i21, i22, -i32, -i31, -i32, i33;
      m.where = c.first_where;
      conm2s_.push_back(m);
    } else if (n.rfind("CORD", 0) == 0) {
      warn("CORD", "coordinate systems (" + n + ") skipped, first at " + c.first_where);
    } else if (!n.empty() && n[0] == 'C') {
      throw InputError(c.first_where, "element type " + n + " is not supported",
                       "use linear shells CQUAD4 or CTRIA3 (and CONM2 masses)");
    } else {
      warn(n, "entry " + n + " skipped, first at " + c.first_where);
    }
  }

  std::string file_;
  std::unordered_map<long long, RawGrid> grids_;
  std::vector<long long> grid_order_;
  std::vector<RawShell> shells_;
  std::set<long long> shell_ids_;
  std::map<long long, RawPshell> pshells_;
  std::map<long long, RawMat1> mat1s_;
  std::vector<RawConm2> conm2s_;
  std::vector<std::string> warnings_;
  std::set<std::string> warned_;
};

std::ifstream open_or_throw(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string(), "cannot be opened (missing file or no permission)",
                     "check the path (relative to the case directory)");
  return in;
}

}  // namespace

StructuralModel read_nastran_model(std::istream& in, const std::string& filename) {
  return NastranDeck(in, filename).model();
}
SurfaceMesh read_nastran_mesh(std::istream& in, const std::string& filename) {
  return NastranDeck(in, filename).geometry();
}
SurfaceMesh read_nastran_geometry(const std::filesystem::path& path) {
  std::ifstream in = open_or_throw(path);
  return NastranDeck(in, path.string()).geometry();
}
StructuralModel read_nastran_structural_model(const std::filesystem::path& path) {
  std::ifstream in = open_or_throw(path);
  return NastranDeck(in, path.string()).model();
}

}  // namespace flexwave
