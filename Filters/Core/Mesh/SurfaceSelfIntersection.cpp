#include "SurfaceSelfIntersection.h"

#include "TriangleClosestPoint.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace polycube
{
namespace
{
using V3 = Eigen::Vector3d;

// Squared distance between segments p0-p1 and q0-q1 (Ericson, Real-Time Collision Detection 5.1.9).
double SegmentSegmentDistance2(const V3& p0, const V3& p1, const V3& q0, const V3& q1)
{
  const V3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= 0.0 && e <= 0.0)
  {
    return r.squaredNorm();
  }
  if (a <= 0.0)
  {
    t = std::clamp(f / e, 0.0, 1.0);
  }
  else
  {
    const double c = d1.dot(r);
    if (e <= 0.0)
    {
      s = std::clamp(-c / a, 0.0, 1.0);
    }
    else
    {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0)
      {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      }
      else if (t > 1.0)
      {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p0 + s * d1 - (q0 + t * d2)).squaredNorm();
}

// True when segment p-q crosses triangle (a, b, c) (including touching), in floating point;
// callers also test distances, which catches the near-misses this may get wrong.
bool SegmentCrossesTriangle(const V3& p, const V3& q, const V3& a, const V3& b, const V3& c)
{
  const V3 n = (b - a).cross(c - a);
  const double dp = n.dot(p - a), dq = n.dot(q - a);
  if ((dp > 0.0 && dq > 0.0) || (dp < 0.0 && dq < 0.0) || dp == dq)
  {
    return false;
  }
  const V3 x = p + (dp / (dp - dq)) * (q - p);
  const double u = n.dot((b - a).cross(x - a)), v = n.dot((c - b).cross(x - b)), w = n.dot((a - c).cross(x - c));
  return (u >= 0.0 && v >= 0.0 && w >= 0.0) || (u <= 0.0 && v <= 0.0 && w <= 0.0);
}

double PointTriangleDistance2(const V3& p, const V3& a, const V3& b, const V3& c)
{
  return (TriangleClosestPoint::ClosestOnTriangle(p, a, b, c) - p).squaredNorm();
}

// Two triangles without a common vertex: do they come within sqrt(tol2)?
bool DisjointTrianglesClose(const std::array<V3, 3>& s, const std::array<V3, 3>& t, double tol2)
{
  for (int i = 0; i < 3; ++i)
  {
    if (SegmentCrossesTriangle(s[i], s[(i + 1) % 3], t[0], t[1], t[2]) ||
      SegmentCrossesTriangle(t[i], t[(i + 1) % 3], s[0], s[1], s[2]))
    {
      return true;
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    if (PointTriangleDistance2(s[i], t[0], t[1], t[2]) <= tol2 || PointTriangleDistance2(t[i], s[0], s[1], s[2]) <= tol2)
    {
      return true;
    }
    for (int j = 0; j < 3; ++j)
    {
      if (SegmentSegmentDistance2(s[i], s[(i + 1) % 3], t[j], t[(j + 1) % 3]) <= tol2)
      {
        return true;
      }
    }
  }
  return false;
}

// Is direction w (from the corner) inside the corner sector of triangle (v, p1, p2) at v, with a
// small angular margin? Both corner edges count as inside.
bool InsideCornerSector(const V3& v, const V3& p1, const V3& p2, const V3& w)
{
  const V3 e1 = p1 - v, e2 = p2 - v, n = e1.cross(e2);
  const double margin = 1e-9 * n.norm() * w.norm();
  return e1.cross(w).dot(n) >= -margin * e1.norm() && w.cross(e2).dot(n) >= -margin * e2.norm();
}

// Triangles s and t sharing exactly the vertex s[si] == t[ti]: may they meet elsewhere? t meets
// s's plane in a segment from the shared vertex (or lies in it); the triangles meet beyond the
// vertex only if that segment starts into s's corner sector, or, coplanar, if the sectors overlap.
bool VertexSharingTrianglesMayMeet(const std::array<V3, 3>& s, int si, const std::array<V3, 3>& t, int ti, double tol)
{
  for (int pass = 0; pass < 2; ++pass)
  {
    const std::array<V3, 3>& a = pass == 0 ? s : t;
    const std::array<V3, 3>& b = pass == 0 ? t : s;
    const int ai = pass == 0 ? si : ti, bi = pass == 0 ? ti : si;
    const V3& v = a[ai];
    const V3& p1 = a[(ai + 1) % 3];
    const V3& p2 = a[(ai + 2) % 3];
    V3 n = (p1 - v).cross(p2 - v);
    const double length = n.norm();
    if (!(length > 0.0))
    {
      return true;
    }
    n /= length;
    const V3& c = b[(bi + 1) % 3];
    const V3& d = b[(bi + 2) % 3];
    const double hc = n.dot(c - v), hd = n.dot(d - v);
    const bool cIn = std::abs(hc) <= tol, dIn = std::abs(hd) <= tol;
    if (cIn && InsideCornerSector(v, p1, p2, c - v))
    {
      return true;
    }
    if (dIn && InsideCornerSector(v, p1, p2, d - v))
    {
      return true;
    }
    if (!cIn && !dIn && ((hc > 0.0) != (hd > 0.0)))
    {
      const V3 x = c + (hc / (hc - hd)) * (d - c);
      if (InsideCornerSector(v, p1, p2, x - v))
      {
        return true;
      }
    }
    // Coplanar: the sectors overlap when one holds an edge direction of the other (c and d in
    // a's sector were tested above; here a's edges in b's sector). The test ignores orientation.
    if (cIn && dIn && (InsideCornerSector(v, c, d, p1 - v) || InsideCornerSector(v, c, d, p2 - v)))
    {
      return true;
    }
  }
  return false;
}
// The bounding boxes of the triangles, grown by the tolerance, on a uniform grid: each triangle
// is listed in every cell its box touches.
class BoxGrid
{
public:
  /// False when a box is not finite (then nothing can be certain).
  bool Build(const TriangleMesh& mesh, double tolerance)
  {
    const int nt = mesh.NumberOfTriangles();
    this->low.resize(nt);
    this->high.resize(nt);
    this->boxLow = V3::Constant(std::numeric_limits<double>::infinity());
    V3 boxHigh = -this->boxLow;
    double meanExtent = 0.0;
    for (int t = 0; t < nt; ++t)
    {
      const Triangle& tri = mesh.Tri(t);
      const V3& a = mesh.Point(tri[0]);
      const V3& b = mesh.Point(tri[1]);
      const V3& c = mesh.Point(tri[2]);
      this->low[t] = a.cwiseMin(b).cwiseMin(c) - V3::Constant(tolerance);
      this->high[t] = a.cwiseMax(b).cwiseMax(c) + V3::Constant(tolerance);
      if (!this->low[t].allFinite() || !this->high[t].allFinite())
      {
        return false;
      }
      this->boxLow = this->boxLow.cwiseMin(this->low[t]);
      boxHigh = boxHigh.cwiseMax(this->high[t]);
      meanExtent += (this->high[t] - this->low[t]).maxCoeff();
    }
    meanExtent /= nt;
    this->ChooseCells(boxHigh - this->boxLow, meanExtent, nt);
    const long long cells = this->dims[0] * this->dims[1] * this->dims[2];
    this->offsets.assign(cells + 1, 0);
    for (int t = 0; t < nt; ++t)
    {
      this->ForEachCell(t, [this](long long c) {
        ++this->offsets[c + 1];
        return true;
      });
    }
    for (long long c = 0; c < cells; ++c)
    {
      this->offsets[c + 1] += this->offsets[c];
    }
    std::vector<int> fill(this->offsets.begin(), this->offsets.end() - 1);
    this->entries.assign(this->offsets[cells], 0);
    for (int t = 0; t < nt; ++t)
    {
      this->ForEachCell(t, [this, &fill, t](long long c) {
        this->entries[fill[c]++] = t;
        return true;
      });
    }
    return true;
  }

  /// Calls visit(cell) for every cell the box of t touches until a call returns false, and then
  /// returns false.
  template <typename Visit>
  bool ForEachCell(int t, const Visit& visit) const
  {
    std::array<long long, 3> from, to;
    for (int d = 0; d < 3; ++d)
    {
      const long long last = this->dims[d] - 1;
      from[d] = std::clamp(static_cast<long long>((this->low[t][d] - this->boxLow[d]) / this->cell), 0LL, last);
      to[d] = std::clamp(static_cast<long long>((this->high[t][d] - this->boxLow[d]) / this->cell), 0LL, last);
    }
    for (long long i = from[0]; i <= to[0]; ++i)
      for (long long j = from[1]; j <= to[1]; ++j)
        for (long long k = from[2]; k <= to[2]; ++k)
          if (!visit((i * this->dims[1] + j) * this->dims[2] + k))
          {
            return false;
          }
    return true;
  }

  /// The triangles listed in cell c are entries[offsets[c] .. offsets[c + 1]).
  std::vector<int> offsets;
  std::vector<int> entries;
  /// The grown box of each triangle.
  std::vector<V3> low, high;

private:
  // Cells about twice the mean triangle extent, at most ~8 per triangle in all.
  void ChooseCells(const V3& size, double meanExtent, int nt)
  {
    this->cell = std::max(2.0 * meanExtent, std::cbrt(size.prod() / (8.0 * nt)));
    this->cell = std::max(this->cell, 1e-300);
    for (int d = 0; d < 3; ++d)
    {
      this->dims[d] = std::clamp(static_cast<long long>(size[d] / this->cell) + 1, 1LL, 1LL << 20);
    }
    while (this->dims[0] * this->dims[1] * this->dims[2] > 16LL * nt + 64)
    {
      this->cell *= 1.5;
      for (int d = 0; d < 3; ++d)
      {
        this->dims[d] = std::clamp(static_cast<long long>(size[d] / this->cell) + 1, 1LL, 1LL << 20);
      }
    }
  }

  V3 boxLow;
  double cell = 1.0;
  std::array<long long, 3> dims;
};

// Triangles t (corners s) and u of the mesh, whose grown boxes overlap: may they meet anywhere
// but in the vertices or the edge they share?
bool PairMayIntersect(const TriangleMesh& mesh, int t, const std::array<V3, 3>& s, int u, double tolerance, double tol2)
{
  const Triangle& ta = mesh.Tri(t);
  const Triangle& tb = mesh.Tri(u);
  const std::array<V3, 3> q = { mesh.Point(tb[0]), mesh.Point(tb[1]), mesh.Point(tb[2]) };
  int shared = 0, si = -1, ti = -1;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      if (ta[x] == tb[y])
      {
        ++shared;
        si = x;
        ti = y;
      }
  if (shared == 0)
  {
    return DisjointTrianglesClose(s, q, tol2);
  }
  if (shared == 1)
  {
    return VertexSharingTrianglesMayMeet(s, si, q, ti, tolerance);
  }
  if (shared == 3)
  {
    return true; // duplicate triangle
  }
  // Sharing edge a-b: they meet beyond it only when u's far vertex d lies in t's plane on the
  // same side of a-b as t's far vertex c (folded flat onto t).
  int far = 0, farU = 0;
  for (int x = 0; x < 3; ++x)
  {
    far = (ta[x] != tb[0] && ta[x] != tb[1] && ta[x] != tb[2]) ? x : far;
    farU = (tb[x] != ta[0] && tb[x] != ta[1] && tb[x] != ta[2]) ? x : farU;
  }
  const V3& a = s[(far + 1) % 3];
  const V3& b = s[(far + 2) % 3];
  const V3 n = (b - a).cross(s[far] - a);
  const double length = n.norm();
  if (!(length > 0.0))
  {
    return true;
  }
  const V3 side = n.cross(b - a); // in t's plane, across a-b
  return std::abs(n.dot(q[farU] - a)) <= tolerance * length && side.dot(q[farU] - a) * side.dot(s[far] - a) >= 0.0;
}

} // namespace

bool SurfaceIsCertainlySimple(const TriangleMesh& mesh, double tolerance)
{
  const int nt = mesh.NumberOfTriangles();
  if (nt == 0)
  {
    return true;
  }
  const double tol2 = tolerance * tolerance;
  BoxGrid grid;
  if (!grid.Build(mesh, tolerance))
  {
    return false;
  }
  // Every pair of triangles whose boxes overlap, once: u > t, found in the first cell they share.
  std::vector<int> seen(nt, -1);
  for (int t = 0; t < nt; ++t)
  {
    const Triangle& ta = mesh.Tri(t);
    const std::array<V3, 3> s = { mesh.Point(ta[0]), mesh.Point(ta[1]), mesh.Point(ta[2]) };
    const bool certain = grid.ForEachCell(t, [&](long long c) {
      for (int e = grid.offsets[c]; e < grid.offsets[c + 1]; ++e)
      {
        const int u = grid.entries[e];
        if (u <= t || seen[u] == t)
        {
          continue;
        }
        seen[u] = t;
        if ((grid.low[t].array() > grid.high[u].array()).any() || (grid.low[u].array() > grid.high[t].array()).any())
        {
          continue;
        }
        if (PairMayIntersect(mesh, t, s, u, tolerance, tol2))
        {
          return false;
        }
      }
      return true;
    });
    if (!certain)
    {
      return false;
    }
  }
  return true;
}

} // namespace polycube
