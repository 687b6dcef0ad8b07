// Private helper of the mesh generators (not part of the public API): a builder that merges
// coincident nodes and collapses degenerate quadrilaterals into triangles, a Coons-patch block
// mesher, and the shared input checks. Metres throughout.
#pragma once

#include "core/SurfaceMesh.hpp"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace flexwave::detail {

// Accumulates nodes and elements. add_node() returns the index of an existing node within
// merge_tolerance (metres) of p, or appends p; so patches that are meshed separately share the
// nodes of their common edges as long as both compute those nodes from the same formula.
// Limits of a generated mesh, far beyond what the solvers take (a dense fluid matrix of 1e5
// panels is 160 GB; 2e6 shell elements are 7e6 dofs), so that a length in the wrong unit ends in
// an input error at once rather than in an overflow or an exhausted memory: at most 5000 cells
// along one side (a block's points, 5000^2 at most, are allocated before it is checked) and
// 2e6 elements in all.
inline constexpr int kMaxGeneratedElements = 2'000'000;
inline constexpr double kMaxCellsPerSide = 5'000;

class MeshBuilder {
 public:
  explicit MeshBuilder(double merge_tolerance);

  int add_node(const Eigen::Vector3d& p);
  // Declares a group (in the order of the calls); returns its index.
  int add_group(std::string_view name);
  // Adds the quadrilateral a-b-c-d (counter-clockwise about its normal). Repeated consecutive
  // nodes are removed: three distinct nodes give a triangle, fewer give nothing (a fully collapsed
  // cell of a degenerate patch). Throws InternalError (FLEXWAVE_CHECK) on a twisted or zero-area
  // element (a bug), InputError beyond kMaxGeneratedElements elements.
  void add_quad(int a, int b, int c, int d, int group);

  // Throws InputError when `more` elements would take the mesh past kMaxGeneratedElements:
  // called before a block's nodes are added, so that an oversized block fails at once.
  void require_room_for(long long more) const;

  SurfaceMesh finish() &&;

 private:
  using Key = std::array<std::int64_t, 3>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  Key key_of(const Eigen::Vector3d& p) const;
  void add_element(const std::array<int, 4>& nodes, int group);

  double tolerance_;
  double cell_;
  std::vector<Eigen::Vector3d> nodes_;
  std::unordered_map<Key, std::vector<int>, KeyHash> buckets_;
  SurfaceMesh mesh_;
};

// A structured block: nodes(i, j) for i = 0..nu, j = 0..nv, row-major in j. The block's cells are
// (i, j)-(i+1, j)-(i+1, j+1)-(i, j+1), whose normal is along d/du x d/dv.
struct Block {
  int nu = 0, nv = 0;
  std::vector<Eigen::Vector3d> points;  // (nu + 1) * (nv + 1)
  const Eigen::Vector3d& at(int i, int j) const {
    return points[static_cast<std::size_t>(j * (nu + 1) + i)];
  }
};

// Transfinite (Coons) interpolation of four boundary node lists: bottom(i) and top(i) with nu + 1
// nodes each, left(j) and right(j) with nv + 1 nodes each, the corners shared (bottom[0] = left[0],
// bottom[nu] = right[0], top[0] = left[nv], top[nu] = right[nv]). A side may be degenerate (all its
// nodes equal): its cells become triangles. Boundary nodes are copied exactly.
Block coons_block(const std::vector<Eigen::Vector3d>& bottom,
                  const std::vector<Eigen::Vector3d>& top, const std::vector<Eigen::Vector3d>& left,
                  const std::vector<Eigen::Vector3d>& right);

// Adds the cells of a block; flip reverses the orientation.
void add_block(MeshBuilder& b, const Block& block, bool flip, int group);

// values[k] = a + (b - a) k / n for k = 0..n with both ends exact.
std::vector<double> linspace(double a, double b, int n);

// An axis cut at given break points (ascending, exact), each bay divided into
// ceil(bay / size) equal cells.
struct Axis {
  std::vector<double> values;      // all node coordinates, ascending
  std::vector<int> break_indices;  // index in values of each break point
};
Axis subdivided_axis(const std::vector<double>& breaks, double size);
int cells_for(double length, double size);

// Input checks; where = the generator's name, name = the parameter's name.
void require_positive(const std::string& where, const std::string& name, double value);
void require_at_least(const std::string& where, const std::string& name, int value, int minimum);
// Size no larger than the dimension it divides.
void require_size_fits(const std::string& where, const std::string& name, double size,
                       const std::string& dimension_name, double dimension);
// Number of bays of a bulkhead spacing over a length (1 for spacing 0 = no bulkheads); throws
// unless spacing >= 0 and divides length to 1e-9 relative.
int bay_count(const std::string& where, const std::string& name, double spacing,
              const std::string& length_name, double length);

}  // namespace flexwave::detail
