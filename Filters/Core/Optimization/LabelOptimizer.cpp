// LabelOptimizer's run loop: generations of children made in parallel, the immune sort, the stop
// rules, then the final choice by the full fitness and the repairs of the chosen labeling. The
// evaluation, the mutations and the selection are in LabelOptimizer{Fitness,Mutations,Selection}.cpp.
// A large surface is searched on a remeshed proxy (SearchOnProxy).
#include "LabelOptimizer.h"

#include "FacingAwayRepair.h"
#include "LabelOptimizerEngine.h"
#include "LabelTransfer.h"
#include "ParallelTasks.h"
#include "SurfacePolycubeMap.h"
#include "SurfaceRemesher.h"
#include "TurningBoundaryRepair.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <limits>

namespace polycube
{
namespace
{

using optimizer::Archive;
using optimizer::Engine;
using optimizer::Individual;
using optimizer::Workspace;

// One workspace per worker thread, and a loop that shares tasks among them.
class WorkerPool
{
public:
  WorkerPool(const Engine& engine, const LabelOptimizer::Options& options)
  {
    this->threads = ParallelTaskThreads(options.numberOfThreads, std::max(1, options.offspringCount));
    for (int i = 0; i < this->threads; ++i)
    {
      this->workspaces.push_back(std::make_unique<Workspace>());
      engine.ConfigureChecker(*this->workspaces.back());
    }
  }

  Workspace& First() { return *this->workspaces[0]; }

  /// Runs task(i, workspace) for i = 0..count-1 on the worker threads (RunParallelTasks: an
  /// exception of a task is rethrown here).
  void For(int count, const std::function<void(int, Workspace&)>& task)
  {
    RunParallelTasks(count, this->threads, [&](int i, int worker) { task(i, *this->workspaces[worker]); });
  }

private:
  int threads = 1;
  std::vector<std::unique_ptr<Workspace>> workspaces;
};

// The stop rules of the search: until a valid labeling is found, progress is a smaller validity
// term (and a stall raises the escalation level of the mutations); after, a better fitness.
class StallControl
{
public:
  StallControl(const LabelOptimizer::Options& options, const LabelOptimizer::Fitness& start)
    : options(options), bestTotal(Measured(start)), bestTerm(start.validityTerm), foundValid(start.valid),
      stallLimit(options.invalidStallGenerations)
  {
  }

  /// Takes the best fitness of a generation; false when a stall counter reached its limit.
  bool Continue(const LabelOptimizer::Fitness& best)
  {
    if (!best.valid)
    {
      if (best.validityTerm < this->bestTerm)
      {
        this->bestTerm = best.validityTerm;
        this->stall = 0;
      }
      else if (++this->stall >= this->stallLimit)
      {
        return false;
      }
      this->level = this->options.escalationGenerations > 0
        ? std::min(this->options.maximumEscalation, this->stall / this->options.escalationGenerations)
        : 0;
    }
    else if (!this->foundValid ||
      Measured(best) < this->bestTotal - this->options.improvementTolerance * std::abs(this->bestTotal))
    {
      this->level = 0;
      this->foundValid = true;
      this->bestTotal = Measured(best);
      this->stall = 0;
    }
    else if (++this->stall >= this->options.stallGenerations)
    {
      return false;
    }
    return true;
  }

  /// The escalation level while the validity term stalls (0 otherwise).
  int Level() const { return this->level; }

  /// Whether a stall of the search for validity ended the last Continue().
  bool StalledInvalid() const { return !this->foundValid && this->stall >= this->stallLimit; }

  /// A restart from the best labeling: the stall count and the escalation start again, and the
  /// restart may stall for `generations` generations.
  void Restart(int generations)
  {
    this->stall = 0;
    this->level = 0;
    this->stallLimit = generations;
  }

