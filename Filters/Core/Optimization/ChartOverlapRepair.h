// ChartOverlapRepair: finds charts that overlap themselves along their own axis and gives them
// steps.
//
// The map puts every chart on one plane of its label's axis. A chart whose projection onto that
// plane covers the same place twice, at heights far apart (the top of a helical ramp going
// around a cuboid more than once, a hand labelled like the side of the body behind it), is
// flattened onto itself: the solid between its two layers collapses, the map inverts tets or the
// mesh bridges over the part. The theorem's conditions are topological and cannot see it.
//
// Two charts of one axis cross in the same way when one facing up lies above one facing down
// somewhere but reaches below its top elsewhere (two ramps of a tunnel passing over each other):
// both are cut at the middle of the solid between them there.
//
// A step cuts such a chart where its height crosses the middle of its overlapping layers: the
// triangles there take the label of the direction the surface descends in (their normals
// without the chart's axis), so each side of the cut gets a plane of its own and the band
// becomes the riser between them. A cut is kept only when the labeling stays valid by the
// theorem and realisable (a level that crosses the chart where it turns a corner may not be:
// then the next of a few levels between the layers is tried); it is repeated on what still
// overlaps, a few rounds at most.
#pragma once

#include "TriangleMesh.h"

#include <string>
#include <vector>

namespace polycube
{

/// A chart that overlaps itself: two of its triangles, not sharing a vertex, project onto the
/// chart's plane with overlapping interiors, their heights along the chart's axis at least the
/// minimum gap apart. Or two charts that cross (otherChart >= 0): where `chart`, facing +axis,
/// lies above `otherChart`, facing -axis (the solid between them), it reaches at least the
/// minimum gap below the other's highest point, so flattened each onto one plane they may swap.
struct ChartOverlap
{
  int chart = -1;            ///< in ComputeCharts' numbering
  int label = -1;
  int triangles = 0;         ///< the chart's triangles
  int otherChart = -1;       ///< for a crossing: the lower chart, its label and its triangles
  int otherLabel = -1;
  int otherTriangles = 0;
  int overlappingPairs = 0;  ///< triangle pairs that overlap as described
  /// Self-overlap: the largest height difference of such a pair. Crossing: how far the upper
  /// chart reaches below the lower one's highest point. Model units.
  double largestGap = 0.0;
  double level = 0.0;        ///< the height along the axis where a step would cut it first
  /// Where else it may be cut, in the order a repair tries them: quantiles of the pairs' middle
  /// heights (0.5, i.e. `level`, then 0.35, 0.65, 0.2, 0.8, 0.1, 0.9).
  std::vector<double> levels;
  Vec3 where = Vec3::Zero(); ///< a point of the overlap: the centroid of the higher triangle of the widest pair
};

/// Every chart of `labels` that overlaps itself by at least `minimumGap` (model units). The mesh
/// adjacency must be built.
std::vector<ChartOverlap> FindChartOverlaps(const TriangleMesh& mesh, const std::vector<int>& labels, double minimumGap);

/// One line per overlap for messages: "chart 4 (+Y, 1274 triangles) overlaps itself 2.4 apart
/// (0.25 of the diagonal) near (1, 2, 3)".
std::string DescribeChartOverlaps(const std::vector<ChartOverlap>& overlaps, double diagonal);

struct ChartOverlapRepairResult
{
  int overlappingCharts = 0; ///< charts overlapping themselves before the repair
  int rounds = 0;            ///< rounds of steps kept
  int steps = 0;             ///< bands relabelled (risers made) in the rounds kept
  int changedTriangles = 0;
  int remainingCharts = 0;   ///< charts still overlapping themselves after it
  /// Set when some overlapping chart had no level whose step kept the labeling valid and
  /// realisable; the validity energy of the last such step tried.
  bool rejected = false;
  int rejectedValidityEnergy = 0;
};

class ChartOverlapRepair
{
public:
  /// The smallest height difference that counts as an overlap, as a fraction of the bounding-box
  /// diagonal (default 0.02).
  void SetMinimumGapFraction(double f) { this->minimumGapFraction = f; }
  double GetMinimumGapFraction() const { return this->minimumGapFraction; }
  /// Rounds of steps at most (default 4).
  void SetMaximumRounds(int n) { this->maximumRounds = n; }
  int GetMaximumRounds() const { return this->maximumRounds; }

  /// Steps the overlapping charts of `labels` in place (mesh adjacency built). The labeling
  /// should be valid by the theorem; it never becomes invalid or unrealisable. Returns the
  /// number of triangles changed.
  int Repair(const TriangleMesh& mesh, std::vector<int>& labels, ChartOverlapRepairResult* result = nullptr) const;

private:
  double minimumGapFraction = 0.02;
  int maximumRounds = 4;
};

} // namespace polycube
