#include "TriangleMesh.h"

#include "UnionFind.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace polycube
{

TriangleMesh::TriangleMesh(std::vector<Vec3> pts, std::vector<Triangle> tris)
{
  this->SetGeometry(std::move(pts), std::move(tris));
}

void TriangleMesh::SetGeometry(std::vector<Vec3> pts, std::vector<Triangle> tris)
{
  this->points = std::move(pts);
  this->triangles = std::move(tris);
  this->adjacencyBuilt = false;
  this->triangleEdges.clear();
  this->triangleNeighbors.clear();
  this->edgeVertices.clear();
  this->edgeTriangleOffsets.clear();
  this->edgeTriangleIds.clear();
  this->vertexTriangleOffsets.clear();
  this->vertexShell.clear();
  this->shellEulerCharacteristic.clear();
  this->vertexTriangleIds.clear();
}

void TriangleMesh::BuildAdjacency()
{
  const int nt = this->NumberOfTriangles();
  const int nv = this->NumberOfPoints();

  // Vertex -> triangles, compressed rows.
  this->vertexTriangleOffsets.assign(nv + 1, 0);
  for (const Triangle& tri : this->triangles)
  {
    for (int v : tri)
    {
      ++this->vertexTriangleOffsets[v + 1];
    }
  }
  std::partial_sum(this->vertexTriangleOffsets.begin(), this->vertexTriangleOffsets.end(),
    this->vertexTriangleOffsets.begin());
  this->vertexTriangleIds.assign(this->vertexTriangleOffsets[nv], 0);
  {
    std::vector<int> fill(this->vertexTriangleOffsets.begin(), this->vertexTriangleOffsets.end() - 1);
    for (int t = 0; t < nt; ++t)
    {
      for (int v : this->triangles[t])
      {
        this->vertexTriangleIds[fill[v]++] = t;
      }
    }
  }

  // Unique edges: sort the 3*nt half-edges by (min, max) vertex; equal keys share an edge.
  struct HalfEdge
  {
    int a, b, triangle, local;
  };
  std::vector<HalfEdge> halfEdges;
  halfEdges.reserve(3 * static_cast<size_t>(nt));
  for (int t = 0; t < nt; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      int a = this->triangles[t][k];
      int b = this->triangles[t][(k + 1) % 3];
      halfEdges.push_back({ std::min(a, b), std::max(a, b), t, k });
    }
  }
  std::sort(halfEdges.begin(), halfEdges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.triangle < y.triangle);
  });

  this->triangleEdges.assign(nt, { -1, -1, -1 });
  this->triangleNeighbors.assign(nt, { -1, -1, -1 });
  this->edgeVertices.clear();
  this->edgeTriangleOffsets.assign(1, 0);
  this->edgeTriangleIds.clear();
  this->edgeTriangleIds.reserve(halfEdges.size());
  for (size_t i = 0; i < halfEdges.size();)
  {
    size_t j = i;
    while (j < halfEdges.size() && halfEdges[j].a == halfEdges[i].a && halfEdges[j].b == halfEdges[i].b)
    {
      ++j;
    }
    const int e = static_cast<int>(this->edgeVertices.size());
    this->edgeVertices.push_back({ halfEdges[i].a, halfEdges[i].b });
    for (size_t k = i; k < j; ++k)
    {
      this->triangleEdges[halfEdges[k].triangle][halfEdges[k].local] = e;
      this->edgeTriangleIds.push_back(halfEdges[k].triangle);
    }
    this->edgeTriangleOffsets.push_back(static_cast<int>(this->edgeTriangleIds.size()));
    if (j - i == 2)
    {
      const HalfEdge& h0 = halfEdges[i];
      const HalfEdge& h1 = halfEdges[i + 1];
      this->triangleNeighbors[h0.triangle][h0.local] = h1.triangle;
      this->triangleNeighbors[h1.triangle][h1.local] = h0.triangle;
    }
    i = j;
  }
  this->BuildShells();
  this->adjacencyBuilt = true;
}

void TriangleMesh::BuildShells()
{
  // Union-find over the edges; unused vertices keep parent -1 and belong to no shell.
  const int nv = this->NumberOfPoints();
  std::vector<int> parent(nv, -1);
  for (const Triangle& tri : this->triangles)
  {
    for (int v : tri)
    {
      parent[v] = v;
    }
  }
  for (const std::array<int, 2>& ends : this->edgeVertices)
  {
    const int a = FindRoot(parent, ends[0]);
    const int b = FindRoot(parent, ends[1]);
    parent[std::max(a, b)] = std::min(a, b);
  }
  // Number the shells (a root is the smallest vertex of its shell, so it comes first) and sum
  // V - E + F on each.
  std::vector<int>& shell = this->vertexShell;
  std::vector<int>& chi = this->shellEulerCharacteristic;
  shell.assign(nv, -1);
  chi.clear();
  for (int v = 0; v < nv; ++v)
  {
    if (parent[v] >= 0)
    {
      const int root = FindRoot(parent, v);
      if (root == v)
      {
        shell[v] = static_cast<int>(chi.size());
        chi.push_back(0);
      }
      shell[v] = shell[root];
      ++chi[shell[v]];
    }
  }
  for (const std::array<int, 2>& ends : this->edgeVertices)
  {
    --chi[shell[ends[0]]];
  }
  for (const Triangle& tri : this->triangles)
  {
    ++chi[shell[tri[0]]];
  }
}

