#include "io/CalculixDeck.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/Error.hpp"

namespace flexwave {

namespace {

constexpr const char* kWhere = "CalculiX deck";

// 12 significant digits: at most 19 characters, within ccx's 20-character fields.
std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", value);
  return buffer;
}

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

void check_group_names(const SurfaceMesh& mesh) {
  std::set<std::string> seen;
  for (const std::string& name : mesh.group_names) {
    const bool valid_chars = std::all_of(name.begin(), name.end(), [](unsigned char c) {
      return std::isalnum(c) != 0 || c == '_' || c == '-';
    });
    if (name.empty() || name.size() > 70 || !valid_chars) {
      throw InputError(std::string(kWhere) + ", group \"" + name + "\"",
                       "the group name cannot be a CalculiX element set name",
                       "use 1 to 70 letters, digits, '_' or '-'");
    }
    if (!seen.insert(upper(name)).second) {
      throw InputError(std::string(kWhere) + ", group \"" + name + "\"",
                       "two groups have the same name up to case (CalculiX ignores case)",
                       "rename one of the groups");
    }
  }
}

void check_sections(const SurfaceMesh& mesh, const std::vector<ShellSection>& sections) {
  if (sections.size() != mesh.group_names.size()) {
    throw InputError(kWhere,
                     "got " + std::to_string(sections.size()) + " shell sections for " +
                         std::to_string(mesh.group_names.size()) + " mesh groups",
                     "give one ShellSection per mesh group, in group order");
  }
  for (std::size_t g = 0; g < sections.size(); ++g) {
    const ShellSection& s = sections[g];
    const std::string where =
        std::string(kWhere) + ", section of group \"" + mesh.group_names[g] + "\"";
    if (!(s.thickness > 0.0) || !(s.youngs_modulus > 0.0)) {
      throw InputError(where, "thickness and Young's modulus must be positive",
                       "set thickness (m) and youngs_modulus (Pa) > 0");
    }
    if (!(s.poisson_ratio >= 0.0 && s.poisson_ratio < 0.5)) {
      throw InputError(where, "Poisson ratio " + number(s.poisson_ratio) + " is outside [0, 0.5)",
                       "set poisson_ratio in [0, 0.5)");
    }
    if (!(s.density >= 0.0)) {
      throw InputError(where, "density " + number(s.density) + " is negative",
                       "set density >= 0 (0 = massless)");
    }
  }
}

void check_elements(const SurfaceMesh& mesh) {
  const int n_nodes = mesh.node_count();
  const int n_groups = static_cast<int>(mesh.group_names.size());
  for (int e = 0; e < mesh.element_count(); ++e) {
    const MeshElement& el = mesh.elements[e];
    bool valid = el.group >= 0 && el.group < n_groups;
    for (int k = 0; k < el.node_count(); ++k) {
      valid = valid && el.nodes[k] >= 0 && el.nodes[k] < n_nodes;
    }
    if (!valid) {
      throw InputError(std::string(kWhere) + ", mesh element " + std::to_string(e),
                       "a node index or the group index is out of range",
                       "check the mesh: nodes in [0, " + std::to_string(n_nodes) +
                           "), group in [0, " + std::to_string(n_groups) + ")");
    }
  }
}

// Mid-side nodes: one per undirected mesh edge, numbered in order of first use by the elements.
struct MidsideNodes {
  std::unordered_map<std::uint64_t, int> index;  // edge key -> mid-side node (0-based)
  std::vector<std::pair<int, int>> edges;        // mid-side node -> its edge's end nodes

