#include "PipelineSearch.h"

#include "ChartOverlapRepair.h"
#include "HexLayerCollapse.h"
#include "Labels.h"
#include "PointNeighborhood.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

namespace polycube
{
namespace
{

constexpr double Pi = 3.14159265358979323846;

// A CAD export: few triangles, or many needles (a corner below 10 degrees). Labeling and
// tetrahedralisation need well-shaped triangles; the remesher makes them, keeping sharp edges.
bool LooksLikeCadExport(const TriangleMesh& surface)
{
  const int n = surface.NumberOfTriangles();
  if (n < 2000)
  {
    return true;
  }
  int needles = 0;
  for (int t = 0; t < n; ++t)
  {
    const Triangle& tri = surface.Tri(t);
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 a = surface.Point(tri[(k + 1) % 3]) - surface.Point(tri[k]);
      const Vec3 b = surface.Point(tri[(k + 2) % 3]) - surface.Point(tri[k]);
      const double cosine = a.dot(b) / std::max(1e-300, a.norm() * b.norm());
      if (std::acos(std::clamp(cosine, -1.0, 1.0)) < 10.0 * Pi / 180.0)
      {
        ++needles;
        break;
      }
    }
  }
  return needles > 0.05 * n;
}

// The index of the last stage a run reached (a run that gets further is closer to a mesh).
int StageReached(const PipelineResult& run)
{
  static const char* const order[] = { "input", "remesh", "label", "optimize", "classify", "deform", "extract" };
  if (run.ok)
  {
    return 100;
  }
  for (int i = 0; i < 7; ++i)
  {
    if (run.failedStage == order[i])
    {
      return i;
    }
  }
  return -1;
}

// Whether attempt a is better than b: it passes the gates; else it made a mesh; else it got
// further; among meshes, fewer inverted hexes, then a smaller distance to the surface.
bool Better(const SearchAttempt& a, const PipelineResult& runA, const SearchAttempt& b, const PipelineResult& runB)
{
  if (a.passed != b.passed)
  {
    return a.passed;
  }
  if (a.meshed != b.meshed)
  {
    return a.meshed;
  }
  if (!a.meshed)
  {
    return StageReached(runA) > StageReached(runB);
  }
  if (a.invertedHexes != b.invertedHexes)
  {
    return a.invertedHexes < b.invertedHexes;
  }
  return a.relativeHausdorff < b.relativeHausdorff;
}

// The mean edge of the first `count` hexes (along their three edges at corner 0).
double MeanHexEdge(const HexMesh& mesh, int count)
{
  double edges = 0.0;
  for (int h = 0; h < count; ++h)
  {
    const Hex& hex = mesh.hexes[h];
    edges += (mesh.points[hex[1]] - mesh.points[hex[0]]).norm() + (mesh.points[hex[3]] - mesh.points[hex[0]]).norm() +
      (mesh.points[hex[4]] - mesh.points[hex[0]]).norm();
  }
  return edges / (3.0 * std::max(1, count));
}

// The far region of one mesh (below); false when it has none.
bool FindFarRegion(const HexMesh& mesh, const HexSurfaceDistanceResult& distance, double maximumRelativeHausdorff,
  SearchAttempt& attempt)
{
  attempt.farPoints.clear();
  attempt.farRadius = 0.0;
  if (!(distance.relativeHausdorff > 0) || mesh.NumberOfHexes() == 0 ||
    static_cast<int>(distance.hexDeviation.size()) != mesh.NumberOfHexes())
  {
    return false;
  }
  const double diagonal = distance.hausdorff / distance.relativeHausdorff;
  const double gate = maximumRelativeHausdorff * diagonal;
  attempt.farRadius = 1.5 * MeanHexEdge(mesh, mesh.NumberOfHexes());
  std::vector<int> owner;
  const std::vector<Quad> quads = mesh.BoundaryQuads(&owner);
  for (size_t i = 0; i < quads.size(); ++i)
  {
    if (distance.hexDeviation[owner[i]] > gate)
    {
      for (int v : quads[i])
      {
        attempt.farPoints.push_back(mesh.points[v]);
      }
    }
  }
  if (distance.surfaceToHexMax > gate)
  {
    attempt.farPoints.push_back(distance.surfaceToHexWorst);
  }
  return !attempt.farPoints.empty();
}

// The corners of the hexes farther from the surface than the distance gate allows, and the
// surface's farthest point when it is that far from the hexes; the radius is 1.5 mean hex
// edges, so the region spans the far hexes and the surface under and beside them. Both are read
// off the unpadded mesh where it has far hexes (its distance computed here when a padded one was
// kept), so that the region does not depend on which padding layer the hex stage kept: the far
// hexes are where the labeling left the shape, which every candidate shows, but the quads just at
// the gate differ from one layer to another, and with them the retry's search.
void FindFarRegion(const PipelineResult& run, SearchAttempt& attempt)
{
  const HexMeshBuilderResult& built = run.hexes.built;
  const double gate = run.options.hex.maximumRelativeHausdorff;
  if (built.padded && built.unpaddedMesh.NumberOfHexes() > 0)
  {
    const bool known = static_cast<int>(built.unpaddedDistance.hexDeviation.size()) == built.unpaddedMesh.NumberOfHexes();
    const HexSurfaceDistanceResult unpadded =
      known ? built.unpaddedDistance : ComputeHexSurfaceDistance(built.unpaddedMesh, run.surface);
    if (FindFarRegion(built.unpaddedMesh, unpadded, gate, attempt)) return;
  }
  // Unpadded, or the layer alone is too far: the kept mesh's region (the padding layer's thin
  // hexes, the last ones, left out of the mean edge).
  const HexMesh& mesh = built.extraction.mesh;
  const int gridHexes = mesh.NumberOfHexes() - built.extraction.paddingHexes;
  if (FindFarRegion(mesh, run.hexes.distance, gate, attempt) && gridHexes > 0)
  {
    attempt.farRadius = 1.5 * MeanHexEdge(mesh, gridHexes);
  }
}

// The shape-keeping retry's strict bound: n . d >= 0.25 near the far hexes (see NextMove).
constexpr double StrictShapeAlignment = 0.25;

// The start of a shape-keeping retry: the attempt's optimised labels with the initial
// labeling's restored near the far points (from the labels the optimiser flattened the far part
// with, the search seldom finds its way back: cheburashka's hand stalls at validity energy 8).
void ShapeStart(const PipelineResult& run, SearchAttempt& attempt)
{
  attempt.shapeStart.clear();
  attempt.perpendicularShapeTriangles = 0;
  attempt.departedShapeTriangles = 0;
  const std::vector<int>& optimised = run.optimization.labels;
  const std::vector<int>& initial = run.labeling.labels;
  const TriangleMesh& surface = run.surface;
  if (attempt.farPoints.empty() || static_cast<int>(optimised.size()) != surface.NumberOfTriangles() ||
    initial.size() != optimised.size())
  {
    return;
  }
  attempt.shapeStart = optimised;
  const PointNeighborhood region(attempt.farPoints, attempt.farRadius);
  int restored = 0;
  for (int t = 0; t < surface.NumberOfTriangles(); ++t)
  {
    if (region.Contains(surface.TriangleCentroid(t)))
    {
      const int l = optimised[t];
      const double alignment = LabelAlignment(surface.TriangleNormal(t), l);
      restored += alignment < 0.0 || initial[t] != l;
      attempt.perpendicularShapeTriangles += alignment >= 0.0 && alignment < StrictShapeAlignment;
      attempt.shapeStart[t] = initial[t];
    }
  }
  attempt.departedShapeTriangles = restored;
  if (restored == 0)
  {
    // The optimiser changed nothing there and nothing faces away: the retry would search from
    // the same labeling under a bound it meets (mambo_B0 at a tight gate).
    attempt.shapeStart.clear();
  }
}

void Summarise(const PipelineResult& run, SearchAttempt& attempt)
{
  attempt.meshed = run.ok;
  attempt.mapOnProxy = run.mapOnProxy;
  for (const PipelineStageRecord& stage : run.stages)
  {
    if (stage.name == "deform")
    {
      attempt.mapTriangles = run.mapOnProxy ? run.optimization.proxyTriangles : run.surface.NumberOfTriangles();
    }
  }
  attempt.passed = run.ok && run.verdict.passed;
  attempt.failedStage = run.failedStage;
  attempt.seconds = run.seconds;
  attempt.overlappingCharts = static_cast<int>(run.chartOverlaps.size());
  const bool hausdorffMissed = run.ok && std::any_of(run.verdict.failures.begin(), run.verdict.failures.end(),
    [](const std::string& f) { return f.find("Hausdorff") != std::string::npos; });
  if (!run.chartOverlaps.empty() && !run.mapOnProxy && !run.options.optimization.repairChartOverlaps &&
    run.optimization.valid && (!run.ok || hausdorffMissed))
  {
    // What the optimiser would do with repairChartOverlaps on this run's labeling.
    std::vector<int> labels = run.optimization.labels;
    ChartOverlapRepair repair;
    repair.SetMinimumGapFraction(run.options.optimization.chartOverlapGapFraction);
    attempt.steppable = repair.Repair(run.surface, labels) > 0;
  }
  if (!run.ok)
  {
    attempt.message = run.message;
    return;
  }
  attempt.hexes = run.hexes.built.extraction.mesh.NumberOfHexes();
  attempt.invertedHexes = run.quality.inverted;
  attempt.minimumScaledJacobian = run.quality.minimum;
  attempt.meanScaledJacobian = run.quality.mean;
  attempt.relativeHausdorff = run.hexes.distance.relativeHausdorff;
  attempt.thinLayers = HexLayerCollapse().CountCandidates(run.hexes.quantized);
  if (!attempt.passed)
  {
    // Only a mesh that misses a gate can be the start of a shape-keeping retry.
    FindFarRegion(run, attempt);
    ShapeStart(run, attempt);
  }
  for (const std::string& failure : run.verdict.failures)
  {
    attempt.message += (attempt.message.empty() ? "" : "; ") + failure;
  }
}

// What to try next, given the best attempt so far: the first move of the list that applies and
// has not been tried. Each move changes the best attempt's options in one respect.
// Whether the map on a surface of `triangles` is cheap enough to try before the other moves, given
// the map `best` built on its proxy: when the surface has at most twice the proxy's triangles.
// The map's time grows with about the 3.3th power of the triangle ratio (rocker-arm split 4x,
// 80,352 triangles: its proxy's map 4.6 s, the map on the surface 248 s once and more than 450 s
// in two other runs, exponents 2.9 to above 3.3), so twice the triangles is about ten proxy maps,
// within half the automatic budget at those sizes (a proxy is used above 30,000 triangles, whose
// budget is 180 s).
// A count, not the seconds measured, so that the order of the attempts does not depend on the
// machine's load.
bool SurfaceMapComesEarly(const SearchAttempt& best, int triangles)
{
  return best.mapTriangles > 0 && triangles <= 2 * best.mapTriangles;
}

bool NextMove(const PipelineOptions& given, const std::vector<SearchAttempt>& attempts, const SearchAttempt& best,
  bool cadExport, int triangles, std::vector<std::string>& tried, SearchAttempt& next)
{
  const std::uint64_t seed = given.optimization.seed;
  const bool hausdorffMissed = best.meshed && best.message.find("Hausdorff") != std::string::npos;
  const bool countDriven = best.options.hex.scale == 0.0 && best.options.hex.targetHexSize == 0.0;
  // Each move: its name, whether it applies, and the one option it changes.
  struct Move
  {
    std::string name;
    bool applies;
    std::function<void(PipelineOptions&)> change;
  };
  auto useSeed = [](std::uint64_t s) { return [s](PipelineOptions& o) { o.optimization.seed = s; }; };
  // The map on the surface itself costs many times the proxy's on a large surface: early when
  // the map on the proxy failed or when the surface is at most twice the proxy's size,
  // otherwise last (other labelings on the proxy often pass where it only missed a gate).
  const std::string onSurface = "the map on the surface itself";
  // A mesh too far from its surface that has thin layers: the same labeling on the grid without
  // them, before twice the hexes. After the next seed: as the first retry it passed all three
  // first attempts of the bundled models' seeds 1-5 that miss the distance gate, but rocker-arm
  // seed 4 with a minimum scaled Jacobian of 0.036 where the next seed gives 0.166.
  const std::string collapsed = "thin layers collapsed";
  const bool surfaceMapEarly = SurfaceMapComesEarly(best, triangles);
  auto onTheSurface = [](PipelineOptions& o) { o.mapOnProxy = false; };
  // A mesh too far from its surface, mostly where the labeling flattened a part of the shape
  // into a plane beside it (often facing away from it): the labeling searched again from the
  // initial labels near the far hexes, none of those triangles allowed to face away from its label
  // (LabelOptimizer::Options::shapeRegionPoints), the rest as it was. Before the next seed:
  // rocker-arm seed 4 (1.43 %) passes with it at a minimum scaled Jacobian of 0.225 (0.166 with
  // seed 5), and rocker-arm split 4x (1.22 %) passed with it at the second attempt instead of
  // the fifth when it was measured (with the labeling carried back from the proxy repaired, seeds
  // 1-5 of 4x pass at attempts 4, 3, 1, 1, 1); where its search finds no valid labeling it costs
  // only the optimiser's seconds. First strictly: no triangle there more than 75.5 degrees from
  // its label (StrictShapeAlignment), which also catches a chart wrapped over an edge onto faces
  // perpendicular to it (n . d = 0): encrusted_cube's inset block, 1.06 % from the surface with
  // the plain bound, passes with the strict one (0.98 %); the other order leaves it at 1.06 %
  // (the strict round from that result is not valid). Only where such labels are at least half
  // of what the retry corrects (encrusted_cube 649 of 733 triangles): where they are fewer
  // (rocker-arm seed 4: 27 of 89, spot seeds 4 and 5: 6 of 92, cheburashka 69 of 597, rocker-arm
  // split 4x 99 of 584) the strict round found no valid labeling, at up to 47 s (4x).
  const std::string shapeKept = "the shape kept where the mesh is far";
  const bool shapeApplies = hausdorffMissed && !best.shapeStart.empty();
  auto keepShape = [&best](double alignment) {
    return [&best, alignment](PipelineOptions& o) {
      o.optimization.shapeRegionPoints = best.farPoints;
      o.optimization.shapeRegionRadius = best.farRadius;
      o.optimization.shapeRegionMinimumAlignment = alignment;
      o.optimizationStart = best.shapeStart;
    };
  };
  const std::string shapeKeptStrictly = "the shape kept strictly where the mesh is far";
  const bool strictShapeApplies = shapeApplies && 2 * best.perpendicularShapeTriangles >= best.departedShapeTriangles;
  const int hexCount = best.options.hex.targetHexCount;
  // A labeling with charts that overlap themselves along their axis (the top of a helical ramp)
  // whose map failed or whose mesh is far: the same attempt with steps cut into those charts
  // after the search, from the latest attempt where the steps keep the labeling valid (checked
  // when it ended, so that no attempt repeats one before it). On cuboid_screw_thread that is the
  // remeshed attempt: on its own 108 triangles a band across the chart is two triangles wide
  // and the labeling with it is not valid; on the remeshing it is, and the map is injective.
  // Early where a map failed; where a mesh is only far, after the shape-keeping rounds, the next
  // seed and the collapsed thin layers: spot seeds 4 and 5 (1.02 %, 1.03 %) pass with it first
  // at 0.039 / 0.886, where the next seed and the collapsed layers give 0.232 and 0.083.
  const std::string stepped = "steps in the charts that overlap themselves";
  const SearchAttempt* stepSource = nullptr;
  const SearchAttempt* failedMapStepSource = nullptr;
  for (const SearchAttempt& attempt : attempts)
  {
    stepSource = attempt.steppable ? &attempt : stepSource;
    failedMapStepSource = attempt.steppable && !attempt.meshed ? &attempt : failedMapStepSource;
  }
  auto stepCharts = [](const SearchAttempt* source) {
    return [source](PipelineOptions& o) {
      o = source->options;
      o.optimization.repairChartOverlaps = true;
    };
  };
  const Move moves[] = {
    { "remeshed", cadExport && !best.options.remesh, [](PipelineOptions& o) { o.remesh = true; } },
    { stepped, failedMapStepSource != nullptr, stepCharts(failedMapStepSource) },
    { onSurface, best.mapOnProxy && (!best.meshed || surfaceMapEarly), onTheSurface },
    { shapeKeptStrictly, strictShapeApplies, keepShape(StrictShapeAlignment) },
    { shapeKept, shapeApplies, keepShape(0.0) },
    { "seed " + std::to_string(seed + 1), true, useSeed(seed + 1) },
    { collapsed, hausdorffMissed && best.thinLayers > 0 && !best.options.hex.collapseThinLayers,
      [](PipelineOptions& o) { o.hex.collapseThinLayers = true; } },
    { stepped, stepSource != nullptr, stepCharts(stepSource) },
    { "twice the hexes", hausdorffMissed && countDriven,
      [hexCount](PipelineOptions& o) { o.hex.targetHexCount = 2 * hexCount; } },
    { "seed " + std::to_string(seed + 2), true, useSeed(seed + 2) },
    { "seed " + std::to_string(seed + 3), true, useSeed(seed + 3) },
    { onSurface, best.mapOnProxy, onTheSurface },
  };
  for (const Move& move : moves)
  {
    if (!move.applies || std::find(tried.begin(), tried.end(), move.name) != tried.end())
    {
      continue;
    }
    tried.push_back(move.name);
    next.options = best.options;
    next.change = move.name;
    move.change(next.options);
    return true;
  }
  return false;
}

} // namespace

