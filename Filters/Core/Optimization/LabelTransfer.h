// LabelTransfer: a labeling carried from one triangulation of a surface to another -- from a
// fine input to the coarse proxy the optimiser searches on, and back.
//
// The charts are what must survive, not the triangles: every target triangle takes the chart of
// the source triangle closest to its centroid; where that cuts a chart into pieces (a few
// triangles on the wrong side of a boundary), every piece but the largest joins the neighbouring
// chart it shares the longest boundary with, so each source chart becomes one target chart.
// Then the boundaries are re-solved by the labeling energy's local graph cut in a narrow band,
// each band triangle choosing only among the labels already within its rings, so the boundaries
// follow the target's own triangles and normals without a chart appearing there. With
// keepChartsApart (a result carried back), two charts of one label that touch on the target are
// parted again by the chart between them on the source. Last, at each V5 corner the largest
// (concave) sector goes to the chart that has it on the source, and triangles the map would
// flatten are relabeled to the plane they lie on.
#pragma once

#include "TriangleMesh.h"

#include <vector>

namespace polycube
{

struct RealisabilityReport;

/// Relabels each triangle the map would flatten (its three vertices on one plane set of another
/// axis, `report` from RealisabilityChecker) to that plane's axis, the side most of its
/// neighbours of that axis have.
void RelabelFlattenedTriangles(const TriangleMesh& mesh, const RealisabilityReport& report, std::vector<int>& labels);

/// For every triangle of `to`, the value of the triangle of `from` closest to its centroid.
std::vector<int> TransferByClosestTriangle(
  const TriangleMesh& from, const std::vector<int>& values, const TriangleMesh& to);

struct LabelTransferOptions
{
  /// Labeling-energy weights of the boundary re-solve (give those of the labeling).
  double fidelity = 3.0;
  double compactness = 1.0;
  /// Width of the re-solved band on each side of a chart boundary, in triangle rings; 0 keeps
  /// the transferred boundaries as they are.
  int bandRings = 2;
  /// Then, at every V5 corner of three charts, give the largest sector to the chart that has it
  /// at the nearest source V5 corner of the same charts (the validity theorem's T3 sector of a
  /// V5 corner is its largest one, an angle the target's fan would otherwise decide).
  bool matchCorners = true;
  /// Keep every source chart apart from the other charts of its label: where two of them touch
  /// on the target (the chart between them thinner there than the target's triangles, or thinned
  /// by the re-solve), the triangles of the touching edges join the chart that separates them on
  /// the source, so the target has the source's charts and corners. Off by default: a start
  /// labeling carried to the proxy need not keep its slivers; a result carried back must.
  bool keepChartsApart = false;
  /// Rounds of relabeling triangles the map would flatten (RelabelFlattenedTriangles); 0: none.
  int flattenedRounds = 3;
};

struct LabelTransferResult
{
  /// The target's labeling with the re-solved boundaries, and without the re-solve.
  std::vector<int> labels;
  std::vector<int> unsmoothedLabels;
  /// Pieces of a chart cut off from its largest piece and given to a neighbour.
  int absorbedPieces = 0;
  /// Triangles the boundary re-solve relabeled.
  int smoothedTriangles = 0;
  /// Triangles relabeled where two source charts of one label touched (SeparateMergedCharts).
  int separatedTriangles = 0;
  /// Triangles relabeled to match the source's largest corner sectors.
  int cornerTriangles = 0;
  /// Flattened triangles relabeled (counted once per round).
  int flattenedRelabeled = 0;
};

/// The labeling of `target` with the charts of `sourceLabels` on `source` (both closed
/// triangulations of the same surface, adjacency built).
LabelTransferResult TransferLabeling(const TriangleMesh& source, const std::vector<int>& sourceLabels,
  const TriangleMesh& target, const LabelTransferOptions& options);

} // namespace polycube
