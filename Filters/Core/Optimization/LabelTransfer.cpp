#include "LabelTransfer.h"

#include "Charts.h"
#include "Labels.h"
#include "LocalGraphCut.h"
#include "RealisabilityChecker.h"
#include "TriangleClosestPoint.h"

#include <algorithm>
#include <array>
#include <map>

namespace polycube
{

std::vector<int> TransferByClosestTriangle(
  const TriangleMesh& from, const std::vector<int>& values, const TriangleMesh& to)
{
  TriangleClosestPoint tree;
  tree.Build(from.Points(), from.Triangles());
  std::vector<int> result(to.NumberOfTriangles(), values.empty() ? 0 : values[0]);
  for (int t = 0; t < to.NumberOfTriangles(); ++t)
  {
    Eigen::Vector3d closest;
    int triangle = -1;
    tree.Closest(to.TriangleCentroid(t), closest, triangle);
    if (triangle >= 0)
    {
      result[t] = values[triangle];
    }
  }
  return result;
}

void RelabelFlattenedTriangles(const TriangleMesh& mesh, const RealisabilityReport& rr, std::vector<int>& labels)
{
  for (size_t i = 0; i < rr.flattenedTriangleIds.size(); ++i)
  {
    const int t = rr.flattenedTriangleIds[i];
    const int axis = rr.flattenedTriangleAxis[i];
    int votes[2] = { 0, 0 };
    for (int n : mesh.TriangleNeighbors(t))
    {
      if (n >= 0 && IsValidLabel(labels[n]) && LabelAxis(labels[n]) == axis)
      {
        votes[labels[n] & 1] += 4;
      }
    }
    for (const int v : mesh.Tri(t))
    {
      for (const int* it = mesh.VertexTrianglesBegin(v); it != mesh.VertexTrianglesEnd(v); ++it)
      {
        if (IsValidLabel(labels[*it]) && LabelAxis(labels[*it]) == axis)
        {
          votes[labels[*it] & 1] += 1;
        }
      }
    }
    labels[t] = MakeLabel(axis, votes[1] > votes[0] ? -1 : 1);
  }
}

namespace
{

// Gives every piece of a chart but its largest to the neighbouring piece it shares the longest
// boundary with, until each chart is one piece (pieces surrounded by other pieces go in a later
// round). Returns the number of pieces given away.
int AbsorbChartPieces(const TriangleMesh& mesh, std::vector<int>& chart)
{
  int absorbed = 0;
  for (int round = 0; round < 8; ++round)
  {
    const ChartSet pieces = ComputeCharts(mesh, chart);
    const int n = pieces.NumberOfCharts();
    std::map<int, int> largest; // chart -> its largest piece
    for (int p = 0; p < n; ++p)
    {
      auto it = largest.find(pieces.chartLabel[p]);
      if (it == largest.end() || pieces.chartSize[p] > pieces.chartSize[it->second])
      {
        largest[pieces.chartLabel[p]] = p;
      }
    }
    std::vector<char> stray(n, 0);
    int strays = 0;
    for (int p = 0; p < n; ++p)
    {
      stray[p] = largest[pieces.chartLabel[p]] != p;
      strays += stray[p];
    }
    if (strays == 0)
    {
      break;
    }
    // Boundary length from each stray piece to each neighbouring piece that is not stray.
    std::vector<std::map<int, double>> shared(n);
    for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      const int p = pieces.triangleChart[t];
      if (!stray[p])
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const int u = mesh.TriangleNeighbor(t, k);
        if (u >= 0 && pieces.triangleChart[u] != p && !stray[pieces.triangleChart[u]])
        {
          shared[p][pieces.chartLabel[pieces.triangleChart[u]]] += mesh.EdgeLength(mesh.TriangleEdge(t, k));
        }
      }
    }
    std::vector<int> destination(n, -1);
    for (int p = 0; p < n; ++p)
    {
      if (stray[p] && !shared[p].empty())
      {
        destination[p] = std::max_element(shared[p].begin(), shared[p].end(),
          [](const auto& a, const auto& b) { return a.second < b.second; })->first;
        ++absorbed;
      }
    }
    for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      const int d = destination[pieces.triangleChart[t]];
      if (d >= 0)
      {
        chart[t] = d;
      }
    }
  }
  return absorbed;
}

