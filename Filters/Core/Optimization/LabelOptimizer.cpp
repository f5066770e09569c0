#include "LabelOptimizer.h"

#include "FacingAwayRepair.h"
#include "TurningBoundaryRepair.h"

#include "Charts.h"
#include "Labels.h"
#include "LocalGraphCut.h"
#include "RealisabilityChecker.h"
#include "SurfacePolycubeMap.h"
#include "ValidityChecker.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <thread>

namespace polycube
{
namespace
{

using Fitness = LabelOptimizer::Fitness;

// SplitMix64: a small generator with the same stream on every platform, seeded per child from
// (seed, generation, index) so that children do not depend on which thread makes them.
class Random
{
public:
  Random(std::uint64_t seed, std::uint64_t generation, std::uint64_t index)
  {
    this->state = seed;
    this->state = this->Next() ^ (generation * 0x9E3779B97F4A7C15ULL);
    this->state = this->Next() ^ (index * 0xC2B2AE3D27D4EB4FULL);
    this->Next();
  }
  std::uint64_t Next()
  {
    std::uint64_t z = (this->state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform in 0..n-1 (0 when n <= 1).
  int Int(int n) { return n <= 1 ? 0 : static_cast<int>(this->Next() % static_cast<std::uint64_t>(n)); }
  /// Uniform in [0, 1).
  double Uniform() { return static_cast<double>(this->Next() >> 11) * (1.0 / 9007199254740992.0); }

private:
  std::uint64_t state;
};

enum class DefectKind
{
  ErrorVertex,      // a vertex no corner rule classifies
  LoopCorner,       // a corner on a loop with a nonzero residual
  LoopVertex,       // a vertex on such a loop when it has no corner
  ChartDeficit,     // a chart with fewer than 4 neighbours (traditional mode)
  BadCorner,        // a corner with more than 3 polycube edges (traditional mode)
  OppositeBoundary, // a boundary between opposite labels (traditional mode)
  OppositeEdge,     // realisability: a mesh edge between opposite labels
  MissingAxis,      // realisability: a chart not bordering both other axes
  Flattened,        // realisability: a triangle left flattened by the repair
};

struct Defect
{
  DefectKind kind;
  int vertex;
  int triangle; // a triangle of the chart concerned, or -1
};

struct Individual
{
  std::vector<int> labels;
  Fitness fitness;
  /// Defects by group (one group per failing vertex, loop, chart or polycube edge):
  /// group g is defects[groupStart[g] .. groupStart[g + 1]).
  std::vector<Defect> defects;
  std::vector<int> groupStart;
  std::vector<int> turningPoints;
  std::uint64_t hash = 0;
  int NumberOfGroups() const { return this->groupStart.empty() ? 0 : static_cast<int>(this->groupStart.size()) - 1; }
};

// Read-only per-mesh data shared by all workers.
struct Geometry
{
  std::vector<Vec3> normals;
  std::vector<double> areas;
  std::vector<std::array<double, 3>> edgeLengths; // per triangle edge k
  double totalArea = 0.0;
};

// Per-thread scratch: the checker, the map and buffers reused for every child.
struct Workspace
{
  ValidityChecker checker;
  RealisabilityChecker realisability;
  SurfacePolycubeMap map;
  ChartSet charts;
  std::vector<int> stampOf; // per triangle: last stamp that touched it
  int stamp = 0;
  std::vector<int> queue;
  std::vector<int> depth;
  std::vector<int> region;
  std::vector<int> changed;
  std::vector<int> chartSeed;
  std::vector<int> chartTriangles;
  std::vector<char> polycubeEdgeSeen;
  LocalGraphCut::Scratch cut;
  std::vector<int> band;
  std::vector<int> bandLabels;
  std::vector<unsigned char> forbidden;

  int NewStamp(int nt)
  {
    if (static_cast<int>(this->stampOf.size()) != nt || this->stamp == std::numeric_limits<int>::max())
    {
      this->stampOf.assign(nt, 0);
      this->stamp = 0;
    }
    return ++this->stamp;
  }
};

std::uint64_t HashLabels(const std::vector<int>& labels)
{
  std::uint64_t h = 1469598103934665603ULL;
  for (int l : labels)
  {
    h = (h ^ static_cast<std::uint64_t>(l + 1)) * 1099511628211ULL;
  }
  return h;
}

// Hamming distance, or limit + 1 as soon as it exceeds `limit`.
int Hamming(const std::vector<int>& a, const std::vector<int>& b, int limit)
{
  int d = 0;
  const size_t n = a.size();
  for (size_t i = 0; i < n; ++i)
  {
    d += a[i] != b[i];
    if (d > limit)
    {
      return d;
    }
  }
  return d;
}

class Engine
{
public:
  Engine(const TriangleMesh& mesh, const LabelOptimizer::Options& options, const std::vector<int>* start = nullptr)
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
  }

  static LocalGraphCut::Options CutOptions(const LabelOptimizer::Options& options)
  {
    LocalGraphCut::Options o;
    o.fidelity = options.labelingFidelity;
    o.compactness = options.labelingCompactness;
    // Opposite labels side by side are what realisability forbids most often: make the cut
    // pay for them (the pairwise term stays submodular by truncation).
    o.oppositePenalty = options.requireRealisable ? 4.0 : 1.0;
    return o;
  }

  void ConfigureChecker(Workspace& ws) const
  {
    ValidityChecker::Options co;
    co.generalValence = this->options.generalValence;
    co.describeFailures = false;
    ws.checker.SetOptions(co);
  }

  // Fitness and defects of `ind.labels`; Ew only when asked for and the labeling is valid.
  void Evaluate(Workspace& ws, Individual& ind, bool withDistortion) const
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
    for (int t = 0; t < this->nt; ++t)
    {
      const int l = labels[t];
      const double nd = IsValidLabel(l) ? LabelSign(l) * this->geometry.normals[t][LabelAxis(l)] : -1.0;
      fidelity += this->geometry.areas[t] * (1.0 - nd);
      for (int k = 0; k < 3; ++k)
      {
        const int n = this->mesh.TriangleNeighbor(t, k);
        if (n >= 0 && labels[n] != l)
        {
          boundary += this->geometry.edgeLengths[t][k];
        }
      }
    }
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
    ind.hash = HashLabels(labels);
  }

