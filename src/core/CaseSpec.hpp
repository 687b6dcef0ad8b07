// Everything one run needs, as read from a case directory's case.toml (docs/CASE_FORMAT.md).
// Plain data in SI units; io/CaseReader fills and checks it, src/pipeline runs it.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/PressureMethod.hpp"

namespace flexwave {

struct MaterialSpec {
  std::string name;
  double youngs_modulus = 0.0;    // Pa
  double poisson_ratio = 0.3;     // -
  std::optional<double> density;  // kg/m^3; absent = none given
};

struct ElementSetSpec {
  std::string name;       // group name of the structural mesh
  double thickness = 0;   // m
  std::string material;   // key of CaseSpec::materials
  bool massless = false;  // stiffens, carries no mass (bulkheads of the seed's barge)
};

// A mesh from a built-in generator (parameters by name, SI units) or from a file.
struct MeshSource {
  std::string generator;                     // "barge", "cylinder", ...; empty when file is set
  std::map<std::string, double> parameters;  // generator parameters (validated by io)
  std::filesystem::path file;                // absolute path of a mesh file, when given
  // [structure] model = FILE: a structural model (Abaqus .inp / Nastran bulk data) whose
  // materials, shell sections, element sets and point masses come from the file; false for
  // mesh = FILE (geometry only, sections from [[structure.sets]]).
  bool is_model = false;
  // Mesh-file reading options (docs/CASE_FORMAT.md): the reader ("" = chosen by content; else
  // gdf, nemoh, pnl, gmsh, abaqus, nastran, assimp), the file units in metres, the file's up axis
  // ("+z", "-y", ...), and the symmetry of a half mesh: mirrored about x = 0 / y = 0.
  std::string format;
  double scale = 1.0;
  std::string up = "+z";
  bool mirror_x = false, mirror_y = false;
  bool merge_triangles = false;  // join triangle pairs of a triangulated quad mesh into quads
};

struct RigidBodySpec {  // rigid cases: mass properties are given, not computed from a shell model
  std::optional<double> mass;                                   // kg; absent = the displaced mass
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d radii_of_gyration =
      Eigen::Vector3d::Zero();  // m, about the CoG (roll, pitch, yaw)
};

struct OutputPoint {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m
  std::vector<std::string> sets;  // element sets whose stresses are averaged there; empty = all
};

struct PatchSpec {   // a parametric patch of the wetted surface (transfer, seed ch. 3-4)
  std::string type;  // plane, cylinder, polar, sphere, wigley
  std::vector<std::string> groups;  // fluid and structural mesh groups it covers
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double radius = 0.0;
  // Extents of a patch of a structure read from a file (0 = not given; generators know theirs):
  // plane: the box's length (x), beam (y), draft; cylinder: its length (x) and draft (axis at
  // z = radius - draft); wigley: length, beam, draft.
  double length = 0.0, beam = 0.0, draft = 0.0;
};

struct SmoothingSpec {
  double displacement_alpha = 100.0, displacement_beta = 1e-7;
  double pressure_alpha = 1.0, pressure_beta = 0.0;
  double lambda = 1000.0;                        // LF-S penalty (dimensionless)
  PressureMethod method = PressureMethod::lf_s;  // [smoothing] method: LF-S, GF-S, GF-F, pure
  double smoothing_element_size = 0.0;  // m; 0 = from the meshes (4:1 pressure, 1:1 displacement)
  // The rigid modes on the fluid panels: set exactly from the panel geometry (the default), or
  // transferred from the structural nodes by the same smoothing as the flexible modes (the seed's
  // section 4.4 check of the displacement transfer).
  bool transfer_rigid_modes = false;
  int energy_patch_elements = 16;      // LF-S: structural elements per energy patch, at least
  double energy_rank_tolerance = 0.0;  // LF-S: PressureMappingOptions::patch_rank_tolerance
};

// [hydrostatics]: the hydrostatic stiffness of a flexible structure (docs/HYDROSTATICS.md).
struct HydrostaticsSpec {
  // complete: Huang (6.14) + K^g of the equilibrium stresses (6.16); newman: (6.7); price_wu:
  // (6.6); riggs: Newman (6.7) + Riggs's weight term (6.8).
  std::string formulation = "complete";
  // Element sets facing the water; empty = the generator's outer hull (barge: bottom, side, end;
  // cylinder: shell, end), every set of a mesh file.
  std::vector<std::string> wetted_sets;
  double face_offset = 0.0;       // wetted face off the meshed surface, fraction of t, [-0.5, 0.5]
  bool accept_imbalance = false;  // weight and buoyancy may differ by more than 0.1 %
};

// [response]: the equations of motion.
struct ResponseSpec {
  // Modal structural damping ratios zeta of the flexible modes (B_s,jj = 2 zeta_j omega_j m_jj):
  // one per flexible mode, or one for all; empty = none.
  std::vector<double> structural_damping;
};

// [render]: the default images of `flexwave run` (docs/CASE_FORMAT.md, issue 7).
struct CameraSpec {
  std::string preset = "iso_below";  // iso_below, iso_above, side, bottom, top; "" = explicit
  // Explicit view (preset empty): orthographic along target - eye, `up` projected on the image
  // plane; the meshes are fitted to their panels, so only the direction matters.
  Eigen::Vector3d eye = Eigen::Vector3d::Zero(), target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
};

struct ImageSpec {
  std::string field = "total";       // total, incident, diffraction, radiation, mode
  std::string part = "real";         // real, imag, abs (pressure fields)
  double period = 0;                 // s, one of the case's periods (pressure fields)
  double heading_deg = 0;            // deg, one of the case's headings (pressure fields)
  int mode = 0;                      // 1-based mode number (field = "mode")
  std::string meshes = "both";       // both, fluid, structure
  std::optional<CameraSpec> camera;  // absent = RenderSpec::camera
};

struct RenderSpec {
  bool given = false;  // a [render] table was read (else the pipeline's built-in default set)
  std::vector<ImageSpec> images;
  CameraSpec camera;              // default camera of the case's images and of `flexwave render`
  int width = 900, height = 500;  // pixels
  // Total-pressure VTU/PVD fields of `flexwave run`: "images" (the periods and headings of the
  // images), "all" (every period and heading), "none".
  std::string pressure_fields = "images";
};

struct CaseSpec {
  std::filesystem::path file;  // the case.toml that was read
  // The case as TOML with every default filled in, written by the case reader from the schema
  // (io/CaseSchema.hpp): what case_used.toml holds. Empty for a case built in code.
  std::string effective_settings;
  std::string name;
  std::string description;
  double water_density = 1025.0;  // kg/m^3
  double gravity = 9.80665;       // m/s^2
  bool rigid = false;             // rigid-body case (no shell model)
  MeshSource structure;
  double structure_element_size = 0.0;  // m (generators)
  std::vector<ElementSetSpec> sets;
  std::map<std::string, MaterialSpec> materials;
  RigidBodySpec rigid_body;
  int flexible_modes = 0;
  Eigen::Vector3d reference_point = Eigen::Vector3d::Zero();
  int reference_direction = 2;  // 0 x, 1 y, 2 z
  std::vector<OutputPoint> output_points;
  MeshSource fluid;
  double fluid_panel_size = 0.0;         // m (generators)
  bool fluid_lid = true;                 // interior free-surface lid against irregular frequencies
  int fluid_lid_rings = 0;               // rings of lid panels; 0 = from the waterline edge length
  bool fluid_mixed_precision_lu = true;  // PanelOptions::mixed_precision_lu ([fluid] lu_precision)
  std::vector<double> periods;           // s
  std::vector<double> headings_deg;      // deg, 0 = towards +x, counter-clockwise
  std::vector<PatchSpec> patches;
  SmoothingSpec smoothing;
  HydrostaticsSpec hydrostatics;
  ResponseSpec response;
  RenderSpec render;
};

}  // namespace flexwave
