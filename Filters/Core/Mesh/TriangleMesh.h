// TriangleMesh: a compact, VTK-free triangle surface with edge and vertex adjacency.
//
// The points and triangles are plain vectors; BuildAdjacency() derives the unique undirected
// edges, the triangles around each edge, each triangle's neighbour across each of its edges and
// the triangles around each vertex (compressed rows) and the shells. Every stage of the pipeline works on it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry> // cross products are used with Vec3 throughout

#include <array>
#include <cstdint>
#include <vector>

namespace polycube
{

using Vec3 = Eigen::Vector3d;
using Triangle = std::array<int, 3>;

class TriangleMesh
{
public:
  TriangleMesh() = default;
  TriangleMesh(std::vector<Vec3> points, std::vector<Triangle> triangles);

  /// Replaces the geometry and clears the adjacency (call BuildAdjacency() again).
  void SetGeometry(std::vector<Vec3> points, std::vector<Triangle> triangles);

  /// Derives edges and adjacency. Works on any input, including non-manifold and open ones;
  /// triangles with an out-of-range vertex index must be rejected before (see MeshValidator).
  void BuildAdjacency();
  bool HasAdjacency() const { return this->adjacencyBuilt; }

  int NumberOfPoints() const { return static_cast<int>(this->points.size()); }
  int NumberOfTriangles() const { return static_cast<int>(this->triangles.size()); }
  int NumberOfEdges() const { return static_cast<int>(this->edgeVertices.size()); }

  const std::vector<Vec3>& Points() const { return this->points; }
  std::vector<Vec3>& MutablePoints() { return this->points; }
  const std::vector<Triangle>& Triangles() const { return this->triangles; }
  const Vec3& Point(int v) const { return this->points[v]; }
  const Triangle& Tri(int t) const { return this->triangles[t]; }

  /// Edge k of triangle t joins Tri(t)[k] and Tri(t)[(k+1)%3].
  int TriangleEdge(int t, int k) const { return this->triangleEdges[t][k]; }
  /// Neighbour of t across its edge k, or -1 when that edge is a boundary or non-manifold edge.
  int TriangleNeighbor(int t, int k) const { return this->triangleNeighbors[t][k]; }
  const std::array<int, 3>& TriangleNeighbors(int t) const { return this->triangleNeighbors[t]; }

  /// The two end vertices of edge e, smaller index first.
  const std::array<int, 2>& EdgeVertices(int e) const { return this->edgeVertices[e]; }
  /// Number of triangles that use edge e (2 on a closed manifold).
  int EdgeValence(int e) const { return this->edgeTriangleOffsets[e + 1] - this->edgeTriangleOffsets[e]; }
  /// The i-th triangle around edge e.
  int EdgeTriangle(int e, int i) const { return this->edgeTriangleIds[this->edgeTriangleOffsets[e] + i]; }

  /// Triangles around vertex v, in no particular order.
  int VertexValence(int v) const { return this->vertexTriangleOffsets[v + 1] - this->vertexTriangleOffsets[v]; }
  const int* VertexTrianglesBegin(int v) const { return this->vertexTriangleIds.data() + this->vertexTriangleOffsets[v]; }
  const int* VertexTrianglesEnd(int v) const { return this->vertexTriangleIds.data() + this->vertexTriangleOffsets[v + 1]; }

  /// Shells: the connected components (a solid with cavities has several), each vertex's shell
  /// (-1 for a vertex without triangles) and each shell's V - E + F (2 - 2g when closed).
  int NumberOfShells() const { return static_cast<int>(this->shellEulerCharacteristic.size()); }
  int VertexShell(int v) const { return this->vertexShell[v]; }
  int ShellEulerCharacteristic(int shell) const { return this->shellEulerCharacteristic[shell]; }

  /// Index (0..2) of vertex v in triangle t, or -1.
  int LocalIndex(int t, int v) const;

  /// The triangles around vertex v in order, counter-clockwise seen from outside (triangle
  /// (v, a, b) is followed by the one across its edge (b, v)), with v's local index in each.
  /// True when they close into a disk around v; false (the fan walked so far in the vectors)
  /// at a boundary or non-manifold vertex. The vectors are cleared first, so they can be reused.
  bool OrderedFan(int v, std::vector<int>& fanTriangles, std::vector<int>& fanLocal) const;

  /// Unit normal (zero for a degenerate triangle), area and centroid.
  Vec3 TriangleNormal(int t) const;
  Vec3 TriangleAreaVector(int t) const; // (b - a) x (c - a) / 2
  double TriangleArea(int t) const;
  Vec3 TriangleCentroid(int t) const;
  /// Interior angle of triangle t at its local corner k.
  double CornerAngle(int t, int k) const;
  double EdgeLength(int e) const;
  double MeanEdgeLength() const;
  /// Signed enclosed volume (positive when a closed surface is oriented outward).
  double SignedVolume() const;
  /// Length of the bounding-box diagonal.
  double BoundingBoxDiagonal() const;

  /// Reverses the orientation of every triangle (adjacency stays valid).
  void FlipOrientation();

private:
  void BuildShells();

  std::vector<Vec3> points;
  std::vector<Triangle> triangles;

  bool adjacencyBuilt = false;
  std::vector<std::array<int, 3>> triangleEdges;
  std::vector<std::array<int, 3>> triangleNeighbors;
  std::vector<std::array<int, 2>> edgeVertices;
  std::vector<int> edgeTriangleOffsets;
  std::vector<int> edgeTriangleIds;
  std::vector<int> vertexTriangleOffsets;
  std::vector<int> vertexTriangleIds;
  std::vector<int> vertexShell;
  std::vector<int> shellEulerCharacteristic;
};

} // namespace polycube
