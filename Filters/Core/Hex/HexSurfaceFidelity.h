// HexSurfaceFidelity: how far the boundary quads of a hex mesh are from the input surface, as
// HexSmoothing's guard and fitting measure it while the vertices move.
//
// The deviation of a boundary quad is the larger of (a) the distance from points of its bilinear
// patch (the 4 x 4 parameter grid without its corners, the centre and the edge midpoints) to the
// surface and (b) the distance to the quad (a fan of four triangles around its centre) of the
// surface samples (vertices and triangle centroids) whose closest quad it is and that were
// farther than a quarter of the tolerance from the boundary at the last assignment. Samples
// closer than that are picked up at the next assignment (Refresh).
//
// Queries are cached so that re-measuring a quad whose corners barely moved costs little: each
// quad keeps its last full patch measurement (reused while its corners stay put) and, per patch
// point, the triangle that was closest at its last query, whose distance bounds the point's from
// above; each sample keeps its last closest fan triangle. Per quad the tracker also keeps an
// upper bound of its deviation: exact after Refresh, raised by the length of every recorded move
// of one of its corners (a corner moving by d moves no point of its quads by more than d), and
// recomputed where a bound above the tolerance would decide a move.
#pragma once

#include "HexBoundaryStructure.h"
#include "HexMesh.h"
#include "TriangleClosestPoint.h"
#include "TriangleMesh.h"

#include <Eigen/Core>

#include <array>
#include <limits>
#include <utility>
#include <vector>

namespace polycube
{

class HexSurfaceFidelity
{
public:
  /// Tracks the boundary quads of `boundary` at the current positions of mesh.points (read at
  /// every query) against `surface`, indexed in `surfaceTree`. Nothing is measured before the
  /// first Refresh.
  HexSurfaceFidelity(const HexMesh& mesh, const HexBoundaryStructure& boundary, const TriangleMesh& surface,
    const TriangleClosestPoint& surfaceTree, double tolerance);

  /// Reassigns the far surface samples to their closest quads and recomputes every quad's
  /// deviation exactly (the bounds become exact).
  void Refresh();

  /// Deviation of quad i; `from`/`to` receive the worst pair (hex point, surface point). Stops
  /// as soon as it exceeds `limit` (the value returned is then a lower bound above the limit).
  /// `decisionOnly`: the caller only asks whether the deviation exceeds `limit`, so a value at
  /// most `limit` may be returned lower than the deviation.
  double QuadDeviation(int i, Eigen::Vector3d* from = nullptr, Eigen::Vector3d* to = nullptr,
    double limit = std::numeric_limits<double>::infinity(), bool decisionOnly = false);

  /// The bound of quad i's deviation.
  double QuadBound(int i) const { return this->bound[i]; }
  /// The largest bound of boundary vertex v's quads.
  double CachedDeviation(int v) const;
  /// Exact deviations of v's quads (stored as their bounds), and their maximum.
  double ExactDeviation(int v);
  /// The deviation of v's quads before a move, for the guard: the bound when it is within the
  /// tolerance (then the allowance is the tolerance either way), else exact.
  double DeviationBefore(int v);
  /// Whether boundary vertex v, moved from `old` to where it is now, keeps the deviation of its
  /// quads within `allowed`, given their deviation `before` the move; short moves need no
  /// distance queries.
  bool WithinDeviation(int v, const Eigen::Vector3d& old, double before, double allowed);
  /// Whether every surface sample whose closest quad was one of v's at the last assignment, far
  /// or not, is within `allowed` of v's quads: the guard for a vertex that may leave a sharp
  /// part of the surface behind, which the near samples alone would show.
  bool SamplesWithin(int v, double allowed) const;
  /// Records the move of boundary vertex v from `old` in the bounds of its quads.
  void RecordMove(int v, const Eigen::Vector3d& old);

  /// The largest deviation of v's quads, their mean into `mean`, and the worst pair (hex point,
  /// surface point) of the quad with the largest one into `gapFrom`/`gapTo` (left as they are
  /// when no quad deviates).
  double LargestDeviation(int v, double& mean, Eigen::Vector3d& gapFrom, Eigen::Vector3d& gapTo);
  /// The fitting score of v's quads at v's current position: their largest deviation (into
  /// `largest`) plus a quarter of their mean (into `score`). False, without the score, as soon as
  /// the position must lose: a quad above `largestAllowed`, or a score that can no longer drop
  /// below `target`. Each quad's measurement stops once it exceeds what the quads before it
  /// leave for it, with a margin far above the rounding, so the decisions are those of the full
  /// computation.
  bool FittingScore(int v, double largestAllowed, double target, double& score, double& largest);

private:
  // A quad's last full measurement of its patch points.
  struct MeasuredPatch
  {
    std::array<Eigen::Vector3d, 4> corners;
    double worst = -1.0; // < 0: none
    Eigen::Vector3d from, to;
  };

  void AssignSamples();
  // Whether no quad around v deviates more than `allowed` (stops at the first).
  bool DeviationWithin(int v, double allowed);
  // Part (a) of QuadDeviation into `worst`; true when it stopped above `limit`.
  bool PatchDeviation(int i, double& worst, Eigen::Vector3d* from, Eigen::Vector3d* to, double limit, bool decisionOnly);
  // Part (b), raising `worst`; stops above `limit`.
  double SampleDeviation(int i, double worst, Eigen::Vector3d* from, Eigen::Vector3d* to, double limit) const;

  const HexMesh& mesh;
  const HexBoundaryStructure& boundary;
  const TriangleClosestPoint& surfaceTree;
  const double tolerance;
  std::vector<Eigen::Vector3d> samples;
  // The far samples per closest quad (CSR over the quads).
  std::vector<int> farOffsets, farSamples;
  // Each sample's closest fan triangle at the last assignment (fan k of quad i is 4 i + k).
  std::vector<int> sampleHint;
  // Every sample per closest quad at the last assignment (CSR over the quads).
  std::vector<int> ownedOffsets, ownedSamples;
  // The patch points (u, v) that the deviation measures, and per quad and point the closest
  // surface triangle at the last query.
  std::vector<std::pair<double, double>> facePoints;
  int pointsPerQuad = 0;
  std::vector<int> pointHint;
  std::vector<MeasuredPatch> measured;
  std::vector<double> bound;
};

} // namespace polycube
