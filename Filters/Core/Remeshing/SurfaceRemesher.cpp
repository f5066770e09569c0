#include "SurfaceRemesher.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

namespace polycube
{
namespace
{

constexpr double Pi = 3.14159265358979323846;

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

/// Shape quality 4 sqrt(3) area / (sum of squared edge lengths): 1 for an equilateral triangle,
/// 0 for a degenerate one. Scale-free, so thresholds on it do not depend on L.
double TriangleQuality(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const double area2 = (b - a).cross(c - a).norm(); // twice the area
  const double sum = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  return sum > 0 ? 2.0 * std::sqrt(3.0) * area2 / sum : 0.0;
}

/// The input surface with its feature graph, and closest-point queries restricted to one
/// patch (a region bounded by feature edges) or one feature curve.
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

  /// Detects the features; dangling feature chains shorter than pruneLength are dropped.
  void Build(const TriangleMesh& input, double featureAngleDegrees, double pruneLength)
  {
    this->mesh = &input;
    const int ne = input.NumberOfEdges();
    const int nv = input.NumberOfPoints();
    const int nt = input.NumberOfTriangles();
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
      this->PruneDanglingChains(input, pruneLength, isFeature, featureDegree);
    }
    for (int e = 0; e < ne; ++e)
    {
      this->featureEdgeCount += isFeature[e];
    }

    // Feature edges at each vertex, to walk the curves and to find sharp turns.
    std::vector<int> featureOffsets(nv + 1, 0);
    for (int v = 0; v < nv; ++v)
    {
      featureOffsets[v + 1] = featureOffsets[v] + featureDegree[v];
    }
    std::vector<int> featureEdgesAt(featureOffsets[nv]);
    {
      std::vector<int> fill(featureOffsets.begin(), featureOffsets.end() - 1);
      for (int e = 0; e < ne; ++e)
      {
        if (isFeature[e])
        {
          featureEdgesAt[fill[input.EdgeVertices(e)[0]]++] = e;
          featureEdgesAt[fill[input.EdgeVertices(e)[1]]++] = e;
        }
      }
    }
    auto otherEnd = [&](int e, int v) {
      return input.EdgeVertices(e)[0] == v ? input.EdgeVertices(e)[1] : input.EdgeVertices(e)[0];
    };

    // Corners: the feature graph branches or ends there, or the line turns sharply.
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
      const Vec3 d0 = (input.Point(otherEnd(featureEdgesAt[featureOffsets[v]], v)) - input.Point(v)).normalized();
      const Vec3 d1 = (input.Point(otherEnd(featureEdgesAt[featureOffsets[v] + 1], v)) - input.Point(v)).normalized();
      // A straight line has d0 . d1 = -1; the turn is the angle between d0 and -d1.
      if (-d0.dot(d1) < cosFeature)
      {
        this->vertexCorner[v] = 1;
      }
    }

