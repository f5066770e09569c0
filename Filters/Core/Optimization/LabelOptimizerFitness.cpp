#include "LabelOptimizerEngine.h"

#include "Labels.h"
#include "PointNeighborhood.h"
#include "LabelTransfer.h"
#include "SurfaceRemesher.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace polycube
{
namespace optimizer
{
namespace
{

std::uint64_t HashLabels(const std::vector<int>& labels)
{
  std::uint64_t h = 1469598103934665603ULL;
  for (int l : labels)
  {
    h = (h ^ static_cast<std::uint64_t>(l + 1)) * 1099511628211ULL;
  }
  return h;
}

// Ends the current defect group (an empty group is not kept).
void CloseGroup(Individual& ind)
{
  if (static_cast<int>(ind.defects.size()) > ind.groupStart.back())
  {
    ind.groupStart.push_back(static_cast<int>(ind.defects.size()));
  }
}

} // namespace

Engine::Engine(
  const TriangleMesh& mesh, const LabelOptimizer::Options& options, const std::vector<int>* start, bool coarseDistortion)
  : mesh(mesh), options(options), nt(mesh.NumberOfTriangles()), cut(mesh, CutOptions(options)), start(start)
{
  this->geometry.normals.resize(this->nt);
  this->geometry.areas.resize(this->nt);
  this->geometry.edgeLengths.resize(this->nt);
  for (int t = 0; t < this->nt; ++t)
  {
    this->geometry.normals[t] = mesh.TriangleNormal(t);
    this->geometry.areas[t] = mesh.TriangleArea(t);
    this->geometry.totalArea += this->geometry.areas[t];
    const Triangle& tri = mesh.Tri(t);
    for (int k = 0; k < 3; ++k)
    {
      this->geometry.edgeLengths[t][k] = (mesh.Point(tri[(k + 1) % 3]) - mesh.Point(tri[k])).norm();
    }
  }
  this->MarkShapeRegion();
  if (coarseDistortion)
  {
    this->BuildCoarseSurface();
  }
}

void Engine::BuildCoarseSurface()
{
  const int target = this->options.distortionProxyTriangles;
  if (!this->options.distortionInSearch || !(this->options.distortionWeight > 0) || target <= 0 ||
    this->nt <= 2 * target)
  {
    return;
  }
  RemeshOptions remeshing;
  remeshing.targetEdgeLength = EdgeLengthForTriangles(this->geometry.totalArea, target);
  if (!RemeshSurface(this->mesh, remeshing, this->coarse).ok)
  {
    this->coarse = TriangleMesh();
    return;
  }
  std::vector<int> ids(this->nt);
  std::iota(ids.begin(), ids.end(), 0);
  this->coarseSource = TransferByClosestTriangle(this->mesh, ids, this->coarse);
}

double Engine::NormalAlignment(int t, int label) const
{
  return LabelAlignment(this->geometry.normals[t], label);
}

void Engine::MarkShapeRegion()
{
  if (this->options.shapeRegionPoints.empty() || !(this->options.shapeRegionRadius > 0))
  {
    return;
  }
  const PointNeighborhood region(this->options.shapeRegionPoints, this->options.shapeRegionRadius);
  this->geometry.inShapeRegion.assign(this->nt, 0);
  for (int t = 0; t < this->nt; ++t)
  {
    this->geometry.inShapeRegion[t] = region.Contains(this->mesh.TriangleCentroid(t));
  }
}

LocalGraphCut::Options Engine::CutOptions(const LabelOptimizer::Options& options)
{
  LocalGraphCut::Options o;
  o.fidelity = options.labelingFidelity;
  o.compactness = options.labelingCompactness;
  // Opposite labels side by side are what realisability forbids most often: make the cut
  // pay for them (the pairwise term stays submodular by truncation).
  o.oppositePenalty = options.requireRealisable ? 4.0 : 1.0;
  return o;
}

void Engine::ConfigureChecker(Workspace& ws) const
{
  ValidityChecker::Options co;
  co.generalValence = this->options.generalValence;
  co.describeFailures = false;
  ws.checker.SetOptions(co);
}

void Engine::Evaluate(Workspace& ws, Individual& ind, bool withDistortion) const
{
  const std::vector<int>& labels = ind.labels;
  const ValidityReport& r = ws.checker.Evaluate(this->mesh, labels);
  Fitness& f = ind.fitness;
  f = Fitness();
  f.validityEnergy = r.validityEnergy;
  f.invalidityScore = r.invalidityScore;
  const bool traditional = this->options.validityMode == LabelOptimizer::ValidityMode::Traditional;
  f.validityTerm = traditional ? r.invalidityScore : r.validityEnergy;
  f.valid = traditional ? r.traditionalValid : r.enhancedValid;
  f.charts = r.numberOfCharts;
  const RealisabilityReport& rr = ws.realisability.Evaluate(this->mesh, labels, r.charts);
  f.missingLabels = rr.missingLabels;
  f.oppositeEdges = rr.oppositeEdges;
  f.chartsMissingAxis = rr.chartsMissingAxis;
  f.flattenedTriangles = rr.flattenedTriangles;
  f.realisabilityDefects = rr.Total();
  if (this->options.requireRealisable)
  {
    f.validityTerm += f.realisabilityDefects;
    f.valid = f.valid && f.realisabilityDefects == 0;
  }
  double fidelity = 0.0;
  double boundary = 0.0;
  const bool shapeRegion = !this->geometry.inShapeRegion.empty();
  for (int t = 0; t < this->nt; ++t)
  {
    const int l = labels[t];
    const double nd = this->NormalAlignment(t, l);
    fidelity += this->geometry.areas[t] * (1.0 - nd);
    if (shapeRegion && this->geometry.inShapeRegion[t] && nd < this->options.shapeRegionMinimumAlignment)
    {
      ++f.shapeDefects;
    }
    for (int k = 0; k < 3; ++k)
    {
      const int n = this->mesh.TriangleNeighbor(t, k);
      if (n >= 0 && labels[n] != l)
      {
        boundary += this->geometry.edgeLengths[t][k];
      }
    }
  }
  f.validityTerm += f.shapeDefects;
  f.valid = f.valid && f.shapeDefects == 0;
  const double area = this->geometry.totalArea > 0 ? this->geometry.totalArea : 1.0;
  f.fidelity = fidelity / area;
  f.compactness = 0.5 * boundary / std::sqrt(area);
  const double partial = this->options.validityWeight * f.validityTerm + this->options.fidelityWeight * f.fidelity +
    this->options.compactnessWeight * f.compactness;
  f.total = partial;
  if (withDistortion)
  {
    this->AddDistortion(ws, ind);
  }
  this->CollectDefects(ws, r, ind);
  if (this->options.requireRealisable)
  {
    this->CollectRealisabilityDefects(rr, ind);
  }
  if (f.shapeDefects > 0)
  {
    this->CollectShapeDefects(r, ind);
  }
  ind.hash = HashLabels(labels);
}

void Engine::AddDistortion(Workspace& ws, Individual& ind, bool exact) const
{
  Fitness& f = ind.fitness;
  const bool coarse = !exact && !this->coarseSource.empty();
  // An exact Ew serves every caller, a coarse one only those that take a coarse one.
  const bool upToDate = f.hasDistortion && (coarse || !f.coarseDistortion);
  if (!f.valid || this->options.distortionWeight <= 0 || upToDate)
  {
    return;
  }
  if (f.hasDistortion)
  {
    f.total -= this->options.distortionWeight * f.distortion;
  }
  if (coarse)
  {
    ws.coarseLabels.resize(this->coarseSource.size());
    for (size_t t = 0; t < this->coarseSource.size(); ++t) ws.coarseLabels[t] = ind.labels[this->coarseSource[t]];
    f.distortion = ws.coarseMap.Compute(this->coarse, ws.coarseLabels) ? ws.coarseMap.GetDistortion()
                                                                       : ws.coarseMap.distortionCap;
  }
  else
  {
    f.distortion = ws.map.Compute(this->mesh, ind.labels) ? ws.map.GetDistortion() : ws.map.distortionCap;
  }
  f.hasDistortion = true;
  f.coarseDistortion = coarse;
  f.total += this->options.distortionWeight * f.distortion;
}

int Engine::SmallestChartTriangle(const ValidityReport& r, int v) const
{
  int best = -1;
  for (const int* it = this->mesh.VertexTrianglesBegin(v); it != this->mesh.VertexTrianglesEnd(v); ++it)
  {
    const int c = r.charts.triangleChart[*it];
    if (best < 0 || r.charts.chartSize[c] < r.charts.chartSize[r.charts.triangleChart[best]])
    {
      best = *it;
    }
  }
  return best;
}

void Engine::CollectDefects(Workspace& ws, const ValidityReport& r, Individual& ind) const
{
  ind.defects.clear();
  ind.groupStart.assign(1, 0);
  ind.turningPoints.clear();
  ws.chartSeed.assign(r.numberOfCharts, -1);
  for (int t = this->nt - 1; t >= 0; --t)
  {
    ws.chartSeed[r.charts.triangleChart[t]] = t;
  }
  if (this->options.validityMode == LabelOptimizer::ValidityMode::Traditional)
  {
    this->CollectTraditionalDefects(ws, r, ind);
  }
  else
  {
    this->CollectTheoremDefects(ws, r, ind);
  }
  if (this->options.validityMode == LabelOptimizer::ValidityMode::Enhanced && this->options.cornerMergeProbability > 0)
  {
    this->CollectMergeableEdges(r, ind);
  }
  const int nv = this->mesh.NumberOfPoints();
  // Turning points (at most 64, evenly spread): targets of straightening moves.
  int total = 0;
  for (int v = 0; v < nv; ++v)
  {
    total += r.turningPoint[v] != 0;
  }
  const int step = std::max(1, total / 64);
  int seen = 0;
  for (int v = 0; v < nv; ++v)
  {
    if (r.turningPoint[v] && (seen++ % step) == 0)
    {
      ind.turningPoints.push_back(v);
    }
  }
}

void Engine::CollectTheoremDefects(Workspace& ws, const ValidityReport& r, Individual& ind) const
{
  const int nv = this->mesh.NumberOfPoints();
  for (int v = 0; v < nv; ++v)
  {
    if (r.cornerType[v] < 0)
    {
      ind.defects.push_back({ DefectKind::ErrorVertex, v, this->SmallestChartTriangle(r, v) });
      CloseGroup(ind);
    }
  }
  for (const BoundaryLoop& loop : r.loops)
  {
    if (loop.residual == 0 || loop.chart < 0)
    {
      continue;
    }
    const int seed = ws.chartSeed[loop.chart];
    const int n = static_cast<int>(loop.vertices.size());
    int corners = 0;
    for (int i = 0; i < n; ++i)
    {
      corners += loop.cornerT[i] > 0;
    }
    // At most 16 corners per loop (evenly spread), or 4 loop vertices without corners.
    const int step = std::max(1, corners / 16);
    int seen = 0;
    for (int i = 0; i < n; ++i)
    {
      if (loop.cornerT[i] > 0 && (seen++ % step) == 0)
      {
        ind.defects.push_back({ DefectKind::LoopCorner, loop.vertices[i], seed });
      }
    }
    if (corners == 0)
    {
      for (int i = 0; i < 4 && i < n; ++i)
      {
        ind.defects.push_back({ DefectKind::LoopVertex, loop.vertices[(i * n) / 4], seed });
      }
    }
    CloseGroup(ind);
  }
}

void Engine::CollectMergeableEdges(const ValidityReport& r, Individual& ind) const
{
  ind.mergePaths.clear();
  ind.mergeStart.assign(1, 0);
  if (r.nV5 < 2)
  {
    return;
  }
  const int maxLength = std::max(2, this->options.maximumMergeEdgeLength);
  // The chart across the mesh edge (a, b) from `chart`.
  auto chartAcross = [&](int a, int b, int chart) {
    for (const int* it = this->mesh.VertexTrianglesBegin(a); it != this->mesh.VertexTrianglesEnd(a); ++it)
    {
      const Triangle& tri = this->mesh.Tri(*it);
      const int c = r.charts.triangleChart[*it];
      if ((tri[0] == b || tri[1] == b || tri[2] == b) && c != chart)
      {
        return c;
      }
    }
    return -1;
  };
  auto isV5 = [&](int v) { return r.cornerType[v] == 5 && r.cornerConnectivity[v] == 3; };
  std::vector<int> paths;
  std::vector<int> starts(1, 0);
  std::vector<int> corners;
  for (const BoundaryLoop& loop : r.loops)
  {
    const int n = static_cast<int>(loop.vertices.size());
    if (loop.chart < 0 || n < 3)
    {
      continue;
    }
    corners.clear();
    for (int i = 0; i < n; ++i)
    {
      if (loop.cornerT[i] > 0)
      {
        corners.push_back(i);
      }
    }
    const int nc = static_cast<int>(corners.size());
    for (int k = 0; nc >= 2 && k < nc; ++k)
    {
      const int i = corners[k];
      const int length = (corners[(k + 1) % nc] - i + n) % n;
      if (length < 2 || length > maxLength || !isV5(loop.vertices[i]) || !isV5(loop.vertices[(i + length) % n]))
      {
        continue;
      }
      // Each edge once: from the loop of the chart with the smaller id.
      const int across = chartAcross(loop.vertices[i], loop.vertices[(i + 1) % n], loop.chart);
      if (across < loop.chart)
      {
        continue;
      }
      for (int s = 0; s <= length; ++s)
      {
        paths.push_back(loop.vertices[(i + s) % n]);
      }
      starts.push_back(static_cast<int>(paths.size()));
    }
  }
  const int total = static_cast<int>(starts.size()) - 1;
  const int step = std::max(1, total / 32);
  for (int k = 0; k < total; k += step)
  {
    ind.mergePaths.insert(ind.mergePaths.end(), paths.begin() + starts[k], paths.begin() + starts[k + 1]);
    ind.mergeStart.push_back(static_cast<int>(ind.mergePaths.size()));
  }
}

void Engine::CollectTraditionalDefects(Workspace& ws, const ValidityReport& r, Individual& ind) const
{
  const int nv = this->mesh.NumberOfPoints();
  const int nc = r.numberOfCharts;
  for (int v = 0; v < nv; ++v)
  {
    if (r.cornerType[v] < 0 || r.cornerConnectivity[v] > 3)
    {
      ind.defects.push_back({ DefectKind::BadCorner, v, -1 });
      CloseGroup(ind);
    }
  }
  ws.polycubeEdgeSeen.assign(std::max(0, r.numberOfPolycubeEdges), 0);
  for (int t = 0; t < this->nt; ++t)
  {
    const int l = ind.labels[t];
    for (int k = 0; k < 3; ++k)
    {
      const int n = this->mesh.TriangleNeighbor(t, k);
      if (n < t || !IsValidLabel(l) || ind.labels[n] != OppositeLabel(l))
      {
        continue;
      }
      const int pe = r.edgePolycubeEdge[this->mesh.TriangleEdge(t, k)];
      if (pe >= 0 && pe < static_cast<int>(ws.polycubeEdgeSeen.size()))
      {
        if (ws.polycubeEdgeSeen[pe])
        {
          continue;
        }
        ws.polycubeEdgeSeen[pe] = 1;
      }
      ind.defects.push_back({ DefectKind::OppositeBoundary, this->mesh.Tri(t)[k], t });
      CloseGroup(ind);
    }
  }
  for (int c = 0; c < nc; ++c)
  {
    if (r.chartNeighbors[c].size() < 4)
    {
      const int seed = ws.chartSeed[c];
      ind.defects.push_back({ DefectKind::ChartDeficit, this->mesh.Tri(seed)[0], seed });
      CloseGroup(ind);
    }
  }
}

void Engine::CollectRealisabilityDefects(const RealisabilityReport& rr, Individual& ind) const
{
  // Opposite edges: grouped by the pair of charts they separate.
  const int ne = static_cast<int>(rr.oppositeEdgeIds.size());
  std::vector<long long> pairKey(ne);
  std::vector<int> order(ne);
  for (int i = 0; i < ne; ++i)
  {
    const int e = rr.oppositeEdgeIds[i];
    const int a = rr.charts.triangleChart[this->mesh.EdgeTriangle(e, 0)];
    const int b = rr.charts.triangleChart[this->mesh.EdgeTriangle(e, 1)];
    pairKey[i] = static_cast<long long>(std::min(a, b)) * (rr.charts.NumberOfCharts() + 1) + std::max(a, b);
    order[i] = i;
  }
  std::stable_sort(order.begin(), order.end(), [&pairKey](int x, int y) { return pairKey[x] < pairKey[y]; });
  for (int i = 0; i < ne;)
  {
    int j = i;
    while (j < ne && pairKey[order[j]] == pairKey[order[i]])
    {
      ++j;
    }
    const int step = std::max(1, (j - i) / 4);
    for (int k = i; k < j; k += step)
    {
      const int e = rr.oppositeEdgeIds[order[k]];
      const int s = this->mesh.EdgeTriangle(e, 0);
      const int t = this->mesh.EdgeTriangle(e, 1);
      // Name the triangle of the smaller chart: the likelier one to give way.
      const int small = rr.charts.chartSize[rr.charts.triangleChart[s]] <= rr.charts.chartSize[rr.charts.triangleChart[t]] ? s : t;
      ind.defects.push_back({ DefectKind::OppositeEdge, this->mesh.EdgeVertices(e)[0], small });
    }
    CloseGroup(ind);
    i = j;
  }
  for (int c : rr.chartsMissingAxisIds)
  {
    int seed = -1;
    for (int t = 0; t < this->nt && seed < 0; ++t)
    {
      seed = rr.charts.triangleChart[t] == c ? t : -1;
    }
    ind.defects.push_back({ DefectKind::MissingAxis, this->mesh.Tri(seed)[0], seed });
    CloseGroup(ind);
  }
  const int nf = static_cast<int>(rr.flattenedTriangleIds.size());
  const int step = std::max(1, nf / 16);
  for (int i = 0; i < nf; i += step)
  {
    const int t = rr.flattenedTriangleIds[i];
    ind.defects.push_back({ DefectKind::Flattened, this->mesh.Tri(t)[0], t });
    CloseGroup(ind);
  }
}

void Engine::CollectShapeDefects(const ValidityReport& r, Individual& ind) const
{
  // By chart: a mutation then picks a chart first, so a large chart's many departures do not
  // crowd out a small one's.
  std::vector<std::vector<int>> byChart(r.numberOfCharts);
  for (int t = 0; t < this->nt; ++t)
  {
    if (this->geometry.inShapeRegion[t] && this->NormalAlignment(t, ind.labels[t]) < this->options.shapeRegionMinimumAlignment)
    {
      byChart[r.charts.triangleChart[t]].push_back(t);
    }
  }
  for (const std::vector<int>& triangles : byChart)
  {
    const int n = static_cast<int>(triangles.size());
    const int step = std::max(1, n / 8);
    for (int i = 0; i < n; i += step)
    {
      ind.defects.push_back({ DefectKind::ShapeDeparture, this->mesh.Tri(triangles[i])[0], triangles[i] });
    }
    CloseGroup(ind);
  }
}

} // namespace optimizer
} // namespace polycube
