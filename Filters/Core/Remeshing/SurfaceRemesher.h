// SurfaceRemesher: feature-preserving isotropic remeshing (Botsch & Kobbelt 2004).
//
// CAD exports come as few long, thin triangles; the labeling and the tetrahedralisation need
// well-shaped triangles of a chosen size. The remesher repeats split / collapse / flip /
// tangential smoothing with projection back onto the input, and keeps sharp features exactly:
// feature edges (dihedral angle above a threshold) are never flipped, vertices on a feature line
// only slide along it and are projected onto the input's own feature polyline, and corners
// (vertices where the number of feature edges is not 2, or where a feature line turns sharply)
// never move and are never removed.
#pragma once

#include "TriangleMesh.h"

#include <string>

namespace polycube
{

/// Parameters of RemeshSurface().
struct RemeshOptions
{
  /// Target edge length L. 0 selects it automatically: the smaller of the input's mean edge
  /// length and bounding-box diagonal / 50 (a fine input keeps its density, a coarse CAD
  /// export is refined to about 50 edges across its diagonal).
  double targetEdgeLength = 0.0;
  /// Angle in degrees between the normals of two adjacent input triangles above which their
  /// common edge is a sharp feature. Must lie in (0, 180).
  double featureAngleDegrees = 40.0;
  /// Feature chains with a free end (a vertex with a single feature edge) that are shorter
  /// than this many target edge lengths are dropped before remeshing: on scanned or organic
  /// surfaces they are noise, and their fixed ends would force needle triangles. 0 keeps all.
  double pruneFeatureLength = 1.0;
  /// Number of split / collapse / flip / smooth rounds (0 keeps the input, useful for checks).
  int iterations = 5;
  /// Collapse edges shorter than 4/5 L. Off gives a cheaper refine-only mode (split, flip,
  /// smooth) that never removes an input vertex.
  bool collapseShortEdges = true;
  /// The run fails rather than exceeding this many output triangles (estimated beforehand from
  /// the surface area and L), so a tiny L cannot exhaust memory.
  int maxTriangles = 5000000;
};

/// Outcome and statistics of RemeshSurface().
struct RemeshResult
{
  /// False when the input or the options were rejected or the result failed validation;
  /// the output mesh is then left empty.
  bool ok = false;
  /// Empty on success, otherwise a sentence saying what went wrong.
  std::string message;
  /// The target edge length actually used (after the automatic choice).
  double targetEdgeLength = 0.0;
  int inputTriangles = 0;
  int outputTriangles = 0;
  /// Feature edges and corner vertices of the output (they match the input's feature graph).
  int featureEdges = 0;
  int cornerVertices = 0;
  /// Smallest interior angle of any output triangle, in degrees.
  double minAngleDegrees = 0.0;
  double meanEdgeLength = 0.0;
  /// Largest distance of an output vertex to the input surface.
  double maxDistanceToInput = 0.0;
};

/// The edge length of equilateral triangles that tile `area` about `triangles` times (the target
/// edge length of a remeshing to that many triangles).
double EdgeLengthForTriangles(double area, int triangles);

/// Remeshes `input` (closed, 2-manifold, consistently oriented, adjacency built) into `output`
/// (closed, 2-manifold, same genus and orientation, adjacency built, no degenerate triangle).
RemeshResult RemeshSurface(const TriangleMesh& input, const RemeshOptions& options, TriangleMesh& output);

} // namespace polycube