    // Curves: maximal chains of feature edges that pass only through non-corner vertices.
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
          for (int i = featureOffsets[v]; i < featureOffsets[v + 1]; ++i)
          {
            const int f = featureEdgesAt[i];
            if (this->edgeCurve[f] < 0)
            {
              this->edgeCurve[f] = curve;
              stack.push_back(f);
            }
          }
        }
      }
    }

    // Patches: triangles connected across non-feature edges.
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

    this->BuildGrid();
  }

  /// Drops feature chains that start at a free end (a vertex with one feature edge) and reach a
  /// branch or another free end within `pruneLength`, repeatedly (a pruned branch can leave a
  /// new free end). Such chains come from noise on scanned or organic surfaces, and their fixed
  /// end vertices would force needle triangles.
  static void PruneDanglingChains(
    const TriangleMesh& input, double pruneLength, std::vector<char>& isFeature, std::vector<int>& featureDegree)
  {
    const int ne = input.NumberOfEdges();
    const int nv = input.NumberOfPoints();
    // Incidence of the initial feature edges; pruned ones are skipped by their flag.
    std::vector<int> offsets(nv + 1, 0);
    for (int v = 0; v < nv; ++v)
    {
      offsets[v + 1] = offsets[v] + featureDegree[v];
    }
    std::vector<int> edgesAt(offsets[nv]);
    std::vector<int> fill(offsets.begin(), offsets.end() - 1);
    for (int e = 0; e < ne; ++e)
    {
      if (isFeature[e])
      {
        edgesAt[fill[input.EdgeVertices(e)[0]]++] = e;
        edgesAt[fill[input.EdgeVertices(e)[1]]++] = e;
      }
    }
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
          v = input.EdgeVertices(e)[0] == v ? input.EdgeVertices(e)[1] : input.EdgeVertices(e)[0];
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

  /// Closest point on the input triangles of one patch (any patch when patch < 0).
  Vec3 ClosestOnPatch(const Vec3& p, int patch) const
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

  /// Closest point on one feature curve.
  Vec3 ClosestOnCurve(const Vec3& p, int curve) const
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

private:
  Vec3 lo = Vec3::Zero();
  double cellSize = 1.0;
  int dims[3] = { 1, 1, 1 };
  std::vector<int> cellOffsets;
  std::vector<int> cellTriangles;
  mutable std::vector<int> stamps;
  mutable int stampCounter = 0;

  int CellIndex(const Vec3& p, int axis) const
  {
    const int i = static_cast<int>(std::floor((p[axis] - this->lo[axis]) / this->cellSize));
    return std::clamp(i, 0, this->dims[axis] - 1);
  }

  // A uniform grid over the input; a triangle is stored in every cell its bounding box touches.
  void BuildGrid()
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
};

/// The mesh being remeshed, as a corner table: corner h = 3 t + k of triangle t holds vertex
/// V[h] and starts the half-edge V[h] -> V[Next(h)]; O[h] is the opposite half-edge.
class WorkMesh
{
public:
  enum VertexKind : char
  {
    Regular = 0,
    Feature = 1,
    Corner = 2
  };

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

