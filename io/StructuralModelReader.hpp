// Reads a shell finite-element model (docs/FORMATS.md section 3): the mesh with one
// group per element set that carries a section, the sections and materials of the sets, and the
// point masses. Chosen by content: an Abaqus/CalculiX deck starts with a *KEYWORD line, Nastran
// bulk data has BEGIN BULK or GRID/CQUAD4/... cards.
//
// Abaqus/CalculiX .inp subset: *NODE [NSET=]; *ELEMENT, TYPE=S3|S3R|S4|S4R [, ELSET=] (S6, S8,
// S8R, S9R5 and solids are errors: the shell element is linear); *NSET/*ELSET with id lists, set
// names or GENERATE (a, b [, step]); *MATERIAL, NAME= with *ELASTIC (E, nu; isotropic) and
// *DENSITY; *SHELL SECTION (or *SHELL GENERAL SECTION), ELSET=, MATERIAL= [, OFFSET=0] with the
// thickness on the next line; *INCLUDE, INPUT= (relative to the including file). *STEP ... *END
// STEP and other keywords are skipped with a warning. Every element must lie in exactly one
// section's set.
//
// Nastran bulk data subset (small 8-, large 16-character "GRID*" and free comma fields; reals
// with implied exponents such as 1.-3 or 7.9+7; only between BEGIN BULK and ENDDATA when BEGIN
// BULK is present): GRID (CP = 0; CD is ignored, it only orients output), CTRIA3, CQUAD4
// (ZOFFS = 0, no corner thicknesses), PSHELL (MID2 = MID1, 12I/T^3 = 1, no NSM), MAT1 (two of E,
// G, NU give the third), CONM2 (CID = 0 or -1). Groups are "pshell_<PID>", materials "mat1_<MID>".
// Other element cards are errors, other cards are skipped with a warning.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <istream>
#include <map>
#include <string>
#include <vector>

#include "core/CaseSpec.hpp"
#include "core/ShellSection.hpp"
#include "core/SurfaceMesh.hpp"

namespace flexwave {

// A lumped mass at a node (Nastran CONM2).
struct PointMass {
  long long id = 0;                                   // the card's element id
  int node = -1;                                      // index into StructuralModel::mesh.nodes
  double mass = 0.0;                                  // kg
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();   // m, from the node to the mass centre
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2 about the mass centre (symmetric)
};

struct StructuralModel {
  SurfaceMesh mesh;                               // groups = the sections' element sets
  std::vector<ElementSetSpec> sets;               // one per mesh group, same order and names
  std::map<std::string, MaterialSpec> materials;  // by name; every density is set
  std::vector<PointMass> point_masses;
  std::map<std::string, std::vector<int>> node_sets;  // Abaqus *NSET: node indices into mesh
  std::vector<std::string> warnings;                  // skipped keywords and cards, one per kind

  // The section of every mesh group (index = group), from sets and materials.
  std::vector<ShellSection> sections() const;
  // "N nodes, M elements (T triangles), S sets, P point masses (total mass kg)".
  std::string summary() const;
};

StructuralModel read_structural_model(const std::filesystem::path& path);
// include_dir: where *INCLUDE, INPUT= relative paths are looked up.
StructuralModel read_abaqus_model(std::istream& in, const std::string& filename,
                                  const std::filesystem::path& include_dir);
StructuralModel read_nastran_model(std::istream& in, const std::string& filename);

// Only the mesh, with no section checks: Abaqus groups from *ELEMENT, ELSET= (else "default"),
// Nastran groups per PSHELL id of the elements.
SurfaceMesh read_abaqus_geometry(const std::filesystem::path& path);
SurfaceMesh read_nastran_geometry(const std::filesystem::path& path);
SurfaceMesh read_nastran_mesh(std::istream& in, const std::string& filename);

}  // namespace flexwave
