#include "HexBoundaryStructure.h"

#include "Labels.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>

namespace polycube
{

namespace
{
// Sorted unique neighbour lists from edge pairs.
void BuildNeighbours(int n, std::vector<std::array<int, 2>>& edges, VertexAdjacency& adjacency)
{
  std::vector<int>& offsets = adjacency.offsets;
  std::vector<int>& ids = adjacency.ids;
  for (auto& e : edges)
  {
    if (e[0] > e[1]) std::swap(e[0], e[1]);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  offsets.assign(n + 1, 0);
  for (const auto& e : edges)
  {
    ++offsets[e[0] + 1];
    ++offsets[e[1] + 1];
  }
  for (int v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
  ids.resize(offsets[n]);
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for (const auto& e : edges)
  {
    ids[fill[e[0]]++] = e[1];
    ids[fill[e[1]]++] = e[0];
  }
}

// Vertex -> the elements (hexes or quads) that contain it, in element order.
template <typename Element>
void BuildElementsAround(int n, const std::vector<Element>& elements, VertexAdjacency& adjacency)
{
  std::vector<int>& offsets = adjacency.offsets;
  offsets.assign(n + 1, 0);
  for (const Element& element : elements)
    for (int v : element) ++offsets[v + 1];
  for (int v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
  adjacency.ids.resize(offsets[n]);
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for (size_t i = 0; i < elements.size(); ++i)
    for (int v : elements[i]) adjacency.ids[fill[v]++] = static_cast<int>(i);
}
} // namespace

HexBoundaryStructure::HexBoundaryStructure(const HexMesh& mesh)
{
  this->LabelQuads(mesh);
  this->BuildEdgeNeighbours(mesh);
  this->ClassifyVertices();
  this->BuildIncidence(mesh);
}

std::vector<int> BoundaryQuadLabels(const HexMesh& mesh, const std::vector<Quad>& quads)
{
  const bool hasPolycube = mesh.polycubePoints.size() == mesh.points.size();
  const std::vector<Eigen::Vector3d>& p = hasPolycube ? mesh.polycubePoints : mesh.points;
  std::vector<int> labels(quads.size(), 0);
  for (size_t i = 0; i < quads.size(); ++i)
  {
    const Quad& q = quads[i];
    const Eigen::Vector3d normal = (p[q[2]] - p[q[0]]).cross(p[q[3]] - p[q[1]]);
    labels[i] = normal.squaredNorm() > 0.0 ? ClosestLabel(normal) : 0;
  }
  return labels;
}

void HexBoundaryStructure::LabelQuads(const HexMesh& mesh)
{
  this->quads = mesh.BoundaryQuads();
  this->quadLabel = BoundaryQuadLabels(mesh, this->quads);
  this->kind.assign(mesh.NumberOfPoints(), HexVertexKind::Interior);
  for (const Quad& q : this->quads)
  {
    for (int v : q) this->kind[v] = HexVertexKind::Face;
  }
}

void HexBoundaryStructure::BuildEdgeNeighbours(const HexMesh& mesh)
{
  // Boundary edges with their two quad labels; crease edges join quads of different labels.
  std::map<std::array<int, 2>, std::array<int, 2>> edgeLabels;
  for (size_t i = 0; i < this->quads.size(); ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      std::array<int, 2> e = { this->quads[i][k], this->quads[i][(k + 1) % 4] };
      if (e[0] > e[1]) std::swap(e[0], e[1]);
      auto it = edgeLabels.find(e);
      if (it == edgeLabels.end())
        edgeLabels.emplace(e, std::array<int, 2>{ this->quadLabel[i], -1 });
      else
        it->second[1] = this->quadLabel[i];
    }
  }
  std::vector<std::array<int, 2>> hexEdges, boundaryEdges, creaseEdges;
  for (const Hex& h : mesh.hexes)
    for (const auto& e : HexMesh::EdgeCorners) hexEdges.push_back({ h[e[0]], h[e[1]] });
  for (const auto& [e, l] : edgeLabels)
  {
    boundaryEdges.push_back(e);
    if (l[0] != l[1]) creaseEdges.push_back(e);
  }
  const int n = mesh.NumberOfPoints();
  BuildNeighbours(n, hexEdges, this->hexNeighbours);
  BuildNeighbours(n, boundaryEdges, this->boundaryNeighbours);
  BuildNeighbours(n, creaseEdges, this->creaseNeighbours);
}

void HexBoundaryStructure::ClassifyVertices()
{
  const int n = static_cast<int>(this->kind.size());
  std::vector<std::array<int, 6>> labelCount(n, std::array<int, 6>{});
  for (size_t i = 0; i < this->quads.size(); ++i)
    for (int v : this->quads[i]) ++labelCount[v][this->quadLabel[i]];
  this->faceLabel.assign(n, -1);
  for (int v = 0; v < n; ++v)
  {
    if (this->kind[v] == HexVertexKind::Interior) continue;
    int distinct = 0;
    for (int l = 0; l < 6; ++l)
    {
      if (labelCount[v][l] > 0)
      {
        ++distinct;
        this->faceLabel[v] = l;
      }
    }
    if (distinct >= 3 || (distinct == 2 && this->creaseNeighbours.Count(v) != 2))
      this->kind[v] = HexVertexKind::Corner;
    else if (distinct == 2)
      this->kind[v] = HexVertexKind::Crease;
    this->faceVertices += this->kind[v] == HexVertexKind::Face;
    this->creaseVertices += this->kind[v] == HexVertexKind::Crease;
    this->cornerVertices += this->kind[v] == HexVertexKind::Corner;
  }
  this->interiorVertices = n - this->faceVertices - this->creaseVertices - this->cornerVertices;
}

void HexBoundaryStructure::BuildIncidence(const HexMesh& mesh)
{
  const int n = mesh.NumberOfPoints();
  BuildElementsAround(n, mesh.hexes, this->incidentHexes);
  BuildElementsAround(n, this->quads, this->vertexQuads);
}

} // namespace polycube