  /// Returns false with a message when the input is not a closed, oriented 2-manifold.
  bool Build(const TriangleMesh& input, const InputSurface& inputSurface, std::string& message)
  {
    this->surface = &inputSurface;
    const int nt = input.NumberOfTriangles();
    const int nv = input.NumberOfPoints();
    this->P = input.Points();
    this->V.resize(3 * nt);
    this->O.assign(3 * nt, -1);
    this->halfEdgeCurve.assign(3 * nt, -1);
    this->trianglePatch = inputSurface.trianglePatch;
    this->triangleDead.assign(nt, 0);
    for (int t = 0; t < nt; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->V[3 * t + k] = input.Tri(t)[k];
      }
    }
    for (int t = 0; t < nt; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int e = input.TriangleEdge(t, k);
        const int n = input.TriangleNeighbor(t, k);
        if (n < 0 || input.EdgeValence(e) != 2)
        {
          message = "The input surface is not closed and manifold: an edge is shared by " +
            std::to_string(input.EdgeValence(e)) + " triangles instead of 2.";
          return false;
        }
        const int a = input.Tri(t)[k], b = input.Tri(t)[(k + 1) % 3];
        const int j = input.LocalIndex(n, b);
        if (j < 0 || input.Tri(n)[(j + 1) % 3] != a)
        {
          message = "The input surface is not consistently oriented (two neighbouring triangles "
                    "traverse their common edge in the same direction).";
          return false;
        }
        this->O[3 * t + k] = 3 * n + j;
        this->halfEdgeCurve[3 * t + k] = inputSurface.edgeCurve[e];
      }
    }

    this->vertexHalfEdge.assign(nv, -1);
    for (int h = 0; h < 3 * nt; ++h)
    {
      this->vertexHalfEdge[this->V[h]] = h;
    }
    this->vertexDead.assign(nv, 0);
    this->valence.assign(nv, 0);
    this->kind.assign(nv, Regular);
    this->vertexCurve.assign(nv, -1);
    this->targetValence.assign(nv, 6);
    for (int v = 0; v < nv; ++v)
    {
      if (this->vertexHalfEdge[v] < 0)
      {
        // An unused point would be dropped silently; the input contract forbids it.
        message = "The input surface has a point used by no triangle (point " + std::to_string(v) + ").";
        return false;
      }
      // A single fan around v must contain every triangle of v, or v is a pinched vertex.
      int count = 0;
      double angleSum = 0;
      const int h0 = this->vertexHalfEdge[v];
      int h = h0;
      do
      {
        ++count;
        angleSum += input.CornerAngle(h / 3, h % 3);
        if (this->halfEdgeCurve[h] >= 0)
        {
          this->kind[v] = Feature;
          this->vertexCurve[v] = this->halfEdgeCurve[h];
        }
        h = this->RotateOutgoing(h);
      } while (h != h0 && count <= input.VertexValence(v));
      if (count != input.VertexValence(v))
      {
        message = "The input surface is not manifold at point " + std::to_string(v) +
          " (its triangles form more than one fan).";
        return false;
      }
      this->valence[v] = count;
      if (inputSurface.vertexCorner[v])
      {
        this->kind[v] = Corner;
        this->vertexCurve[v] = -1;
        // A corner keeps the valence its cone angle suggests (60 degrees per triangle).
        this->targetValence[v] = std::max(3, static_cast<int>(std::lround(angleSum / (Pi / 3))));
      }
    }
    return true;
  }

  int AddVertex(const Vec3& p)
  {
    this->P.push_back(p);
    this->kind.push_back(Regular);
    this->vertexCurve.push_back(-1);
    this->vertexHalfEdge.push_back(-1);
    this->valence.push_back(0);
    this->targetValence.push_back(6);
    this->vertexDead.push_back(0);
    return this->NumberOfVertices() - 1;
  }

  int AddTriangle(int a, int b, int c, int patch)
  {
    const int t = this->NumberOfTriangles();
    this->V.insert(this->V.end(), { a, b, c });
    this->O.insert(this->O.end(), { -1, -1, -1 });
    this->halfEdgeCurve.insert(this->halfEdgeCurve.end(), { -1, -1, -1 });
    this->trianglePatch.push_back(patch);
    this->triangleDead.push_back(0);
    return t;
  }

  void Link(int h, int g)
  {
    this->O[h] = g;
    this->O[g] = h;
  }

  Vec3 Normal(int t) const
  {
    const Vec3& a = this->P[this->V[3 * t]];
    return (this->P[this->V[3 * t + 1]] - a).cross(this->P[this->V[3 * t + 2]] - a);
  }

  /// Splits the edge of half-edge h at its midpoint.
  void Split(int h)
  {
    const int o = this->O[h];
    const int hn = Next(h), hp = Prev(h), on = Next(o), op = Prev(o);
    const int a = this->V[h], b = this->V[hn], c = this->V[hp], d = this->V[op];
    const int curve = this->halfEdgeCurve[h];
    const int m = this->AddVertex(0.5 * (this->P[a] + this->P[b]));
    if (curve >= 0)
    {
      this->kind[m] = Feature;
      this->vertexCurve[m] = curve;
    }
    const int oldHn = this->O[hn], oldOn = this->O[on];
    const int curveHn = this->halfEdgeCurve[hn], curveOn = this->halfEdgeCurve[on];
    const int t2 = this->AddTriangle(m, b, c, this->trianglePatch[h / 3]);
    const int t3 = this->AddTriangle(m, a, d, this->trianglePatch[o / 3]);
    this->V[hn] = m; // t = (a, m, c)
    this->V[on] = m; // t' = (b, m, d)
    const int t2mb = 3 * t2, t2bc = 3 * t2 + 1, t2cm = 3 * t2 + 2;
    const int t3ma = 3 * t3, t3ad = 3 * t3 + 1, t3dm = 3 * t3 + 2;
    this->Link(h, t3ma);
    this->Link(o, t2mb);
    this->Link(hn, t2cm);
    this->Link(on, t3dm);
    this->Link(t2bc, oldHn);
    this->Link(t3ad, oldOn);
    this->halfEdgeCurve[t3ma] = this->halfEdgeCurve[t2mb] = curve;
    this->halfEdgeCurve[hn] = this->halfEdgeCurve[on] = -1;
    this->halfEdgeCurve[t2bc] = curveHn;
    this->halfEdgeCurve[t3ad] = curveOn;
    this->vertexHalfEdge[a] = h;
    this->vertexHalfEdge[b] = o;
    this->vertexHalfEdge[c] = hp;
    this->vertexHalfEdge[d] = op;
    this->vertexHalfEdge[m] = hn;
    this->valence[m] = 4;
    ++this->valence[c];
    ++this->valence[d];
  }

  /// Flips the edge of half-edge h: triangles (a, b, c), (b, a, d) become (a, d, c), (d, b, c).
  void Flip(int h)
  {
    const int o = this->O[h];
    const int hn = Next(h), hp = Prev(h), on = Next(o), op = Prev(o);
    const int a = this->V[h], b = this->V[hn], c = this->V[hp], d = this->V[op];
    const int oOn = this->O[on], oOp = this->O[op], oHn = this->O[hn];
    const int cOn = this->halfEdgeCurve[on], cOp = this->halfEdgeCurve[op], cHn = this->halfEdgeCurve[hn];
    this->V[h] = a;
    this->V[hn] = d;
    this->V[hp] = c;
    this->V[o] = d;
    this->V[on] = b;
    this->V[op] = c;
    this->Link(h, oOn);
    this->Link(o, oOp);
    this->Link(on, oHn);
    this->Link(hn, op);
    this->halfEdgeCurve[h] = cOn;
    this->halfEdgeCurve[o] = cOp;
    this->halfEdgeCurve[on] = cHn;
    this->halfEdgeCurve[hn] = this->halfEdgeCurve[op] = -1;
    this->vertexHalfEdge[a] = h;
    this->vertexHalfEdge[b] = on;
    this->vertexHalfEdge[c] = hp;
    this->vertexHalfEdge[d] = o;
    --this->valence[a];
    --this->valence[b];
    ++this->valence[c];
    ++this->valence[d];
  }

  /// Collapses half-edge h = (v -> w): v disappears, w keeps its position.
  void Collapse(int h)
  {
    const int o = this->O[h];
    const int hn = Next(h), hp = Prev(h), on = Next(o), op = Prev(o);
    const int v = this->V[h], w = this->V[hn], x = this->V[hp], y = this->V[op];
    // Every corner of v becomes a corner of w.
    {
      const int h0 = h;
      int g = h0;
      do
      {
        this->V[g] = w;
        g = this->RotateOutgoing(g);
      } while (g != h0);
    }
    const int a1 = this->O[hn], a2 = this->O[hp];
    const int b1 = this->O[on], b2 = this->O[op];
    const int ca = std::max(this->halfEdgeCurve[hn], this->halfEdgeCurve[hp]);
    const int cb = std::max(this->halfEdgeCurve[on], this->halfEdgeCurve[op]);
    this->Link(a1, a2);
    this->Link(b1, b2);
    this->halfEdgeCurve[a1] = this->halfEdgeCurve[a2] = ca;
    this->halfEdgeCurve[b1] = this->halfEdgeCurve[b2] = cb;
    this->triangleDead[h / 3] = 1;
    this->triangleDead[o / 3] = 1;
    this->vertexDead[v] = 1;
    this->vertexHalfEdge[w] = a2;
    this->vertexHalfEdge[x] = a1;
    this->vertexHalfEdge[y] = b1;
    this->valence[w] += this->valence[v] - 4;
    --this->valence[x];
    --this->valence[y];
  }

  /// May v be removed by collapsing it along half-edge h (v -> w)?
  bool MayRemove(int h) const
  {
    const int v = this->From(h);
    switch (this->kind[v])
    {
      case Corner:
        return false;
      case Feature:
        // A feature vertex only moves along its own line.
        return this->IsFeatureEdge(h);
      default:
        return true;
    }
  }

  /// Checks every condition for collapsing h = (v -> w) into w's position.
  bool CollapseAllowed(int h, double high, std::vector<int>& mark, int& stamp) const
  {
    if (!this->MayRemove(h))
    {
      return false;
    }
    const int o = this->O[h];
    const int hn = Next(h), hp = Prev(h), on = Next(o), op = Prev(o);
    const int v = this->V[h], w = this->V[hn], x = this->V[hp], y = this->V[op];
    if (x == y || this->valence[x] <= 3 || this->valence[y] <= 3)
    {
      return false;
    }
    // Two feature edges would merge into one: the feature graph would change.
    if ((this->IsFeatureEdge(hn) && this->IsFeatureEdge(hp)) || (this->IsFeatureEdge(on) && this->IsFeatureEdge(op)))
    {
      return false;
    }
    // Link condition: v and w share exactly the neighbours x and y.
    ++stamp;
    {
      int g = this->vertexHalfEdge[w];
      const int g0 = g;
      do
      {
        mark[this->To(g)] = stamp;
        g = this->RotateOutgoing(g);
      } while (g != g0);
    }
    const Vec3& pw = this->P[w];
    int g = h;
    do
    {
      const int u = this->To(g);
      if (u != w)
      {
        if (mark[u] == stamp && u != x && u != y)
        {
          return false;
        }
        if ((this->P[u] - pw).squaredNorm() > high * high)
        {
          return false;
        }
      }
      // Triangles that keep existing must not flip or degenerate when v moves to w.
      const int t = g / 3;
      if (t != h / 3 && t != o / 3)
      {
        const int g1 = Next(g), g2 = Prev(g);
        const Vec3& p1 = this->P[this->V[g1]];
        const Vec3& p2 = this->P[this->V[g2]];
        const Vec3 before = (p1 - this->P[v]).cross(p2 - this->P[v]);
        const Vec3 after = (p1 - pw).cross(p2 - pw);
        if (before.dot(after) < 0.5 * before.norm() * after.norm() || TriangleQuality(pw, p1, p2) < 0.05)
        {
          return false;
        }
      }
      g = this->RotateOutgoing(g);
    } while (g != h);
    return true;
  }

  /// Valence excess, summed over the four vertices of the flip of h, before and after.
  bool FlipImprovesValence(int h) const
  {
    const int o = this->O[h];
    const int a = this->V[h], b = this->V[Next(h)], c = this->V[Prev(h)], d = this->V[Prev(o)];
    auto dev = [&](int v, int delta) { return std::abs(this->valence[v] + delta - this->targetValence[v]); };
    const int before = dev(a, 0) + dev(b, 0) + dev(c, 0) + dev(d, 0);
    const int after = dev(a, -1) + dev(b, -1) + dev(c, 1) + dev(d, 1);
    return after < before;
  }

  /// Geometric and topological conditions for flipping h (the triangles stay valid).
  bool FlipAllowed(int h, double minNormalCos) const
  {
    if (this->IsFeatureEdge(h))
    {
      return false;
    }
    const int o = this->O[h];
    const int a = this->V[h], b = this->V[Next(h)], c = this->V[Prev(h)], d = this->V[Prev(o)];
    if (c == d || this->valence[a] <= 3 || this->valence[b] <= 3)
    {
      return false;
    }
    // The new edge (c, d) must not exist already.
    int g = this->vertexHalfEdge[c];
    const int g0 = g;
    do
    {
      if (this->To(g) == d)
      {
        return false;
      }
      g = this->RotateOutgoing(g);
    } while (g != g0);
    const Vec3 &pa = this->P[a], &pb = this->P[b], &pc = this->P[c], &pd = this->P[d];
    const Vec3 n1 = (pd - pa).cross(pc - pa);
    const Vec3 n2 = (pb - pd).cross(pc - pd);
    const Vec3 old1 = (pb - pa).cross(pc - pa);
    const Vec3 old2 = (pa - pb).cross(pd - pb);
    const double l1 = n1.norm(), l2 = n2.norm();
    if (l1 <= 0 || l2 <= 0 || TriangleQuality(pa, pd, pc) < 1e-3 || TriangleQuality(pd, pb, pc) < 1e-3)
    {
      return false;
    }
    // No fold: the new triangles agree with each other and with the old pair.
    const Vec3 oldSum = old1.normalized() + old2.normalized();
    const double cosNew = n1.dot(n2) / (l1 * l2);
    const double cosOld = old1.normalized().dot(old2.normalized());
    return cosNew >= std::min(cosOld, minNormalCos) && n1.dot(oldSum) > 0 && n2.dot(oldSum) > 0;
  }

  /// Would flipping h raise the smallest angle of its two triangles? (final polishing pass)
  bool FlipImprovesMinAngle(int h) const
  {
    const int o = this->O[h];
    const Vec3& pa = this->P[this->V[h]];
    const Vec3& pb = this->P[this->V[Next(h)]];
    const Vec3& pc = this->P[this->V[Prev(h)]];
    const Vec3& pd = this->P[this->V[Prev(o)]];
    auto minAngle = [](const Vec3& p, const Vec3& q, const Vec3& r) {
      auto angle = [](const Vec3& x, const Vec3& y, const Vec3& z) {
        const Vec3 u = y - x, w = z - x;
        return std::atan2(u.cross(w).norm(), u.dot(w));
      };
      return std::min(angle(p, q, r), std::min(angle(q, r, p), angle(r, p, q)));
    };
    const double before = std::min(minAngle(pa, pb, pc), minAngle(pb, pa, pd));
    const double after = std::min(minAngle(pa, pd, pc), minAngle(pd, pb, pc));
    return after > before + 1e-9;
  }

  /// Moves every non-corner vertex towards the area-weighted centroid of its one-ring, within
  /// its tangent plane (or along its feature line), and projects it back onto the input.
  void SmoothAndProject()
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

  /// Closest point on the input for vertex v: its feature curve, or its patch.
  Vec3 Project(int v, const Vec3& q) const
  {
    if (this->kind[v] == Feature)
    {
      return this->surface->ClosestOnCurve(q, this->vertexCurve[v]);
    }
    return this->surface->ClosestOnPatch(q, this->trianglePatch[this->vertexHalfEdge[v] / 3]);
  }

  /// Would moving v to q keep every triangle around v oriented and not degenerate?
  bool MoveKeepsTriangles(int v, const std::vector<int>& ring, const Vec3& q) const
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
};

