// The parametric description of a case's wetted surface (transfer, Huang 2004 ch. 3-4): the
// patches both meshes are mapped onto for smoothing. From the case's [[patches]] and the
// structure generator's dimensions.
#pragma once

#include "core/CaseSpec.hpp"
#include "transfer/ParametricDomain.hpp"

namespace flexwave {

// From the structure generator's dimensions:
//   barge, box     box_domain (one "plane" entry: groups bottom, side, end / bottom, side_xpos,
//                  side_xneg, side_ypos, side_yneg)
//   halfcylinder   half_cylinder_domain ("cylinder" groups body, "polar" groups end; origin on the
//                  axis (0, 0, 0), axis x, radius R)
//   cylinder       cylinder_segment_domain ("cylinder" groups shell, "polar" groups end; origin on
//                  the axis (0, 0, R - draft), axis x, radius R; "polar" stands for the segment
//                  ends parametrised by the rim angle, SegmentEndPatch)
//   hemisphere     hemisphere_domain ("sphere" groups hemisphere, origin (0, 0, 0), radius R)
// The case's [[patches]] must agree with that list (types, each wetted group once under its type,
// origin on the axis, axis of either sign, radius to 1e-6 R); none = the generator's default.
// A structure read from a mesh or model file is described by its [[patches]] alone, with their
// extents: plane entries with length, beam, draft (box_domain, centred on the z axis); cylinder
// (+ polar) entries with length, radius, draft (cylinder_segment_domain, axis along x at
// z = radius - draft; draft = radius is the half-cylinder); one sphere entry (vertical axis,
// centre within R of the waterline: the wetted cap below z = 0); wigley entries with length,
// beam, draft. Extents on a generator's patches are errors. Every failure is an InputError
// naming the case file, the entry and the fix.
ParametricDomain build_parametric_domain(const CaseSpec& c);

}  // namespace flexwave
