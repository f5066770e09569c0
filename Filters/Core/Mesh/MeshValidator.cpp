#include "MeshValidator.h"
#include "UnionFind.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace polycube
{
namespace
{

std::string Count(int n, const char* singular, const char* plural)
{
  std::ostringstream out;
  out << n << ' ' << (n == 1 ? singular : plural);
  return out.str();
}

} // namespace

std::string ValidationReport::ErrorSummary() const
{
  std::string summary;
  for (const std::string& e : this->errors)
  {
    summary += (summary.empty() ? "" : "; ") + e;
  }
  return summary;
}

ValidationReport MeshValidator::Check(const TriangleMesh& mesh) const
{
  TriangleMesh copy(mesh.Points(), mesh.Triangles());
  return this->Run(copy, false);
}

ValidationReport MeshValidator::CheckAndOrient(TriangleMesh& mesh) const
{
  return this->Run(mesh, true);
}

ValidationReport MeshValidator::Run(TriangleMesh& mesh, bool repair) const
{
  ValidationReport r;
  r.numberOfPoints = mesh.NumberOfPoints();
  r.numberOfTriangles = mesh.NumberOfTriangles();
  const int nv = r.numberOfPoints;
  const int nt = r.numberOfTriangles;

  if (nt == 0)
  {
    r.errors.push_back("empty mesh: 0 triangles");
    return r;
  }
  for (const Triangle& tri : mesh.Triangles())
  {
    for (int v : tri)
    {
      r.invalidIndices += (v < 0 || v >= nv);
    }
  }
  if (r.invalidIndices > 0)
  {
    r.errors.push_back(Count(r.invalidIndices, "triangle corner refers", "triangle corners refer") +
      " to no point");
    return r; // nothing else can be checked safely
  }

  // Points: used, finite.
  std::vector<char> used(nv, 0);
  for (const Triangle& tri : mesh.Triangles())
  {
    for (int v : tri)
    {
      used[v] = 1;
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    if (!used[v])
    {
      ++r.unusedPoints;
    }
    else if (!mesh.Point(v).allFinite())
    {
      ++r.nonFinitePoints;
    }
  }
  if (r.nonFinitePoints > 0)
  {
    r.errors.push_back(Count(r.nonFinitePoints, "point has", "points have") + " a NaN or infinite coordinate");
  }
  if (r.unusedPoints > 0)
  {
    r.warnings.push_back(Count(r.unusedPoints, "point is", "points are") + " used by no triangle (ignored)");
  }

  // Degenerate and duplicate triangles.
  std::vector<std::array<int, 3>> sortedTriangles(nt);
  for (int t = 0; t < nt; ++t)
  {
    const Triangle& tri = mesh.Tri(t);
    std::array<int, 3> s = tri;
    std::sort(s.begin(), s.end());
    sortedTriangles[t] = s;
    if (s[0] == s[1] || s[1] == s[2])
    {
      ++r.degenerateTriangles;
      continue;
    }
    if (r.nonFinitePoints > 0)
    {
      continue;
    }
    const Vec3& a = mesh.Point(tri[0]);
    const Vec3& b = mesh.Point(tri[1]);
    const Vec3& c = mesh.Point(tri[2]);
    const double longest = std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
    const double twiceArea = (b - a).cross(c - a).norm();
    if (!(twiceArea > this->DegeneracyTolerance * longest))
    {
      ++r.degenerateTriangles;
    }
  }
  std::sort(sortedTriangles.begin(), sortedTriangles.end());
  for (int t = 1; t < nt; ++t)
  {
    r.duplicateTriangles += sortedTriangles[t] == sortedTriangles[t - 1];
  }
  if (r.degenerateTriangles > 0)
  {
    r.errors.push_back(Count(r.degenerateTriangles, "degenerate triangle", "degenerate triangles") +
      " (repeated vertex or zero area)");
  }
  if (r.duplicateTriangles > 0)
  {
    r.errors.push_back(Count(r.duplicateTriangles, "duplicate triangle", "duplicate triangles"));
  }

  // Edges.
  mesh.BuildAdjacency();
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int valence = mesh.EdgeValence(e);
    r.boundaryEdges += valence == 1;
    r.nonManifoldEdges += valence > 2;
  }
  if (r.boundaryEdges > 0)
  {
    // Readers that split vertices along texture seams (OBJ) leave coincident points behind:
    // say so, since merging them is the fix.
    std::vector<int> order;
    for (int v = 0; v < nv; ++v)
    {
      if (used[v])
      {
        order.push_back(v);
      }
    }
    auto less = [&mesh](int a, int b) {
      const Vec3& p = mesh.Point(a);
      const Vec3& q = mesh.Point(b);
      return p.x() != q.x() ? p.x() < q.x() : (p.y() != q.y() ? p.y() < q.y() : p.z() < q.z());
    };
    std::sort(order.begin(), order.end(), less);
    for (size_t i = 1; i < order.size(); ++i)
    {
      r.coincidentPoints += mesh.Point(order[i]) == mesh.Point(order[i - 1]);
    }
    std::string message = "open surface: " + Count(r.boundaryEdges, "boundary edge", "boundary edges");
    if (r.coincidentPoints > 0)
    {
      message += " (" + Count(r.coincidentPoints, "point coincides", "points coincide") +
        " with another: merge coincident points, e.g. with ParaView's Clean filter, if the surface is closed)";
    }
    r.errors.push_back(message);
  }
  if (r.nonManifoldEdges > 0)
  {
    r.errors.push_back(Count(r.nonManifoldEdges, "non-manifold edge", "non-manifold edges") +
      " (shared by three or more triangles)");
  }

  // Pinched vertices: the triangles around a vertex must form one fan through manifold edges.
  std::vector<int> fanParent;
  for (int v = 0; v < nv; ++v)
  {
    const int* begin = mesh.VertexTrianglesBegin(v);
    const int valence = mesh.VertexValence(v);
    if (valence < 2)
    {
      continue;
    }
    fanParent.resize(valence);
    std::iota(fanParent.begin(), fanParent.end(), 0);
    for (int i = 0; i < valence; ++i)
    {
      const int t = begin[i];
      for (int k = 0; k < 3; ++k)
      {
        const int n = mesh.TriangleNeighbor(t, k);
        const bool edgeHasV = mesh.Tri(t)[k] == v || mesh.Tri(t)[(k + 1) % 3] == v;
        if (n < 0 || !edgeHasV)
        {
          continue;
        }
        const int j = static_cast<int>(std::find(begin, begin + valence, n) - begin);
        if (j < valence)
        {
          fanParent[FindRoot(fanParent, i)] = FindRoot(fanParent, j);
        }
      }
    }
    int fans = 0;
    for (int i = 0; i < valence; ++i)
    {
      fans += FindRoot(fanParent, i) == i;
    }
    r.nonManifoldVertices += fans > 1;
  }
  if (r.nonManifoldVertices > 0)
  {
    r.errors.push_back(Count(r.nonManifoldVertices, "non-manifold (pinched) vertex", "non-manifold (pinched) vertices"));
  }

  // Components over shared vertices (so that pieces joined only at a vertex or a non-manifold
  // edge still count as one; those defects are reported above).
  {
    std::vector<int> parent(nv);
    std::iota(parent.begin(), parent.end(), 0);
    for (const Triangle& tri : mesh.Triangles())
    {
      parent[FindRoot(parent, tri[0])] = FindRoot(parent, tri[1]);
      parent[FindRoot(parent, tri[1])] = FindRoot(parent, tri[2]);
    }
    for (int v = 0; v < nv; ++v)
    {
      r.components += used[v] && FindRoot(parent, v) == v;
    }
  }
  if (r.components > 1)
  {
    r.errors.push_back("the surface has " + std::to_string(r.components) + " connected components (expected 1)");
  }

  // Orientation: neighbours across a manifold edge must traverse it in opposite directions.
  auto agrees = [&mesh](int t, int k, int n) {
    const int a = mesh.Tri(t)[k];
    const int b = mesh.Tri(t)[(k + 1) % 3];
    const int la = mesh.LocalIndex(n, a);
    return mesh.Tri(n)[(la + 2) % 3] == b; // n runs b -> a
  };
  for (int t = 0; t < nt; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int n = mesh.TriangleNeighbor(t, k);
      if (n > t && !agrees(t, k, n))
      {
        ++r.inconsistentEdges;
      }
    }
  }

  const bool topologyOk = r.boundaryEdges == 0 && r.nonManifoldEdges == 0 && r.nonManifoldVertices == 0 &&
    r.components == 1 && r.degenerateTriangles == 0 && r.duplicateTriangles == 0;

  if (r.inconsistentEdges > 0 && topologyOk)
  {
    // Propagate the orientation of triangle 0; a contradiction means the surface is non-orientable.
    std::vector<signed char> flip(nt, -1);
    std::vector<int> stack = { 0 };
    flip[0] = 0;
    while (!stack.empty() && !r.nonOrientable)
    {
      const int t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const int n = mesh.TriangleNeighbor(t, k);
        const signed char want = static_cast<signed char>(flip[t] ^ (agrees(t, k, n) ? 0 : 1));
        if (flip[n] < 0)
        {
          flip[n] = want;
          stack.push_back(n);
        }
        else if (flip[n] != want)
        {
          r.nonOrientable = true;
          break;
        }
      }
    }
    if (r.nonOrientable)
    {
      r.errors.push_back("non-orientable surface (" +
        Count(r.inconsistentEdges, "edge with inconsistent orientation", "edges with inconsistent orientation") + ")");
    }
    else if (repair)
    {
      std::vector<Vec3> points = mesh.Points();
      std::vector<Triangle> triangles = mesh.Triangles();
      int flipped = 0;
      for (int t = 0; t < nt; ++t)
      {
        if (flip[t])
        {
          std::swap(triangles[t][1], triangles[t][2]);
          ++flipped;
        }
      }
      mesh.SetGeometry(std::move(points), std::move(triangles));
      mesh.BuildAdjacency();
      r.reorientedConsistently = true;
      r.warnings.push_back("inconsistent orientation on " + Count(r.inconsistentEdges, "edge", "edges") + ": " +
        Count(flipped, "triangle was", "triangles were") + " reversed");
    }
    else
    {
      r.errors.push_back("inconsistent orientation on " + Count(r.inconsistentEdges, "edge", "edges"));
    }
  }

  if (topologyOk && !r.nonOrientable && r.nonFinitePoints == 0 &&
    (r.inconsistentEdges == 0 || r.reorientedConsistently))
  {
    // A closed surface that encloses no volume (two layers on top of each other, e.g. an
    // octahedron with its two apexes at one point) has no inside: orientation is undefined.
    const double volume = mesh.SignedVolume();
    const double diagonal = mesh.BoundingBoxDiagonal();
    if (!(std::abs(volume) > 1e-12 * diagonal * diagonal * diagonal))
    {
      std::ostringstream message;
      message << "the surface encloses no volume (signed volume " << volume << "): it is flat or overlaps itself";
      r.errors.push_back(message.str());
    }
    else if (volume < 0)
    {
      if (repair)
      {
        mesh.FlipOrientation();
        r.flippedInward = true;
        r.warnings.push_back("the surface was oriented inward (negative volume): every triangle was reversed");
      }
      else
      {
        r.errors.push_back("the surface is oriented inward (negative volume)");
      }
    }
  }

  const int usedPoints = nv - r.unusedPoints;
  r.eulerCharacteristic = usedPoints - mesh.NumberOfEdges() + nt;
  if (r.errors.empty())
  {
    r.genus = (2 - r.eulerCharacteristic) / 2;
  }
  return r;
}

} // namespace polycube
