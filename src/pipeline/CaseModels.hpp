// From a case description to the models the stages work on: the structural mesh (generated or
// read), one shell section per element set, the fluid (wetted) mesh.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/CaseSpec.hpp"
#include "core/ShellSection.hpp"
#include "core/SurfaceMesh.hpp"
#include "io/MeshReader.hpp"
#include "io/StructuralModelReader.hpp"
#include "solver/fluid/GreenFunction.hpp"
#include "solver/fluid/PanelSolver.hpp"
#include "solver/structure/ShellModel.hpp"

namespace flexwave {

// The reading options of a mesh file named by the case ([fluid] or [structure] mesh = FILE with
// format, scale, up, mirror_x, mirror_y).
MeshReadOptions mesh_read_options(const CaseSpec& c, const MeshSource& m);
// [structure] model = FILE: the structural model (mesh, sets, materials, point masses) from the
// Abaqus/Nastran file, the reader chosen by [structure] format or by content.
StructuralModel read_case_model(const CaseSpec& c);
// The structural mesh: generated, read from a mesh file, or the mesh of the model file.
SurfaceMesh build_structural_mesh(const CaseSpec& c);
// The wetted surface used for the fluid solution; for a generated case also used for the
// displaced volume. Throws InputError when the case has no [fluid] table.
SurfaceMesh build_fluid_mesh(const CaseSpec& c);
// One section per group of the mesh, from [[structure.sets]]; every group needs a set and every
// set a group (InputError naming the case file and the set).
// With [structure] model = FILE: the file's sections, a [[structure.sets]] entry overriding the
// set of its name (an entry naming no set of the file is an InputError listing the file's sets).
std::vector<ShellSection> build_sections(const CaseSpec& c, const SurfaceMesh& mesh);
// Adds lumped masses (Nastran CONM2: mass, offset from the node, inertia about the mass centre)
// to the model's mass matrix at their nodes' six dofs.
void add_point_masses(ShellModel& model, const std::vector<PointMass>& masses);
// The assembled shell model of a flexible case: mesh, sections, K and M, plus the model file's
// point masses.
ShellModel build_shell_model(const CaseSpec& c);
// The panel solver of the case's fluid mesh `wetted` (from build_fluid_mesh): its panels, the
// interior lid unless [fluid] lid = false, the environment's density and gravity.
PanelSolver build_panel_solver(const CaseSpec& c, const SurfaceMesh& wetted);
// The fluid solver's options of the case: water density, gravity, [fluid] lu_precision, the
// Green function.
PanelOptions panel_options(const CaseSpec& c);
// The water of the case (GreenFunction.hpp): deep water, the only one the case schema offers.
std::shared_ptr<const GreenFunction> case_green_function(const CaseSpec& c);
// The structure's wetted sets: [hydrostatics] wetted_sets, else the generator's outer hull
// (barge: bottom, side, end; cylinder: shell, end), else every set (mesh files, rigid cases).
std::vector<std::string> wetted_sets(const CaseSpec& c);

}  // namespace flexwave
