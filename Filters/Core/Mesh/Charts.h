// Charts of a labeling: maximal edge-connected sets of triangles sharing one label.
#pragma once

#include "TriangleMesh.h"

#include <vector>

namespace polycube
{

struct ChartSet
{
  /// Chart id of every triangle (0 .. NumberOfCharts()-1, in order of first triangle).
  std::vector<int> triangleChart;
  /// Label of every chart.
  std::vector<int> chartLabel;
  /// Number of triangles of every chart.
  std::vector<int> chartSize;

  int NumberOfCharts() const { return static_cast<int>(this->chartLabel.size()); }
};

/// Flood-fills charts across manifold edges (mesh adjacency must be built). Labels are not
/// checked: triangles with equal values join, whatever the value.
ChartSet ComputeCharts(const TriangleMesh& mesh, const std::vector<int>& labels);

/// Computes charts into an existing set, reusing its storage (for hot loops such as the I-GA).
void ComputeCharts(const TriangleMesh& mesh, const std::vector<int>& labels, ChartSet& charts);

/// A polycube edge of a labeling: a maximal chain of mesh edges between the same two charts.
/// The polycube puts its vertices, in order, on one segment along `axis` (the axis neither
/// chart's label fixes).
struct ChartBoundaryChain
{
  int chartA = -1, chartB = -1; ///< the two charts, chartA < chartB
  int axis = 0;                 ///< 0..2; -1 when both charts have the same axis
  std::vector<int> vertices;    ///< in order; both ends are corners (3 or more charts)
  std::vector<double> arcFraction; ///< arc length from vertices[0] over the total, 0 .. 1
};

/// Every open chain of chart-boundary edges (closed ones, without a corner, have no segment and
/// are skipped; so are chains of one edge and chains of zero length). The mesh adjacency must
/// be built; `charts` must belong to the mesh.
std::vector<ChartBoundaryChain> TraceChartBoundaryChains(const TriangleMesh& mesh, const ChartSet& charts);

} // namespace polycube
