// SurfaceSelfIntersection: a fast, conservative screen for self-intersecting triangle surfaces.
//
// TetGen's own detection pass ("d") is exact but slow: most of TetGen's time on large surfaces,
// and it grows faster than linearly with their size. This screen is O(n) on a uniform grid of the
// triangles' bounding boxes and answers only "certainly simple" or "maybe not": it passes when
//  - no two triangles that share no vertex come within `tolerance` of each other (their edges
//    do not cross the other triangle and every vertex-triangle and edge-edge distance is larger),
//  - no two triangles that share one vertex have the other's far edge within `tolerance`, or one
//    of the other's vertices within `tolerance` of their plane (only then can they meet beyond
//    the shared vertex), and
//  - no two triangles that share an edge are folded onto each other (normals opposite to 1e-9).
// A surface that intersects itself always fails it; a surface that fails it may still be simple
// (then an exact test must decide, e.g. TetGen's "d" pass, as Tetrahedralizer does).
#pragma once

#include "TriangleMesh.h"

namespace polycube
{

/// True when `mesh` (adjacency not needed) certainly does not intersect itself; false when it
/// may (see above). `tolerance` is absolute (e.g. 1e-9 of the bounding-box diagonal).
bool SurfaceIsCertainlySimple(const TriangleMesh& mesh, double tolerance);

} // namespace polycube
