// The LF-S energy patches (Huang 2004, 3.4.1.4; docs/FORMULATION.md 4): every structural Gauss
// point and every share of a fluid panel's area belongs to one patch, over which the structural
// and the fluid work of each mode are made equal by a penalty (transfer/LfsMapping.hpp). The two
// ways of forming them are EnergyPatchKind's (transfer/PressureMapping.hpp).
#pragma once

#include <vector>

#include "core/SurfaceMesh.hpp"
#include "transfer/FluidPanels.hpp"
#include "transfer/SmoothingMesh.hpp"
#include "transfer/StructuralSurface.hpp"

namespace flexwave {

// A share of a fluid panel's area that belongs to one LF-S energy patch.
struct PanelShare {
  int patch = 0, panel = 0;
  double fraction = 1;
};

struct EnergyPatches {
  int count = 0;
  std::vector<int> gauss_patch;  // per structural Gauss point
  std::vector<PanelShare> panel_shares;
};

// The smoothing macroelements themselves: panels by their centroid, Gauss points by their
// location (panels and gauss: the located panel centroids and structural Gauss points).
EnergyPatches smoothing_element_patches(const SmoothingMesh& mesh, const ParametricPoints& panels,
                                        const ParametricPoints& gauss);

// Each wetted structural element joins the cell of its centroid on the smoothing mesh's grid
// coarsened c times along u and v, c the smallest integer with c^2 (elements per macroelement) >=
// patch_elements rounded (so a patch holds several non-coplanar facets of a curved body and can
// take up a force in every direction: a single flat facet cannot, int p n dA being parallel to its
// normal); the patches are the cells that hold an element, numbered in order. Each panel is cut
// into subdivision x subdivision bilinear sub-panels whose centres go to the nearest element.
// Panels without corners (FluidPanels::corners empty) go whole, by their centroid. wetted: the
// structure's wetted elements; gp: their Gauss points (gauss_points); tolerance (m): of the
// location of the element centroids on the domain.
EnergyPatches structural_element_patches(const SmoothingMesh& mesh, const FluidPanels& fluid,
                                         const SurfaceMesh& sm, const std::vector<int>& wetted,
                                         const std::vector<GaussPoint>& gp, double tolerance,
                                         int subdivision, int patch_elements);

}  // namespace flexwave
