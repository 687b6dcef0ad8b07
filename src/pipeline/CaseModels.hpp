// From a case description to the models the stages work on: the structural mesh (generated or
// read), one shell section per element set, the fluid (wetted) mesh.
#pragma once

#include <string>
#include <vector>

#include "core/CaseSpec.hpp"
#include "core/ShellSection.hpp"
#include "core/SurfaceMesh.hpp"
#include "solver/fluid/PanelSolver.hpp"

namespace flexwave {

SurfaceMesh build_structural_mesh(const CaseSpec& c);
// The wetted surface used for the fluid solution; for a generated case also used for the
// displaced volume. Throws InputError when the case has no [fluid] table.
SurfaceMesh build_fluid_mesh(const CaseSpec& c);
// One section per group of the mesh, from [[structure.sets]]; every group needs a set and every
// set a group (InputError naming the case file and the set).
std::vector<ShellSection> build_sections(const CaseSpec& c, const SurfaceMesh& mesh);
// The panel solver of the case's fluid mesh `wetted` (from build_fluid_mesh): its panels, the
// interior lid unless [fluid] lid = false, the environment's density and gravity.
PanelSolver build_panel_solver(const CaseSpec& c, const SurfaceMesh& wetted);
// The structure's wetted sets: [hydrostatics] wetted_sets, else the generator's outer hull
// (barge: bottom, side, end; cylinder: shell, end), else every set (mesh files, rigid cases).
std::vector<std::string> wetted_sets(const CaseSpec& c);

}  // namespace flexwave
