#include "HexSmoothing.h"

#include "HexQuality.h"
#include "HexSurfaceDistance.h"
#include "Labels.h"
#include "MovingVertexQuality.h"
#include "TriangleClosestPoint.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace polycube
{

namespace
{
// No early stop for a trial evaluation (HexSmoothing::Smooth's trialQuality).
constexpr double noBound = -std::numeric_limits<double>::infinity();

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

// Marks the vertices of the inverted hexes (scaled Jacobian <= 0) and of the hexes within `rings`
// vertex rings of them; false when no hex is inverted.
bool MarkAroundInverted(const HexMesh& mesh, const std::vector<double>& quality, int rings, std::vector<char>& marked)
{
  bool any = false;
  for (int h = 0; h < mesh.NumberOfHexes(); ++h)
  {
    if (quality[h] > 0.0) continue;
    any = true;
    for (int v : mesh.hexes[h]) marked[v] = 1;
  }
  for (int r = 0; any && r < rings; ++r)
  {
    std::vector<char> grown = marked;
    for (const Hex& hex : mesh.hexes)
    {
      if (std::any_of(hex.begin(), hex.end(), [&](int v) { return marked[v] != 0; }))
        for (int v : hex) grown[v] = 1;
    }
    marked.swap(grown);
  }
  return any;
}
} // namespace

void HexSmoothing::Smooth(HexMesh& mesh, const TriangleMesh& surface, const std::vector<int>& labels,
  HexSmoothingResult* result) const
{
  HexSmoothingResult info;
  // Progress after a sweep; false (and result.aborted) when the callback asks to stop.
  auto keepGoing = [&](double fraction) {
    if (this->progress && !info.aborted && !this->progress(std::min(1.0, fraction))) info.aborted = true;
    return !info.aborted;
  };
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

  const bool snapCreases = this->fittingTolerance > 0.0 && this->smoothBoundary;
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
      const Eigen::Vector3d& onLine = (pa - target).squaredNorm() < (pb - target).squaredNorm() ? pa : pb;
      if (!snapCreases) return onLine;
      // The polyline is a chord of the surface where the crease is curved: back onto it.
      Eigen::Vector3d closest;
      int triangle = 0;
      all.Closest(onLine, closest, triangle);
      return closest;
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
  // The same for trial positions of one vertex (the others fixed): prepareTrials(v), then
  // trialQuality(p, mean) is incidentQuality(v, mean) with v at p, bit for bit, for about half
  // the cost. Where the caller rejects the position anyway it stops early and returns -inf:
  // at a hex below `below` (the minimum would be), or when the score minimum + 0.2 mean could
  // not exceed `beat` even if the hexes left were perfect.
  MovingVertexQuality trials;
  auto prepareTrials = [&](int v) {
    trials.Prepare(mesh, v, incident.data() + incidentOffsets[v], incidentOffsets[v + 1] - incidentOffsets[v]);
  };
  auto trialQuality = [&](const Eigen::Vector3d& p, double& mean, double below = noBound, double beat = noBound) {
    double q = 1e300;
    mean = 0.0;
    const int m = trials.NumberOfHexes();
    for (int i = 0; i < m; ++i)
    {
      const double h = trials.Evaluate(i, p);
      const double counted = h == 0.0 ? -2.0 : h;
      // A scaled Jacobian is at most 1; the margins are far above the rounding of the sums.
      if (counted < below || std::min(q, counted) + 0.2 * (mean + h + (m - 1 - i) * (1.0 + 1e-12)) / m + 1e-12 <= beat)
      {
        mean = 0.0;
        return noBound;
      }
      q = std::min(q, counted);
      mean += h;
    }
    mean /= std::max(1, m);
    return q;
  };

  // Surface fidelity. The deviation of a boundary quad is the larger of (a) the distance from its
  // 4 x 4 parameter grid, centre and edge midpoints to the surface and (b) the distance to the
  // quad of the surface samples (vertices and triangle centroids) that were farther than a
  // quarter of the tolerance from the boundary at the last assignment and whose closest quad it
  // is (samples closer than that are picked up at the next assignment). Boundary moves of the quality passes are guarded by it
  // (header), so that smoothing for quality cannot pull the boundary across a fillet or off a
  // thin feature; the fitting pass lowers it where it is above the tolerance.
  const double tolerance = this->fittingTolerance * surface.BoundingBoxDiagonal();
  std::vector<int> quadOffsets(n + 1, 0), vertexQuads;
  for (const Quad& q : quads)
    for (int v : q) ++quadOffsets[v + 1];
  for (int v = 0; v < n; ++v) quadOffsets[v + 1] += quadOffsets[v];
  vertexQuads.resize(quadOffsets[n]);
  {
    std::vector<int> fill(quadOffsets.begin(), quadOffsets.end() - 1);
    for (size_t i = 0; i < quads.size(); ++i)
      for (int v : quads[i]) vertexQuads[fill[v]++] = static_cast<int>(i);
  }
  std::vector<Eigen::Vector3d> samples(surface.Points().begin(), surface.Points().end());
  for (const Triangle& t : surface.Triangles())
    samples.push_back((surface.Point(t[0]) + surface.Point(t[1]) + surface.Point(t[2])) / 3.0);
  // A surface much finer than the hexes needs no more than ~64 samples per boundary quad (each
  // reassignment queries every sample): keep every k-th. The bundled models stay below that.
  const size_t sampleCap = std::max<size_t>(20000, 64 * quads.size());
  if (samples.size() > sampleCap)
  {
    const size_t stride = (samples.size() + sampleCap - 1) / sampleCap;
    size_t kept = 0;
    for (size_t i = 0; i < samples.size(); i += stride) samples[kept++] = samples[i];
    samples.resize(kept);
  }
  // Samples farther than a quarter of the tolerance from the boundary, per closest quad (CSR).
  std::vector<int> farOffsets(quads.size() + 1, 0), farSamples;
  // Each sample's closest fan triangle at the last assignment (fan k of quad i is 4 i + k in
  // every rebuild): when the distance to it is already within the quarter tolerance, the sample
  // is not far and needs no query.
  std::vector<int> sampleHint(samples.size(), -1);
  auto assignSamples = [&]() {
    // The quads as HexSurfaceDistance measures them.
    TriangleClosestPoint boundary;
    BuildQuadFans(mesh.points, quads, boundary);
    std::vector<int> owner(samples.size(), -1);
    std::fill(farOffsets.begin(), farOffsets.end(), 0);
    const double near = 0.0625 * tolerance * tolerance;
    Eigen::Vector3d closest;
    for (size_t s = 0; s < samples.size(); ++s)
    {
      int& triangle = sampleHint[s];
      if (triangle >= 0)
      {
        const auto& t = boundary.Corners(triangle);
        if ((TriangleClosestPoint::ClosestOnTriangle(samples[s], t[0], t[1], t[2]) - samples[s]).squaredNorm() <= near)
          continue;
      }
      if (boundary.Closest(samples[s], closest, triangle) > near)
      {
        owner[s] = triangle / 4;
        ++farOffsets[owner[s] + 1];
      }
    }
    for (size_t i = 0; i < quads.size(); ++i) farOffsets[i + 1] += farOffsets[i];
    farSamples.resize(farOffsets[quads.size()]);
    std::vector<int> fill(farOffsets.begin(), farOffsets.end() - 1);
    for (size_t s = 0; s < samples.size(); ++s)
      if (owner[s] >= 0) farSamples[fill[owner[s]]++] = static_cast<int>(s);
  };
  // The points of a quad's bilinear patch that the deviation measures: the 4 x 4 parameter grid
  // without its corners (HexSurfaceDistance's first samples), the centre and the edge midpoints,
  // where a face bulges most and which that grid misses (the certified distance finds them:
  // rocker-arm's hub had a quad at 0.96 % on the grid and 1.35 % near its middle).
  std::vector<std::pair<double, double>> facePoints;
  for (int u = 0; u <= 3; ++u)
    for (int w = 0; w <= 3; ++w)
      if (!((u == 0 || u == 3) && (w == 0 || w == 3))) facePoints.emplace_back(u / 3.0, w / 3.0);
  for (const auto& middle : { std::pair<double, double>{ 0.5, 0.5 }, { 0.5, 0.0 }, { 1.0, 0.5 }, { 0.5, 1.0 }, { 0.0, 0.5 } })
    facePoints.push_back(middle);
  // Most deviation queries re-measure points that barely moved, so each quad keeps, per point,
  // the triangle that was closest at its last query: the distance to that triangle bounds the
  // point's distance from above, and a point whose bound cannot change the result needs no
  // query. A quad whose corners have not moved since its last full measurement reuses it.
  const int pointsPerQuad = static_cast<int>(facePoints.size());
  std::vector<int> pointHint(quads.size() * pointsPerQuad, -1);
  struct MeasuredPatch
  {
    std::array<Eigen::Vector3d, 4> corners;
    double worst = -1.0; // < 0: none
    Eigen::Vector3d from, to;
  };
  std::vector<MeasuredPatch> measured(quads.size());
  // Deviation of quad i; `from`/`to` receive the worst pair (hex point, surface point). Stops
  // as soon as it exceeds `limit` (the value returned is then a lower bound above the limit).
  // `decisionOnly`: the caller only asks whether the deviation exceeds `limit`, so a value at
  // most `limit` may be returned lower than the deviation.
  auto quadDeviation = [&](int i, Eigen::Vector3d* from = nullptr, Eigen::Vector3d* to = nullptr,
                         double limit = std::numeric_limits<double>::infinity(), bool decisionOnly = false) {
    const Quad& q = quads[i];
    const Eigen::Vector3d& a = mesh.points[q[0]];
    const Eigen::Vector3d& b = mesh.points[q[1]];
    const Eigen::Vector3d& c = mesh.points[q[2]];
    const Eigen::Vector3d& d = mesh.points[q[3]];
    double worst = 0.0;
    MeasuredPatch& patch = measured[i];
    if (patch.worst >= 0.0 && patch.corners[0] == a && patch.corners[1] == b && patch.corners[2] == c &&
      patch.corners[3] == d)
    {
      worst = patch.worst;
      if (worst > 0.0)
      {
        if (from) *from = patch.from;
        if (to) *to = patch.to;
      }
      if (worst > limit) return worst;
    }
    else
    {
      int* hints = &pointHint[static_cast<size_t>(i) * pointsPerQuad];
      const double skipBelow = decisionOnly ? limit : 0.0;
      Eigen::Vector3d closest, worstFrom = a, worstTo = a;
      for (int k = 0; k < pointsPerQuad; ++k)
      {
        const Eigen::Vector3d p = BilinearPoint(a, b, c, d, facePoints[k].first, facePoints[k].second);
        if (hints[k] >= 0)
        {
          // The tree's minimum is at most this (the same computation on one of its triangles).
          const auto& t = all.Corners(hints[k]);
          const double bound = std::sqrt((TriangleClosestPoint::ClosestOnTriangle(p, t[0], t[1], t[2]) - p).squaredNorm());
          if (bound <= worst || bound <= skipBelow) continue;
        }
        const double distance = std::sqrt(all.Closest(p, closest, hints[k]));
        if (distance > worst)
        {
          worst = distance;
          worstFrom = p;
          worstTo = closest;
          if (worst > limit)
          {
            if (from) *from = p;
            if (to) *to = closest;
            return worst;
          }
        }
      }
      if (!decisionOnly)
      {
        patch.corners = { a, b, c, d };
        patch.worst = worst;
        patch.from = worstFrom;
        patch.to = worstTo;
      }
      if (worst > 0.0)
      {
        if (from) *from = worstFrom;
        if (to) *to = worstTo;
      }
    }
    const Eigen::Vector3d centre = 0.25 * (a + b + c + d);
    for (int k = farOffsets[i]; k < farOffsets[i + 1]; ++k)
    {
      const Eigen::Vector3d& s = samples[farSamples[k]];
      Eigen::Vector3d p = centre;
      double squared = 1e300;
      for (int e = 0; e < 4; ++e)
      {
        const Eigen::Vector3d onFan =
          TriangleClosestPoint::ClosestOnTriangle(s, mesh.points[q[e]], mesh.points[q[(e + 1) % 4]], centre);
        if ((onFan - s).squaredNorm() < squared)
        {
          squared = (onFan - s).squaredNorm();
          p = onFan;
        }
      }
      const double distance = std::sqrt(squared);
      if (distance > worst)
      {
        worst = distance;
        if (from) *from = p;
        if (to) *to = s;
        if (worst > limit) return worst;
      }
    }
    return worst;
  };
  // Whether no quad around boundary vertex v deviates more than `allowed` (stops at the first).
  auto deviationWithin = [&](int v, double allowed) {
    for (int k = quadOffsets[v]; k < quadOffsets[v + 1]; ++k)
      if (quadDeviation(vertexQuads[k], nullptr, nullptr, allowed, true) > allowed) return false;
    return true;
  };
  const bool guard = this->fittingTolerance > 0.0 && this->smoothBoundary;
  if (guard)
  {
    // Corners stay where the map put them, which is off the surface where the map is coarse:
    // move each to its closest surface point unless an incident hex would drop below
    // min(its worst before, the quality floor).
    for (int v = 0; v < n; ++v)
    {
      if (kind[v] != Corner) continue;
      const Eigen::Vector3d old = mesh.points[v];
      double mean = 0.0;
      const double floor = std::min(incidentQuality(v, mean), this->fittingQualityFloor);
      int triangle = 0;
      all.Closest(old, mesh.points[v], triangle);
      const double q = incidentQuality(v, mean);
      if (q > 0.0 && q >= floor)
        ++info.snappedCorners;
      else
        mesh.points[v] = old;
    }
  }

  // An upper bound of the deviation of every boundary quad: exact after the surface samples are
  // (re)assigned, raised by the length of every later move of one of its corners (a corner
  // moving by d moves every point of its quads by at most d, so no deviation changes by more),
  // and recomputed where a bound above the tolerance would decide a move.
  std::vector<double> quadCache(quads.size(), 0.0);
  auto refreshFidelity = [&]() {
    assignSamples();
    for (size_t i = 0; i < quads.size(); ++i) quadCache[i] = quadDeviation(static_cast<int>(i));
  };
  auto cachedDeviation = [&](int v) {
    double worst = 0.0;
    for (int k = quadOffsets[v]; k < quadOffsets[v + 1]; ++k) worst = std::max(worst, quadCache[vertexQuads[k]]);
    return worst;
  };
  // Exact deviations of v's quads (stored), and their maximum.
  auto exactDeviation = [&](int v) {
    double worst = 0.0;
    for (int k = quadOffsets[v]; k < quadOffsets[v + 1]; ++k)
    {
      quadCache[vertexQuads[k]] = quadDeviation(vertexQuads[k]);
      worst = std::max(worst, quadCache[vertexQuads[k]]);
    }
    return worst;
  };
  // The deviation of v's quads before a move, for the guard: the bound when it is within the
  // tolerance (then the allowance is the tolerance either way), else exact.
  auto deviationBefore = [&](int v) {
    const double bound = cachedDeviation(v);
    return bound <= tolerance ? bound : exactDeviation(v);
  };
  // Whether boundary vertex v, moved from `old` to where it is now, keeps the deviation of its
  // quads within `allowed`; short moves need no distance queries.
  auto withinDeviation = [&](int v, const Eigen::Vector3d& old, double before, double allowed) {
    if (before + (mesh.points[v] - old).norm() <= allowed) return true;
    return deviationWithin(v, allowed);
  };
  // Records the move of boundary vertex v from `old` in the bounds.
  auto recordMove = [&](int v, const Eigen::Vector3d& old) {
    const double d = (mesh.points[v] - old).norm();
    for (int k = quadOffsets[v]; k < quadOffsets[v + 1]; ++k) quadCache[vertexQuads[k]] += d;
  };
  if (guard) refreshFidelity();
  // Active sets of the optimisation passes: a vertex is tried again only if it or one of its hex
  // neighbours moved in the previous sweep.
  auto isActive = [&](int v, const std::vector<char>& moved) {
    if (moved[v]) return true;
    for (int i = hexOffsets[v]; i < hexOffsets[v + 1]; ++i)
      if (moved[hexIds[i]]) return true;
    return false;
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
      const bool guarded = guard && k != Interior;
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
      // lower the mean on an already good grid). And, for boundary vertices, if it keeps the
      // surface fidelity.
      bool keep = newMin > 0.0 && newMin >= threshold && (newMin > oldMin || newSum >= oldSum);
      // The Laplacian moves are for quality only: their quads must end within the tolerance
      // (allowing max(before, tolerance), as the optimisation below does, leaves spot at 1.03 %
      // instead of 0.76 %: quads already off the surface drift further).
      if (keep && guarded) keep = withinDeviation(v, old, cachedDeviation(v), tolerance);
      if (keep)
      {
        ++accepted;
        if (guarded) recordMove(v, old);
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
    if (guard) refreshFidelity();
    if (!keepGoing(0.15 * (sweep + 1) / this->iterations)) break;
    if (accepted == 0) break;
  }

  // Fitting: the boundary vertices of quads that deviate more than the tolerance try moves along
  // the worst gap of their quads (scaled, since a corner moves a quad point by its bilinear
  // weight only) and along the lattice directions, projected as above; each keeps the move that
  // best lowers the largest (then the mean) deviation of its quads while no incident hex drops
  // below min(its worst before, the quality floor) or to <= 0. Corners too may slide on the
  // surface here: where the map put them is no better than their neighbourhood, and the
  // deviation keeps them at sharp corners.
  std::vector<Eigen::Vector3d> directions;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        if (dx || dy || dz) directions.push_back(Eigen::Vector3d(dx, dy, dz).normalized());
  auto meanEdge = [&](int v) {
    double edge = 0.0;
    for (int i = hexOffsets[v]; i < hexOffsets[v + 1]; ++i) edge += (mesh.points[hexIds[i]] - mesh.points[v]).norm();
    return edge / std::max(1, hexOffsets[v + 1] - hexOffsets[v]);
  };
  std::vector<char> movedBefore(n, 1), movedNow(n, 0);
  // `final`: the pass after the optimisation, where no incident hex may drop below the worst of
  // them before the move (so the minimum cannot drop) instead of down to the quality floor.
  auto fit = [&](bool final) {
    std::fill(movedBefore.begin(), movedBefore.end(), 1);
    for (int sweep = 0; guard && !info.aborted && sweep < this->fittingIterations; ++sweep)
    {
      std::vector<char> far(n, 0);
      for (size_t i = 0; i < quads.size(); ++i)
      {
        if (quadCache[i] > tolerance)
          for (int v : quads[i]) far[v] = kind[v] != Interior;
      }
      std::fill(movedNow.begin(), movedNow.end(), 0);
      int improved = 0;
      for (int v = 0; v < n; ++v)
      {
        if (!far[v] || !isActive(v, movedBefore)) continue;
        const Eigen::Vector3d old = mesh.points[v];
        // The largest and mean deviation of v's quads, and the worst gap, in one pass.
        Eigen::Vector3d gapFrom = old, gapTo = old;
        double oldDeviation = 0.0, deviationSum = 0.0;
        for (int k = quadOffsets[v]; k < quadOffsets[v + 1]; ++k)
        {
          Eigen::Vector3d from = old, to = old;
          const double deviation = quadDeviation(vertexQuads[k], &from, &to);
          deviationSum += deviation;
          if (deviation > oldDeviation)
          {
            oldDeviation = deviation;
            gapFrom = from;
            gapTo = to;
          }
        }
        if (oldDeviation <= tolerance) continue;
        const double oldMeanDeviation = deviationSum / std::max(1, quadOffsets[v + 1] - quadOffsets[v]);
        double unused = 0.0;
        prepareTrials(v);
        const double incidentMinimum = trialQuality(old, unused);
        const double floor = final ? incidentMinimum : std::min(incidentMinimum, this->fittingQualityFloor);
        double bestScore = oldDeviation + 0.25 * oldMeanDeviation;
        Eigen::Vector3d best = old;
        auto tryPosition = [&](const Eigen::Vector3d& p) {
          if (kind[v] == Corner)
          {
            int triangle = 0;
            all.Closest(p, mesh.points[v], triangle);
          }
          else
          {
            mesh.points[v] = project(v, p);
          }
          double mean = 0.0;
          // (q > 0 and q >= floor) is q >= max(floor, the smallest positive double).
          const double q = trialQuality(mesh.points[v], mean, std::max(floor, std::numeric_limits<double>::denorm_min()));
          if (!(q > 0.0 && q >= floor)) return;
          // The move is kept if its quads' largest deviation stays <= oldDeviation and the score
          // (largest + a quarter of the mean) drops below `target`. Each quad's computation stops
          // once it exceeds what the quads before it leave for it (with a margin far above the
          // rounding, so the decisions are those of the full computation).
          const int m = std::max(1, quadOffsets[v + 1] - quadOffsets[v]);
          const double target = bestScore - 1e-12 * tolerance;
          const double margin = 1e-9 * tolerance;
          double deviation = 0.0, sum = 0.0;
          for (int k = quadOffsets[v]; k < quadOffsets[v + 1]; ++k)
          {
            // Smallest d with max(deviation, d) + 0.25 (sum + d) / m >= target.
            const double atCurrent = deviation + 0.25 * (sum + deviation) / m;
            const double scoreLimit = atCurrent >= target ? 4.0 * m * (target - deviation) - sum
                                                          : (target - 0.25 * sum / m) / (1.0 + 0.25 / m);
            const double limit = std::min(oldDeviation, scoreLimit + margin);
            const double d = quadDeviation(vertexQuads[k], nullptr, nullptr, limit);
            if (d > limit) return;
            deviation = std::max(deviation, d);
            sum += d;
          }
          const double score = deviation + 0.25 * (sum / m);
          if (score < target && deviation <= oldDeviation)
          {
            bestScore = score;
            best = mesh.points[v];
          }
        };
        const Eigen::Vector3d gap = gapTo - gapFrom;
        for (double f : { 0.5, 1.0, 2.0, 4.0 }) tryPosition(old + f * gap);
        const double edge = meanEdge(v);
        for (double step : { 0.3, 0.1, 0.03 })
        {
          for (const Eigen::Vector3d& d : directions) tryPosition(old + step * edge * d);
        }
        mesh.points[v] = best;
        if (best != old)
        {
          exactDeviation(v);
          movedNow[v] = 1;
          ++improved;
          ++(final ? info.finalFittedMoves : info.fittedMoves);
        }
      }
      ++(final ? info.finalFittingSweeps : info.fittingSweeps);
      refreshFidelity();
      std::swap(movedBefore, movedNow);
      if (!keepGoing(final ? 1.0 : 0.15 + 0.15 * (sweep + 1) / this->fittingIterations)) break;
      if (improved == 0) break;
    }
  };
  fit(false);

  // Worst-hex optimisation: every movable vertex of a hex below the quality threshold tries
  // steps along the 26 lattice directions at a few lengths (projected like above) and takes the
  // one that best raises the minimum (then the mean) scaled Jacobian of its incident hexes.
  // Only those hexes change and their minimum does not drop, so the mesh minimum never
  // decreases; inverted hexes can be repaired (the Laplacian pass above never moves them).
  std::vector<double> quality;
  std::vector<Eigen::Vector3d> candidateBuffer;
  std::vector<std::pair<double, int>> ranked;
  std::fill(movedBefore.begin(), movedBefore.end(), 1);
  const int regularSweeps = std::max(0, this->optimizationIterations);
  const int allSweeps = regularSweeps > 0 ? regularSweeps + std::max(0, this->inversionRepairIterations) : 0;
  for (int sweep = 0; !info.aborted && sweep < allSweeps; ++sweep)
  {
    ComputeHexQuality(mesh, &quality);
    std::vector<char> bad(n, 0);
    if (sweep < regularSweeps)
    {
      for (int h = 0; h < mesh.NumberOfHexes(); ++h)
      {
        if (quality[h] < this->optimizationThreshold)
          for (int v : mesh.hexes[h]) bad[v] = 1;
      }
    }
    else if (!MarkAroundInverted(mesh, quality, inversionRepairRings, bad))
    {
      break; // nothing inverted: the inversion repair is not needed
    }
    else if (sweep == regularSweeps)
    {
      ++info.inversionRepairs;
    }
    std::fill(movedNow.begin(), movedNow.end(), 0);
    int improved = 0;
    for (int v = 0; v < n; ++v)
    {
      if (!bad[v] || kind[v] == Corner || (kind[v] == Interior && !this->smoothInterior) ||
        (kind[v] != Interior && !this->smoothBoundary) || !isActive(v, movedBefore))
      {
        continue;
      }
      const double edge = meanEdge(v);
      const Eigen::Vector3d old = mesh.points[v];
      double oldMean = 0.0;
      prepareTrials(v);
      const double oldMin = trialQuality(old, oldMean);
      // Repairing an inverted hex comes before fidelity.
      const bool boundary = guard && kind[v] != Interior;
      const bool guarded = boundary && oldMin > 0.0;
      const double oldDeviation = guarded ? deviationBefore(v) : 0.0;
      const double allowedDeviation = std::max(oldDeviation, tolerance);
      // Score: the incident minimum, then (weighted 0.2) the incident mean, so that raising the
      // worst hex does not flatten its neighbours more than needed; the minimum may not drop.
      double bestScore = oldMin + 0.2 * oldMean;
      Eigen::Vector3d best = old;
      // Around hexes that are only fair (none below 0.5) it is the mean that moves, and the
      // middle step alone does as well there as all three (measured) at a third of the cost.
      const bool fair = oldMin >= 0.5;
      auto tryPosition = [&](const Eigen::Vector3d& p) {
        mesh.points[v] = project(v, p);
        double mean = 0.0;
        const double q = trialQuality(mesh.points[v], mean, oldMin, bestScore + 1e-9);
        if (q >= oldMin && q + 0.2 * mean > bestScore + 1e-9 &&
          (!guarded || withinDeviation(v, old, oldDeviation, allowedDeviation)))
        {
          bestScore = q + 0.2 * mean;
          best = mesh.points[v];
        }
      };
      // Candidates: towards the neighbour average (the way out of a fold), then the lattice
      // directions.
      std::vector<Eigen::Vector3d>& candidates = candidateBuffer;
      candidates.clear();
      const std::vector<int>& off = kind[v] == Interior ? hexOffsets : (kind[v] == Face ? boundaryOffsets : creaseOffsets);
      const std::vector<int>& ids = kind[v] == Interior ? hexIds : (kind[v] == Face ? boundaryIds : creaseIds);
      if (off[v + 1] > off[v])
      {
        Eigen::Vector3d average = Eigen::Vector3d::Zero();
        for (int i = off[v]; i < off[v + 1]; ++i) average += mesh.points[ids[i]];
        average /= double(off[v + 1] - off[v]);
        for (double f : { 1.0, 0.5, 0.25 }) candidates.push_back(old + f * (average - old));
      }
      for (double step : { 0.2, 0.05, 0.01 })
      {
        if (fair && step != 0.05) continue;
        for (const Eigen::Vector3d& d : directions) candidates.push_back(old + step * edge * d);
      }
      if (kind[v] == Interior || !fair)
      {
        for (const Eigen::Vector3d& c : candidates) tryPosition(c);
      }
      else
      {
        // A boundary candidate costs a projection onto the surface (and maybe a deviation
        // check). Around fair hexes, rank them unprojected (the projection moves a short step
        // by a second-order amount) and project the best few; near poor or inverted hexes,
        // where the ranking can mislead, all are projected.
        ranked.clear();
        for (size_t c = 0; c < candidates.size(); ++c)
        {
          mesh.points[v] = candidates[c];
          double mean = 0.0;
          const double q = trialQuality(mesh.points[v], mean);
          ranked.push_back({ q + 0.2 * mean, static_cast<int>(c) });
        }
        const size_t keep = std::min<size_t>(ranked.size(), 4);
        std::partial_sort(ranked.begin(), ranked.begin() + keep, ranked.end(),
          [](const std::pair<double, int>& a, const std::pair<double, int>& b) { return a.first > b.first; });
        for (size_t r = 0; r < keep; ++r) tryPosition(candidates[ranked[r].second]);
      }
      mesh.points[v] = best;
      if (best != old)
      {
        if (boundary) recordMove(v, old);
        movedNow[v] = 1;
        ++improved;
        ++info.optimizedMoves;
      }
    }
    ++info.optimizationSweeps;
    if (sweep >= regularSweeps) ++info.inversionRepairSweeps;
    // Reassigning the surface samples costs a query per sample: every few sweeps (the cached
    // deviations stay exact for the assignment in between).
    if (guard && sweep % 5 == 4) refreshFidelity();
    std::swap(movedBefore, movedNow);
    if (!keepGoing(0.3 + 0.7 * (sweep + 1) / regularSweeps)) break;
    if (improved == 0) break;
  }

  // The optimisation's repair of inverted hexes may push quads off the surface (it comes before
  // fidelity): a last fitting pass that keeps every incident minimum brings them back (rocker-arm:
  // its hub's quads from 1.26 % of the diagonal to below 1 %, minimum 0.035 -> 0.047).
  if (this->finalFitting && !info.aborted)
  {
    if (guard) refreshFidelity();
    fit(true);
  }
  keepGoing(1.0);
  const HexQualityStatistics after = ComputeHexQuality(mesh);
  info.minimumAfter = after.minimum;
  info.meanAfter = after.mean;
  if (result) *result = info;
}

} // namespace polycube
