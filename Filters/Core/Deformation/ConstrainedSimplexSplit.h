// ConstrainedSimplexSplit: refines a tet mesh so that no interior simplex lies in one chart
// plane.
//
// The polycube map shares one variable per axis among the vertices of a plane set (the vertices
// of the charts of that axis, merged across shared vertices). An interior edge, interior face or
// tet whose vertices all lie in one plane set would be flattened onto the plane or folded across
// it, so it is split: midpoints, face centroids and tet centroids are inserted, and the new
// points are interior and free.
#pragma once

#include "TetMesh.h"
#include "TriangleMesh.h"

#include <array>
#include <vector>

namespace polycube
{

/// Splits every interior edge, interior face and tet of `mesh` whose vertices all lie in one plane
/// set (planeSets[d][v]: the plane set of surface vertex v on axis d, -1 for none; see
/// RealisabilityChecker::GetPlaneSets) until none is left. `surface` is the triangle surface the
/// mesh was made from (its edges and triangles are the boundary ones, never split; fewer than 2^21
/// points). Within a tet the bad edge with the smallest key is split first, so both tets of a
/// shared face triangulate it alike and the mesh stays conforming. Points 0 .. n-1 and the
/// boundary faces keep their indices (boundaryFaceTet follows the splits); new points are
/// appended. Returns the number of inserted points.
int SplitConstrainedSimplices(TetMesh& mesh, const TriangleMesh& surface, const std::array<std::vector<int>, 3>& planeSets);

} // namespace polycube
