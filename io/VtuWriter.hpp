// ParaView/VTK unstructured-grid (.vtu, XML, ASCII) files of a surface mesh with point and cell
// fields, and ParaView collection (.pvd) files that list such files against a time value (here:
// the wave period), written atomically.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "core/SurfaceMesh.hpp"

namespace flexwave {

struct VtuField {
  std::string name;
  Eigen::MatrixXd values;  // n_points (or n_cells) x n_components (1, 3, 6, ...)
};

void write_vtu(const std::filesystem::path& path, const SurfaceMesh& mesh,
               const std::vector<VtuField>& point_fields, const std::vector<VtuField>& cell_fields);

struct PvdEntry {
  double time = 0;             // the value ParaView's time control shows (e.g. the period, s)
  std::filesystem::path file;  // the .vtu, relative to the .pvd's folder
};

// Throws InternalError (FLEXWAVE_CHECK) for an absolute entry path (the collection must move with
// its files).
void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

}  // namespace flexwave