int TriangleMesh::LocalIndex(int t, int v) const
{
  const Triangle& tri = this->triangles[t];
  return tri[0] == v ? 0 : (tri[1] == v ? 1 : (tri[2] == v ? 2 : -1));
}

bool TriangleMesh::OrderedFan(int v, std::vector<int>& fanTriangles, std::vector<int>& fanLocal) const
{
  fanTriangles.clear();
  fanLocal.clear();
  const int* begin = this->VertexTrianglesBegin(v);
  const int valence = static_cast<int>(this->VertexTrianglesEnd(v) - begin);
  if (valence == 0)
  {
    return false;
  }
  int t = *begin;
  int k = this->LocalIndex(t, v);
  for (int step = 0; step < valence; ++step)
  {
    fanTriangles.push_back(t);
    fanLocal.push_back(k);
    const int n = this->TriangleNeighbor(t, (k + 2) % 3);
    if (n < 0)
    {
      return false;
    }
    if (n == *begin)
    {
      return static_cast<int>(fanTriangles.size()) == valence;
    }
    t = n;
    k = this->LocalIndex(n, v);
    if (k < 0)
    {
      return false;
    }
  }
  return false;
}

Vec3 TriangleMesh::TriangleAreaVector(int t) const
{
  const Triangle& tri = this->triangles[t];
  const Vec3& a = this->points[tri[0]];
  return 0.5 * (this->points[tri[1]] - a).cross(this->points[tri[2]] - a);
}

Vec3 TriangleMesh::TriangleNormal(int t) const
{
  Vec3 n = this->TriangleAreaVector(t);
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

double TriangleMesh::TriangleArea(int t) const
{
  return this->TriangleAreaVector(t).norm();
}

Vec3 TriangleMesh::TriangleCentroid(int t) const
{
  const Triangle& tri = this->triangles[t];
  return (this->points[tri[0]] + this->points[tri[1]] + this->points[tri[2]]) / 3.0;
}

double TriangleMesh::CornerAngle(int t, int k) const
{
  const Triangle& tri = this->triangles[t];
  const Vec3& p = this->points[tri[k]];
  const Vec3 u = this->points[tri[(k + 1) % 3]] - p;
  const Vec3 w = this->points[tri[(k + 2) % 3]] - p;
  // atan2 stays accurate for angles near 0 and pi, unlike acos of the normalised dot.
  return std::atan2(u.cross(w).norm(), u.dot(w));
}

double TriangleMesh::EdgeLength(int e) const
{
  return (this->points[this->edgeVertices[e][0]] - this->points[this->edgeVertices[e][1]]).norm();
}

double TriangleMesh::MeanEdgeLength() const
{
  if (this->edgeVertices.empty())
  {
    return 0.0;
  }
  double sum = 0.0;
  for (int e = 0; e < this->NumberOfEdges(); ++e)
  {
    sum += this->EdgeLength(e);
  }
  return sum / this->NumberOfEdges();
}

double TriangleMesh::SignedVolume() const
{
  double volume = 0.0;
  for (const Triangle& tri : this->triangles)
  {
    volume += this->points[tri[0]].dot(this->points[tri[1]].cross(this->points[tri[2]]));
  }
  return volume / 6.0;
}

double TriangleMesh::BoundingBoxDiagonal() const
{
  if (this->points.empty())
  {
    return 0.0;
  }
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const Vec3& p : this->points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

void TriangleMesh::FlipOrientation()
{
  for (Triangle& tri : this->triangles)
  {
    std::swap(tri[1], tri[2]);
  }
  if (this->adjacencyBuilt)
  {
    // Edge k was (v_k, v_k+1); after the swap the local edges are (0,2),(2,1),(1,0):
    // old edge 2 is new edge 0, old 1 is new 1, old 0 is new 2.
    for (size_t t = 0; t < this->triangles.size(); ++t)
    {
      std::swap(this->triangleEdges[t][0], this->triangleEdges[t][2]);
      std::swap(this->triangleNeighbors[t][0], this->triangleNeighbors[t][2]);
    }
  }
}

} // namespace polycube
