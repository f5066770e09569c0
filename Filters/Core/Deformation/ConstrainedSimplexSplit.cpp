#include "ConstrainedSimplexSplit.h"

#include "SimplexKeys.h"

#include <cstdint>
#include <initializer_list>
#include <unordered_map>
#include <unordered_set>

namespace polycube
{

namespace
{
// SplitConstrainedSimplices with the surface's edges and triangles as keys.
int SplitInteriorSimplices(TetMesh& mesh, const std::array<std::vector<int>, 3>& planeSets,
  const std::unordered_set<uint64_t>& surfaceEdges, const std::unordered_set<uint64_t>& surfaceFaces)
{
  const int nsv = mesh.numberOfSurfacePoints;
  auto shareSet = [&](std::initializer_list<int> vertices) {
    for (int v : vertices)
    {
      if (v >= nsv)
      {
        return false;
      }
    }
    for (int d = 0; d < 3; ++d)
    {
      const int first = planeSets[d][*vertices.begin()];
      bool all = first >= 0;
      for (int v : vertices)
      {
        all = all && planeSets[d][v] == first;
      }
      if (all)
      {
        return true;
      }
    }
    return false;
  };
  static const int edges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
  static const int faces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
  std::unordered_map<uint64_t, int> inserted;
  std::unordered_map<uint64_t, int> insertedFace;
  const int before = mesh.NumberOfPoints();
  std::vector<Tet> work = mesh.tets, next;
  bool changed = true;
  while (changed)
  {
    changed = false;
    next.clear();
    for (const Tet& tet : work)
    {
      int bestEdge = -1;
      uint64_t bestKey = 0;
      for (int e = 0; e < 6; ++e)
      {
        const int a = tet[edges[e][0]], b = tet[edges[e][1]];
        const uint64_t key = EdgeKey(a, b);
        if ((bestEdge < 0 || key < bestKey) && shareSet({ a, b }) && !surfaceEdges.count(key))
        {
          bestEdge = e;
          bestKey = key;
        }
      }
      if (bestEdge >= 0)
      {
        const int a = tet[edges[bestEdge][0]], b = tet[edges[bestEdge][1]];
        auto it = inserted.find(bestKey);
        if (it == inserted.end())
        {
          mesh.points.push_back(0.5 * (mesh.points[a] + mesh.points[b]));
          it = inserted.emplace(bestKey, mesh.NumberOfPoints() - 1).first;
        }
        Tet t0 = tet, t1 = tet;
        t0[edges[bestEdge][0]] = it->second;
        t1[edges[bestEdge][1]] = it->second;
        next.push_back(t0);
        next.push_back(t1);
        changed = true;
        continue;
      }
      int badFace = -1;
      for (int f = 0; f < 4 && badFace < 0; ++f)
      {
        const int a = tet[faces[f][0]], b = tet[faces[f][1]], c = tet[faces[f][2]];
        if (shareSet({ a, b, c }) && !surfaceFaces.count(FaceKey(a, b, c)))
        {
          badFace = f;
        }
      }
      if (badFace >= 0)
      {
        const int a = tet[faces[badFace][0]], b = tet[faces[badFace][1]], c = tet[faces[badFace][2]];
        const uint64_t key = FaceKey(a, b, c);
        auto it = insertedFace.find(key);
        if (it == insertedFace.end())
        {
          mesh.points.push_back((mesh.points[a] + mesh.points[b] + mesh.points[c]) / 3.0);
          it = insertedFace.emplace(key, mesh.NumberOfPoints() - 1).first;
        }
        for (int k = 0; k < 3; ++k)
        {
          Tet child = tet;
          child[faces[badFace][k]] = it->second;
          next.push_back(child);
        }
        changed = true;
        continue;
      }
      if (shareSet({ tet[0], tet[1], tet[2], tet[3] }))
      {
        mesh.points.push_back(0.25 * (mesh.points[tet[0]] + mesh.points[tet[1]] + mesh.points[tet[2]] + mesh.points[tet[3]]));
        for (int k = 0; k < 4; ++k)
        {
          Tet child = tet;
          child[k] = mesh.NumberOfPoints() - 1;
          next.push_back(child);
        }
        changed = true;
        continue;
      }
      next.push_back(tet);
    }
    work.swap(next);
  }
  mesh.tets = work;
  // Boundary faces keep their vertices; find their new owners.
  std::unordered_map<uint64_t, int> owner;
  owner.reserve(mesh.boundaryFaces.size());
  for (size_t i = 0; i < mesh.boundaryFaces.size(); ++i)
  {
    const auto& f = mesh.boundaryFaces[i];
    owner.emplace(FaceKey(f[0], f[1], f[2]), static_cast<int>(i));
  }
  for (int t = 0; t < mesh.NumberOfTets(); ++t)
  {
    const Tet& tet = mesh.tets[t];
    for (const auto& f : faces)
    {
      if (tet[f[0]] < nsv && tet[f[1]] < nsv && tet[f[2]] < nsv)
      {
        const auto it = owner.find(FaceKey(tet[f[0]], tet[f[1]], tet[f[2]]));
        if (it != owner.end())
        {
          mesh.boundaryFaceTet[it->second] = t;
        }
      }
    }
  }
  return mesh.NumberOfPoints() - before;
}
} // namespace

int SplitConstrainedSimplices(TetMesh& mesh, const TriangleMesh& surface, const std::array<std::vector<int>, 3>& planeSets)
{
  std::unordered_set<uint64_t> surfaceEdges, surfaceFaces;
  surfaceEdges.reserve(3 * surface.NumberOfTriangles());
  surfaceFaces.reserve(2 * surface.NumberOfTriangles());
  for (const Triangle& tri : surface.Triangles())
  {
    surfaceFaces.insert(FaceKey(tri[0], tri[1], tri[2]));
    for (int k = 0; k < 3; ++k)
    {
      surfaceEdges.insert(EdgeKey(tri[k], tri[(k + 1) % 3]));
    }
  }
  return SplitInteriorSimplices(mesh, planeSets, surfaceEdges, surfaceFaces);
}

} // namespace polycube