/// Euler characteristic V - E + F of a mesh with adjacency.
int EulerCharacteristic(const TriangleMesh& mesh)
{
  return mesh.NumberOfPoints() - mesh.NumberOfEdges() + mesh.NumberOfTriangles();
}

} // namespace

RemeshResult RemeshSurface(const TriangleMesh& input, const RemeshOptions& options, TriangleMesh& output)
{
  RemeshResult result;
  output.SetGeometry({}, {});
  result.inputTriangles = input.NumberOfTriangles();
  auto fail = [&](const std::string& message) {
    result.ok = false;
    result.message = message;
    output.SetGeometry({}, {});
    return result;
  };

  if (!input.HasAdjacency())
  {
    return fail("The input mesh has no adjacency: call BuildAdjacency() first.");
  }
  if (input.NumberOfTriangles() < 4)
  {
    return fail("The input surface has fewer than 4 triangles and cannot be closed.");
  }
  if (!std::isfinite(options.featureAngleDegrees) || options.featureAngleDegrees <= 0 ||
    options.featureAngleDegrees >= 180)
  {
    return fail("The feature angle must lie strictly between 0 and 180 degrees.");
  }
  if (options.iterations < 0)
  {
    return fail("The number of iterations must not be negative.");
  }
  if (!std::isfinite(options.pruneFeatureLength) || options.pruneFeatureLength < 0)
  {
    return fail("The dangling-feature pruning length must be a finite, non-negative number.");
  }
  if (!std::isfinite(options.targetEdgeLength) || options.targetEdgeLength < 0)
  {
    return fail("The target edge length must be a finite, non-negative number (0 chooses it automatically).");
  }
  for (const Vec3& p : input.Points())
  {
    if (!p.allFinite())
    {
      return fail("The input surface has a point with a non-finite coordinate.");
    }
  }
  double totalArea = 0;
  for (int t = 0; t < input.NumberOfTriangles(); ++t)
  {
    const double a = input.TriangleArea(t);
    if (!(a > 0))
    {
      return fail("The input surface has a degenerate (zero-area) triangle: " + std::to_string(t) + ".");
    }
    totalArea += a;
  }

  double L = options.targetEdgeLength;
  if (L == 0)
  {
    L = std::min(input.MeanEdgeLength(), input.BoundingBoxDiagonal() / 50.0);
  }
  if (!(L > 0) || !std::isfinite(L))
  {
    return fail("The automatic target edge length is not positive (the input has no extent).");
  }
  result.targetEdgeLength = L;
  // An equilateral triangle of side L covers sqrt(3)/4 L^2.
  const double expectedTriangles = totalArea / (std::sqrt(3.0) / 4.0 * L * L);
  if (expectedTriangles > options.maxTriangles)
  {
    std::ostringstream s;
    s << "The target edge length " << L << " would give about " << static_cast<long long>(expectedTriangles)
      << " triangles, more than the limit of " << options.maxTriangles << ".";
    return fail(s.str());
  }

  InputSurface surface;
  surface.Build(input, options.featureAngleDegrees, options.pruneFeatureLength * L);
  WorkMesh mesh;
  std::string message;
  if (!mesh.Build(input, surface, message))
  {
    return fail(message);
  }

  const double high = 4.0 / 3.0 * L;
  const double low = 4.0 / 5.0 * L;
  // Flips must not bend the surface by more than this, unless it was bent that much already.
  const double flipNormalCos = std::cos(20.0 * Pi / 180.0);
  std::vector<int> mark;
  int stamp = 0;
  std::vector<std::pair<double, int>> candidates;

  for (int iteration = 0; iteration < options.iterations; ++iteration)
  {
    // 1. Split long edges, longest first, until none is left (splits create new long edges
    // when an input triangle is much longer than L).
    for (;;)
    {
      candidates.clear();
      for (int h = 0; h < static_cast<int>(mesh.V.size()); ++h)
      {
        if (!mesh.triangleDead[h / 3] && h < mesh.O[h])
        {
          const double len = mesh.Length(h);
          if (len > high)
          {
            candidates.emplace_back(-len, h);
          }
        }
      }
      if (candidates.empty())
      {
        break;
      }
      std::sort(candidates.begin(), candidates.end());
      for (const auto& candidate : candidates)
      {
        // Earlier splits of this round rewired some half-edges: split only what is still long.
        if (mesh.Length(candidate.second) > high)
        {
          mesh.Split(candidate.second);
        }
      }
    }

    // 2. Collapse short edges.
    if (options.collapseShortEdges)
    {
      mark.assign(mesh.NumberOfVertices(), 0);
      const int nh = static_cast<int>(mesh.V.size());
      for (int h = 0; h < nh; ++h)
      {
        if (mesh.triangleDead[h / 3] || h > mesh.O[h] || mesh.Length(h) >= low)
        {
          continue;
        }
        if (mesh.CollapseAllowed(h, high, mark, stamp))
        {
          mesh.Collapse(h);
        }
        else if (mesh.CollapseAllowed(mesh.O[h], high, mark, stamp))
        {
          mesh.Collapse(mesh.O[h]);
        }
      }
    }

    // 3. Flip edges towards the target valences.
    for (int pass = 0; pass < 3; ++pass)
    {
      int flips = 0;
      for (int h = 0; h < static_cast<int>(mesh.V.size()); ++h)
      {
        if (!mesh.triangleDead[h / 3] && h < mesh.O[h] && mesh.FlipImprovesValence(h) &&
          mesh.FlipAllowed(h, flipNormalCos))
        {
          mesh.Flip(h);
          ++flips;
        }
      }
      if (flips == 0)
      {
        break;
      }
    }

    // 4. Tangential smoothing with projection onto the input.
    mesh.SmoothAndProject();
  }

  // Final polish: flips that raise the smallest angle of nearly flat pairs (on a plane this
  // converges to the Delaunay triangulation of the vertices, which maximises the minimum
  // angle), one more smoothing of the improved connectivity, and the flips again.
  const double flatCos = std::cos(5.0 * Pi / 180.0);
  auto angleFlips = [&]() {
    for (int pass = 0; pass < 10; ++pass)
    {
      int flips = 0;
      for (int h = 0; h < static_cast<int>(mesh.V.size()); ++h)
      {
        if (!mesh.triangleDead[h / 3] && h < mesh.O[h] && mesh.FlipImprovesMinAngle(h) && mesh.FlipAllowed(h, flatCos))
        {
          mesh.Flip(h);
          ++flips;
        }
      }
      if (flips == 0)
      {
        break;
      }
    }
  };
  if (options.iterations > 0)
  {
    angleFlips();
    mesh.SmoothAndProject();
    angleFlips();
  }

  // Compact into the output mesh.
  std::vector<int> newIndex(mesh.NumberOfVertices(), -1);
  std::vector<Vec3> points;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    if (!mesh.vertexDead[v])
    {
      newIndex[v] = static_cast<int>(points.size());
      points.push_back(mesh.P[v]);
    }
  }
  std::vector<Triangle> triangles;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    if (!mesh.triangleDead[t])
    {
      triangles.push_back({ newIndex[mesh.V[3 * t]], newIndex[mesh.V[3 * t + 1]], newIndex[mesh.V[3 * t + 2]] });
    }
  }
  output.SetGeometry(std::move(points), std::move(triangles));
  output.BuildAdjacency();

  // Validate before handing the result out.
  for (int e = 0; e < output.NumberOfEdges(); ++e)
  {
    if (output.EdgeValence(e) != 2)
    {
      return fail("Internal error: the remeshed surface has an edge shared by " +
        std::to_string(output.EdgeValence(e)) + " triangles.");
    }
  }
  if (EulerCharacteristic(output) != EulerCharacteristic(input))
  {
    return fail("Internal error: remeshing changed the Euler characteristic from " +
      std::to_string(EulerCharacteristic(input)) + " to " + std::to_string(EulerCharacteristic(output)) + ".");
  }
  if ((output.SignedVolume() > 0) != (input.SignedVolume() > 0))
  {
    return fail("Internal error: remeshing reversed the orientation of the surface.");
  }
  double minAngle = Pi;
  for (int t = 0; t < output.NumberOfTriangles(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      minAngle = std::min(minAngle, output.CornerAngle(t, k));
    }
  }
  if (!(minAngle > 0))
  {
    return fail("Internal error: the remeshed surface has a degenerate triangle.");
  }

  result.ok = true;
  result.outputTriangles = output.NumberOfTriangles();
  result.minAngleDegrees = minAngle * 180.0 / Pi;
  result.meanEdgeLength = output.MeanEdgeLength();
  for (int h = 0; h < static_cast<int>(mesh.V.size()); ++h)
  {
    if (!mesh.triangleDead[h / 3] && h < mesh.O[h] && mesh.IsFeatureEdge(h))
    {
      ++result.featureEdges;
    }
  }
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    if (!mesh.vertexDead[v] && mesh.kind[v] == WorkMesh::Corner)
    {
      ++result.cornerVertices;
    }
  }
  for (const Vec3& p : output.Points())
  {
    result.maxDistanceToInput = std::max(result.maxDistanceToInput, (surface.ClosestOnPatch(p, -1) - p).norm());
  }
  return result;
}

} // namespace polycube
