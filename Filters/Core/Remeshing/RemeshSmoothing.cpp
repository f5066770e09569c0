#include "RemeshWorkMesh.h"

namespace polycube
{
namespace remeshing
{

void WorkMesh::SmoothAndProject()
{
  std::vector<int> ring;
  const int nv = this->NumberOfVertices();
  for (int v = 0; v < nv; ++v)
  {
    if (this->vertexDead[v] || this->kind[v] == Corner)
    {
      continue;
    }
    ring.clear();
    Vec3 centroid = Vec3::Zero();
    Vec3 normal = Vec3::Zero();
    double area = 0;
    Vec3 lineTarget = Vec3::Zero();
    int lineNeighbours = 0;
    const int h0 = this->vertexHalfEdge[v];
    int h = h0;
    do
    {
      const int t = h / 3;
      ring.push_back(h);
      const Vec3 n = this->Normal(t);
      const double a = n.norm();
      normal += n;
      area += a;
      centroid += a * (this->P[this->V[3 * t]] + this->P[this->V[3 * t + 1]] + this->P[this->V[3 * t + 2]]) / 3.0;
      if (this->IsFeatureEdge(h))
      {
        lineTarget += this->P[this->To(h)];
        ++lineNeighbours;
      }
      h = this->RotateOutgoing(h);
    } while (h != h0);
    if (area <= 0 || (this->kind[v] == Feature && lineNeighbours != 2))
    {
      continue;
    }
    const Vec3 p = this->P[v];
    Vec3 step;
    if (this->kind[v] == Feature)
    {
      step = lineTarget / lineNeighbours - p;
    }
    else
    {
      centroid /= area;
      const Vec3 n = normal.normalized();
      step = centroid - p;
      step -= n.dot(step) * n;
    }
    // Full step first; shorter ones when the full one would fold a triangle.
    // The last try (no step) only projects; when even that folds a triangle, v stays.
    for (double lambda : { 1.0, 0.5, 0.25, 0.0 })
    {
      const Vec3 q = this->Project(v, p + lambda * step);
      if (this->MoveKeepsTriangles(v, ring, q))
      {
        this->P[v] = q;
        break;
      }
    }
  }
}

Vec3 WorkMesh::Project(int v, const Vec3& q) const
{
  if (this->kind[v] == Feature)
  {
    return this->surface->ClosestOnCurve(q, this->vertexCurve[v]);
  }
  return this->surface->ClosestOnPatch(q, this->trianglePatch[this->vertexHalfEdge[v] / 3]);
}

bool WorkMesh::MoveKeepsTriangles(int v, const std::vector<int>& ring, const Vec3& q) const
{
  const Vec3& p = this->P[v];
  for (int h : ring)
  {
    const Vec3& p1 = this->P[this->To(h)];
    const Vec3& p2 = this->P[this->V[Prev(h)]];
    const Vec3 before = (p1 - p).cross(p2 - p);
    const Vec3 after = (p1 - q).cross(p2 - q);
    const double quality = TriangleQuality(q, p1, p2);
    if (before.dot(after) < 0.5 * before.norm() * after.norm() ||
      (quality < 1e-2 && quality < TriangleQuality(p, p1, p2)))
    {
      return false;
    }
  }
  return true;
}

} // namespace remeshing
} // namespace polycube