double PipelineSearch::AutomaticBudget(int triangles)
{
  return std::max(120.0, 120.0 * triangles / 20000.0);
}

SearchResult PipelineSearch::Run(const TriangleMesh& input) const
{
  SearchResult result;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&]() { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  result.budgetSeconds =
    this->search.timeBudgetSeconds > 0 ? this->search.timeBudgetSeconds : AutomaticBudget(input.NumberOfTriangles());
  const bool cadExport = LooksLikeCadExport(input);
  std::vector<std::string> tried;
  bool stopped = false;
  double longest = 0.0;

  // The attempts work in the frame a polycube fits best; what they report is turned back.
  AxisFrame::Options frameOptions;
  frameOptions.keepTolerance = this->search.axisFrameTolerance;
  result.frame = this->search.axisFrame ? AxisFrame(frameOptions).Find(input) : AxisFrameResult();
  TriangleMesh turned;
  if (result.frame.turned)
  {
    turned = input;
    TurnPoints(result.frame.rotation, turned.MutablePoints());
  }
  const TriangleMesh& surface = result.frame.turned ? turned : input;

  SearchAttempt attempt;
  attempt.change = "the given options";
  attempt.options = this->pipeline;
  attempt.options.reportFrame = result.frame.rotation.transpose();
  while (true)
  {
    attempt.index = static_cast<int>(result.attempts.size()) + 1;
    if (this->attemptCallback)
    {
      this->attemptCallback(attempt, false);
    }
    Pipeline pipeline(attempt.options);
    pipeline.SetStageCallback(this->stageCallback);
    const int index = attempt.index;
    pipeline.SetProgressCallback([&](const std::string& stage, double value) {
      // Past the budget the running attempt stops: a run that cannot succeed ends in time.
      const bool go = (!this->progress || this->progress(index, stage, value)) && elapsed() <= result.budgetSeconds;
      stopped = stopped || !go;
      return go;
    });
    PipelineResult run = pipeline.Run(surface);
    if (!run.ok && stopped)
    {
      run.message = elapsed() > result.budgetSeconds ? "stopped: the time budget (" +
          std::to_string(static_cast<int>(result.budgetSeconds)) + " s) ran out in this stage" : "stopped";
    }
    Summarise(run, attempt);
    longest = std::max(longest, attempt.seconds);
    if (this->attemptCallback)
    {
      this->attemptCallback(attempt, true);
    }
    const bool best = result.bestAttempt == 0 ||
      Better(attempt, run, result.attempts[result.bestAttempt - 1], result.best);
    result.attempts.push_back(attempt);
    if (best)
    {
      result.best = std::move(run);
      result.bestAttempt = attempt.index;
    }
    const SearchAttempt& bestAttempt = result.attempts[result.bestAttempt - 1];
    if (bestAttempt.passed)
    {
      result.stopReason = "passed";
      break;
    }
    if (stopped)
    {
      result.stopReason = elapsed() > result.budgetSeconds ? "time budget" : "stopped";
      break;
    }
    SearchAttempt next;
    if (static_cast<int>(result.attempts.size()) >= this->search.maximumAttempts ||
      !NextMove(this->pipeline, result.attempts, bestAttempt, cadExport, surface.NumberOfTriangles(), tried, next))
    {
      result.stopReason = "no more attempts";
      break;
    }
    if (elapsed() + longest > result.budgetSeconds)
    {
      result.stopReason = "time budget";
      break;
    }
    attempt = next;
  }
  if (result.frame.turned)
  {
    TurnResult(result.frame.rotation.transpose(), result.best);
  }
  result.seconds = elapsed();
  return result;
}

} // namespace polycube
