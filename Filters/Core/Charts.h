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

} // namespace polycube