  /// The fraction of the run done after `generation`, never going backwards: the run ends at
  /// the generation limit or when a stall counter reaches its limit, whichever comes first.
  double Progress(int generation)
  {
    const int stallLimit = this->foundValid ? this->options.stallGenerations : this->stallLimit;
    this->reported = std::max(this->reported,
      std::max(static_cast<double>(generation) / std::max(1, this->options.maximumGenerations),
        static_cast<double>(this->stall) / std::max(1, stallLimit)));
    return std::min(this->reported, 0.99);
  }

private:
  // The fitness the stop rule reads: without Ew, which keeps falling by small amounts long after
  // the other terms have settled (with Ew in it, the runs took 2-3 times the generations).
  double Measured(const LabelOptimizer::Fitness& f) const
  {
    return f.hasDistortion ? f.total - this->options.distortionWeight * f.distortion : f.total;
  }

  const LabelOptimizer::Options& options;
  double bestTotal;
  int bestTerm;
  bool foundValid;
  int stallLimit;
  int stall = 0;
  int level = 0;
  double reported = 0.0;
};

// Ew of the valid children that can enter the population. Ew >= 0, so a valid child whose
// fitness without it is no better than the worst of a full population cannot (nor be the final
// choice, which is at least as good as the population's best): it is removed from `children`
// without Ew. Once the population has converged this skips most of the cost of Ew.
void AddDistortionWhereItCounts(const Engine& engine, WorkerPool& workers, const std::vector<Individual>& population,
  int keep, std::vector<Individual>& children)
{
  double threshold = std::numeric_limits<double>::infinity();
  if (static_cast<int>(population.size()) >= keep)
  {
    std::vector<double> totals;
    for (const Individual& p : population)
    {
      totals.push_back(p.fitness.total);
    }
    std::nth_element(totals.begin(), totals.begin() + (keep - 1), totals.end());
    threshold = totals[keep - 1];
  }
  // About a third of these children are copies of a parent or of an earlier child (a crossover
  // of near-identical parents, a mutation undone by the clean-up): they take the Ew computed once.
  auto same = [](const Individual& a, const Individual& b) { return a.hash == b.hash && a.labels == b.labels; };
  std::vector<int> pending;
  std::vector<std::pair<int, const Individual*>> copies;
  for (int i = 0; i < static_cast<int>(children.size()); ++i)
  {
    Individual& child = children[i];
    if (!child.fitness.valid || !(child.fitness.total < threshold))
    {
      continue;
    }
    const Individual* original = nullptr;
    for (const Individual& p : population)
    {
      original = !original && p.fitness.hasDistortion && same(p, child) ? &p : original;
    }
    for (int k : pending)
    {
      original = !original && same(children[k], child) ? &children[k] : original;
    }
    if (original)
    {
      copies.emplace_back(i, original);
    }
    else
    {
      pending.push_back(i);
    }
  }
  workers.For(static_cast<int>(pending.size()),
    [&](int k, Workspace& ws) { engine.AddDistortion(ws, children[pending[k]]); });
  for (const auto& copy : copies)
  {
    children[copy.first].fitness = copy.second->fitness;
  }
  children.erase(std::remove_if(children.begin(), children.end(),
                   [](const Individual& child) { return child.fitness.valid && !child.fitness.hasDistortion; }),
    children.end());
}

// Calls f(operator index) for each operator of a child's bit set.
template <typename F>
void ForEachOperator(unsigned operators, F f)
{
  for (int op = 0; op < static_cast<int>(LabelOptimizer::Operator::Count); ++op)
  {
    if (operators & (1u << op))
    {
      f(op);
    }
  }
}

void CountOperators(const Individual& child, int bestTerm, std::vector<LabelOptimizer::OperatorRecord>& records)
{
  ForEachOperator(child.operators, [&](int op) {
    LabelOptimizer::OperatorRecord& r = records[op];
    ++r.children;
    r.validityDrops += child.fitness.validityTerm < child.parentValidityTerm;
    r.bestValidityDrops += child.fitness.validityTerm < bestTerm;
  });
}

// Adds the operator records of another search of the same run.
void AddOperators(std::vector<LabelOptimizer::OperatorRecord>& to, const std::vector<LabelOptimizer::OperatorRecord>& from)
{
  for (size_t op = 0; op < to.size() && op < from.size(); ++op)
  {
    to[op].children += from[op].children;
    to[op].survived += from[op].survived;
    to[op].validityDrops += from[op].validityDrops;
    to[op].bestValidityDrops += from[op].bestValidityDrops;
  }
}

// The options of a short search from a carried labeling, whose defects are local: it stops soon
// after validity (or after 20 generations without progress toward it).
LabelOptimizer::Options ShortSearchOptions(LabelOptimizer::Options options)
{
  options.invalidStallGenerations = std::min(options.invalidStallGenerations, 20);
  options.stallGenerations = std::min(options.stallGenerations, 3);
  options.restarts = std::min(options.restarts, 1);
  options.restartStallGenerations = std::min(options.restartStallGenerations, 10);
  return options;
}

// A search on the surface after the proxy's: its history continues the proxy's generations and
// evaluations, its seconds from `startSeconds` (since the search on the proxy began).
void ShiftHistory(LabelOptimizer::Result& fine, const LabelOptimizer::Result& proxyResult, double startSeconds)
{
  for (LabelOptimizer::GenerationRecord& record : fine.history)
  {
    record.generation += proxyResult.generations;
    record.evaluations += proxyResult.evaluations;
    record.seconds += startSeconds;
  }
}

// The triangles within `rings` vertex rings of the defects of `labels` (its failing loops'
// corners or target vertices, error vertices, realisability defects): where a labeling carried
// from a proxy differs from one valid on the surface, which elsewhere keeps the proxy's charts.
std::vector<char> TrianglesAroundDefects(
  const TriangleMesh& mesh, const LabelOptimizer::Options& options, const std::vector<int>& labels, int rings)
{
  Engine engine(mesh, options);
  Workspace ws;
  engine.ConfigureChecker(ws);
  Individual ind;
  ind.labels = labels;
  engine.Evaluate(ws, ind, false);
  std::vector<char> vertexIn(mesh.NumberOfPoints(), 0), triangleIn(mesh.NumberOfTriangles(), 0);
  std::vector<int> front;
  for (const optimizer::Defect& d : ind.defects)
  {
    if (d.vertex >= 0 && !vertexIn[d.vertex])
    {
      vertexIn[d.vertex] = 1;
      front.push_back(d.vertex);
    }
  }
  for (int ring = 0; ring <= rings && !front.empty(); ++ring)
  {
    std::vector<int> next;
    for (int v : front)
    {
      for (const int* t = mesh.VertexTrianglesBegin(v); t != mesh.VertexTrianglesEnd(v); ++t)
      {
        triangleIn[*t] = 1;
        for (int w : mesh.Tri(*t))
        {
          if (!vertexIn[w])
          {
            vertexIn[w] = 1;
            next.push_back(w);
          }
        }
      }
    }
    front.swap(next);
  }
  return triangleIn;
}

// The archived labeling with the best full fitness, or the best of the population when no
// valid labeling was archived.
const Individual& ChooseBest(const Individual& bestOfPopulation, const std::vector<Individual>& archive)
{
  const Individual* chosen = &bestOfPopulation;
  for (const Individual& a : archive)
  {
    if (chosen == &bestOfPopulation || a.fitness.total < chosen->fitness.total)
    {
      chosen = &a;
    }
  }
  return *chosen;
}

// Applies the turning-boundary and facing-away repairs the options ask for to the chosen valid
// labeling, and keeps them when the repaired labeling is still valid.
void RepairChosenLabeling(const LabelOptimizer& optimizer, const TriangleMesh& mesh, LabelOptimizer::Result& result)
{
  const LabelOptimizer::Options& options = optimizer.GetOptions();
  const bool enhanced = options.validityMode == LabelOptimizer::ValidityMode::Enhanced;
  std::vector<int> labels = result.labels;
  int repairs = 0;
  if (options.repairTurningBoundaries)
  {
    TurningBoundaryRepair repair;
    repair.SetEnhancedValidity(enhanced);
    TurningBoundaryRepairResult repaired;
    repairs += repair.Repair(mesh, labels, &repaired);
    result.turningBoundariesBefore = repaired.turningBefore;
    result.turningBoundariesAfter = repaired.turningAfter;
  }
  int facingAway = 0;
  if (options.repairFacingAway)
  {
    FacingAwayRepair repair;
    repair.SetEnhancedValidity(enhanced);
    facingAway = repair.Repair(mesh, labels);
    repairs += facingAway;
  }
  ChartOverlapRepairResult overlap;
  if (options.repairChartOverlaps && enhanced)
  {
    ChartOverlapRepair repair;
    repair.SetMinimumGapFraction(options.chartOverlapGapFraction);
    repairs += repair.Repair(mesh, labels, &overlap) > 0 ? 1 : 0;
  }
  result.chartOverlapRepair = overlap;
  if (repairs == 0)
  {
    return;
  }
  const LabelOptimizer::Fitness fitness = optimizer.Evaluate(mesh, labels);
  if (!fitness.valid)
  {
    result.turningBoundariesAfter = result.turningBoundariesBefore;
    result.chartOverlapRepair.rounds = result.chartOverlapRepair.steps = result.chartOverlapRepair.changedTriangles = 0;
    result.chartOverlapRepair.remainingCharts = result.chartOverlapRepair.overlappingCharts;
    return;
  }
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    result.repairedTriangles += labels[t] != result.labels[t];
  }
  result.labels = std::move(labels);
  result.fitness = fitness;
  result.facingAwayClustersRepaired = facingAway;
}

} // namespace

