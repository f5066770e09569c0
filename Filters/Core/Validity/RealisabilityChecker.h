// RealisabilityChecker: the cheap rejection rules of PolycubeDeformation::Map, counted.
//
// A labeling can be valid by the validity theorem (its polycube exists as an immersion, the
// "expanded solvable space" even allows opposite labels side by side) and still be one the
// volumetric map rejects before solving. The map rejects through this checker, and its plane
// sets (GetPlaneSets) are the map's variable sharing. The map needs:
//  - all six labels present;
//  - no mesh edge between opposite labels (+X next to -X would fold the surface flat there);
//  - every chart bordering charts of both other axes (else its polygon has edges in one
//    direction only and collapses);
//  - no triangle whose three vertices lie on one plane of another axis than its own: per axis
//    d, the vertices of all triangles of axis d are merged (disjoint set) into plane sets, and
//    such a triangle would be flattened to a segment.
//  - no polycube edge that turns back: a chain of chart-boundary edges between two corners must
//    become a straight segment along the axis neither chart fixes, so where the original curve
//    retreats along that axis (a hairpin, typically beside a corner) by more than
//    max(2 mean edge lengths, 0.5 % of the bounding-box diagonal) the map has to fold or crush
//    the charts beside it. (Small retreats, a fraction of an edge on organic models, are what
//    the map straightens itself.) These are looked for only with SetReportTurningBoundaries
//    (off by default: the I-GA evaluates thousands of labelings and does not use them) and are
//    reported for diagnosis (the deformation names them when it fails), not part of Total():
//    the I-GA's mutations cannot always remove one without losing validity (TurningBoundaryRepair
//    grows the chart beside the hairpin instead).
// The checker counts each kind and lists where it occurs, so the I-GA can penalise and target
// them and the VTK layer can report them. Buffers are kept between calls.
#pragma once

#include "Charts.h"
#include "TriangleMesh.h"

#include <array>
#include <vector>

namespace polycube
{

struct RealisabilityReport
{
  /// Labels 0..5 that no triangle has.
  int missingLabels = 0;
  /// Mesh edges between two triangles of opposite labels.
  int oppositeEdges = 0;
  /// Charts that do not border charts of both axes other than their own.
  int chartsMissingAxis = 0;
  /// Triangles whose three vertices lie in one plane set of an axis other than their own.
  int flattenedTriangles = 0;
  /// Triangles whose label is outside 0..5 (or missing from a too-short label vector).
  int invalidLabels = 0;
  /// Polycube edges (chart-boundary chains) that turn back along their axis (see above; only
  /// with RealisabilityChecker::SetReportTurningBoundaries).
  int turningBoundaries = 0;

  /// Where: labels, mesh edge ids, chart ids (in `charts`), triangle ids; all in increasing
  /// order.
  std::vector<int> missingLabelIds;
  std::vector<int> oppositeEdgeIds;
  std::vector<int> chartsMissingAxisIds;
  std::vector<int> flattenedTriangleIds;
  /// Per entry of flattenedTriangleIds: the axis of the plane set holding its three vertices.
  std::vector<int> flattenedTriangleAxis;
  /// Per turning boundary: its two charts, the vertex where it has retreated furthest, and the
  /// retreat (model units).
  std::vector<std::array<int, 2>> turningCharts;
  std::vector<int> turningVertexIds;
  std::vector<double> turningRetreat;
  /// Over every polycube edge, turning or not: the largest retreat and the sum of the retreats
  /// (model units; with SetReportTurningBoundaries). How far a labeling is from edges that run
  /// one way, below the reporting threshold too.
  double maximumRetreat = 0.0;
  double retreatSum = 0.0;
  /// The charts of the labeling.
  ChartSet charts;

  /// Sum of the five counts above (turning boundaries are reported, not counted: see below).
  int Total() const
  {
    return this->missingLabels + this->oppositeEdges + this->chartsMissingAxis + this->flattenedTriangles +
      this->invalidLabels;
  }
  /// True when PolycubeDeformation::Map passes all its cheap checks on this labeling.
  bool IsRealisable() const { return this->Total() == 0; }
};

class RealisabilityChecker
{
public:
  /// Counts the defects of a labeling (one label per triangle) on a closed manifold mesh with
  /// its adjacency built. The report is owned by the checker and overwritten by the next call.
  const RealisabilityReport& Evaluate(const TriangleMesh& mesh, const std::vector<int>& labels);

  /// The same with the charts of `labels` already computed (e.g. ValidityReport::charts), which
  /// saves the chart flood fill; `charts` must belong to `labels`.
  const RealisabilityReport& Evaluate(const TriangleMesh& mesh, const std::vector<int>& labels, const ChartSet& charts);

  /// Only the flattened triangles (what the I-GA's repair rounds need, without the chart
  /// neighbour and label checks): the report's charts and flattened-triangle fields are set,
  /// its other counts are 0. Returns flattenedTriangles.
  int CountFlattenedTriangles(const TriangleMesh& mesh, const std::vector<int>& labels);

  /// The report of the last Evaluate() call.
  const RealisabilityReport& GetReport() const { return this->report; }

  /// The plane sets of the last Evaluate() call: per axis d and vertex, the set of vertices
  /// that share their d-coordinate in the polycube (the vertices of charts of axis d, merged
  /// across shared vertices), named by one of its charts (an id in report.charts); -1 for a
  /// vertex on no chart of axis d.
  const std::array<std::vector<int>, 3>& GetPlaneSets() const { return this->planeSets; }

  /// Also trace the chart-boundary chains and report those that turn back (turningBoundaries
  /// and its lists; default off, they then stay 0 and empty).
  void SetReportTurningBoundaries(bool on) { this->reportTurningBoundaries = on; }
  bool GetReportTurningBoundaries() const { return this->reportTurningBoundaries; }

private:
  const RealisabilityReport& Run(const TriangleMesh& mesh, const std::vector<int>& labels, const ChartSet* charts);
  /// Zeroes the counts and empties the lists of the report.
  void ClearReport();
  /// `input` when it has one label 0..5 per triangle; else a copy in labelBuffer with every
  /// missing or out-of-range label set to -1.
  const std::vector<int>& CleanLabels(int numberOfTriangles, const std::vector<int>& input);
  /// Invalid and missing labels.
  void CountLabels(const std::vector<int>& labels);
  /// Opposite labels across an edge, and charts not bordering both other axes (report.charts
  /// computed).
  void CheckChartNeighbours(const TriangleMesh& mesh, const std::vector<int>& labels);
  /// planeSets from report.charts.
  void BuildPlaneSets(const TriangleMesh& mesh, const std::vector<int>& labels);
  /// Triangles with all three vertices in one plane set of another axis (planeSets built).
  void FindFlattenedTriangles(const TriangleMesh& mesh, const std::vector<int>& labels);
  /// Polycube edges that turn back along their axis, and the retreat figures.
  void FindTurningBoundaries(const TriangleMesh& mesh);

  RealisabilityReport report;
  std::vector<int> labelBuffer;
  // Plane sets are unions of same-axis charts that share a vertex: a disjoint set over charts
  // (chartParent), and per axis and vertex the representative chart of its set (-1: none).
  std::vector<int> chartParent;
  std::array<std::vector<int>, 3> planeSets;
  std::vector<unsigned char> chartAxes;
  bool reportTurningBoundaries = false;
};

} // namespace polycube
