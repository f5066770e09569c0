// HexBoundaryStructure: what HexSmoothing reads from a hex mesh before it moves any vertex.
//
// Each boundary quad gets the label of its normal in the polycube (HexMesh::polycubePoints, or
// the points themselves when there are none). A boundary vertex whose quads carry one label is a
// face vertex, two a crease vertex, three or more (or two without exactly two crease neighbours)
// a corner. Crease edges are boundary edges between quads of different labels. The neighbour
// lists over hex, boundary and crease edges, the hexes around each vertex and the boundary quads
// around each vertex are flat offset/id arrays (CSR).
#pragma once

#include "HexMesh.h"

#include <array>
#include <vector>

namespace polycube
{

enum class HexVertexKind : char
{
  Interior = 0,
  Face = 1,
  Crease = 2,
  Corner = 3
};

/// Per vertex v, the ids offsets[v] .. offsets[v + 1] - 1 of `ids`.
struct VertexAdjacency
{
  std::vector<int> offsets;
  std::vector<int> ids;

  int Count(int v) const { return this->offsets[v + 1] - this->offsets[v]; }
};

/// The polycube label (0..5) of each of `quads` (outward boundary quads of `mesh`): that of its
/// normal in the polycube (HexMesh::polycubePoints, or the points themselves when there are
/// none); 0 for a quad without area there.
std::vector<int> BoundaryQuadLabels(const HexMesh& mesh, const std::vector<Quad>& quads);

struct HexBoundaryStructure
{
  explicit HexBoundaryStructure(const HexMesh& mesh);

  /// The boundary quads (HexMesh::BoundaryQuads) and the polycube label (0..5) of each.
  std::vector<Quad> quads;
  std::vector<int> quadLabel;
  /// Per vertex: its kind, and the label of its quads for face vertices (the largest of its
  /// quads' labels for other boundary vertices, -1 for interior vertices).
  std::vector<HexVertexKind> kind;
  std::vector<int> faceLabel;
  /// Sorted neighbours over hex edges, boundary edges and crease edges.
  VertexAdjacency hexNeighbours, boundaryNeighbours, creaseNeighbours;
  /// The hexes (ids into mesh.hexes) and the boundary quads (ids into quads) around each vertex.
  VertexAdjacency incidentHexes, vertexQuads;
  int faceVertices = 0, creaseVertices = 0, cornerVertices = 0, interiorVertices = 0;

  /// The neighbours a Laplacian step of v averages: over hex edges for interior vertices,
  /// boundary edges for face vertices, crease edges for crease (and corner) vertices.
  const VertexAdjacency& SmoothingNeighbours(int v) const
  {
    const HexVertexKind k = this->kind[v];
    return k == HexVertexKind::Interior ? this->hexNeighbours
                                        : (k == HexVertexKind::Face ? this->boundaryNeighbours : this->creaseNeighbours);
  }

private:
  void LabelQuads(const HexMesh& mesh);
  void BuildEdgeNeighbours(const HexMesh& mesh);
  void ClassifyVertices();
  void BuildIncidence(const HexMesh& mesh);
};

} // namespace polycube
