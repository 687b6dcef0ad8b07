#include "io/VtuWriter.hpp"

#include <stdexcept>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

namespace flexwave {
namespace {
void write_array(std::ostream& os, const VtuField& f) {
  os << "        <DataArray type=\"Float64\" Name=\"" << f.name << "\" NumberOfComponents=\""
     << f.values.cols() << "\" format=\"ascii\">\n";
  for (Eigen::Index i = 0; i < f.values.rows(); ++i) {
    os << "         ";
    for (Eigen::Index j = 0; j < f.values.cols(); ++j) os << ' ' << f.values(i, j);
    os << '\n';
  }
  os << "        </DataArray>\n";
}
}  // namespace

void write_vtu(const std::filesystem::path& path, const SurfaceMesh& mesh,
               const std::vector<VtuField>& point_fields,
               const std::vector<VtuField>& cell_fields) {
  for (const auto& f : point_fields)
    FLEXWAVE_CHECK(f.values.rows() == mesh.node_count(), "vtu point field size: " + f.name);
  for (const auto& f : cell_fields)
    FLEXWAVE_CHECK(f.values.rows() == mesh.element_count(), "vtu cell field size: " + f.name);
  write_atomically(path, [&](std::ostream& os) {
    os.precision(10);
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
          "byte_order=\"LittleEndian\">\n  <UnstructuredGrid>\n";
    os << "    <Piece NumberOfPoints=\"" << mesh.node_count() << "\" NumberOfCells=\""
       << mesh.element_count() << "\">\n";
    os << "      <Points>\n";
    write_array(os, VtuField{"coordinates", mesh.nodes});
    os << "      </Points>\n      <Cells>\n";
    os << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (const auto& e : mesh.elements) {
      os << "         ";
      for (int k = 0; k < e.node_count(); ++k) os << ' ' << e.nodes[static_cast<std::size_t>(k)];
      os << '\n';
    }
    os << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
          "format=\"ascii\">\n";
    long long off = 0;
    for (const auto& e : mesh.elements) {
      off += e.node_count();
      os << "          " << off << '\n';
    }
    os << "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" "
          "format=\"ascii\">\n";
    for (const auto& e : mesh.elements) os << "          " << (e.is_triangle() ? 5 : 9) << '\n';
    os << "        </DataArray>\n      </Cells>\n";
    os << "      <PointData>\n";
    for (const auto& f : point_fields) write_array(os, f);
    os << "      </PointData>\n      <CellData>\n";
    Eigen::MatrixXd group(mesh.element_count(), 1);
    for (int e = 0; e < mesh.element_count(); ++e)
      group(e, 0) = mesh.elements[static_cast<std::size_t>(e)].group;
    write_array(os, VtuField{"group", group});
    for (const auto& f : cell_fields) write_array(os, f);
    os << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  });
}

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  for (const auto& e : entries)
    FLEXWAVE_CHECK(!e.file.is_absolute() && !e.file.empty(),
                   "pvd entry must be a relative path: " + e.file.string());
  write_atomically(path, [&](std::ostream& os) {
    os.precision(10);
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
          "byte_order=\"LittleEndian\">\n  <Collection>\n";
    for (const auto& e : entries)
      os << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"0\" file=\""
         << e.file.generic_string() << "\"/>\n";
    os << "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace flexwave
