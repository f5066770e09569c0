#include "PolycubeDeformation.h"

#include "PolycubeMapSolver.h"
#include "Tetrahedralizer.h"

#include "Labels.h"
#include "RealisabilityChecker.h"
#include "ValidityChecker.h"

#include <algorithm>
#include <array>
#include <chrono>

namespace polycube
{

namespace
{
// Triangles that alone cover their chart's angle at a chart corner (a vertex with three or more
// labels around it) while both other vertices lie on the chart's boundary: the triangle is then
// fixed by the two polycube edges it spans and flips where the chart's angle there is reflex in
// the polycube. Splitting its edge opposite the corner gives the chart an interior vertex there.
std::vector<int> FindCornerSpanningTriangles(const TriangleMesh& surface, const std::vector<int>& labels)
{
  const int nv = surface.NumberOfPoints();
  // Labels around each vertex, one bit each.
  std::vector<unsigned> labelMask(nv, 0);
  for (int t = 0; t < surface.NumberOfTriangles(); ++t)
  {
    for (int v : surface.Tri(t))
    {
      labelMask[v] |= 1u << labels[t];
    }
  }
  auto labelCount = [&](int v) { return __builtin_popcount(labelMask[v]); };
  std::vector<int> found;
  for (int t = 0; t < surface.NumberOfTriangles(); ++t)
  {
    const Triangle& tri = surface.Tri(t);
    for (int k = 0; k < 3; ++k)
    {
      const int corner = tri[k];
      if (labelCount(corner) < 3 || labelCount(tri[(k + 1) % 3]) < 2 || labelCount(tri[(k + 2) % 3]) < 2)
      {
        continue;
      }
      int sameLabel = 0;
      for (const int* n = surface.VertexTrianglesBegin(corner); n != surface.VertexTrianglesEnd(corner); ++n)
      {
        sameLabel += labels[*n] == labels[t];
      }
      if (sameLabel == 1)
      {
        found.push_back(t);
        break;
      }
    }
  }
  return found;
}

bool AllLabelsValid(const std::vector<int>& labels)
{
  return std::all_of(labels.begin(), labels.end(), IsValidLabel);
}
} // namespace

int PolycubeDeformation::RelabelDegenerateTriangles(const TriangleMesh& surface, std::vector<int>& labels)
{
  if (!surface.HasAdjacency() || static_cast<int>(labels.size()) != surface.NumberOfTriangles() ||
    !AllLabelsValid(labels))
  {
    return -1;
  }
  ValidityChecker checker;
  ValidityChecker::Options options;
  options.describeFailures = false;
  checker.SetOptions(options);
  const int startEnergy = checker.Evaluate(surface, labels).validityEnergy;
  RealisabilityChecker realisability;
  int relabeled = 0;
  for (int pass = 0; pass < 4; ++pass)
  {
    // The plane sets and flattened triangles of the labels as the pass starts.
    const std::vector<int>& degenerate = realisability.Evaluate(surface, labels).flattenedTriangleIds;
    const std::array<std::vector<int>, 3>& setOf = realisability.GetPlaneSets();
    int changed = 0;
    for (int t : degenerate)
    {
      const Triangle& tri = surface.Tri(t);
      const int own = labels[t];
      for (int k = 0; k < 3 && labels[t] == own; ++k)
      {
        // A neighbour of the axis whose plane holds the triangle: the triangle is a tooth of
        // that chart's boundary, and joining it keeps its vertices where they already are.
        const int n = surface.TriangleNeighbor(t, k);
        const int candidate = labels[n];
        const int axis = LabelAxis(candidate);
        if (axis == LabelAxis(own) || setOf[axis][tri[0]] < 0 || setOf[axis][tri[0]] != setOf[axis][tri[1]] ||
          setOf[axis][tri[0]] != setOf[axis][tri[2]])
        {
          continue;
        }
        bool opposite = false;
        for (int j = 0; j < 3; ++j)
        {
          opposite |= labels[surface.TriangleNeighbor(t, j)] == OppositeLabel(candidate);
        }
        if (opposite)
        {
          continue;
        }
        labels[t] = candidate;
        if (checker.Evaluate(surface, labels).validityEnergy > startEnergy)
        {
          labels[t] = own;
          continue;
        }
        ++changed;
      }
    }
    relabeled += changed;
    if (changed == 0)
    {
      break;
    }
  }
  return relabeled;
}

// Splits each listed triangle (and, for an edge split, its neighbour) once: at the midpoint of
// its longest edge shared with a same-label neighbour, else at its centroid. Returns the points
// inserted.
static int SplitTriangles(TriangleMesh& surface, std::vector<int>& labels, const std::vector<int>& degenerate)
{
  int inserted = 0;
  std::vector<Vec3> points = surface.Points();
  std::vector<Triangle> triangles = surface.Triangles();
  std::vector<char> touched(triangles.size(), 0);
  for (int t : degenerate)
  {
    if (touched[t])
    {
      continue;
    }
    // Longest edge shared with a same-label neighbour: its midpoint is interior to the chart.
    int bestEdge = -1;
    double bestLength = -1.0;
    for (int k = 0; k < 3; ++k)
    {
      const int n = surface.TriangleNeighbor(t, k);
      const double length = surface.EdgeLength(surface.TriangleEdge(t, k));
      if (n >= 0 && !touched[n] && labels[n] == labels[t] && length > bestLength)
      {
        bestEdge = k;
        bestLength = length;
      }
    }
    const Triangle tri = triangles[t];
    const int m = static_cast<int>(points.size());
    touched[t] = 1;
    if (bestEdge >= 0)
    {
      const int a = tri[bestEdge], b = tri[(bestEdge + 1) % 3], c = tri[(bestEdge + 2) % 3];
      const int n = surface.TriangleNeighbor(t, bestEdge);
      const Triangle other = triangles[n];
      const int j = surface.LocalIndex(n, b); // other = (b, a, d) from j
      const int d = other[(j + 2) % 3];
      points.push_back(0.5 * (points[a] + points[b]));
      triangles[t] = { a, m, c };
      triangles.push_back({ m, b, c });
      labels.push_back(labels[t]);
      triangles[n] = { b, m, d };
      triangles.push_back({ m, a, d });
      labels.push_back(labels[n]);
      touched[n] = 1;
    }
    else
    {
      points.push_back((points[tri[0]] + points[tri[1]] + points[tri[2]]) / 3.0);
      triangles[t] = { tri[0], tri[1], m };
      triangles.push_back({ tri[1], tri[2], m });
      triangles.push_back({ tri[2], tri[0], m });
      labels.push_back(labels[t]);
      labels.push_back(labels[t]);
    }
    touched.resize(triangles.size(), 1);
    ++inserted;
  }
  surface.SetGeometry(std::move(points), std::move(triangles));
  surface.BuildAdjacency();
  return inserted;
}

// Splits what `find` reports until it reports nothing (a split can take a neighbour's edge, which
// a later pass handles), at most `passes` times. Returns the points inserted, -1 on bad input.
static int SplitInPasses(TriangleMesh& surface, std::vector<int>& labels, int passes,
  const std::function<std::vector<int>(const TriangleMesh&, const std::vector<int>&)>& find)
{
  if (!surface.HasAdjacency() || static_cast<int>(labels.size()) != surface.NumberOfTriangles())
  {
    return -1;
  }
  int inserted = 0;
  for (int pass = 0; pass < passes; ++pass)
  {
    const std::vector<int> triangles = find(surface, labels);
    if (triangles.empty())
    {
      break;
    }
    inserted += SplitTriangles(surface, labels, triangles);
  }
  return inserted;
}

int PolycubeDeformation::RefineDegenerateTriangles(TriangleMesh& surface, std::vector<int>& labels)
{
  if (!AllLabelsValid(labels))
  {
    return -1;
  }
  // The new vertex of a split belongs to charts of the triangle's own axis only.
  RealisabilityChecker realisability;
  return SplitInPasses(surface, labels, 8, [&realisability](const TriangleMesh& mesh, const std::vector<int>& l) {
    return realisability.Evaluate(mesh, l).flattenedTriangleIds;
  });
}

int PolycubeDeformation::SplitCornerSpanningTriangles(TriangleMesh& surface, std::vector<int>& labels)
{
  return SplitInPasses(surface, labels, 4, FindCornerSpanningTriangles);
}

// The triangles of `surface` that differ in `split`, its copy refined by
// SplitCornerSpanningTriangles (which keeps a triangle's index for its first part): the
// corner-spanning ones, the neighbours across their split edges, and those of later passes.
static std::vector<int> ChangedTriangles(const TriangleMesh& surface, const TriangleMesh& split)
{
  std::vector<int> changed;
  for (int t = 0; t < surface.NumberOfTriangles(); ++t)
  {
    if (split.Tri(t) != surface.Tri(t))
    {
      changed.push_back(t);
    }
  }
  return changed;
}

bool PolycubeDeformation::TetrahedralizeAndMap(Tetrahedralizer& tetrahedralizer, TriangleMesh& surface,
  std::vector<int>& labels, PolycubeMapResult& result, TetrahedralizeAndMapRecord* record, std::string* problem) const
{
  TetrahedralizeAndMapRecord info;
  auto tetrahedralizeAndMap = [&](const TriangleMesh& mesh, const std::vector<int>& meshLabels,
                                const PolycubeDeformation& deformation, PolycubeMapResult& map) {
    TetMesh tets;
    const auto start = std::chrono::steady_clock::now();
    const bool ok = tetrahedralizer.Tetrahedralize(mesh, tets);
    info.tetrahedralizationSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (ok)
    {
      deformation.Map(mesh, meshLabels, tets, map);
    }
    return ok;
  };
  // The splits are made once: their triangles tell the first map when to stop, and the second
  // map, if any, runs on them.
  TriangleMesh refined = surface;
  std::vector<int> refinedLabels = labels;
  const int inserted = SplitCornerSpanningTriangles(refined, refinedLabels);
  PolycubeDeformation first = *this;
  first.SetSplittableTriangles(inserted > 0 ? ChangedTriangles(surface, refined) : std::vector<int>());
  if (!tetrahedralizeAndMap(surface, labels, first, result))
  {
    if (problem)
    {
      *problem = "tetrahedralisation failed: " + tetrahedralizer.GetMessage();
    }
    return false;
  }
  info.firstInvertedTets = result.invertedTets;
  info.firstFlippedBoundaryTriangles = result.flippedBoundaryTriangles;
  info.firstMapStoppedEarly = result.stoppedAtSplittableFlips;
  info.firstUntangleIterations = result.untangleIterations;
  int defects = result.invertedTets + result.flippedBoundaryTriangles;
  // Inverted tets or flipped boundary triangles often sit under a triangle that alone spans a
  // chart corner: split those and map once more.
  if (!result.ok && !result.aborted && !result.points.empty() && defects > 0)
  {
    PolycubeDeformation second = *this;
    second.SetSplittableTriangles({});
    second.SetProgressCallback([this](double fraction) { return !this->progress || this->progress(0.5 + 0.5 * fraction); });
    PolycubeMapResult map;
    const bool mapped = inserted > 0 && tetrahedralizeAndMap(refined, refinedLabels, second, map);
    if (mapped && map.aborted)
    {
      result.aborted = true;
    }
    else
    {
      if (info.firstMapStoppedEarly && !(mapped && map.ok))
      {
        // The splits did not give a valid map: compare with the first map refined in full, as
        // without the early stop.
        PolycubeMapResult full;
        if (tetrahedralizeAndMap(surface, labels, second, full))
        {
          result = std::move(full);
          info.firstInvertedTets = result.invertedTets;
          info.firstFlippedBoundaryTriangles = result.flippedBoundaryTriangles;
          defects = result.invertedTets + result.flippedBoundaryTriangles;
        }
      }
      if (mapped && !result.aborted && !map.points.empty() &&
        (map.ok || map.invertedTets + map.flippedBoundaryTriangles < defects))
      {
        surface = std::move(refined);
        labels = std::move(refinedLabels);
        result = std::move(map);
        info.cornerSplits = inserted;
      }
    }
  }
  if (record)
  {
    *record = info;
  }
  return true;
}

bool PolycubeDeformation::Map(const TriangleMesh& surface, const std::vector<int>& labels, const TetMesh& tets,
  PolycubeMapResult& result) const
{
  return PolycubeMapSolver(*this, this->progress, surface, labels, tets, result).Run();
}

} // namespace polycube
