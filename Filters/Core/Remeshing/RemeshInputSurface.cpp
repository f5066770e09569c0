#include "RemeshInputSurface.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace polycube
{
namespace remeshing
{
namespace
{

/// Closest point to p on triangle (a, b, c) (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return a;
  }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
  {
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

Vec3 ClosestPointOnSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0)
  {
    return a;
  }
  const double s = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + s * ab;
}

// The end of feature edge e that is not v.
int OtherEnd(const TriangleMesh& input, int e, int v)
{
  return input.EdgeVertices(e)[0] == v ? input.EdgeVertices(e)[1] : input.EdgeVertices(e)[0];
}

} // namespace

InputSurface::FeatureIncidence::FeatureIncidence(
  const TriangleMesh& input, const std::vector<char>& isFeature, const std::vector<int>& featureDegree)
{
  const int ne = input.NumberOfEdges();
  const int nv = input.NumberOfPoints();
  this->offsets.assign(nv + 1, 0);
  for (int v = 0; v < nv; ++v)
  {
    this->offsets[v + 1] = this->offsets[v] + featureDegree[v];
  }
  this->edgesAt.resize(this->offsets[nv]);
  std::vector<int> fill(this->offsets.begin(), this->offsets.end() - 1);
  for (int e = 0; e < ne; ++e)
  {
    if (isFeature[e])
    {
      this->edgesAt[fill[input.EdgeVertices(e)[0]]++] = e;
      this->edgesAt[fill[input.EdgeVertices(e)[1]]++] = e;
    }
  }
}

void InputSurface::Build(const TriangleMesh& input, double featureAngleDegrees, double pruneLength)
{
  this->mesh = &input;
  const int ne = input.NumberOfEdges();
  const int nv = input.NumberOfPoints();
  const double cosFeature = std::cos(featureAngleDegrees * Pi / 180.0);

  // Feature edges: the normals of the two triangles differ by more than the angle.
  std::vector<char> isFeature(ne, 0);
  std::vector<int> featureDegree(nv, 0);
  for (int e = 0; e < ne; ++e)
  {
    const Vec3 n0 = input.TriangleNormal(input.EdgeTriangle(e, 0));
    const Vec3 n1 = input.TriangleNormal(input.EdgeTriangle(e, 1));
    if (n0.dot(n1) < cosFeature)
    {
      isFeature[e] = 1;
      ++featureDegree[input.EdgeVertices(e)[0]];
      ++featureDegree[input.EdgeVertices(e)[1]];
    }
  }
  if (pruneLength > 0)
  {
    PruneDanglingChains(input, pruneLength, isFeature, featureDegree);
  }
  for (int e = 0; e < ne; ++e)
  {
    this->featureEdgeCount += isFeature[e];
  }
  // Feature edges at each vertex, to walk the curves and to find sharp turns.
  const FeatureIncidence incidence(input, isFeature, featureDegree);
  this->MarkCorners(input, cosFeature, featureDegree, incidence);
  this->TraceCurves(input, isFeature, incidence);
  this->FloodPatches(input, isFeature);
  this->BuildGrid();
}

void InputSurface::PruneDanglingChains(
  const TriangleMesh& input, double pruneLength, std::vector<char>& isFeature, std::vector<int>& featureDegree)
{
  const int nv = input.NumberOfPoints();
  // Incidence of the initial feature edges; pruned ones are skipped by their flag.
  const FeatureIncidence incidence(input, isFeature, featureDegree);
  const std::vector<int>& offsets = incidence.offsets;
  const std::vector<int>& edgesAt = incidence.edgesAt;
  std::vector<int> chain;
  for (bool changed = true; changed;)
  {
    changed = false;
    for (int start = 0; start < nv; ++start)
    {
      if (featureDegree[start] != 1)
      {
        continue;
      }
      chain.clear();
      double length = 0;
      int v = start;
      int previous = -1;
      for (;;)
      {
        int e = -1;
        for (int i = offsets[v]; i < offsets[v + 1]; ++i)
        {
          if (isFeature[edgesAt[i]] && edgesAt[i] != previous)
          {
            e = edgesAt[i];
            break;
          }
        }
        chain.push_back(e);
        length += input.EdgeLength(e);
        v = OtherEnd(input, e, v);
        previous = e;
        if (featureDegree[v] != 2 || length >= pruneLength)
        {
          break;
        }
      }
      if (length < pruneLength)
      {
        for (int e : chain)
        {
          isFeature[e] = 0;
          --featureDegree[input.EdgeVertices(e)[0]];
          --featureDegree[input.EdgeVertices(e)[1]];
        }
        changed = true;
      }
    }
  }
}

