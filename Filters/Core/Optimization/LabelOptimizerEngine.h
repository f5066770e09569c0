// LabelOptimizerEngine: the inside of LabelOptimizer (internal to the optimisation stage).
//
// An Individual is one labeling with its fitness and the defects its ValidityReport names,
// grouped so that a mutation can aim at one failing vertex, loop, chart or polycube edge. The
// Engine holds what every worker reads (the mesh, the options, per-triangle geometry, the local
// graph cut) and makes children; a Workspace holds what one worker writes. The Engine's methods
// are defined by responsibility:
//   LabelOptimizerFitness.cpp    evaluation: fitness terms and defect collection
//   LabelOptimizerMutations.cpp  the mutation operators, crossover, island clean-up, MakeChild
//   LabelOptimizerSelection.cpp  the immune sort and the archive of valid labelings
#pragma once

#include "LabelOptimizer.h"

#include "Charts.h"
#include "LocalGraphCut.h"
#include "RealisabilityChecker.h"
#include "SurfacePolycubeMap.h"
#include "ValidityChecker.h"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace polycube
{
namespace optimizer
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
  ShapeDeparture,   // shape region: a triangle whose label departs too far from its normal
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
  /// Polycube edges whose two ends are V5 corners (targets of MergeCorners, with
  /// cornerMergeProbability > 0): edge k runs along the vertices
  /// mergePaths[mergeStart[k] .. mergeStart[k + 1]), from one corner to the other.
  std::vector<int> mergePaths;
  std::vector<int> mergeStart;
  std::uint64_t hash = 0;
  /// For a child of this generation: the operators it came from (bit per LabelOptimizer::Operator)
  /// and its first parent's validity term; 0 once counted.
  unsigned operators = 0;
  int parentValidityTerm = 0;
  int NumberOfGroups() const { return this->groupStart.empty() ? 0 : static_cast<int>(this->groupStart.size()) - 1; }
  int NumberOfMergeableEdges() const { return this->mergeStart.empty() ? 0 : static_cast<int>(this->mergeStart.size()) - 1; }
};

// Read-only per-mesh data shared by all workers.
struct Geometry
{
  std::vector<Vec3> normals;
  std::vector<double> areas;
  std::vector<std::array<double, 3>> edgeLengths; // per triangle edge k
  double totalArea = 0.0;
  /// Per triangle: inside the shape region (Options::shapeRegionPoints); empty without one.
  std::vector<char> inShapeRegion;
};

// Per-thread scratch: the checker, the map and buffers reused for every child.
struct Workspace
{
  ValidityChecker checker;
  RealisabilityChecker realisability;
  SurfacePolycubeMap map;
  // Ew on the coarse remeshing (its own map: the map keeps an elimination order per mesh).
  SurfacePolycubeMap coarseMap;
  std::vector<int> coarseLabels;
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

class Engine
{
public:
  /// `start` (the starting labeling) is needed by the mutations that revert toward it; an
  /// Engine without it only evaluates. `coarseDistortion`: build the coarse remeshing that Ew
  /// uses while a search evolves (Options::distortionProxyTriangles; a search's Engine only).
  Engine(const TriangleMesh& mesh, const LabelOptimizer::Options& options, const std::vector<int>* start = nullptr,
    bool coarseDistortion = false);

  void ConfigureChecker(Workspace& ws) const;

  // Evaluation (LabelOptimizerFitness.cpp).

  // Fitness and defects of `ind.labels`; Ew only when asked for and the labeling is valid.
  void Evaluate(Workspace& ws, Individual& ind, bool withDistortion) const;
  // Adds w2 Ew to a valid individual's fitness (invalid ones keep Ew = 0): on the coarse
  // remeshing when there is one, unless `exact` (which replaces a coarse Ew).
  void AddDistortion(Workspace& ws, Individual& ind, bool exact = false) const;

  // Children (LabelOptimizerMutations.cpp).

