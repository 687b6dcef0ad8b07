// The fluid panel mesh: the wetted surface (z <= 0) as flat constant-strength panels, checked for
// the properties the boundary-element solver relies on. Metres; z up; still water at z = 0.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/SurfaceMesh.hpp"
#include "solver/fluid/RankineIntegrals.hpp"

namespace flexwave {

// Largest accepted warp of a quadrilateral: the distance of its corners from the mean plane
// (PanelGeometry::warp) over its diameter. Above it the flat-panel approximation leaks (gaps of
// the order of the warp between neighbours); split such panels into triangles or refine.
inline constexpr double kMaxPanelWarp = 0.05;

struct PanelMesh {
  std::vector<PanelGeometry> panels;  // one per element of `surface`, same order
  SurfaceMesh surface;                // the wetted surface as given
  std::string source_name;            // where the mesh came from (file name), for messages
  double body_size = 0;               // largest side of the nodes' bounding box, m
  double volume = 0;                  // enclosed (displaced) volume, sum z_c n_z A, m^3
  // Waterline: edges used by one panel only, with both ends on z = 0, as node index pairs
  // (indices into surface.nodes) in the direction of their panel's boundary (counter-clockwise
  // about the normal), with the panel index.
  struct WaterlineEdge {
    int node_a = -1, node_b = -1, panel = -1;
  };
  std::vector<WaterlineEdge> waterline;

  int panel_count() const { return static_cast<int>(panels.size()); }
  double total_area() const;
  // Centroids (panel_count x 3, m), normals (panel_count x 3, unit) and areas (m^2).
  Eigen::MatrixX3d centroids() const;
  Eigen::MatrixX3d normals() const;
  Eigen::VectorXd areas() const;
};

// Builds the panels of `wetted` and checks them; source_name names the mesh in the messages.
// Throws InputError (naming the panel, 1-based, and its group, and the fix) for:
// - a node index out of range;
// - a degenerate panel: a repeated corner (same node or the same position within
//   1e-9 x body size), or zero area;
// - a panel above the still-water plane: a corner with z > 1e-6 x body size;
// - a strongly warped quadrilateral: warp > kMaxPanelWarp x diameter;
// - inconsistent normals: an edge used twice in the same direction (a flipped neighbour), or an
//   edge used by more than two panels;
// - an open mesh below the waterline: an edge used by one panel only that is not on z = 0
//   (both ends within 1e-6 x body size of z = 0);
// - inverted normals: enclosed volume V = sum z_c n_z A < 0 (normals into the body; divergence
//   theorem over the wetted surface closed by the waterplane, where z = 0).
// Nodes at the same position (within 1e-9 x body size) count as one for the edge checks.
PanelMesh make_panel_mesh(const SurfaceMesh& wetted, const std::string& source_name);

// Mirror planes: axis 0 is the plane y = 0 (x-z plane, y -> -y), axis 1 the plane x = 0 (y-z
// plane, x -> -x). mirror_panel_map returns for each panel i the panel j whose corners are those
// of i mirrored (each corner within tol, metres; j == i for a panel mirrored onto itself), or an
// empty vector when some panel has no mirror image.
std::vector<int> mirror_panel_map(const PanelMesh& mesh, int axis, double tol);
std::vector<int> mirror_panel_map(const std::vector<PanelGeometry>& panels, int axis, double tol);
bool has_symmetry_plane(const PanelMesh& mesh, int axis, double tol);

}  // namespace flexwave