void InputSurface::MarkCorners(const TriangleMesh& input, double cosFeature, const std::vector<int>& featureDegree,
  const FeatureIncidence& incidence)
{
  const int nv = input.NumberOfPoints();
  this->vertexCorner.assign(nv, 0);
  for (int v = 0; v < nv; ++v)
  {
    if (featureDegree[v] == 0)
    {
      continue;
    }
    if (featureDegree[v] != 2)
    {
      this->vertexCorner[v] = 1;
      continue;
    }
    const int first = incidence.offsets[v];
    const Vec3 d0 = (input.Point(OtherEnd(input, incidence.edgesAt[first], v)) - input.Point(v)).normalized();
    const Vec3 d1 = (input.Point(OtherEnd(input, incidence.edgesAt[first + 1], v)) - input.Point(v)).normalized();
    // A straight line has d0 . d1 = -1; the turn is the angle between d0 and -d1.
    if (-d0.dot(d1) < cosFeature)
    {
      this->vertexCorner[v] = 1;
    }
  }
}

void InputSurface::TraceCurves(
  const TriangleMesh& input, const std::vector<char>& isFeature, const FeatureIncidence& incidence)
{
  const int ne = input.NumberOfEdges();
  this->edgeCurve.assign(ne, -1);
  for (int e0 = 0; e0 < ne; ++e0)
  {
    if (!isFeature[e0] || this->edgeCurve[e0] >= 0)
    {
      continue;
    }
    const int curve = static_cast<int>(this->curveSegments.size());
    this->curveSegments.emplace_back();
    std::vector<int> stack = { e0 };
    this->edgeCurve[e0] = curve;
    while (!stack.empty())
    {
      const int e = stack.back();
      stack.pop_back();
      this->curveSegments[curve].emplace_back(
        input.Point(input.EdgeVertices(e)[0]), input.Point(input.EdgeVertices(e)[1]));
      for (int end = 0; end < 2; ++end)
      {
        const int v = input.EdgeVertices(e)[end];
        if (this->vertexCorner[v])
        {
          continue;
        }
        for (int i = incidence.offsets[v]; i < incidence.offsets[v + 1]; ++i)
        {
          const int f = incidence.edgesAt[i];
          if (this->edgeCurve[f] < 0)
          {
            this->edgeCurve[f] = curve;
            stack.push_back(f);
          }
        }
      }
    }
  }
}

void InputSurface::FloodPatches(const TriangleMesh& input, const std::vector<char>& isFeature)
{
  const int nt = input.NumberOfTriangles();
  this->trianglePatch.assign(nt, -1);
  int patches = 0;
  for (int t0 = 0; t0 < nt; ++t0)
  {
    if (this->trianglePatch[t0] >= 0)
    {
      continue;
    }
    std::vector<int> stack = { t0 };
    this->trianglePatch[t0] = patches;
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const int n = input.TriangleNeighbor(t, k);
        if (n >= 0 && this->trianglePatch[n] < 0 && !isFeature[input.TriangleEdge(t, k)])
        {
          this->trianglePatch[n] = patches;
          stack.push_back(n);
        }
      }
    }
    ++patches;
  }
}

Vec3 InputSurface::ClosestOnPatch(const Vec3& p, int patch) const
{
  const int cx = this->CellIndex(p, 0), cy = this->CellIndex(p, 1), cz = this->CellIndex(p, 2);
  ++this->stampCounter;
  double best = std::numeric_limits<double>::infinity();
  Vec3 bestPoint = p;
  const int maxR = std::max(this->dims[0], std::max(this->dims[1], this->dims[2]));
  for (int r = 0; r <= maxR; ++r)
  {
    for (int ix = std::max(0, cx - r); ix <= std::min(this->dims[0] - 1, cx + r); ++ix)
    {
      for (int iy = std::max(0, cy - r); iy <= std::min(this->dims[1] - 1, cy + r); ++iy)
      {
        // Only the shell at Chebyshev distance r is new in this round: inside the (x, y)
        // square only its two z layers are.
        const bool inner = std::abs(ix - cx) < r && std::abs(iy - cy) < r;
        const int zStep = inner ? 2 * r : 1;
        for (int iz = inner ? cz - r : std::max(0, cz - r); iz <= std::min(this->dims[2] - 1, cz + r); iz += zStep)
        {
          if (iz < 0)
          {
            continue;
          }
          const int cell = (iz * this->dims[1] + iy) * this->dims[0] + ix;
          for (int i = this->cellOffsets[cell]; i < this->cellOffsets[cell + 1]; ++i)
          {
            const int t = this->cellTriangles[i];
            if (this->stamps[t] == this->stampCounter || (patch >= 0 && this->trianglePatch[t] != patch))
            {
              continue;
            }
            this->stamps[t] = this->stampCounter;
            const Triangle& tri = this->mesh->Tri(t);
            const Vec3 q = ClosestPointOnTriangle(
              p, this->mesh->Point(tri[0]), this->mesh->Point(tri[1]), this->mesh->Point(tri[2]));
            const double d = (q - p).squaredNorm();
            if (d < best)
            {
              best = d;
              bestPoint = q;
            }
          }
        }
      }
    }
    // Every unvisited cell lies beyond a face of the searched box (faces on the grid's
    // border have nothing beyond them).
    double reach = std::numeric_limits<double>::infinity();
    const int c[3] = { cx, cy, cz };
    for (int d = 0; d < 3; ++d)
    {
      if (c[d] - r > 0)
      {
        reach = std::min(reach, p[d] - (this->lo[d] + (c[d] - r) * this->cellSize));
      }
      if (c[d] + r < this->dims[d] - 1)
      {
        reach = std::min(reach, this->lo[d] + (c[d] + r + 1) * this->cellSize - p[d]);
      }
    }
    if (best <= reach * reach || reach == std::numeric_limits<double>::infinity())
    {
      break;
    }
  }
  return bestPoint;
}