  // Child `index` of `generation`: a crossover of two rank-biased parents or a mutant of one,
  // cleaned of small islands, its flattened triangles repaired when realisability is required,
  // and evaluated (without Ew).
  void MakeChild(Workspace& ws, std::uint64_t generation, int index, const std::vector<Individual>& population,
    Individual& child, int level) const;

  // Merges the two V5 ends of one of the parent's mergeable edges (p ... q, between charts of
  // labels A and B) into a V6 at a vertex m of the edge: the triangles of A and B around the
  // vertices from p to m take the label C of the third chart at p, those from q to m the label D
  // at q (C = -D), and at m each of C and D takes one triangle of the fan, on opposite sides of
  // the edge, so that C, A, D, B meet there. False when the edge does not allow it (then the
  // labels are unchanged).
  bool MergeCorners(Workspace& ws, Random& random, const Individual& parent, std::vector<int>& labels) const;

  // Selection (LabelOptimizerSelection.cpp).

  // The immune sort: by fitness, with individuals near a better kept one moved behind the
  // others; keeps the best `keep`.
  void ImmuneSort(std::vector<Individual>& pool, int keep) const;

private:
  static LocalGraphCut::Options CutOptions(const LabelOptimizer::Options& options);

  // A triangle around v of the smallest chart there (the likeliest sliver to dissolve).
  int SmallestChartTriangle(const ValidityReport& r, int v) const;
  // The defects of the report by group, and the turning points (targets of straightening).
  void CollectDefects(Workspace& ws, const ValidityReport& r, Individual& ind) const;
  // Enhanced mode: one group per error vertex and per loop with a nonzero residual.
  void CollectTheoremDefects(Workspace& ws, const ValidityReport& r, Individual& ind) const;
  // Traditional mode: one group per bad corner, per opposite-label polycube edge and per chart
  // with fewer than 4 neighbours.
  void CollectTraditionalDefects(Workspace& ws, const ValidityReport& r, Individual& ind) const;
  // One group per opposite polycube boundary (at most 4 of its edges, evenly spread), per chart
  // missing an axis and per flattened triangle (at most 16).
  void CollectRealisabilityDefects(const RealisabilityReport& rr, Individual& ind) const;
  // The polycube edges of at most maximumMergeEdgeLength mesh edges between two V5 corners, each
  // once (at most 32, evenly spread), into ind.mergePaths.
  void CollectMergeableEdges(const ValidityReport& r, Individual& ind) const;
  // One group per chart with shape defects (at most 8 of its triangles, evenly spread).
  void CollectShapeDefects(const ValidityReport& r, Individual& ind) const;
  // Marks the triangles of the shape region in geometry.inShapeRegion.
  void MarkShapeRegion();
  // n_t . d_label (-1 for an invalid label): 1 when the label faces the triangle's normal.
  double NormalAlignment(int t, int label) const;

