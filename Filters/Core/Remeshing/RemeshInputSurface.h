// RemeshInputSurface: the remesher's view of its input (internal to the remeshing stage).
//
// Detects the sharp-feature graph of the input: feature edges (dihedral angle above the feature
// angle), corners (vertices where the feature graph branches or ends, or where a feature line
// turns sharply), curves (maximal chains of feature edges through non-corner vertices) and
// patches (regions bounded by feature edges). Answers closest-point queries restricted to one
// patch, on a uniform grid of the input triangles, or to one feature curve.
#pragma once

#include "TriangleMesh.h"

#include <utility>
#include <vector>

namespace polycube
{
namespace remeshing
{

constexpr double Pi = 3.14159265358979323846;

class InputSurface
{
public:
  const TriangleMesh* mesh = nullptr;
  /// Per input edge: curve id, or -1 when the edge is not a feature.
  std::vector<int> edgeCurve;
  /// Per input vertex: true when it is a corner (fixed forever).
  std::vector<char> vertexCorner;
  /// Per input triangle: the patch it belongs to.
  std::vector<int> trianglePatch;
  /// Segments of every feature curve, as (start, end) points.
  std::vector<std::vector<std::pair<Vec3, Vec3>>> curveSegments;
  int featureEdgeCount = 0;

  /// Detects the features of `input` (closed, adjacency built); dangling feature chains shorter
  /// than pruneLength are dropped.
  void Build(const TriangleMesh& input, double featureAngleDegrees, double pruneLength);

  /// Closest point on the input triangles of one patch (any patch when patch < 0).
  Vec3 ClosestOnPatch(const Vec3& p, int patch) const;

  /// Closest point on one feature curve.
  Vec3 ClosestOnCurve(const Vec3& p, int curve) const;

private:
  /// The feature edges at each vertex (compressed rows): those of vertex v are
  /// edgesAt[offsets[v] .. offsets[v + 1]).
  struct FeatureIncidence
  {
    FeatureIncidence(
      const TriangleMesh& input, const std::vector<char>& isFeature, const std::vector<int>& featureDegree);
    std::vector<int> offsets;
    std::vector<int> edgesAt;
  };

  /// Drops feature chains that start at a free end (a vertex with one feature edge) and reach a
  /// branch or another free end within `pruneLength`, repeatedly (a pruned branch can leave a
  /// new free end). Such chains come from noise on scanned or organic surfaces, and their fixed
  /// end vertices would force needle triangles.
  static void PruneDanglingChains(
    const TriangleMesh& input, double pruneLength, std::vector<char>& isFeature, std::vector<int>& featureDegree);
  /// Corners: the feature graph branches or ends there, or the line turns sharply.
  void MarkCorners(const TriangleMesh& input, double cosFeature, const std::vector<int>& featureDegree,
    const FeatureIncidence& incidence);
  /// Curves: maximal chains of feature edges that pass only through non-corner vertices.
  void TraceCurves(const TriangleMesh& input, const std::vector<char>& isFeature, const FeatureIncidence& incidence);
  /// Patches: triangles connected across non-feature edges.
  void FloodPatches(const TriangleMesh& input, const std::vector<char>& isFeature);
  /// A uniform grid over the input; a triangle is stored in every cell its bounding box touches.
  void BuildGrid();

  int CellIndex(const Vec3& p, int axis) const;

  Vec3 lo = Vec3::Zero();
  double cellSize = 1.0;
  int dims[3] = { 1, 1, 1 };
  std::vector<int> cellOffsets;
  std::vector<int> cellTriangles;
  mutable std::vector<int> stamps;
  mutable int stampCounter = 0;
};

} // namespace remeshing
} // namespace polycube