Vec3 InputSurface::ClosestOnCurve(const Vec3& p, int curve) const
{
  double best = std::numeric_limits<double>::infinity();
  Vec3 bestPoint = p;
  for (const auto& segment : this->curveSegments[curve])
  {
    const Vec3 q = ClosestPointOnSegment(p, segment.first, segment.second);
    const double d = (q - p).squaredNorm();
    if (d < best)
    {
      best = d;
      bestPoint = q;
    }
  }
  return bestPoint;
}

int InputSurface::CellIndex(const Vec3& p, int axis) const
{
  const int i = static_cast<int>(std::floor((p[axis] - this->lo[axis]) / this->cellSize));
  return std::clamp(i, 0, this->dims[axis] - 1);
}

void InputSurface::BuildGrid()
{
  const TriangleMesh& m = *this->mesh;
  const int nt = m.NumberOfTriangles();
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  this->lo = -hi;
  for (const Vec3& p : m.Points())
  {
    this->lo = this->lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diagonal = (hi - this->lo).norm();
  const Vec3 extent = (hi - this->lo).cwiseMax(Vec3::Constant(1e-3 * diagonal));
  // Cells of about two mean edge lengths hold a few triangles each on a surface; a cap on
  // the number of cells keeps the grid small for inputs with very short edges.
  this->cellSize = std::max(2.0 * m.MeanEdgeLength(), std::cbrt(extent.prod() / 4.0e6));
  for (int d = 0; d < 3; ++d)
  {
    this->dims[d] = std::clamp(static_cast<int>(std::ceil(extent[d] / this->cellSize)), 1, 256);
  }
  // The clamp above may have limited a dimension: grow the cells so the grid covers the box.
  for (int d = 0; d < 3; ++d)
  {
    this->cellSize = std::max(this->cellSize, extent[d] / this->dims[d] * (1 + 1e-9));
  }
  const int cells = this->dims[0] * this->dims[1] * this->dims[2];
  std::vector<std::array<int, 6>> ranges(nt);
  this->cellOffsets.assign(cells + 1, 0);
  for (int t = 0; t < nt; ++t)
  {
    const Triangle& tri = m.Tri(t);
    Vec3 a = m.Point(tri[0]).cwiseMin(m.Point(tri[1])).cwiseMin(m.Point(tri[2]));
    Vec3 b = m.Point(tri[0]).cwiseMax(m.Point(tri[1])).cwiseMax(m.Point(tri[2]));
    for (int d = 0; d < 3; ++d)
    {
      ranges[t][d] = this->CellIndex(a, d);
      ranges[t][3 + d] = this->CellIndex(b, d);
    }
    for (int iz = ranges[t][2]; iz <= ranges[t][5]; ++iz)
      for (int iy = ranges[t][1]; iy <= ranges[t][4]; ++iy)
        for (int ix = ranges[t][0]; ix <= ranges[t][3]; ++ix)
          ++this->cellOffsets[(iz * this->dims[1] + iy) * this->dims[0] + ix + 1];
  }
  for (int c = 0; c < cells; ++c)
  {
    this->cellOffsets[c + 1] += this->cellOffsets[c];
  }
  this->cellTriangles.assign(this->cellOffsets[cells], 0);
  std::vector<int> fill(this->cellOffsets.begin(), this->cellOffsets.end() - 1);
  for (int t = 0; t < nt; ++t)
  {
    for (int iz = ranges[t][2]; iz <= ranges[t][5]; ++iz)
      for (int iy = ranges[t][1]; iy <= ranges[t][4]; ++iy)
        for (int ix = ranges[t][0]; ix <= ranges[t][3]; ++ix)
          this->cellTriangles[fill[(iz * this->dims[1] + iy) * this->dims[0] + ix]++] = t;
  }
  this->stamps.assign(nt, 0);
  this->stampCounter = 0;
}

} // namespace remeshing
} // namespace polycube
