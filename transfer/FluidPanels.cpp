#include "transfer/FluidPanels.hpp"

#include <algorithm>

#include "core/Error.hpp"
#include "transfer/MappingChecks.hpp"

namespace flexwave {

FluidPanels fluid_panels(const SurfaceMesh& fluid, const Eigen::MatrixXd& centroid_modes) {
  const int np = fluid.element_count();
  if (centroid_modes.rows() < 3 * np)
    throw InputError("pressure transfer", "the fluid mode shapes need 3 rows per panel centroid");
  FluidPanels f;
  f.centroids.resize(np, 3);
  f.normals.resize(np, 3);
  f.areas.resize(np);
  f.normal_modes.resize(np, centroid_modes.cols());
  f.corners.resize(np, 12);
  for (int c = 0; c < np; ++c) {
    f.centroids.row(c) = fluid.element_centroid(c).transpose();
    const Eigen::Vector3d n = fluid.element_normal(c);
    f.normals.row(c) = n.transpose();
    f.areas(c) = fluid.element_area(c);
    const MeshElement& el = fluid.elements[static_cast<std::size_t>(c)];
    for (int a = 0; a < 4; ++a)
      f.corners.block<1, 3>(c, 3 * a) =
          fluid.nodes.row(el.nodes[static_cast<std::size_t>(std::min(a, el.node_count() - 1))]);
    for (Eigen::Index i = 0; i < centroid_modes.cols(); ++i)
      f.normal_modes(c, i) = -n.dot(centroid_modes.block<3, 1>(3 * c, i));
  }
  return f;
}

void check_fluid_panels(const FluidPanels& fluid) {
  const Eigen::Index np = fluid.centroids.rows();
  if (np == 0) throw InputError("pressure transfer", "there are no fluid panels");
  if (fluid.areas.size() != np || fluid.normals.rows() != np || fluid.normal_modes.rows() != np)
    throw InputError("pressure transfer",
                     "the panel areas, normals and modal normal displacements need one row per "
                     "panel centroid");
  if (!(fluid.areas.array() > 0).all())
    throw InputError("pressure transfer", "a panel area is not positive",
                     "remove degenerate panels from the fluid mesh");
  check_finite(fluid.centroids, "the panel centroids");
  check_finite(fluid.normal_modes, "the fluid modal normal displacements");
}

}  // namespace flexwave