// Where two source charts of one label touch on the target (a chart between them narrower than
// the target's triangles there, or thinned by the re-solve), they would merge into one chart
// with the corners of neither: the two triangles of each such edge take the label (and chart)
// that the triangles around the edge's ends have most among the other labels, so the chart
// between them reaches across again. A few rounds, each relabeling only triangles at such edges.
// Returns the triangles relabeled.
int SeparateMergedCharts(
  const TriangleMesh& mesh, std::vector<int>& chart, const std::vector<int>& chartLabel, std::vector<int>& labels)
{
  int relabeled = 0;
  for (int round = 0; round < 8; ++round)
  {
    std::vector<std::array<int, 3>> merges; // (edge, t1, t2)
    for (int e = 0; e < mesh.NumberOfEdges(); ++e)
    {
      if (mesh.EdgeValence(e) != 2) continue;
      const int a = mesh.EdgeTriangle(e, 0), b = mesh.EdgeTriangle(e, 1);
      if (labels[a] == labels[b] && chart[a] != chart[b]) merges.push_back({ e, a, b });
    }
    if (merges.empty()) break;
    for (const auto& [e, a, b] : merges)
    {
      if (labels[a] != labels[b] || chart[a] == chart[b]) continue; // an earlier merge fixed it
      // The separator: a chart across another edge of a or b (so the relabeled triangles join
      // it), the one the triangles around the edge's ends have most.
      std::map<int, int> votes; // candidate chart -> triangles around the edge's ends
      for (int t : { a, b })
      {
        for (int u : mesh.TriangleNeighbors(t))
        {
          if (u >= 0 && labels[u] != labels[a]) votes[chart[u]] = 0;
        }
      }
      if (votes.empty()) continue;
      for (int v : mesh.EdgeVertices(e))
      {
        for (const int* t = mesh.VertexTrianglesBegin(v); t != mesh.VertexTrianglesEnd(v); ++t)
        {
          auto it = votes.find(chart[*t]);
          if (it != votes.end()) ++it->second;
        }
      }
      const int separator = std::max_element(votes.begin(), votes.end(),
        [](const auto& x, const auto& y) { return x.second < y.second; })->first;
      for (int t : { a, b })
      {
        const auto& n = mesh.TriangleNeighbors(t);
        if (std::none_of(n.begin(), n.end(), [&](int u) { return u >= 0 && chart[u] == separator; })) continue;
        chart[t] = separator;
        labels[t] = chartLabel[separator];
        ++relabeled;
      }
    }
  }
  return relabeled;
}

// After the boundary re-solve: each relabeled triangle joins the chart of a neighbour it now
// shares its label with, reached across triangles that kept theirs, so two charts of one label
// that the re-solve made touch keep their own triangles (and SeparateMergedCharts can part
// them); one that reaches none (an island of a label its source chart has not) gets its label
// back.
void FollowResolvedLabels(
  const TriangleMesh& mesh, const std::vector<int>& chartLabel, std::vector<int>& labels, std::vector<int>& chart)
{
  const int nt = mesh.NumberOfTriangles();
  std::vector<char> settled(nt, 0);
  std::vector<int> queue;
  for (int t = 0; t < nt; ++t)
  {
    if (chartLabel[chart[t]] == labels[t])
    {
      settled[t] = 1;
      queue.push_back(t);
    }
  }
  for (size_t i = 0; i < queue.size(); ++i)
  {
    const int t = queue[i];
    for (int u : mesh.TriangleNeighbors(t))
    {
      if (u >= 0 && !settled[u] && labels[u] == labels[t])
      {
        settled[u] = 1;
        chart[u] = chart[t];
        queue.push_back(u);
      }
    }
  }
  for (int t = 0; t < nt; ++t)
  {
    if (!settled[t]) labels[t] = chartLabel[chart[t]];
  }
}