  // Adds w2 Ew to a valid individual's fitness (invalid ones keep Ew = 0).
  void AddDistortion(Workspace& ws, Individual& ind) const
  {
    Fitness& f = ind.fitness;
    if (!f.valid || f.hasDistortion || this->options.distortionWeight <= 0)
    {
      return;
    }
    f.distortion = ws.map.Compute(this->mesh, ind.labels) ? ws.map.GetDistortion() : ws.map.distortionCap;
    f.hasDistortion = true;
    f.total += this->options.distortionWeight * f.distortion;
  }

  // A triangle around v of the smallest chart there (the likeliest sliver to dissolve).
  int SmallestChartTriangle(const ValidityReport& r, int v) const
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

  void CollectDefects(Workspace& ws, const ValidityReport& r, Individual& ind) const
  {
    ind.defects.clear();
    ind.groupStart.assign(1, 0);
    ind.turningPoints.clear();
    const int nc = r.numberOfCharts;
    ws.chartSeed.assign(nc, -1);
    for (int t = this->nt - 1; t >= 0; --t)
    {
      ws.chartSeed[r.charts.triangleChart[t]] = t;
    }
    auto closeGroup = [&ind]() {
      if (static_cast<int>(ind.defects.size()) > ind.groupStart.back())
      {
        ind.groupStart.push_back(static_cast<int>(ind.defects.size()));
      }
    };
    const int nv = this->mesh.NumberOfPoints();
    const bool traditional = this->options.validityMode == LabelOptimizer::ValidityMode::Traditional;
    if (!traditional)
    {
      for (int v = 0; v < nv; ++v)
      {
        if (r.cornerType[v] < 0)
        {
          ind.defects.push_back({ DefectKind::ErrorVertex, v, this->SmallestChartTriangle(r, v) });
          closeGroup();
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
        closeGroup();
      }
    }
    else
    {
      for (int v = 0; v < nv; ++v)
      {
        if (r.cornerType[v] < 0 || r.cornerConnectivity[v] > 3)
        {
          ind.defects.push_back({ DefectKind::BadCorner, v, -1 });
          closeGroup();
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
          closeGroup();
        }
      }
      for (int c = 0; c < nc; ++c)
      {
        if (r.chartNeighbors[c].size() < 4)
        {
          const int seed = ws.chartSeed[c];
          ind.defects.push_back({ DefectKind::ChartDeficit, this->mesh.Tri(seed)[0], seed });
          closeGroup();
        }
      }
    }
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

  // One group per opposite polycube boundary (at most 4 of its edges, evenly spread), per chart
  // missing an axis and per flattened triangle (at most 16).
  void CollectRealisabilityDefects(const RealisabilityReport& rr, Individual& ind) const
  {
    auto closeGroup = [&ind]() {
      if (static_cast<int>(ind.defects.size()) > ind.groupStart.back())
      {
        ind.groupStart.push_back(static_cast<int>(ind.defects.size()));
      }
    };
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
      closeGroup();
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
      closeGroup();
    }
    const int nf = static_cast<int>(rr.flattenedTriangleIds.size());
    const int step = std::max(1, nf / 16);
    for (int i = 0; i < nf; i += step)
    {
      const int t = rr.flattenedTriangleIds[i];
      ind.defects.push_back({ DefectKind::Flattened, this->mesh.Tri(t)[0], t });
      closeGroup();
    }
  }

  // Relabels every flattened triangle of the report to the label of the plane set it lies on
  // (the label of that axis most of its neighbours have): the repair realisability needs most
  // often, a tooth of one chart between two triangles of another.
  void RepairFlattened(const RealisabilityReport& rr, std::vector<int>& labels) const
  {
    for (size_t i = 0; i < rr.flattenedTriangleIds.size(); ++i)
    {
      const int t = rr.flattenedTriangleIds[i];
      const int axis = rr.flattenedTriangleAxis[i];
      int votes[2] = { 0, 0 };
      for (int n : this->mesh.TriangleNeighbors(t))
      {
        if (n >= 0 && IsValidLabel(labels[n]) && LabelAxis(labels[n]) == axis)
        {
          votes[labels[n] & 1] += 4;
        }
      }
      for (const int v : this->mesh.Tri(t))
      {
        for (const int* it = this->mesh.VertexTrianglesBegin(v); it != this->mesh.VertexTrianglesEnd(v); ++it)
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

  // A vertex on a chart boundary, at random (any vertex when there is one chart).
  int RandomBoundaryVertex(Random& random, const std::vector<int>& labels) const
  {
    for (int attempt = 0; attempt < 200; ++attempt)
    {
      const int t = random.Int(this->nt);
      const int k = random.Int(3);
      const int n = this->mesh.TriangleNeighbor(t, k);
      if (n >= 0 && labels[n] != labels[t])
      {
        return this->mesh.Tri(t)[k];
      }
    }
    return this->mesh.Tri(random.Int(this->nt))[0];
  }

  // Sets label L on the triangles within `radius` rings of the fan of v whose normal makes
  // n . d_L >= threshold.
  void RelabelRegion(Workspace& ws, std::vector<int>& labels, int v, int label, int radius, double threshold) const
  {
    const int stamp = ws.NewStamp(this->nt);
    ws.queue.clear();
    ws.depth.clear();
    for (const int* it = this->mesh.VertexTrianglesBegin(v); it != this->mesh.VertexTrianglesEnd(v); ++it)
    {
      ws.stampOf[*it] = stamp;
      ws.queue.push_back(*it);
      ws.depth.push_back(0);
    }
    const Vec3 d = LabelDirection(label);
    for (size_t head = 0; head < ws.queue.size(); ++head)
    {
      const int t = ws.queue[head];
      const int depth = ws.depth[head];
      if (labels[t] != label && this->geometry.normals[t].dot(d) >= threshold)
      {
        labels[t] = label;
        ws.changed.push_back(t);
      }
      if (depth >= radius)
      {
        continue;
      }
      for (int n : this->mesh.TriangleNeighbors(t))
      {
        if (n >= 0 && ws.stampOf[n] != stamp)
        {
          ws.stampOf[n] = stamp;
          ws.queue.push_back(n);
          ws.depth.push_back(depth + 1);
        }
      }
    }
  }

  // The chart of `seed` (in the current labels) into ws.chartTriangles, at most `limit`
  // triangles (returns false when the chart is larger).
  bool CollectChart(Workspace& ws, const std::vector<int>& labels, int seed, int limit) const
  {
    const int stamp = ws.NewStamp(this->nt);
    const int label = labels[seed];
    ws.chartTriangles.assign(1, seed);
    ws.stampOf[seed] = stamp;
    for (size_t head = 0; head < ws.chartTriangles.size(); ++head)
    {
      if (static_cast<int>(ws.chartTriangles.size()) > limit)
      {
        return false;
      }
      for (int n : this->mesh.TriangleNeighbors(ws.chartTriangles[head]))
      {
        if (n >= 0 && ws.stampOf[n] != stamp && labels[n] == label)
        {
          ws.stampOf[n] = stamp;
          ws.chartTriangles.push_back(n);
        }
      }
    }
    return static_cast<int>(ws.chartTriangles.size()) <= limit;
  }

  // Gives the chart in ws.chartTriangles (marked with the current stamp) to its neighbours:
  // a breadth-first flood from the chart's boundary, each triangle taking the label it is
  // reached from (on the boundary: the neighbouring label closest to its normal).
  void DissolveChart(Workspace& ws, std::vector<int>& labels) const
  {
    const int stamp = ws.stamp;
    const int own = labels[ws.chartTriangles[0]];
    ws.queue.clear();
    ws.region.clear(); // region[i]: the label that queue[i] takes
    for (int t : ws.chartTriangles)
    {
      int best = -1;
      double bestDot = -std::numeric_limits<double>::infinity();
      for (int n : this->mesh.TriangleNeighbors(t))
      {
        if (n >= 0 && ws.stampOf[n] != stamp && labels[n] != own)
        {
          const double dot = this->geometry.normals[t].dot(LabelDirection(labels[n]));
          if (dot > bestDot)
          {
            bestDot = dot;
            best = labels[n];
          }
        }
      }
      if (best >= 0)
      {
        ws.queue.push_back(t);
        ws.region.push_back(best); // label to assign, parallel to queue
      }
    }
    for (size_t head = 0; head < ws.queue.size(); ++head)
    {
      const int t = ws.queue[head];
      const int label = ws.region[head];
      if (labels[t] != own)
      {
        continue; // already taken
      }
      labels[t] = label;
      ws.changed.push_back(t);
      for (int n : this->mesh.TriangleNeighbors(t))
      {
        if (n >= 0 && ws.stampOf[n] == stamp && labels[n] == own)
        {
          ws.queue.push_back(n);
          ws.region.push_back(label);
        }
      }
    }
  }

  // Distinct labels of the triangles around v, plus the label closest to their mean normal.
  int CandidateLabels(int v, const std::vector<int>& labels, int* out) const
  {
    int count = 0;
    Vec3 mean = Vec3::Zero();
    auto add = [&](int l) {
      for (int i = 0; i < count; ++i)
      {
        if (out[i] == l)
        {
          return;
        }
      }
      out[count++] = l;
    };
    for (const int* it = this->mesh.VertexTrianglesBegin(v); it != this->mesh.VertexTrianglesEnd(v); ++it)
    {
      if (IsValidLabel(labels[*it]))
      {
        add(labels[*it]);
      }
      mean += this->geometry.areas[*it] * this->geometry.normals[*it];
    }
    if (mean.squaredNorm() > 0)
    {
      add(ClosestLabel(mean));
    }
    return count;
  }

  // Gives the triangles within a random radius of a random triangle that differs from the start
  // back their start labels: undoes changes that the defects no longer need (most often the
  // fidelity lost to an early fix). Returns false when nothing differs.
  bool RevertTowardStart(Workspace& ws, Random& random, std::vector<int>& labels) const
  {
    const std::vector<int>& original = *this->start;
    const int offset = random.Int(this->nt);
    int seed = -1;
    for (int i = 0; i < this->nt && seed < 0; ++i)
    {
      const int t = (offset + i) % this->nt;
      seed = labels[t] != original[t] ? t : -1;
    }
    if (seed < 0)
    {
      return false;
    }
    ws.band.assign(1, seed);
    this->GrowBand(ws, random.Int(2 * std::max(1, this->options.maximumMutationRadius) + 1));
    for (int t : ws.band)
    {
      if (labels[t] != original[t])
      {
        labels[t] = original[t];
        ws.changed.push_back(t);
      }
    }
    return true;
  }

  // `level` > 0 when the search has stalled: larger regions (radius times 1 + level).
  void Mutate(Workspace& ws, Random& random, const Individual& parent, std::vector<int>& labels, int level) const
  {
    const int groups = parent.NumberOfGroups();
    const int maxRadius = std::max(1, this->options.maximumMutationRadius) * (1 + level);
    // Reverting only pays once valid: before, it pulls back into the start's local minimum.
    if (this->start && parent.fitness.valid && random.Uniform() < this->options.revertProbability &&
      this->RevertTowardStart(ws, random, labels))
    {
      return;
    }
    int vertex = -1;
    const Defect* defect = nullptr;
    const double u = random.Uniform();
    if (groups > 0 && u < 0.85)
    {
      const int g = random.Int(groups);
      const int begin = parent.groupStart[g];
      const int end = parent.groupStart[g + 1];
      defect = &parent.defects[begin + random.Int(end - begin)];
      vertex = defect->vertex;
    }
    else if (!parent.turningPoints.empty() && random.Uniform() < 0.5)
    {
      vertex = parent.turningPoints[random.Int(static_cast<int>(parent.turningPoints.size()))];
      // Straighten: relabel a small fan with one of the two labels there.
      int candidates[8];
      const int count = this->CandidateLabels(vertex, labels, candidates);
      this->RelabelRegion(ws, labels, vertex, candidates[random.Int(count)], random.Int(3), -0.2);
      return;
    }
    else
    {
      vertex = this->RandomBoundaryVertex(random, labels);
    }
    // Charts named by a defect may be dissolved into their neighbours.
    if (defect && defect->triangle >= 0 && labels[defect->triangle] == parent.labels[defect->triangle])
    {
      const double pDissolve =
        defect->kind == DefectKind::ChartDeficit || defect->kind == DefectKind::MissingAxis ? 0.6 : 0.25;
      if (random.Uniform() < pDissolve && this->CollectChart(ws, labels, defect->triangle, this->nt / 20))
      {
        if (random.Uniform() < this->options.graphCutProbability)
        {
          this->CutDissolveChart(ws, labels, std::exp2(2.0 * random.Uniform() - 1.0));
        }
        else
        {
          this->DissolveChart(ws, labels);
        }
        return;
      }
    }
    int candidates[8];
    const int count = this->CandidateLabels(vertex, labels, candidates);
    int label = candidates[random.Int(count)];
    if (defect && defect->triangle >= 0 && random.Uniform() < 0.3)
    {
      label = parent.labels[defect->triangle]; // grow the chart of the defect
    }
    if (random.Uniform() < this->options.graphCutProbability)
    {
      const int mode = random.Int(3);
      const int radius = 2 + random.Int(maxRadius + 2);
      this->CutAroundVertex(ws, labels, vertex, label, mode, radius, std::exp2(3.0 * random.Uniform() - 1.0));
      return;
    }
    const double s = random.Uniform();
    const int radius = static_cast<int>(s * s * maxRadius) + (defect && defect->kind == DefectKind::ErrorVertex ? 0 : 1);
    static const double thresholds[] = { -0.5, 0.0, 0.3 };
    this->RelabelRegion(ws, labels, vertex, label, radius, thresholds[random.Int(3)]);
  }

  // The triangles within `radius` rings of ws.band's current content (the seeds), into ws.band.
  void GrowBand(Workspace& ws, int radius) const
  {
    const int stamp = ws.NewStamp(this->nt);
    ws.depth.assign(ws.band.size(), 0);
    for (int t : ws.band)
    {
      ws.stampOf[t] = stamp;
    }
    for (size_t head = 0; head < ws.band.size(); ++head)
    {
      const int t = ws.band[head];
      const int depth = ws.depth[head];
      if (depth >= radius)
      {
        continue;
      }
      for (int n : this->mesh.TriangleNeighbors(t))
      {
        if (n >= 0 && ws.stampOf[n] != stamp)
        {
          ws.stampOf[n] = stamp;
          ws.band.push_back(n);
          ws.depth.push_back(depth + 1);
        }
      }
    }
  }

  // Runs the local graph cut on ws.band with ws.forbidden over the labels present in the band
  // and around it plus `extraLabels`; records the changed triangles.
  void CutBand(Workspace& ws, std::vector<int>& labels, unsigned extraLabels, unsigned excludedLabels, double scale) const
  {
    unsigned mask = extraLabels;
    for (int t : ws.band)
    {
      for (int n : this->mesh.TriangleNeighbors(t))
      {
        if (n >= 0 && IsValidLabel(labels[n]))
        {
          mask |= 1u << labels[n];
        }
      }
    }
    mask &= ~excludedLabels;
    ws.bandLabels.resize(ws.band.size());
    for (size_t i = 0; i < ws.band.size(); ++i)
    {
      ws.bandLabels[i] = labels[ws.band[i]];
    }
    if (this->cut.Solve(labels, ws.band, mask, ws.forbidden, scale, ws.cut) == 0)
    {
      return;
    }
    for (size_t i = 0; i < ws.band.size(); ++i)
    {
      if (labels[ws.band[i]] != ws.bandLabels[i])
      {
        ws.changed.push_back(ws.band[i]);
      }
    }
  }

  // Local graph cut around vertex v: force `label` on its fan (mode 0), forbid it on the fan
  // and the ring around (mode 1), or only smooth (mode 2), within `radius` rings, with the
  // compactness scaled by `scale`.
  void CutAroundVertex(Workspace& ws, std::vector<int>& labels, int v, int label, int mode, int radius, double scale) const
  {
    ws.band.assign(this->mesh.VertexTrianglesBegin(v), this->mesh.VertexTrianglesEnd(v));
    const size_t fan = ws.band.size();
    this->GrowBand(ws, radius);
    ws.forbidden.assign(ws.band.size(), 0);
    const unsigned all = (1u << NumberOfLabels) - 1u;
    for (size_t i = 0; i < ws.band.size(); ++i)
    {
      if (mode == 0 && i < fan)
      {
        ws.forbidden[i] = static_cast<unsigned char>(all & ~(1u << label));
      }
      else if (mode == 1 && ws.depth[i] <= 1)
      {
        ws.forbidden[i] = static_cast<unsigned char>(1u << label);
      }
    }
    this->CutBand(ws, labels, mode == 0 ? 1u << label : 0u, 0u, scale);
  }

  // Dissolves the chart in ws.chartTriangles by a graph cut on it and two rings around, its
  // label forbidden everywhere there.
  void CutDissolveChart(Workspace& ws, std::vector<int>& labels, double scale) const
  {
    const int own = labels[ws.chartTriangles[0]];
    ws.band = ws.chartTriangles;
    this->GrowBand(ws, 2);
    ws.forbidden.assign(ws.band.size(), static_cast<unsigned char>(1u << own));
    this->CutBand(ws, labels, 0u, 1u << own, scale);
  }

  // Copies the labels of `other` on a random half of the charts of `labels`.
  void Crossover(Workspace& ws, Random& random, std::vector<int>& labels, const std::vector<int>& other) const
  {
    ComputeCharts(this->mesh, labels, ws.charts);
    const int nc = ws.charts.NumberOfCharts();
    ws.region.assign(nc, 0);
    for (int c = 0; c < nc; ++c)
    {
      ws.region[c] = random.Uniform() < 0.5;
    }
    for (int t = 0; t < this->nt; ++t)
    {
      if (ws.region[ws.charts.triangleChart[t]] && labels[t] != other[t])
      {
        labels[t] = other[t];
        ws.changed.push_back(t);
      }
    }
  }

  // Absorbs the charts smaller than minimumIslandSize that touch the changed triangles into
  // the neighbouring label sharing the longest boundary with them.
  void CleanUp(Workspace& ws, std::vector<int>& labels) const
  {
    const int limit = this->options.minimumIslandSize - 1;
    if (limit < 1)
    {
      return;
    }
    for (int pass = 0; pass < 2 && !ws.changed.empty(); ++pass)
    {
      std::vector<int> seeds;
      seeds.swap(ws.changed);
      ws.changed.clear();
      for (int t0 : seeds)
      {
        for (int j = -1; j < 3; ++j)
        {
          const int t = j < 0 ? t0 : this->mesh.TriangleNeighbor(t0, j);
          if (t < 0 || !this->CollectChart(ws, labels, t, limit))
          {
            continue;
          }
          double length[NumberOfLabels] = { 0, 0, 0, 0, 0, 0 };
          for (int c : ws.chartTriangles)
          {
            for (int k = 0; k < 3; ++k)
            {
              const int n = this->mesh.TriangleNeighbor(c, k);
              if (n >= 0 && labels[n] != labels[c] && IsValidLabel(labels[n]))
              {
                length[labels[n]] += this->geometry.edgeLengths[c][k];
              }
            }
          }
          const int best = static_cast<int>(std::max_element(length, length + NumberOfLabels) - length);
          if (length[best] <= 0)
          {
            continue;
          }
          for (int c : ws.chartTriangles)
          {
            labels[c] = best;
            ws.changed.push_back(c);
          }
        }
      }
    }
    ws.changed.clear();
  }

  // Index into a population sorted best first, biased to the top ranks.
  static int SelectRank(Random& random, int size)
  {
    const double u = random.Uniform();
    return std::min(size - 1, static_cast<int>(u * u * size));
  }

  void MakeChild(Workspace& ws, std::uint64_t generation, int index, const std::vector<Individual>& population,
    Individual& child, int level) const
  {
    Random random(this->options.seed, generation, static_cast<std::uint64_t>(index));
    const int size = static_cast<int>(population.size());
    const int parentIndex = SelectRank(random, size);
    const Individual& parent = population[parentIndex];
    child.labels = parent.labels;
    ws.changed.clear();
    if (size >= 2 && random.Uniform() < this->options.crossoverProbability)
    {
      int otherIndex = SelectRank(random, size);
      if (otherIndex == parentIndex)
      {
        otherIndex = (otherIndex + 1) % size;
      }
      this->Crossover(ws, random, child.labels, population[otherIndex].labels);
    }
    else
    {
      const int mutations = 1 + random.Int(std::max(1, this->options.maximumMutations) + level);
      for (int m = 0; m < mutations; ++m)
      {
        this->Mutate(ws, random, parent, child.labels, level);
      }
    }
    this->CleanUp(ws, child.labels);
    this->Evaluate(ws, child, false);
    // A few repair rounds, since a relabeled triangle can leave a neighbour flattened. Whether
    // to go on only needs the realisability check (rocker-arm: 906 of 1,752 children use all
    // three rounds), so only the labels the rounds end with are evaluated in full.
    if (this->options.requireRealisable && child.fitness.flattenedTriangles > 0)
    {
      const int rounds = 3;
      for (int round = 0; round < rounds; ++round)
      {
        this->RepairFlattened(ws.realisability.GetReport(), child.labels);
        if (round + 1 == rounds || ws.realisability.Evaluate(this->mesh, child.labels).flattenedTriangles == 0)
        {
          break;
        }
      }
      this->Evaluate(ws, child, false);
    }
  }

  // The immune sort: by fitness, with individuals near a better kept one moved behind the
  // others; keeps the best `keep`.
  void ImmuneSort(std::vector<Individual>& pool, int keep) const
  {
    std::vector<int> order(pool.size());
    for (size_t i = 0; i < order.size(); ++i)
    {
      order[i] = static_cast<int>(i);
    }
    std::stable_sort(order.begin(), order.end(),
      [&pool](int a, int b) { return pool[a].fitness.total < pool[b].fitness.total; });
    const int limit = static_cast<int>(this->options.similarityThreshold * this->nt);
    std::vector<int> accepted, deferred;
    for (int i : order)
    {
      if (static_cast<int>(accepted.size()) >= keep)
      {
        break;
      }
      bool copy = false;
      for (int a : accepted)
      {
        if ((pool[a].hash == pool[i].hash && pool[a].labels == pool[i].labels) ||
          Hamming(pool[a].labels, pool[i].labels, limit) <= limit)
        {
          copy = true;
          break;
        }
      }
      (copy ? deferred : accepted).push_back(i);
    }
    for (int i : deferred)
    {
      if (static_cast<int>(accepted.size()) >= keep)
      {
        break;
      }
      accepted.push_back(i);
    }
    std::vector<Individual> kept;
    kept.reserve(accepted.size());
    for (int i : accepted)
    {
      kept.push_back(std::move(pool[i]));
    }
    pool.swap(kept);
  }

  const TriangleMesh& mesh;
  const LabelOptimizer::Options& options;
  const int nt;
  const LocalGraphCut cut;
  const std::vector<int>* start;
  Geometry geometry;
};

} // namespace

LabelOptimizer::Fitness LabelOptimizer::Evaluate(const TriangleMesh& mesh, const std::vector<int>& labels) const
{
  Engine engine(mesh, this->options);
  Workspace ws;
  engine.ConfigureChecker(ws);
  Individual ind;
  ind.labels = labels;
  engine.Evaluate(ws, ind, true);
  return ind.fitness;
}

LabelOptimizer::Result LabelOptimizer::Run(const TriangleMesh& mesh, const std::vector<int>& start) const
{
  const auto begin = std::chrono::steady_clock::now();
  auto elapsed = [&begin]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  };
  Result result;
  const int nt = mesh.NumberOfTriangles();
  if (nt == 0 || static_cast<int>(start.size()) != nt)
  {
    result.labels = start;
    return result;
  }
  const Engine engine(mesh, this->options, &start);
  int threads = this->options.numberOfThreads > 0 ? this->options.numberOfThreads
                                                  : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, std::min(threads, std::max(1, this->options.offspringCount)));
  std::vector<std::unique_ptr<Workspace>> workspaces;
  for (int i = 0; i < threads; ++i)
  {
    workspaces.push_back(std::make_unique<Workspace>());
    engine.ConfigureChecker(*workspaces.back());
  }

  const int keep = std::max(1, this->options.populationSize);
  const int childCount = std::max(1, this->options.offspringCount);
  const int archiveSize = std::max(1, this->options.archiveSize);
  // Runs task(i, workspace) for i = 0..count-1 on the worker threads.
  auto parallel = [&](int count, const std::function<void(int, Workspace&)>& task) {
    std::atomic<int> next(0);
    auto work = [&](int w) {
      for (int i = next++; i < count; i = next++)
      {
        task(i, *workspaces[w]);
      }
    };
    const int used = std::min(threads, count);
    if (used <= 1)
    {
      work(0);
      return;
    }
    std::vector<std::thread> pool;
    for (int w = 0; w < used; ++w)
    {
      pool.emplace_back(work, w);
    }
    for (std::thread& th : pool)
    {
      th.join();
    }
  };

  std::vector<Individual> population(1);
  population[0].labels = start;
  engine.Evaluate(*workspaces[0], population[0], false);
  long long evaluations = 1;

  // Archive: the best distinct valid individuals by fitness without Ew; Ew decides among them
  // at the end.
  std::vector<Individual> archive;
  auto offerToArchive = [&](const Individual& ind) {
    if (!ind.fitness.valid)
    {
      return;
    }
    for (const Individual& a : archive)
    {
      if (a.hash == ind.hash && a.labels == ind.labels)
      {
        return;
      }
    }
    if (static_cast<int>(archive.size()) >= archiveSize && !(ind.fitness.total < archive.back().fitness.total))
    {
      return;
    }
    Individual copy;
    copy.labels = ind.labels;
    copy.fitness = ind.fitness;
    copy.hash = ind.hash;
    auto at = std::upper_bound(archive.begin(), archive.end(), copy.fitness.total,
      [](double value, const Individual& a) { return value < a.fitness.total; });
    archive.insert(at, std::move(copy));
    if (static_cast<int>(archive.size()) > archiveSize)
    {
      archive.pop_back();
    }
  };
  offerToArchive(population[0]);

  double bestTotal = population[0].fitness.total;
  int bestTerm = population[0].fitness.validityTerm;
  bool foundValid = population[0].fitness.valid;
  int stall = 0;
  std::vector<Individual> children(childCount);
  int level = 0; // escalation while the validity term stalls
  double reportedProgress = 0.0;
  for (int generation = 1; generation <= this->options.maximumGenerations; ++generation)
  {
    parallel(childCount, [&](int i, Workspace& ws) {
      engine.MakeChild(ws, static_cast<std::uint64_t>(generation), i, population, children[i], level);
    });
    evaluations += childCount;
    for (Individual& child : children)
    {
      offerToArchive(child);
      population.push_back(std::move(child));
    }
    engine.ImmuneSort(population, keep);
    children.assign(childCount, Individual());

    const Individual& best = population[0];
    GenerationRecord record;
    record.generation = generation;
    record.best = best.fitness;
    record.evaluations = evaluations;
    record.seconds = elapsed();
    result.history.push_back(record);
    result.generations = generation;

    if (!best.fitness.valid)
    {
      // Searching for validity: progress is a smaller validity term.
      if (best.fitness.validityTerm < bestTerm)
      {
        bestTerm = best.fitness.validityTerm;
        stall = 0;
      }
      else if (++stall >= this->options.invalidStallGenerations)
      {
        break;
      }
      level = this->options.escalationGenerations > 0
        ? std::min(this->options.maximumEscalation, stall / this->options.escalationGenerations)
        : 0;
    }
    else if (!foundValid || best.fitness.total < bestTotal - this->options.improvementTolerance * std::abs(bestTotal))
    {
      level = 0;
      foundValid = true;
      bestTotal = best.fitness.total;
      stall = 0;
    }
    else if (++stall >= this->options.stallGenerations)
    {
      break;
    }
    // The run ends at the generation limit or when a stall counter reaches its limit, whichever
    // comes first: report the nearer of the two, never going backwards.
    const int stallLimit = foundValid ? this->options.stallGenerations : this->options.invalidStallGenerations;
    reportedProgress = std::max(reportedProgress,
      std::max(static_cast<double>(generation) / std::max(1, this->options.maximumGenerations),
        static_cast<double>(stall) / std::max(1, stallLimit)));
    if (this->progress && !this->progress(std::min(reportedProgress, 0.99)))
    {
      result.aborted = true;
      break;
    }
  }

  // Ew for the archived valid labelings (and the start), then the best full fitness wins.
  Individual startIndividual;
  startIndividual.labels = start;
  engine.Evaluate(*workspaces[0], startIndividual, true);
  result.startFitness = startIndividual.fitness;
  parallel(static_cast<int>(archive.size()), [&](int i, Workspace& ws) { engine.AddDistortion(ws, archive[i]); });
  const Individual* chosen = &population[0];
  for (const Individual& a : archive)
  {
    if (chosen == &population[0] || a.fitness.total < chosen->fitness.total)
    {
      chosen = &a;
    }
  }
  result.labels = chosen->labels;
  result.fitness = chosen->fitness;
  result.valid = chosen->fitness.valid;
  result.evaluations = evaluations;
  if (this->options.requireRealisable && result.valid &&
    (this->options.repairTurningBoundaries || this->options.repairFacingAway))
  {
    std::vector<int> labels = result.labels;
    int repairs = 0;
    if (this->options.repairTurningBoundaries)
    {
      TurningBoundaryRepair repair;
      repair.SetEnhancedValidity(this->options.validityMode == ValidityMode::Enhanced);
      TurningBoundaryRepairResult repaired;
      repairs += repair.Repair(mesh, labels, &repaired);
      result.turningBoundariesBefore = repaired.turningBefore;
      result.turningBoundariesAfter = repaired.turningAfter;
    }
    int facingAway = 0;
    if (this->options.repairFacingAway)
    {
      FacingAwayRepair repair;
      repair.SetEnhancedValidity(this->options.validityMode == ValidityMode::Enhanced);
      facingAway = repair.Repair(mesh, labels);
      repairs += facingAway;
    }
    if (repairs > 0)
    {
      const Fitness fitness = this->Evaluate(mesh, labels);
      if (fitness.valid)
      {
        for (int t = 0; t < nt; ++t)
        {
          result.repairedTriangles += labels[t] != result.labels[t];
        }
        result.labels = std::move(labels);
        result.fitness = fitness;
        result.facingAwayClustersRepaired = facingAway;
      }
      else
      {
        result.turningBoundariesAfter = result.turningBoundariesBefore;
      }
    }
  }
  for (int t = 0; t < nt; ++t)
  {
    result.changedTriangles += result.labels[t] != start[t];
  }
  result.seconds = elapsed();
  return result;
}

} // namespace polycube