LabelOptimizer::Fitness LabelOptimizer::Evaluate(const TriangleMesh& mesh, const std::vector<int>& labels) const
{
  Engine engine(mesh, this->options);
  Workspace ws;
  engine.ConfigureChecker(ws);
  Individual ind;
  ind.labels = labels;
  engine.Evaluate(ws, ind, false);
  engine.AddDistortion(ws, ind, true);
  return ind.fitness;
}

const char* LabelOptimizer::OperatorName(Operator op)
{
  switch (op)
  {
    case Operator::Crossover: return "crossover";
    case Operator::Revert: return "revert";
    case Operator::Straighten: return "straighten";
    case Operator::DissolveFlood: return "dissolve (flood)";
    case Operator::DissolveCut: return "dissolve (graph cut)";
    case Operator::DefectCut: return "defect (graph cut)";
    case Operator::DefectRelabel: return "defect (relabel)";
    case Operator::BoundaryCut: return "boundary (graph cut)";
    case Operator::BoundaryRelabel: return "boundary (relabel)";
    case Operator::EveryLabelCut: return "every label (graph cut)";
    case Operator::MergeCorners: return "merge corners into a V6";
    default: return "?";
  }
}

double LabelOptimizer::Distortion(const TriangleMesh& mesh, const std::vector<int>& labels)
{
  SurfacePolycubeMap map;
  return map.Compute(mesh, labels) ? map.GetDistortion() : map.distortionCap;
}

