// The nodal constraints that make the smoothed field continuous across the parametric patches
// (Huang 2004, eqs. 4.1-4.5 and the hemisphere's seam and pole, section 4.3.3.5), found from the
// geometry: boundary nodes of the smoothing mesh that map to one 3-D point form a cluster, and
//  - value: p equal at every node of the cluster;
//  - fold (the patches' normals differ, e.g. the box's edges, the half-cylinder's rims): the
//    derivative along the shared edge tangent tau is equal, tau^T J (J^T J)^-1 theta matching on
//    both sides ("pressures and tangential derivatives", section 4.3.1.1); the derivative across
//    the edge is free on each side, so that fields linear in 3-D are reproduced on the box;
//  - smooth join (same normal, e.g. the seam psi = 0 / 2 pi): the whole surface gradient is
//    equal, theta_b = J_b^T J_a (J_a^T J_a)^-1 theta_a (with the right rotation and sign);
//  - degenerate edge (a column of J vanishes: the sphere's pole, the polar end's r = 0): the
//    derivative along the collapsed parameter is zero (eq. 4.5 at r = 0) and the other
//    derivatives are those of one gradient g in the tangent plane, theta_t,i = J_t,i . g
//    (eqs. 4.3-4.4: opposite directions give opposite slopes), i.e. theta_t lies in the column
//    space of [J_t,i . e1, J_t,i . e2]; a node of another patch that meets a collapsed point
//    along a fold (the flexible cylinder's rim at its waterline corners, where the segment ends'
//    sides collapse) has its tangential derivative matched to the collapsed node on that edge.
// Relations are pairwise and may be redundant; NodalConstraints resolves them.
#pragma once

#include <string>
#include <vector>

#include "transfer/NodalConstraints.hpp"
#include "transfer/SmoothingMesh.hpp"

namespace flexwave {

struct InterfaceReport {
  int clusters = 0;          // 3-D points shared by two or more boundary nodes
  int fold_pairs = 0;        // node pairs on a fold edge (tangential derivative matched)
  int smooth_pairs = 0;      // node pairs on a smooth join (full gradient matched)
  int degenerate_nodes = 0;  // nodes on a collapsed edge
};

// Throws InputError when a patch boundary node lies on another patch's boundary without a node
// to meet there (non-conforming grids along a shared edge).
std::vector<LinearRelation> interface_relations(const SmoothingMesh& mesh,
                                                InterfaceReport* report = nullptr);

}  // namespace flexwave