  // Relabels every flattened triangle of the report to the label of the plane set it lies on
  // (the label of that axis most of its neighbours have): the repair realisability needs most
  // often, a tooth of one chart between two triangles of another.
  void RepairFlattened(const RealisabilityReport& rr, std::vector<int>& labels) const;
  // A vertex on a chart boundary, at random (any vertex when there is one chart).
  int RandomBoundaryVertex(Random& random, const std::vector<int>& labels) const;
  // Sets label L on the triangles within `radius` rings of the fan of v whose normal makes
  // n . d_L >= threshold.
  void RelabelRegion(Workspace& ws, std::vector<int>& labels, int v, int label, int radius, double threshold) const;
  // The chart of `seed` (in the current labels) into ws.chartTriangles, at most `limit`
  // triangles (returns false when the chart is larger).
  bool CollectChart(Workspace& ws, const std::vector<int>& labels, int seed, int limit) const;
  // Gives the chart in ws.chartTriangles (marked with the current stamp) to its neighbours:
  // a breadth-first flood from the chart's boundary, each triangle taking the label it is
  // reached from (on the boundary: the neighbouring label closest to its normal).
  void DissolveChart(Workspace& ws, std::vector<int>& labels) const;
  // Distinct labels of the triangles around v, plus the label closest to their mean normal.
  int CandidateLabels(int v, const std::vector<int>& labels, int* out) const;
  // Gives the triangles within a random radius of a random triangle that differs from the start
  // back their start labels: undoes changes that the defects no longer need (most often the
  // fidelity lost to an early fix). Returns false when nothing differs.
  bool RevertTowardStart(Workspace& ws, Random& random, std::vector<int>& labels) const;
  // One mutation of `labels` (a copy of parent.labels, maybe already mutated), aimed at one of
  // the parent's defects, a turning point or a random boundary vertex. `level` > 0 when the
  // search has stalled: larger regions (radius times 1 + level). Returns the kind it was.
  LabelOptimizer::Operator Mutate(Workspace& ws, Random& random, const Individual& parent, std::vector<int>& labels,
    int level) const;
  // The triangles within `radius` rings of ws.band's current content (the seeds), into ws.band.
  void GrowBand(Workspace& ws, int radius) const;
  // Runs the local graph cut on ws.band with ws.forbidden over the labels present in the band
  // and around it plus `extraLabels`; records the changed triangles.
  void CutBand(
    Workspace& ws, std::vector<int>& labels, unsigned extraLabels, unsigned excludedLabels, double scale) const;
  // Local graph cut around vertex v: force `label` on its fan (mode 0), forbid it on the fan
  // and the ring around (mode 1), or only smooth (mode 2), within `radius` rings, with the
  // compactness scaled by `scale`.
  void CutAroundVertex(
    Workspace& ws, std::vector<int>& labels, int v, int label, int mode, int radius, double scale) const;
  // Local graph cut on the fan of v and 2 to 2 (maxRadius + 3) rings around, offered every label
  // but the opposite of `chartLabel` (the label of the defect's chart), with a random
  // compactness scale: side charts and caps appear where no neighbour has their label.
  void CutOfferingEveryLabel(
    Workspace& ws, Random& random, std::vector<int>& labels, int v, int chartLabel, int maxRadius) const;
  // Dissolves the chart in ws.chartTriangles by a graph cut on it and two rings around, its
  // label forbidden everywhere there.
  void CutDissolveChart(Workspace& ws, std::vector<int>& labels, double scale) const;
  // Copies the labels of `other` on a random half of the charts of `labels`.
  void Crossover(Workspace& ws, Random& random, std::vector<int>& labels, const std::vector<int>& other) const;
  // Absorbs the charts smaller than minimumIslandSize that touch the changed triangles into
  // the neighbouring label sharing the longest boundary with them.
  void CleanUp(Workspace& ws, std::vector<int>& labels) const;
  // Index into a population sorted best first, biased to the top ranks.
  static int SelectRank(Random& random, int size);

  const TriangleMesh& mesh;
  const LabelOptimizer::Options& options;
  const int nt;
  const LocalGraphCut cut;
  const std::vector<int>* start;
  Geometry geometry;
  // The coarse remeshing for Ew during the search, and per coarse triangle the surface
  // triangle whose label it takes (both empty when Ew is exact).
  TriangleMesh coarse;
  std::vector<int> coarseSource;
  // Builds them (Options::distortionProxyTriangles).
  void BuildCoarseSurface();
};

// The best distinct valid individuals found, by fitness without Ew, best first; Ew decides among
// them at the end (LabelOptimizerSelection.cpp).
class Archive
{
public:
  explicit Archive(int capacity) : capacity(capacity) {}

  /// Keeps a copy of `ind` (labels, fitness, hash) when it is valid, not archived yet and better
  /// than the worst kept one (or there is room).
  void Offer(const Individual& ind);

  std::vector<Individual>& Entries() { return this->entries; }

private:
  const int capacity;
  std::vector<Individual> entries;
};

} // namespace optimizer
} // namespace polycube