// Re-solves the labels within `rings` triangle rings of a chart boundary by the labeling
// energy, each triangle restricted to the labels within its rings. Returns the triangles changed.
int ResolveBoundaryBand(const TriangleMesh& mesh, std::vector<int>& labels, const LabelTransferOptions& options)
{
  const int nt = mesh.NumberOfTriangles();
  std::vector<unsigned char> nearby(nt), grown(nt);
  for (int t = 0; t < nt; ++t)
  {
    nearby[t] = static_cast<unsigned char>(1u << labels[t]);
  }
  for (int ring = 0; ring < options.bandRings; ++ring)
  {
    for (int t = 0; t < nt; ++t)
    {
      unsigned char mask = nearby[t];
      for (const int v : mesh.Tri(t))
      {
        for (const int* it = mesh.VertexTrianglesBegin(v); it != mesh.VertexTrianglesEnd(v); ++it)
        {
          mask |= nearby[*it];
        }
      }
      grown[t] = mask;
    }
    nearby.swap(grown);
  }
  std::vector<int> band;
  std::vector<unsigned char> forbidden;
  for (int t = 0; t < nt; ++t)
  {
    if (nearby[t] != (1u << labels[t]))
    {
      band.push_back(t);
      forbidden.push_back(static_cast<unsigned char>(~nearby[t] & 0x3F));
    }
  }
  if (band.empty())
  {
    return 0;
  }
  LocalGraphCut::Options cutOptions;
  cutOptions.fidelity = options.fidelity;
  cutOptions.compactness = options.compactness;
  const LocalGraphCut cut(mesh, cutOptions);
  LocalGraphCut::Scratch scratch;
  return cut.Solve(labels, band, 0x3F, forbidden, 1.0, scratch);
}

// A V5 corner of three charts, one sector each: the charts (sorted) and the one with the
// largest sector angle, which the validity theorem makes the concave (T3) sector.
struct ThreeChartCorner
{
  int vertex = -1;
  std::array<int, 3> charts{};
  int largest = -1;
};

// The V5 corners of three charts of `mesh` under the chart ids `chart` (labels: chartLabel).
std::vector<ThreeChartCorner> FindConcaveCorners(
  const TriangleMesh& mesh, const std::vector<int>& chart, const std::vector<int>& chartLabel)
{
  std::vector<ThreeChartCorner> corners;
  std::vector<int> fanTriangles, fanLocal, runChart;
  std::vector<double> runAngle;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    // The fan counter-clockwise seen from outside (as ValidityChecker walks it), its runs of
    // one chart, their angles.
    const bool closed = mesh.OrderedFan(v, fanTriangles, fanLocal);
    runChart.clear();
    runAngle.clear();
    for (size_t i = 0; i < fanTriangles.size(); ++i)
    {
      const int t = fanTriangles[i];
      if (runChart.empty() || runChart.back() != chart[t])
      {
        runChart.push_back(chart[t]);
        runAngle.push_back(0.0);
      }
      runAngle.back() += mesh.CornerAngle(t, fanLocal[i]);
    }
    if (closed && runChart.size() > 1 && runChart.front() == runChart.back())
    {
      runAngle.front() += runAngle.back();
      runChart.pop_back();
      runAngle.pop_back();
    }
    if (!closed || runChart.size() != 3 || runChart[0] == runChart[2])
    {
      continue;
    }
    const Eigen::Vector3d d0 = LabelDirection(chartLabel[runChart[0]]), d1 = LabelDirection(chartLabel[runChart[1]]),
                          d2 = LabelDirection(chartLabel[runChart[2]]);
    if (d0.cross(d1).dot(d2) >= 0)
    {
      continue; // a V3 corner (or labels sharing an axis): every sector is T1 whatever its angle
    }
    ThreeChartCorner corner;
    corner.vertex = v;
    corner.largest = runChart[std::max_element(runAngle.begin(), runAngle.end()) - runAngle.begin()];
    std::sort(runChart.begin(), runChart.end());
    corner.charts = { runChart[0], runChart[1], runChart[2] };
    corners.push_back(corner);
  }
  return corners;
}