LabelOptimizer::Result LabelOptimizer::Run(const TriangleMesh& mesh, const std::vector<int>& start) const
{
  const bool onProxy = this->options.proxyTriangles > 0 &&
    mesh.NumberOfTriangles() > 1.5 * this->options.proxyTriangles &&
    static_cast<int>(start.size()) == mesh.NumberOfTriangles();
  Result result = onProxy ? this->SearchOnProxy(mesh, start) : this->Search(mesh, start);
  if (static_cast<int>(start.size()) == mesh.NumberOfTriangles() && mesh.NumberOfTriangles() > 0)
  {
    result.startDistortion =
      result.startFitness.hasDistortion ? result.startFitness.distortion : Distortion(mesh, start);
  }
  return result;
}

LabelOptimizer::Result LabelOptimizer::SearchSeedsOnProxy(
  const TriangleMesh& proxy, const std::vector<int>& proxyStart, bool& aborted) const
{
  // The seed given, and the next ones while it finds no valid labeling (a search on the proxy
  // costs what one at the size the defaults were tuned on does). One history over the seeds;
  // restarts and operator records summed.
  Options direct = this->options;
  direct.proxyTriangles = 0;
  Result proxyResult;
  std::vector<GenerationRecord> proxyHistory;
  long long proxyEvaluations = 0;
  int proxyRestarts = 0;
  std::vector<OperatorRecord> proxyOperators(static_cast<int>(Operator::Count));
  for (int attempt = 0; attempt < std::max(1, this->options.proxySeeds) && !aborted; ++attempt)
  {
    Options seeded = direct;
    seeded.seed = this->options.seed + static_cast<std::uint64_t>(attempt);
    LabelOptimizer onProxy(seeded);
    const double offset = proxyHistory.empty() ? 0.0 : proxyHistory.back().seconds;
    const double share = 0.9 / std::max(1, this->options.proxySeeds);
    onProxy.SetProgressCallback([this, &aborted, attempt, share](double done) {
      aborted = this->progress && !this->progress(share * (attempt + done));
      return !aborted;
    });
    proxyResult = onProxy.Search(proxy, proxyStart);
    for (GenerationRecord record : proxyResult.history)
    {
      record.generation = static_cast<int>(proxyHistory.size()) + 1;
      record.evaluations += proxyEvaluations;
      record.seconds += offset;
      proxyHistory.push_back(record);
    }
    proxyEvaluations += proxyResult.evaluations;
    proxyRestarts += proxyResult.restarts;
    AddOperators(proxyOperators, proxyResult.operators);
    if (proxyResult.valid)
    {
      break;
    }
  }
  proxyResult.history = std::move(proxyHistory);
  proxyResult.generations = static_cast<int>(proxyResult.history.size());
  proxyResult.evaluations = proxyEvaluations;
  proxyResult.restarts = proxyRestarts;
  proxyResult.operators = std::move(proxyOperators);
  return proxyResult;
}