  static std::uint64_t key(int a, int b) {
    const auto lo = static_cast<std::uint64_t>(std::min(a, b));
    const auto hi = static_cast<std::uint64_t>(std::max(a, b));
    return (hi << 32) | lo;
  }
  int of(int a, int b) {
    const auto [it, inserted] = index.try_emplace(key(a, b), static_cast<int>(edges.size()));
    if (inserted) edges.emplace_back(a, b);
    return it->second;
  }
};

void check_print_nodes(const SurfaceMesh& mesh, const std::vector<int>& print_nodes) {
  for (const int node : print_nodes) {
    if (node < 0 || node >= mesh.node_count()) {
      throw InputError("CalculixDeckOptions.print_nodes",
                       "node " + std::to_string(node) + " is not a mesh node",
                       "give mesh node indices in [0, " + std::to_string(mesh.node_count()) + ")");
    }
  }
}

// The elements in ccx numbering (1-based): corners, then (quadratic) the mid-side nodes.
struct CcxElements {
  MidsideNodes midside;
  std::vector<std::vector<int>> connectivity;  // per mesh element
};

CcxElements ccx_elements(const SurfaceMesh& mesh, bool quadratic) {
  CcxElements out;
  const int n_nodes = mesh.node_count();
  out.connectivity.resize(mesh.element_count());
  for (int e = 0; e < mesh.element_count(); ++e) {
    const MeshElement& el = mesh.elements[e];
    const int corners = el.node_count();
    std::vector<int>& c = out.connectivity[e];
    for (int k = 0; k < corners; ++k) c.push_back(el.nodes[k] + 1);
    if (quadratic) {
      for (int k = 0; k < corners; ++k) {
        c.push_back(n_nodes + 1 + out.midside.of(el.nodes[k], el.nodes[(k + 1) % corners]));
      }
    }
  }
  return out;
}

// *NODE: the mesh nodes, then the mid-side nodes at their edges' midpoints.
void write_nodes(std::ostream& os, const SurfaceMesh& mesh, const MidsideNodes& midside) {
  const int n_nodes = mesh.node_count();
  os << "*NODE\n";
  for (int i = 0; i < n_nodes; ++i) {
    os << i + 1 << ", " << number(mesh.nodes(i, 0)) << ", " << number(mesh.nodes(i, 1)) << ", "
       << number(mesh.nodes(i, 2)) << "\n";
  }
  for (std::size_t m = 0; m < midside.edges.size(); ++m) {
    const auto [a, b] = midside.edges[m];
    const Eigen::RowVector3d p = 0.5 * (mesh.nodes.row(a) + mesh.nodes.row(b));
    os << n_nodes + 1 + static_cast<int>(m) << ", " << number(p(0)) << ", " << number(p(1)) << ", "
       << number(p(2)) << "\n";
  }
}

// *ELEMENT blocks: per group, its quadrilaterals then its triangles, in an element set named
// after the group. Returns which groups have elements.
std::vector<bool> write_elements(std::ostream& os, const SurfaceMesh& mesh, const CcxElements& ccx,
                                 bool quadratic) {
  const char* quad_type = quadratic ? "S8R" : "S4";
  const char* tri_type = quadratic ? "S6" : "S3";
  std::vector<bool> group_used(mesh.group_names.size(), false);
  for (std::size_t g = 0; g < mesh.group_names.size(); ++g) {
    const std::string elset = upper(mesh.group_names[g]);
    for (const bool triangles : {false, true}) {
      bool header_written = false;
      for (int e = 0; e < mesh.element_count(); ++e) {
        const MeshElement& el = mesh.elements[e];
        if (el.group != static_cast<int>(g) || el.is_triangle() != triangles) continue;
        if (!header_written) {
          os << "*ELEMENT, TYPE=" << (triangles ? tri_type : quad_type) << ", ELSET=" << elset
             << "\n";
          header_written = true;
          group_used[g] = true;
        }
        os << e + 1;
        for (const int node : ccx.connectivity[e]) os << ", " << node;
        os << "\n";
      }
    }
  }
  return group_used;
}

// One material and one *SHELL SECTION per group that has elements.
void write_sections(std::ostream& os, const SurfaceMesh& mesh,
                    const std::vector<ShellSection>& sections,
                    const std::vector<bool>& group_used) {
  for (std::size_t g = 0; g < mesh.group_names.size(); ++g) {
    if (!group_used[g]) continue;
    const ShellSection& s = sections[g];
    const std::string elset = upper(mesh.group_names[g]);
    os << "*MATERIAL, NAME=M_" << elset << "\n";
    os << "*ELASTIC\n" << number(s.youngs_modulus) << ", " << number(s.poisson_ratio) << "\n";
    os << "*DENSITY\n" << number(s.density) << "\n";
    os << "*SHELL SECTION, ELSET=" << elset << ", MATERIAL=M_" << elset << "\n";
    os << number(s.thickness) << "\n";
  }
}

// The print node set and the *FREQUENCY step.
void write_step(std::ostream& os, const CalculixDeckOptions& options) {
  if (!options.print_nodes.empty()) {
    os << "*NSET, NSET=PRINT_NODES\n";
    for (std::size_t k = 0; k < options.print_nodes.size(); ++k) {
      os << options.print_nodes[k] + 1
         << ((k % 8 == 7 || k + 1 == options.print_nodes.size()) ? "\n" : ", ");
    }
  }
  os << "*STEP\n*FREQUENCY\n" << options.modes;
  if (options.shift_hz > 0.0) os << ", " << number(options.shift_hz);
  os << "\n";
  if (!options.print_nodes.empty()) os << "*NODE PRINT, NSET=PRINT_NODES\nU\n";
  os << "*END STEP\n";
}

}  // namespace

void CalculixDeckOptions::validate() const {
  if (modes < 1) {
    throw InputError("CalculixDeckOptions.modes",
                     "must be at least 1, got " + std::to_string(modes),
                     "ask for the rigid modes plus the flexible modes wanted");
  }
  if (!(shift_hz >= 0.0)) {
    throw InputError("CalculixDeckOptions.shift_hz", "must be >= 0 Hz, got " + number(shift_hz),
                     "use 0 for no lower bound");
  }
  if (title.find_first_of("\r\n") != std::string::npos) {
    throw InputError("CalculixDeckOptions.title", "the title has a line break",
                     "give a single line");
  }
}

void write_calculix_frequency_deck(std::ostream& os, const SurfaceMesh& mesh,
                                   const std::vector<ShellSection>& sections,
                                   const CalculixDeckOptions& options) {
  options.validate();
  check_group_names(mesh);
  check_sections(mesh, sections);
  check_elements(mesh);
  check_print_nodes(mesh, options.print_nodes);
  const CcxElements ccx = ccx_elements(mesh, options.quadratic);

  os << "*HEADING\n" << (options.title.empty() ? std::string("flexwave") : options.title) << "\n";
  os << "** Free-free natural frequencies written by flexwave (io/CalculixDeck.cpp): "
     << mesh.node_count() << " mesh nodes, " << ccx.midside.edges.size() << " mid-side nodes, "
     << mesh.element_count() << " elements, " << mesh.group_names.size() << " groups.\n";
  write_nodes(os, mesh, ccx.midside);
  write_sections(os, mesh, sections, write_elements(os, mesh, ccx, options.quadratic));
  write_step(os, options);
}

}  // namespace flexwave