// Where a V5 corner of the target has a different largest sector than the nearest source V5
// corner of the same three charts, grows the source's largest chart around the vertex,
// one fan triangle at a time, until its sector is the largest there too: the validity
// theorem's T3 sector of a V5 corner is decided by that angle, which the closest-triangle
// transfer leaves to chance on a fine mesh. Returns the triangles relabeled.
int MatchCornerSectors(const TriangleMesh& source, const std::vector<int>& sourceChart, const TriangleMesh& target,
  std::vector<int>& targetChart, const std::vector<int>& chartLabel, std::vector<int>& labels)
{
  std::map<std::array<int, 3>, std::vector<const ThreeChartCorner*>> byCharts;
  const std::vector<ThreeChartCorner> sourceCorners = FindConcaveCorners(source, sourceChart, chartLabel);
  for (const ThreeChartCorner& c : sourceCorners)
  {
    byCharts[c.charts].push_back(&c);
  }
  int relabeled = 0;
  for (const ThreeChartCorner& c : FindConcaveCorners(target, targetChart, chartLabel))
  {
    auto it = byCharts.find(c.charts);
    if (it == byCharts.end())
    {
      continue;
    }
    const ThreeChartCorner* match = nullptr;
    double best = 0.0;
    for (const ThreeChartCorner* s : it->second)
    {
      const double d = (source.Point(s->vertex) - target.Point(c.vertex)).squaredNorm();
      if (!match || d < best)
      {
        match = s;
        best = d;
      }
    }
    const int want = match->largest;
    const int v = c.vertex;
    for (int step = 0; step < 16; ++step)
    {
      double angle[3] = { 0, 0, 0 };
      for (const int* t = target.VertexTrianglesBegin(v); t != target.VertexTrianglesEnd(v); ++t)
      {
        const Triangle& tri = target.Tri(*t);
        const int local = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
        angle[std::find(c.charts.begin(), c.charts.end(), targetChart[*t]) - c.charts.begin()] +=
          target.CornerAngle(*t, local);
      }
      const int wantIndex = static_cast<int>(std::find(c.charts.begin(), c.charts.end(), want) - c.charts.begin());
      const int largestIndex = static_cast<int>(std::max_element(angle, angle + 3) - angle);
      if (largestIndex == wantIndex)
      {
        break;
      }
      // A fan triangle of the largest sector next to the wanted chart's sector joins it, unless
      // it is the last of its sector.
      const int from = c.charts[largestIndex];
      int moved = -1, far = -1, left = 0;
      for (const int* t = target.VertexTrianglesBegin(v); t != target.VertexTrianglesEnd(v); ++t)
      {
        if (targetChart[*t] != from)
        {
          continue;
        }
        ++left;
        for (int k = 0; k < 3 && moved < 0; ++k)
        {
          const int n = target.TriangleNeighbor(*t, k);
          const Triangle& nt = target.Tri(*t);
          const bool throughV = nt[k] == v || nt[(k + 1) % 3] == v;
          if (n >= 0 && throughV && targetChart[n] == want)
          {
            moved = *t;
            far = nt[(k + 2) % 3]; // the vertex not on the shared edge
          }
        }
      }
      if (moved < 0 || left < 2)
      {
        break;
      }
      // The far vertex goes over whole: every triangle of `from` around it joins too, except
      // those around v (v's fan changes one triangle per step). Else the moved triangle would
      // have its three vertices on the plane of `from` and be flattened by the map.
      std::vector<int> joining(1, moved);
      for (const int* t = target.VertexTrianglesBegin(far); t != target.VertexTrianglesEnd(far); ++t)
      {
        const Triangle& tri = target.Tri(*t);
        if (*t != moved && targetChart[*t] == from && tri[0] != v && tri[1] != v && tri[2] != v)
        {
          joining.push_back(*t);
        }
      }
      for (const int t : joining)
      {
        targetChart[t] = want;
        labels[t] = chartLabel[want];
        ++relabeled;
      }
    }
  }
  return relabeled;
}

} // namespace