bool LabelOptimizer::RepairNearDefects(
  const TriangleMesh& mesh, const std::vector<int>& carried, Result& repaired, bool& aborted) const
{
  // The map is built on the proxy, so the surface's labeling must keep the proxy's charts:
  // the short search from the carried labeling, changing only the triangles near its defects
  // (corners whose sector angles round otherwise on the surface's triangles). Without the
  // restriction it dissolves whole charts of the proxy. Whether the short search gets through
  // varies from one labeling, region and seed to the next (measured on rocker-arm 4x and spot
  // 16x, seeds 1 and 2: 3 rings in all four, 2, 4 or 6 rings fail one or two): up to three
  // tries, the region doubled and the seed changed each time.
  Options direct = this->options;
  direct.proxyTriangles = 0;
  Options local = ShortSearchOptions(direct);
  // The proxy's search has kept the shape where it was asked to; on the surface a triangle of
  // that region may face away from its label by the transfer alone, and the map is the proxy's.
  local.shapeRegionPoints.clear();
  for (int attempt = 0, rings = this->options.proxyRepairRings; attempt < 3 && !aborted; ++attempt, rings *= 2)
  {
    local.seed = direct.seed + static_cast<std::uint64_t>(attempt);
    local.changeableTriangles = TrianglesAroundDefects(mesh, direct, carried, rings);
    LabelOptimizer nearby(local);
    nearby.SetProgressCallback([this, &aborted](double done) {
      aborted = this->progress && !this->progress(0.9 + 0.1 * done);
      return !aborted;
    });
    repaired = nearby.Search(mesh, carried);
    if (repaired.valid)
    {
      return true;
    }
  }
  return false;
}

