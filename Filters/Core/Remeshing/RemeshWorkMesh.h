// RemeshWorkMesh: the mesh being remeshed (internal to the remeshing stage).
//
// A corner table: corner h = 3 t + k of triangle t holds vertex V[h] and starts the half-edge
// V[h] -> V[Next(h)]; O[h] is the opposite half-edge. Vertices are Regular, Feature (on a
// feature curve of the input, they only slide along it) or Corner (fixed). The passes of
// isotropic remeshing work on it: split, collapse and flip with the checks that keep the mesh
// a valid, feature-preserving triangulation (RemeshWorkMesh.cpp), and tangential smoothing with
// projection onto the input (RemeshSmoothing.cpp). Removed elements are only marked dead;
// CopyTo compacts them away.
#pragma once

#include "RemeshInputSurface.h"
#include "TriangleMesh.h"

#include <Eigen/Geometry>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace polycube
{
namespace remeshing
{

/// Shape quality 4 sqrt(3) area / (sum of squared edge lengths): 1 for an equilateral triangle,
/// 0 for a degenerate one. Scale-free, so thresholds on it do not depend on L.
inline double TriangleQuality(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const double area2 = (b - a).cross(c - a).norm(); // twice the area
  const double sum = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  return sum > 0 ? 2.0 * std::sqrt(3.0) * area2 / sum : 0.0;
}

class WorkMesh
{
public:
  enum VertexKind : char
  {
    Regular = 0,
    Feature = 1,
    Corner = 2
  };

  /// Copies `input` (its features detected in `inputSurface`); returns false with a message
  /// when the input is not a closed, oriented 2-manifold.
  bool Build(const TriangleMesh& input, const InputSurface& inputSurface, std::string& message);

  /// Splits the edges longer than `high` at their midpoints, longest first, until none is left
  /// (splits create new long edges when an input triangle is much longer than L).
  void SplitLongEdges(double high);
  /// Collapses the edges shorter than `low` where CollapseAllowed permits it (no edge longer
  /// than `high` appears).
  void CollapseShortEdges(double low, double high);
  /// Up to 3 passes of flips that bring the valences nearer their targets, bending the surface
  /// by no more than the angle of `minNormalCos` unless it was bent that much already.
  void FlipTowardTargetValences(double minNormalCos);
  /// Up to 10 passes of flips that raise the smallest angle of a pair (on a plane this
  /// converges to the Delaunay triangulation, which maximises the minimum angle), with the same
  /// bending bound.
  void FlipTowardLargerAngles(double minNormalCos);
  /// Moves every non-corner vertex towards the area-weighted centroid of its one-ring, within
  /// its tangent plane (or along its feature line), and projects it back onto the input.
  void SmoothAndProject();

  /// The live vertices and triangles into `output`, adjacency built.
  void CopyTo(TriangleMesh& output) const;
  /// Live feature edges and corner vertices.
  int CountFeatureEdges() const;
  int CountCorners() const;

private:
  static int Next(int h) { return h % 3 == 2 ? h - 2 : h + 1; }
  static int Prev(int h) { return h % 3 == 0 ? h + 2 : h - 1; }
  int From(int h) const { return this->V[h]; }
  int To(int h) const { return this->V[Next(h)]; }
  int NumberOfTriangles() const { return static_cast<int>(this->V.size() / 3); }
  int NumberOfVertices() const { return static_cast<int>(this->P.size()); }
  bool IsFeatureEdge(int h) const { return this->halfEdgeCurve[h] >= 0; }
  double Length(int h) const { return (this->P[this->From(h)] - this->P[this->To(h)]).norm(); }
  /// Next outgoing half-edge around the start vertex of h.
  int RotateOutgoing(int h) const { return Next(this->O[h]); }
  /// Twice the area times the unit normal of triangle t.
  Vec3 Normal(int t) const
  {
    const Vec3& a = this->P[this->V[3 * t]];
    return (this->P[this->V[3 * t + 1]] - a).cross(this->P[this->V[3 * t + 2]] - a);
  }

  int AddVertex(const Vec3& p);
  int AddTriangle(int a, int b, int c, int patch);
  void Link(int h, int g);

  /// Splits the edge of half-edge h at its midpoint.
  void Split(int h);
  /// Flips the edge of half-edge h: triangles (a, b, c), (b, a, d) become (a, d, c), (d, b, c).
  void Flip(int h);
  /// Collapses half-edge h = (v -> w): v disappears, w keeps its position.
  void Collapse(int h);

  /// May v be removed by collapsing it along half-edge h (v -> w)?
  bool MayRemove(int h) const;
  /// Checks every condition for collapsing h = (v -> w) into w's position.
  bool CollapseAllowed(int h, double high, std::vector<int>& mark, int& stamp) const;
  /// Valence excess, summed over the four vertices of the flip of h, before and after.
  bool FlipImprovesValence(int h) const;
  /// Geometric and topological conditions for flipping h (the triangles stay valid).
  bool FlipAllowed(int h, double minNormalCos) const;
  /// Would flipping h raise the smallest angle of its two triangles? (final polishing pass)
  bool FlipImprovesMinAngle(int h) const;
  /// Up to `passes` passes over the edges, flipping those that `improves` and FlipAllowed
  /// accept, until a pass flips nothing.
  template <typename Improves>
  void FlipPasses(int passes, double minNormalCos, Improves improves);

  /// Closest point on the input for vertex v: its feature curve, or its patch.
  Vec3 Project(int v, const Vec3& q) const;
  /// Would moving v to q keep every triangle around v oriented and not degenerate?
  bool MoveKeepsTriangles(int v, const std::vector<int>& ring, const Vec3& q) const;

  std::vector<Vec3> P;
  std::vector<char> kind;
  std::vector<int> vertexCurve; // curve of a Feature vertex, else -1
  std::vector<int> vertexHalfEdge; // one outgoing half-edge
  std::vector<int> valence;
  std::vector<int> targetValence;
  std::vector<char> vertexDead;

  std::vector<int> V;
  std::vector<int> O;
  std::vector<int> halfEdgeCurve; // curve of a feature edge (same on both halves), else -1
  std::vector<int> trianglePatch;
  std::vector<char> triangleDead;

  const InputSurface* surface = nullptr;

  // Buffers of the passes, kept between rounds.
  std::vector<std::pair<double, int>> splitCandidates;
  std::vector<int> collapseMark;
  int collapseStamp = 0;
};

} // namespace remeshing
} // namespace polycube