LabelTransferResult TransferLabeling(const TriangleMesh& source, const std::vector<int>& sourceLabels,
  const TriangleMesh& target, const LabelTransferOptions& options)
{
  LabelTransferResult result;
  const ChartSet sourceCharts = ComputeCharts(source, sourceLabels);
  std::vector<int> chart = TransferByClosestTriangle(source, sourceCharts.triangleChart, target);
  result.absorbedPieces = AbsorbChartPieces(target, chart);
  result.labels.resize(chart.size());
  for (size_t t = 0; t < chart.size(); ++t)
  {
    result.labels[t] = sourceCharts.chartLabel[chart[t]];
  }
  if (options.keepChartsApart)
  {
    result.separatedTriangles = SeparateMergedCharts(target, chart, sourceCharts.chartLabel, result.labels);
  }
  result.unsmoothedLabels = result.labels;
  if (options.bandRings > 0)
  {
    result.smoothedTriangles = ResolveBoundaryBand(target, result.labels, options);
    if (options.keepChartsApart)
    {
      FollowResolvedLabels(target, sourceCharts.chartLabel, result.labels, chart);
    }
    else
    {
      // Each target chart keeps the source chart most of its triangles came from.
      const ChartSet after = ComputeCharts(target, result.labels);
      std::vector<std::map<int, int>> votes(after.NumberOfCharts());
      for (size_t t = 0; t < chart.size(); ++t)
      {
        ++votes[after.triangleChart[t]][chart[t]];
      }
      for (size_t t = 0; t < chart.size(); ++t)
      {
        const auto& v = votes[after.triangleChart[t]];
        chart[t] = std::max_element(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
      }
    }
    // A chart the re-solve cut in two is one again (its smaller pieces join their neighbours).
    result.absorbedPieces += AbsorbChartPieces(target, chart);
    for (size_t t = 0; t < chart.size(); ++t)
    {
      result.labels[t] = sourceCharts.chartLabel[chart[t]];
    }
    if (options.keepChartsApart)
    {
      result.separatedTriangles += SeparateMergedCharts(target, chart, sourceCharts.chartLabel, result.labels);
    }
  }
  // Flattened triangles relabeled, then the corners matched again (the relabeling can move a
  // corner's sectors), a few rounds: each step changes a few triangles next to a boundary.
  RealisabilityChecker realisability;
  for (int round = 0; round <= options.flattenedRounds; ++round)
  {
    if (options.matchCorners)
    {
      result.cornerTriangles +=
        MatchCornerSectors(source, sourceCharts.triangleChart, target, chart, sourceCharts.chartLabel, result.labels);
    }
    if (round == options.flattenedRounds)
    {
      break;
    }
    const RealisabilityReport& report = realisability.Evaluate(target, result.labels);
    if (report.flattenedTriangles == 0)
    {
      break;
    }
    result.flattenedRelabeled += report.flattenedTriangles;
    const std::vector<int> before = result.labels;
    RelabelFlattenedTriangles(target, report, result.labels);
    for (size_t t = 0; t < chart.size(); ++t)
    {
      if (result.labels[t] != before[t])
      {
        // The chart of the new label next to it (its neighbours across its edges).
        for (int k = 0; k < 3; ++k)
        {
          const int n = target.TriangleNeighbor(static_cast<int>(t), k);
          if (n >= 0 && result.labels[n] == result.labels[t])
          {
            chart[t] = chart[n];
            break;
          }
        }
      }
    }
  }
  return result;
}

} // namespace polycube