LabelOptimizer::Result LabelOptimizer::SearchOnProxy(const TriangleMesh& mesh, const std::vector<int>& start) const
{
  const auto begin = std::chrono::steady_clock::now();
  auto elapsed = [&begin]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  };
  Options direct = this->options;
  direct.proxyTriangles = 0;
  LabelOptimizer onSurface(direct);

  // The proxy: the surface remeshed at the edge length of equilateral triangles that tile its
  // area about proxyTriangles times.
  double area = 0.0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    area += mesh.TriangleArea(t);
  }
  RemeshOptions remeshing;
  remeshing.targetEdgeLength = EdgeLengthForTriangles(area, this->options.proxyTriangles);
  TriangleMesh proxy;
  const RemeshResult remeshed = RemeshSurface(mesh, remeshing, proxy);
  const double proxySeconds = elapsed();
  if (!remeshed.ok)
  {
    onSurface.SetProgressCallback(this->progress);
    Result result = onSurface.Search(mesh, start);
    result.proxyMessage = "no proxy (" + remeshed.message + "); searched on the surface";
    result.proxySeconds = proxySeconds;
    result.seconds = elapsed();
    return result;
  }

  LabelTransferOptions transfer;
  transfer.fidelity = this->options.labelingFidelity;
  transfer.compactness = this->options.labelingCompactness;
  const std::vector<int> proxyStart = TransferLabeling(mesh, start, proxy, transfer).labels;
  // A result carried between the two keeps its charts: the map is built on the proxy's.
  LabelTransferOptions carry = transfer;
  // Matching the V5 corners' sectors (LabelTransfer.h) is left to the short search on the
  // surface: it adds charts and V6 corners when the surface's triangles are much smaller than
  // the proxy's (rocker-arm 4x: 26 proxy charts carried to 31, spot 16x: 34 to 41).
  carry.keepChartsApart = true;
  carry.matchCorners = false;
  bool aborted = false;
  const Result proxyResult = this->SearchSeedsOnProxy(proxy, proxyStart, aborted);

  // Back on the surface; when the carried labeling is not valid there, a short search from it.
  const LabelTransferResult back = TransferLabeling(proxy, proxyResult.labels, mesh, carry);
  Result result;
  result.labels = back.labels;
  result.fitness = onSurface.Evaluate(mesh, result.labels);
  result.valid = result.fitness.valid;
  if (result.valid)
  {
    if (this->options.requireRealisable && (this->options.repairTurningBoundaries || this->options.repairFacingAway ||
        this->options.repairChartOverlaps))
    {
      RepairChosenLabeling(onSurface, mesh, result);
    }
  }
  else if (!aborted)
  {
    // What is left are local defects of the carried boundaries (a few triangles the map would
    // flatten, next to corners). First the repair near them, which keeps the proxy's charts (a
    // search over the whole surface dissolves some: rocker-arm 4x, seed 1, 26 charts to 24).
    // `fine` replaces the carried labeling when one of the two searches on the surface ran to
    // its end: the repair only when it found a valid labeling.
    Result fine;
    bool searched = proxyResult.valid && this->options.proxyRepairRings > 0 &&
      this->RepairNearDefects(mesh, result.labels, fine, aborted);
    if (!searched && !aborted && (this->options.searchSurfaceAfterProxy || !proxyResult.valid))
    {
      // Then a short search from the carried labeling that stops soon after validity, since
      // the proxy's search has already weighed fidelity and compactness.
      LabelOptimizer nearby(ShortSearchOptions(direct));
      nearby.SetProgressCallback([this](double done) { return !this->progress || this->progress(0.9 + 0.1 * done); });
      fine = nearby.Search(mesh, result.labels);
      searched = true;
    }
    if (searched)
    {
      ShiftHistory(fine, proxyResult, elapsed() - fine.seconds);
      result = std::move(fine);
    }
  }
  result.history.insert(result.history.begin(), proxyResult.history.begin(), proxyResult.history.end());
  result.generations = static_cast<int>(result.history.size());
  result.evaluations += proxyResult.evaluations;
  result.restarts += proxyResult.restarts;
  AddOperators(result.operators, proxyResult.operators);
  result.aborted = aborted || result.aborted;
  result.startFitness = onSurface.Evaluate(mesh, start);
  result.changedTriangles = 0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    result.changedTriangles += result.labels[t] != start[t];
  }
  result.proxyTriangles = proxy.NumberOfTriangles();
  result.proxyLabels = proxyResult.labels;
  result.proxyValid = proxyResult.valid;
  if (!proxyResult.valid && result.valid)
  {
    // The search on the surface found what the proxy's did not: carried to the proxy, it may
    // be valid there too, and a map can then be built on the proxy.
    // When it is not, its defects are local again, and a short search on the proxy (a fraction
    // of one on the surface) usually removes them.
    std::vector<int> carried = TransferLabeling(mesh, result.labels, proxy, carry).labels;
    if (onSurface.Evaluate(proxy, carried).valid)
    {
      result.proxyLabels = std::move(carried);
      result.proxyValid = true;
    }
    else if (!aborted)
    {
      const Result repaired = LabelOptimizer(ShortSearchOptions(direct)).Search(proxy, carried);
      if (repaired.valid)
      {
        result.proxyLabels = repaired.labels;
        result.proxyValid = true;
      }
    }
  }
  result.proxyGenerations = proxyResult.generations;
  result.proxySeconds = proxySeconds;
  result.proxy = std::move(proxy);
  result.seconds = elapsed();
  return result;
}

