// Reads a surface mesh file (fluid panels or a structural shell mesh), choosing the reader by
// content where extensions clash (docs/FORMATS.md section 0.4 and 2):
//   WAMIT .gdf        title; ULEN GRAV; ISX ISY; NPAN; 4 vertices per panel (a triangle repeats
//                     one). ISX = 1 / ISY = 1: only the half x >= 0 / y >= 0 is given; it is
//                     mirrored about x = 0 / y = 0 to the full body. Vertices are dimensional:
//                     ULEN is WAMIT's reference length for its outputs and does not scale them.
//                     GRAV = 32.174 (feet) is an error unless options.scale converts the units.
//   NEMOH .dat/.mar   "2 ISYM"; nodes "id x y z" up to a line starting with 0; panels n1..n4 up
//                     to "0 0 0 0". ISYM = 1 mirrors about y = 0.
//   HAMS .pnl         counts "NPanels NNodes XSym YSym"; nodes "id x y z"; panels
//                     "id nv v1 v2 v3 [v4]"; XSym/YSym mirror about x = 0 / y = 0.
//   Gmsh .msh         ASCII versions 2.2 and 4.1; 3-node triangles (type 2) and 4-node quads
//                     (type 3); physical groups become mesh groups (names from $PhysicalNames,
//                     else "physical_<tag>"); points, lines and volume elements are skipped.
//   Abaqus/CalculiX .inp   *NODE and *ELEMENT, TYPE=S3|S3R|S4|S4R, ELSET=name (the element set
//                     becomes the group; io/StructuralModelReader.hpp reads the sections too).
//   Nastran bulk data (.bdf/.nas/.dat)   GRID, CTRIA3, CQUAD4 (groups per PSHELL id).
//   STL, OBJ, PLY, OFF, glTF (through assimp)   identical vertices welded, quads kept, one
//                     group per mesh name.
// Every reader welds no vertices except where stated, drops nodes no element uses, keeps quads,
// and turns a panel with a repeated vertex into a triangle. Errors are InputError naming the file,
// the line and the fix.
#pragma once

#include <filesystem>
#include <istream>
#include <optional>
#include <string>

#include "core/SurfaceMesh.hpp"

namespace flexwave {

// Which axis of the file points up; the mesh is turned (a proper rotation, so the panel
// orientation is kept) to put it on +z.
enum class UpAxis { plus_x, minus_x, plus_y, minus_y, plus_z, minus_z };

enum class MeshFormat { wamit_gdf, nemoh, hams_pnl, gmsh, abaqus, nastran, assimp };

struct MeshReadOptions {
  double scale = 1.0;                // file units -> metres, > 0 (0.001 for a mesh in mm)
  UpAxis up = UpAxis::plus_z;        // the file's up axis
  std::optional<MeshFormat> format;  // the reader to use; absent = chosen by content
  // The file holds half a body: after turning and scaling, mirror it about x = 0 / y = 0 (on top
  // of the symmetry a .gdf/.dat/.pnl header declares).
  bool mirror_x = false, mirror_y = false;
  // Join triangle pairs that form planar convex quads (a quad mesh saved as triangles, e.g. STL)
  // back into quadrilaterals (meshbuild::merge_triangle_pairs).
  bool merge_triangles = false;
  void validate() const;  // throws InputError for scale <= 0 or not finite
};

// "+z", "z", "-y", ... -> UpAxis; throws InputError(where, ...) for anything else.
UpAxis parse_up_axis(const std::string& text, const std::string& where);

const char* mesh_format_name(MeshFormat f);
// "gdf", "nemoh", "pnl", "gmsh", "abaqus", "nastran", "assimp" -> MeshFormat; throws
// InputError(where, ...) for anything else.
MeshFormat parse_mesh_format(const std::string& text, const std::string& where);
// The reader for this file, from its first lines and then its extension; throws InputError
// listing the formats when none fits.
MeshFormat detect_mesh_format(const std::filesystem::path& path);

// One entry point for every format above; options scale and turn the coordinates.
SurfaceMesh read_surface_mesh(const std::filesystem::path& path,
                              const MeshReadOptions& options = {});
// The same with default options (the case reader's path).
SurfaceMesh read_mesh_file(const std::filesystem::path& path);

// The readers on a stream (filename is used in messages only). Coordinates as in the file.
SurfaceMesh read_gdf_mesh(std::istream& in, const std::string& filename);
SurfaceMesh read_nemoh_mesh(std::istream& in, const std::string& filename);
SurfaceMesh read_pnl_mesh(std::istream& in, const std::string& filename);
SurfaceMesh read_gmsh_mesh(std::istream& in, const std::string& filename);
SurfaceMesh read_abaqus_mesh(std::istream& in, const std::string& filename);
// assimp formats: a file, or a buffer with the format's extension as hint ("stl", "obj", ...).
SurfaceMesh read_assimp_mesh(const std::filesystem::path& path);
SurfaceMesh read_assimp_mesh(const std::string& buffer, const std::string& extension,
                             const std::string& filename);

// Applies options (turn, then scale) to the mesh's nodes.
void apply_mesh_options(SurfaceMesh& mesh, const MeshReadOptions& options);

}  // namespace flexwave
