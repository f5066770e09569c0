#include "HexSmoothing.h"

#include "HexQuality.h"
#include "Labels.h"
#include "TriangleClosestPoint.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <map>

namespace polycube
{

namespace
{
enum VertexKind : char
{
  Interior = 0,
  Face = 1,
  Crease = 2,
  Corner = 3
};

Eigen::Vector3d ClosestOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d d = b - a;
  const double l = d.squaredNorm();
  const double t = l > 0.0 ? std::clamp((p - a).dot(d) / l, 0.0, 1.0) : 0.0;
  return a + t * d;
}

// Sorted unique neighbour lists from edge pairs (CSR).
void BuildNeighbours(int n, std::vector<std::array<int, 2>>& edges, std::vector<int>& offsets, std::vector<int>& ids)
{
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
} // namespace

void HexSmoothing::Smooth(HexMesh& mesh, const TriangleMesh& surface, const std::vector<int>& labels,
  HexSmoothingResult* result) const
{
  HexSmoothingResult info;
  const HexQualityStatistics before = ComputeHexQuality(mesh);
  info.minimumBefore = before.minimum;
  info.meanBefore = before.mean;
  const int n = mesh.NumberOfPoints();
  const bool hasPolycube = static_cast<int>(mesh.polycubePoints.size()) == n;

  // Boundary quads, their labels, vertex kinds.
  const std::vector<Quad> quads = mesh.BoundaryQuads();
  std::vector<int> quadLabel(quads.size(), -1);
  std::vector<std::array<int, 6>> labelCount(n, std::array<int, 6>{});
  std::vector<VertexKind> kind(n, Interior);
  for (size_t i = 0; i < quads.size(); ++i)
  {
    const Quad& q = quads[i];
    const std::vector<Eigen::Vector3d>& p = hasPolycube ? mesh.polycubePoints : mesh.points;
    const Eigen::Vector3d normal = (p[q[2]] - p[q[0]]).cross(p[q[3]] - p[q[1]]);
    quadLabel[i] = normal.squaredNorm() > 0.0 ? ClosestLabel(normal) : 0;
    for (int v : q)
    {
      ++labelCount[v][quadLabel[i]];
      kind[v] = Face;
    }
  }
  // Boundary edges with their two quad labels; crease edges join quads of different labels.
  std::map<std::array<int, 2>, std::array<int, 2>> edgeLabels;
  for (size_t i = 0; i < quads.size(); ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      std::array<int, 2> e = { quads[i][k], quads[i][(k + 1) % 4] };
      if (e[0] > e[1]) std::swap(e[0], e[1]);
      auto it = edgeLabels.find(e);
      if (it == edgeLabels.end())
        edgeLabels.emplace(e, std::array<int, 2>{ quadLabel[i], -1 });
      else
        it->second[1] = quadLabel[i];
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
  std::vector<int> hexOffsets, hexIds, boundaryOffsets, boundaryIds, creaseOffsets, creaseIds;
  BuildNeighbours(n, hexEdges, hexOffsets, hexIds);
  BuildNeighbours(n, boundaryEdges, boundaryOffsets, boundaryIds);
  BuildNeighbours(n, creaseEdges, creaseOffsets, creaseIds);
  std::vector<int> faceLabel(n, -1);
  for (int v = 0; v < n; ++v)
  {
    if (kind[v] == Interior) continue;
    int distinct = 0;
    for (int l = 0; l < 6; ++l)
    {
      if (labelCount[v][l] > 0)
      {
        ++distinct;
        faceLabel[v] = l;
      }
    }
    if (distinct >= 3 || (distinct == 2 && creaseOffsets[v + 1] - creaseOffsets[v] != 2))
      kind[v] = Corner;
    else if (distinct == 2)
      kind[v] = Crease;
    info.faceVertices += kind[v] == Face;
    info.creaseVertices += kind[v] == Crease;
    info.cornerVertices += kind[v] == Corner;
  }
  info.interiorVertices = n - info.faceVertices - info.creaseVertices - info.cornerVertices;

  // Projection targets.
  std::array<TriangleClosestPoint, 6> perLabel;
  TriangleClosestPoint all;
  const bool useLabels = static_cast<int>(labels.size()) == surface.NumberOfTriangles();
  if (useLabels)
  {
    std::array<std::vector<std::array<int, 3>>, 6> tris;
    for (int t = 0; t < surface.NumberOfTriangles(); ++t)
    {
      if (IsValidLabel(labels[t])) tris[labels[t]].push_back(surface.Tri(t));
    }
    for (int l = 0; l < 6; ++l) perLabel[l].Build(surface.Points(), tris[l]);
  }
  all.Build(surface.Points(), surface.Triangles());
  const std::vector<Eigen::Vector3d> initial = mesh.points;

  // Vertex -> hexes.
  std::vector<int> incidentOffsets(n + 1, 0), incident;
  for (const Hex& h : mesh.hexes)
    for (int v : h) ++incidentOffsets[v + 1];
  for (int v = 0; v < n; ++v) incidentOffsets[v + 1] += incidentOffsets[v];
  incident.resize(incidentOffsets[n]);
  {
    std::vector<int> fill(incidentOffsets.begin(), incidentOffsets.end() - 1);
    for (int h = 0; h < mesh.NumberOfHexes(); ++h)
      for (int v : mesh.hexes[h]) incident[fill[v]++] = h;
  }

  // Boundary vertices stay on the input surface: face vertices on the triangles of their label,
  // crease vertices on their initial crease polyline.
  auto project = [&](int v, const Eigen::Vector3d& target) -> Eigen::Vector3d {
    if (kind[v] == Face)
    {
      const TriangleClosestPoint& tree =
        useLabels && perLabel[faceLabel[v]].NumberOfTriangles() > 0 ? perLabel[faceLabel[v]] : all;
      Eigen::Vector3d closest;
      int triangle = 0;
      tree.Closest(target, closest, triangle);
      return closest;
    }
    if (kind[v] == Crease)
    {
      const int a = creaseIds[creaseOffsets[v]], b = creaseIds[creaseOffsets[v] + 1];
      const Eigen::Vector3d pa = ClosestOnSegment(target, initial[a], initial[v]);
      const Eigen::Vector3d pb = ClosestOnSegment(target, initial[v], initial[b]);
      return (pa - target).squaredNorm() < (pb - target).squaredNorm() ? pa : pb;
    }
    return target;
  };
  // Minimum and mean scaled Jacobian of the hexes around v; a collapsed edge (exactly 0) counts
  // as worse than any inverted hex, so that no move merges two vertices.
  auto incidentQuality = [&](int v, double& mean) {
    double q = 1e300;
    mean = 0.0;
    for (int i = incidentOffsets[v]; i < incidentOffsets[v + 1]; ++i)
    {
      const double h = HexScaledJacobian(mesh, incident[i]);
      q = std::min(q, h == 0.0 ? -2.0 : h);
      mean += h;
    }
    mean /= std::max(1, incidentOffsets[v + 1] - incidentOffsets[v]);
    return q;
  };

  double threshold = before.minimum;
  for (int sweep = 0; sweep < this->iterations; ++sweep)
  {
    int accepted = 0;
    for (int v = 0; v < n; ++v)
    {
      const VertexKind k = kind[v];
      if (k == Corner || (k == Interior && !this->smoothInterior) || (k != Interior && !this->smoothBoundary))
      {
        continue;
      }
      const std::vector<int>& off = k == Interior ? hexOffsets : (k == Face ? boundaryOffsets : creaseOffsets);
      const std::vector<int>& ids = k == Interior ? hexIds : (k == Face ? boundaryIds : creaseIds);
      if (off[v + 1] == off[v]) continue;
      Eigen::Vector3d average = Eigen::Vector3d::Zero();
      for (int i = off[v]; i < off[v + 1]; ++i) average += mesh.points[ids[i]];
      average /= double(off[v + 1] - off[v]);
      const Eigen::Vector3d target = project(v, mesh.points[v] + this->relaxation * (average - mesh.points[v]));
      const Eigen::Vector3d old = mesh.points[v];
      double oldMin = 1e300, oldSum = 0.0;
      for (int i = incidentOffsets[v]; i < incidentOffsets[v + 1]; ++i)
      {
        const double q = HexScaledJacobian(mesh, incident[i]);
        oldMin = std::min(oldMin, q);
        oldSum += q;
      }
      mesh.points[v] = target;
      double newMin = 1e300, newSum = 0.0;
      for (int i = incidentOffsets[v]; i < incidentOffsets[v + 1] && newMin > 0.0; ++i)
      {
        const double q = HexScaledJacobian(mesh, incident[i]);
        newMin = std::min(newMin, q);
        newSum += q;
      }
      // Keep the move if no incident hex drops below the sweep's minimum (nor to <= 0): every
      // hex is >= threshold already, so the mesh minimum cannot decrease. And only if it helps
      // locally: a better worst incident hex or a better incident sum (plain Laplacian moves
      // lower the mean on an already good grid).
      if (newMin > 0.0 && newMin >= threshold && (newMin > oldMin || newSum >= oldSum))
      {
        ++accepted;
      }
      else
      {
        mesh.points[v] = old;
        ++info.rejectedMoves;
      }
    }
    info.acceptedMoves += accepted;
    ++info.sweeps;
    threshold = ComputeHexQuality(mesh).minimum;
    if (accepted == 0) break;
  }

  // Worst-hex optimisation: every movable vertex of a hex below the quality threshold tries
  // steps along the 26 lattice directions at a few lengths (projected like above) and takes the
  // one that best raises the minimum (then the mean) scaled Jacobian of its incident hexes.
  // Only those hexes change and their minimum does not drop, so the mesh minimum never
  // decreases; inverted hexes can be repaired (the Laplacian pass above never moves them).
  std::vector<Eigen::Vector3d> directions;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        if (dx || dy || dz) directions.push_back(Eigen::Vector3d(dx, dy, dz).normalized());
  std::vector<double> quality;
  for (int sweep = 0; sweep < this->optimizationIterations; ++sweep)
  {
    ComputeHexQuality(mesh, &quality);
    std::vector<char> bad(n, 0);
    for (int h = 0; h < mesh.NumberOfHexes(); ++h)
    {
      if (quality[h] < this->optimizationThreshold)
        for (int v : mesh.hexes[h]) bad[v] = 1;
    }
    int improved = 0;
    for (int v = 0; v < n; ++v)
    {
      if (!bad[v] || kind[v] == Corner || (kind[v] == Interior && !this->smoothInterior) ||
        (kind[v] != Interior && !this->smoothBoundary))
      {
        continue;
      }
      double edge = 0.0;
      for (int i = hexOffsets[v]; i < hexOffsets[v + 1]; ++i) edge += (mesh.points[hexIds[i]] - mesh.points[v]).norm();
      edge /= std::max(1, hexOffsets[v + 1] - hexOffsets[v]);
      const Eigen::Vector3d old = mesh.points[v];
      double oldMean = 0.0;
      const double oldMin = incidentQuality(v, oldMean);
      // Score: the incident minimum, then (weighted 0.2) the incident mean, so that raising the
      // worst hex does not flatten its neighbours more than needed; the minimum may not drop.
      double bestScore = oldMin + 0.2 * oldMean;
      Eigen::Vector3d best = old;
      auto tryPosition = [&](const Eigen::Vector3d& p) {
        mesh.points[v] = project(v, p);
        double mean = 0.0;
        const double q = incidentQuality(v, mean);
        if (q >= oldMin && q + 0.2 * mean > bestScore + 1e-9)
        {
          bestScore = q + 0.2 * mean;
          best = mesh.points[v];
        }
      };
      // Towards the neighbour average (the way out of a fold), then the lattice directions.
      const std::vector<int>& off = kind[v] == Interior ? hexOffsets : (kind[v] == Face ? boundaryOffsets : creaseOffsets);
      const std::vector<int>& ids = kind[v] == Interior ? hexIds : (kind[v] == Face ? boundaryIds : creaseIds);
      if (off[v + 1] > off[v])
      {
        Eigen::Vector3d average = Eigen::Vector3d::Zero();
        for (int i = off[v]; i < off[v + 1]; ++i) average += mesh.points[ids[i]];
        average /= double(off[v + 1] - off[v]);
        for (double f : { 1.0, 0.5, 0.25 }) tryPosition(old + f * (average - old));
      }
      for (double step : { 0.2, 0.05, 0.01 })
      {
        for (const Eigen::Vector3d& d : directions) tryPosition(old + step * edge * d);
      }
      mesh.points[v] = best;
      if (best != old)
      {
        ++improved;
        ++info.optimizedMoves;
      }
    }
    ++info.optimizationSweeps;
    if (improved == 0) break;
  }

  const HexQualityStatistics after = ComputeHexQuality(mesh);
  info.minimumAfter = after.minimum;
  info.meanAfter = after.mean;
  if (result) *result = info;
}

} // namespace polycube