LabelOptimizer::Result LabelOptimizer::Search(const TriangleMesh& mesh, const std::vector<int>& start) const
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
  const Engine engine(mesh, this->options, &start, true);
  WorkerPool workers(engine, this->options);
  const int keep = std::max(1, this->options.populationSize);
  const int childCount = std::max(1, this->options.offspringCount);
  Archive archive(std::max(1, this->options.archiveSize));

  std::vector<Individual> population(1);
  population[0].labels = start;
  engine.Evaluate(workers.First(), population[0], this->options.distortionInSearch);
  long long evaluations = 1;
  archive.Offer(population[0]);

  StallControl control(this->options, population[0].fitness);
  std::vector<Individual> children(childCount);
  for (int generation = 1; generation <= this->options.maximumGenerations; ++generation)
  {
    const int level = control.Level();
    workers.For(childCount, [&](int i, Workspace& ws) {
      engine.MakeChild(ws, static_cast<std::uint64_t>(generation), i, population, children[i], level);
    });
    evaluations += childCount;
    // What this generation's children did, kept in its record and added to the run's.
    std::vector<OperatorRecord> generationOperators(static_cast<int>(Operator::Count));
    const int bestTerm = population[0].fitness.validityTerm;
    for (const Individual& child : children)
    {
      CountOperators(child, bestTerm, generationOperators);
    }
    if (this->options.distortionInSearch && this->options.distortionWeight > 0)
    {
      AddDistortionWhereItCounts(engine, workers, population, keep, children);
    }
    for (Individual& child : children)
    {
      archive.Offer(child);
      population.push_back(std::move(child));
    }
    engine.ImmuneSort(population, keep);
    for (Individual& kept : population)
    {
      ForEachOperator(kept.operators, [&](int op) { ++generationOperators[op].survived; });
      kept.operators = 0;
    }
    children.assign(childCount, Individual());

    GenerationRecord record;
    record.generation = generation;
    record.best = population[0].fitness;
    record.evaluations = evaluations;
    record.seconds = elapsed();
    AddOperators(result.operators, generationOperators);
    record.operators = std::move(generationOperators);
    result.history.push_back(record);
    result.generations = generation;
    if (!control.Continue(population[0].fitness))
    {
      // A population that has converged on an invalid labeling rarely leaves it, while a new
      // one grown from that labeling with small moves often does (cheburashka seed 2 from its
      // stalled result: valid after 58 generations).
      if (!control.StalledInvalid() || result.restarts >= this->options.restarts)
      {
        break;
      }
      ++result.restarts;
      population.resize(1);
      control.Restart(std::max(1, this->options.restartStallGenerations));
    }
    const double done = control.Progress(generation);
    if (this->progress && !this->progress(done))
    {
      result.aborted = true;
      break;
    }
  }

  // Ew for the archived valid labelings (and the start), then the best full fitness wins.
  Individual startIndividual;
  startIndividual.labels = start;
  engine.Evaluate(workers.First(), startIndividual, false);
  engine.AddDistortion(workers.First(), startIndividual, true);
  result.startFitness = startIndividual.fitness;
  std::vector<Individual>& archived = archive.Entries();
  workers.For(
    static_cast<int>(archived.size()), [&](int i, Workspace& ws) { engine.AddDistortion(ws, archived[i], true); });
  const Individual& chosen = ChooseBest(population[0], archived);
  result.labels = chosen.labels;
  result.fitness = chosen.fitness;
  result.valid = chosen.fitness.valid;
  result.evaluations = evaluations;
  // The repairs may relabel any triangle: not when the search is bound to some.
  if (this->options.requireRealisable && result.valid && this->options.changeableTriangles.empty() &&
    (this->options.repairTurningBoundaries || this->options.repairFacingAway ||
        this->options.repairChartOverlaps))
  {
    RepairChosenLabeling(*this, mesh, result);
  }
  for (int t = 0; t < nt; ++t)
  {
    result.changedTriangles += result.labels[t] != start[t];
  }
  result.seconds = elapsed();
  return result;
}

} // namespace polycube
