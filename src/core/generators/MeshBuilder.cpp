#include "core/generators/MeshBuilder.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/Error.hpp"

namespace flexwave::detail {

MeshBuilder::MeshBuilder(double merge_tolerance)
    : tolerance_(merge_tolerance), cell_(4.0 * merge_tolerance) {}

std::size_t MeshBuilder::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = 1469598103934665603ull;
  for (std::int64_t v : k) {
    h ^= static_cast<std::uint64_t>(v);
    h *= 1099511628211ull;
  }
  return static_cast<std::size_t>(h);
}

MeshBuilder::Key MeshBuilder::key_of(const Eigen::Vector3d& p) const {
  return {static_cast<std::int64_t>(std::floor(p.x() / cell_)),
          static_cast<std::int64_t>(std::floor(p.y() / cell_)),
          static_cast<std::int64_t>(std::floor(p.z() / cell_))};
}

int MeshBuilder::add_node(const Eigen::Vector3d& p) {
  const Key k = key_of(p);
  for (std::int64_t dx = -1; dx <= 1; ++dx)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dz = -1; dz <= 1; ++dz) {
        auto it = buckets_.find({k[0] + dx, k[1] + dy, k[2] + dz});
        if (it == buckets_.end()) continue;
        for (int n : it->second)
          if ((nodes_[static_cast<std::size_t>(n)] - p).norm() <= tolerance_) return n;
      }
  const int n = static_cast<int>(nodes_.size());
  nodes_.push_back(p);
  buckets_[k].push_back(n);
  return n;
}

int MeshBuilder::add_group(std::string_view name) { return mesh_.add_group(name); }

void MeshBuilder::add_quad(int a, int b, int c, int d, int group) {
  std::array<int, 4> in{a, b, c, d};
  std::array<int, 4> out{-1, -1, -1, -1};
  int count = 0;
  for (int n : in)
    if (count == 0 || out[static_cast<std::size_t>(count - 1)] != n)
      out[static_cast<std::size_t>(count++)] = n;
  if (count > 1 && out[0] == out[static_cast<std::size_t>(count - 1)])
    out[static_cast<std::size_t>(--count)] = -1;
  if (count < 3) return;  // a cell collapsed to an edge or a point
  add_element(out, group);
}

void MeshBuilder::add_element(const std::array<int, 4>& nodes, int group) {
  const int count = nodes[3] < 0 ? 3 : 4;
  for (int i = 0; i < count; ++i)
    for (int j = i + 1; j < count; ++j)
      if (nodes[static_cast<std::size_t>(i)] == nodes[static_cast<std::size_t>(j)])
        FLEXWAVE_CHECK(false, "mesh generator: twisted element (repeated node)");
  // Area of the fan about the corner mean, as SurfaceMesh::element_area measures it.
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i = 0; i < count; ++i)
    c += nodes_[static_cast<std::size_t>(nodes[static_cast<std::size_t>(i)])];
  c /= count;
  double scale = 0.0;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d& p = nodes_[static_cast<std::size_t>(nodes[static_cast<std::size_t>(i)])];
    const Eigen::Vector3d& q =
        nodes_[static_cast<std::size_t>(nodes[static_cast<std::size_t>((i + 1) % count)])];
    n += (p - c).cross(q - c);
    scale = std::max(scale, (q - p).squaredNorm());
  }
  FLEXWAVE_CHECK(n.norm() > 1e-12 * scale, "mesh generator: zero-area element");
  require_room_for(1);
  MeshElement e;
  e.nodes = nodes;
  e.group = group;
  mesh_.elements.push_back(e);
}

void MeshBuilder::require_room_for(long long more) const {
  if (mesh_.element_count() + more > kMaxGeneratedElements)
    throw InputError("mesh generator",
                     "the mesh has more than " + std::to_string(kMaxGeneratedElements) +
                         " elements, beyond what the solvers can take",
                     "check the units: lengths are in metres (a length given in millimetres is "
                     "1000 times too large); or give a larger element size");
}

SurfaceMesh MeshBuilder::finish() && {
  mesh_.nodes.resize(static_cast<Eigen::Index>(nodes_.size()), 3);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    mesh_.nodes.row(static_cast<Eigen::Index>(i)) = nodes_[i].transpose();
  return std::move(mesh_);
}

