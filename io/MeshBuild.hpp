// Internal to io/: assembling a SurfaceMesh from a reader's nodes and panels.
#pragma once

#include <Eigen/Core>
#include <array>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/SurfaceMesh.hpp"

namespace flexwave::meshbuild {

class MeshBuilder {
 public:
  // A new node (no welding); returns its index.
  int add_node(const Eigen::Vector3d& p);
  // The node at exactly p (-0 and +0 alike), created if absent.
  int add_welded_node(const Eigen::Vector3d& p);
  // A panel of n = 3 or 4 node indices, in order. Repeated neighbours collapse (a quad with a
  // repeated vertex is a triangle); false when fewer than 3 distinct corners remain or a corner
  // repeats otherwise.
  bool add_element(const std::array<int, 4>& nodes, int n, int group);
  int group(std::string_view name);
  int node_count() const { return static_cast<int>(xyz_.size()); }
  // The mesh, without the nodes no element uses (node order kept); new_index (when given)
  // receives the new index of every added node, -1 for a dropped one.
  SurfaceMesh finish(std::vector<int>* new_index = nullptr) const;

 private:
  std::vector<Eigen::Vector3d> xyz_;
  std::map<std::array<double, 3>, int> welded_;
  SurfaceMesh mesh_;
};

// Appends the mirror image of every element about the plane x_axis = 0 (axis 0 or 1), with the
// corner order reversed so that normals keep pointing out. Nodes within 1e-9 of the mesh extent
// of the plane are shared with their image (and put on it).
void mirror_append(SurfaceMesh& mesh, int axis);

// Joins pairs of triangles into quadrilaterals (a triangulated quad mesh, e.g. from STL, back to
// its quads): two triangles of one group whose longest edges are the same edge, run in opposite
// senses, with normals within 1e-6 rad and a convex union. Returns the number of quads made.
int merge_triangle_pairs(SurfaceMesh& mesh);

}  // namespace flexwave::meshbuild
