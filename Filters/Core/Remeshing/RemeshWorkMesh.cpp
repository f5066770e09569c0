#include "RemeshWorkMesh.h"

#include <algorithm>
#include <cmath>

namespace polycube
{
namespace remeshing
{

bool WorkMesh::Build(const TriangleMesh& input, const InputSurface& inputSurface, std::string& message)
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

int WorkMesh::AddVertex(const Vec3& p)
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

int WorkMesh::AddTriangle(int a, int b, int c, int patch)
{
  const int t = this->NumberOfTriangles();
  this->V.insert(this->V.end(), { a, b, c });
  this->O.insert(this->O.end(), { -1, -1, -1 });
  this->halfEdgeCurve.insert(this->halfEdgeCurve.end(), { -1, -1, -1 });
  this->trianglePatch.push_back(patch);
  this->triangleDead.push_back(0);
  return t;
}

void WorkMesh::Link(int h, int g)
{
  this->O[h] = g;
  this->O[g] = h;
}

void WorkMesh::Split(int h)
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

void WorkMesh::Flip(int h)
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

void WorkMesh::Collapse(int h)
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

bool WorkMesh::MayRemove(int h) const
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

bool WorkMesh::CollapseAllowed(int h, double high, std::vector<int>& mark, int& stamp) const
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

bool WorkMesh::FlipImprovesValence(int h) const
{
  const int o = this->O[h];
  const int a = this->V[h], b = this->V[Next(h)], c = this->V[Prev(h)], d = this->V[Prev(o)];
  auto dev = [&](int v, int delta) { return std::abs(this->valence[v] + delta - this->targetValence[v]); };
  const int before = dev(a, 0) + dev(b, 0) + dev(c, 0) + dev(d, 0);
  const int after = dev(a, -1) + dev(b, -1) + dev(c, 1) + dev(d, 1);
  return after < before;
}

bool WorkMesh::FlipAllowed(int h, double minNormalCos) const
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

bool WorkMesh::FlipImprovesMinAngle(int h) const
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

void WorkMesh::SplitLongEdges(double high)
{
  std::vector<std::pair<double, int>>& candidates = this->splitCandidates;
  for (;;)
  {
    candidates.clear();
    for (int h = 0; h < static_cast<int>(this->V.size()); ++h)
    {
      if (!this->triangleDead[h / 3] && h < this->O[h])
      {
        const double len = this->Length(h);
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
      if (this->Length(candidate.second) > high)
      {
        this->Split(candidate.second);
      }
    }
  }
}

void WorkMesh::CollapseShortEdges(double low, double high)
{
  this->collapseMark.assign(this->NumberOfVertices(), 0);
  const int nh = static_cast<int>(this->V.size());
  for (int h = 0; h < nh; ++h)
  {
    if (this->triangleDead[h / 3] || h > this->O[h] || this->Length(h) >= low)
    {
      continue;
    }
    if (this->CollapseAllowed(h, high, this->collapseMark, this->collapseStamp))
    {
      this->Collapse(h);
    }
    else if (this->CollapseAllowed(this->O[h], high, this->collapseMark, this->collapseStamp))
    {
      this->Collapse(this->O[h]);
    }
  }
}

template <typename Improves>
void WorkMesh::FlipPasses(int passes, double minNormalCos, Improves improves)
{
  for (int pass = 0; pass < passes; ++pass)
  {
    int flips = 0;
    for (int h = 0; h < static_cast<int>(this->V.size()); ++h)
    {
      if (!this->triangleDead[h / 3] && h < this->O[h] && improves(h) && this->FlipAllowed(h, minNormalCos))
      {
        this->Flip(h);
        ++flips;
      }
    }
    if (flips == 0)
    {
      break;
    }
  }
}

void WorkMesh::FlipTowardTargetValences(double minNormalCos)
{
  this->FlipPasses(3, minNormalCos, [this](int h) { return this->FlipImprovesValence(h); });
}

void WorkMesh::FlipTowardLargerAngles(double minNormalCos)
{
  this->FlipPasses(10, minNormalCos, [this](int h) { return this->FlipImprovesMinAngle(h); });
}

void WorkMesh::CopyTo(TriangleMesh& output) const
{
  std::vector<int> newIndex(this->NumberOfVertices(), -1);
  std::vector<Vec3> points;
  for (int v = 0; v < this->NumberOfVertices(); ++v)
  {
    if (!this->vertexDead[v])
    {
      newIndex[v] = static_cast<int>(points.size());
      points.push_back(this->P[v]);
    }
  }
  std::vector<Triangle> triangles;
  for (int t = 0; t < this->NumberOfTriangles(); ++t)
  {
    if (!this->triangleDead[t])
    {
      triangles.push_back({ newIndex[this->V[3 * t]], newIndex[this->V[3 * t + 1]], newIndex[this->V[3 * t + 2]] });
    }
  }
  output.SetGeometry(std::move(points), std::move(triangles));
  output.BuildAdjacency();
}

int WorkMesh::CountFeatureEdges() const
{
  int count = 0;
  for (int h = 0; h < static_cast<int>(this->V.size()); ++h)
  {
    if (!this->triangleDead[h / 3] && h < this->O[h] && this->IsFeatureEdge(h))
    {
      ++count;
    }
  }
  return count;
}

int WorkMesh::CountCorners() const
{
  int count = 0;
  for (int v = 0; v < this->NumberOfVertices(); ++v)
  {
    if (!this->vertexDead[v] && this->kind[v] == Corner)
    {
      ++count;
    }
  }
  return count;
}

} // namespace remeshing
} // namespace polycube