Block coons_block(const std::vector<Eigen::Vector3d>& bottom,
                  const std::vector<Eigen::Vector3d>& top, const std::vector<Eigen::Vector3d>& left,
                  const std::vector<Eigen::Vector3d>& right) {
  Block b;
  b.nu = static_cast<int>(bottom.size()) - 1;
  b.nv = static_cast<int>(left.size()) - 1;
  FLEXWAVE_CHECK(
      b.nu >= 1 && b.nv >= 1 && top.size() == bottom.size() && right.size() == left.size(),
      "coons_block: inconsistent side node counts");
  const auto nu = static_cast<std::size_t>(b.nu);
  const auto nv = static_cast<std::size_t>(b.nv);
  const Eigen::Vector3d p00 = bottom[0], p10 = bottom[nu], p01 = top[0], p11 = top[nu];
  b.points.resize((nu + 1) * (nv + 1));
  for (std::size_t j = 0; j <= nv; ++j)
    for (std::size_t i = 0; i <= nu; ++i) {
      Eigen::Vector3d p;
      if (j == 0) {
        p = bottom[i];
      } else if (j == nv) {
        p = top[i];
      } else if (i == 0) {
        p = left[j];
      } else if (i == nu) {
        p = right[j];
      } else {
        const double u = static_cast<double>(i) / static_cast<double>(nu);
        const double v = static_cast<double>(j) / static_cast<double>(nv);
        p = (1 - v) * bottom[i] + v * top[i] + (1 - u) * left[j] + u * right[j] -
            ((1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + (1 - u) * v * p01 + u * v * p11);
      }
      b.points[j * (nu + 1) + i] = p;
    }
  return b;
}

void add_block(MeshBuilder& b, const Block& block, bool flip, int group) {
  b.require_room_for(static_cast<long long>(block.nu) * block.nv);
  std::vector<int> id(block.points.size());
  for (std::size_t k = 0; k < block.points.size(); ++k) id[k] = b.add_node(block.points[k]);
  auto at = [&](int i, int j) { return id[static_cast<std::size_t>(j * (block.nu + 1) + i)]; };
  for (int j = 0; j < block.nv; ++j)
    for (int i = 0; i < block.nu; ++i) {
      if (flip)
        b.add_quad(at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j), group);
      else
        b.add_quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), group);
    }
}

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k)
    v[static_cast<std::size_t>(k)] = a + (b - a) * static_cast<double>(k) / static_cast<double>(n);
  v.front() = a;
  v.back() = b;
  return v;
}

namespace {
std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
}  // namespace

int cells_for(double length, double size) {
  // A bay that is a whole number of sizes (to round-off) is not given an extra sliver cell.
  const double r = length / size;
  if (!(r <= kMaxCellsPerSide))
    throw InputError("mesh generator",
                     "a side of " + number(length) + " m at an element size of " + number(size) +
                         " m needs " + number(std::ceil(r)) + " cells, more than " +
                         number(kMaxCellsPerSide),
                     "check the units: lengths are in metres (a length given in millimetres is "
                     "1000 times too large); or give a larger element size");
  const double rounded = std::round(r);
  if (rounded >= 1.0 && std::abs(r - rounded) <= 1e-9 * r) return static_cast<int>(rounded);
  return std::max(1, static_cast<int>(std::ceil(r)));
}

Axis subdivided_axis(const std::vector<double>& breaks, double size) {
  Axis axis;
  axis.values.push_back(breaks.front());
  axis.break_indices.push_back(0);
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const std::vector<double> bay =
        linspace(breaks[k], breaks[k + 1], cells_for(breaks[k + 1] - breaks[k], size));
    axis.values.insert(axis.values.end(), bay.begin() + 1, bay.end());
    axis.break_indices.push_back(static_cast<int>(axis.values.size()) - 1);
  }
  return axis;
}

void require_positive(const std::string& where, const std::string& name, double value) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw InputError(where, name + " = " + number(value) + " must be positive and finite",
                     "give " + name + " > 0");
}

void require_at_least(const std::string& where, const std::string& name, int value, int minimum) {
  if (value < minimum)
    throw InputError(where, name + " = " + std::to_string(value) + " is too small",
                     "give " + name + " >= " + std::to_string(minimum));
}

void require_size_fits(const std::string& where, const std::string& name, double size,
                       const std::string& dimension_name, double dimension) {
  require_positive(where, name, size);
  if (size > dimension * (1.0 + 1e-12))
    throw InputError(where,
                     name + " = " + number(size) + " is larger than the " + dimension_name + " (" +
                         number(dimension) + ")",
                     "give " + name + " <= " + number(dimension));
}

int bay_count(const std::string& where, const std::string& name, double spacing,
              const std::string& length_name, double length) {
  if (!(spacing >= 0.0) || !std::isfinite(spacing))
    throw InputError(where, name + " = " + number(spacing) + " must be >= 0",
                     "give " + name + " > 0, or 0 for no bulkheads");
  if (spacing == 0.0) return 1;
  const double r = length / spacing;
  const double n = std::round(r);
  if (n < 1.0 || std::abs(n * spacing - length) > 1e-9 * length)
    throw InputError(where,
                     name + " = " + number(spacing) + " does not divide the " + length_name + " (" +
                         number(length) + ") into whole bays",
                     "give a " + name + " of " + length_name + " / n for a whole n, or 0");
  return static_cast<int>(n);
}

}  // namespace flexwave::detail
