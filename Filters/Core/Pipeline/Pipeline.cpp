#include "Pipeline.h"

#include "AxisFrame.h"

#include <algorithm>
#include <exception>
#include <new>
#include <chrono>

namespace polycube
{

// Times the stages of one run and records how each ended.
class StageClock
{
public:
  StageClock(PipelineResult& result, const std::function<void(const PipelineStageRecord&, bool)>& callback)
    : result(result)
    , callback(callback)
    , runStart(std::chrono::steady_clock::now())
  {
  }

  void Start(const char* name)
  {
    this->name = name;
    this->stageStart = std::chrono::steady_clock::now();
    if (this->callback)
    {
      this->callback({ this->name, false, 0.0 }, false);
    }
  }

  /// Records the running stage; on failure, it becomes the run's failed stage with `message`.
  bool Finish(bool ok, const std::string& message = "")
  {
    const auto now = std::chrono::steady_clock::now();
    this->result.stages.push_back(
      { this->name, ok, std::chrono::duration<double>(now - this->stageStart).count() });
    this->result.seconds = std::chrono::duration<double>(now - this->runStart).count();
    if (this->callback)
    {
      this->callback(this->result.stages.back(), true);
    }
    if (!ok)
    {
      this->result.failedStage = this->name;
      this->result.message = message;
    }
    return ok;
  }

  void Warn(const std::vector<std::string>& warnings)
  {
    for (const std::string& w : warnings)
    {
      this->result.warnings.push_back(this->name + ": " + w);
    }
  }

  const std::string& Name() const { return this->name; }

private:
  PipelineResult& result;
  const std::function<void(const PipelineStageRecord&, bool)>& callback;
  std::chrono::steady_clock::time_point runStart, stageStart;
  std::string name;
};

// The overlaps with their points in the frame messages use.
std::vector<ChartOverlap> TurnedOverlaps(const Eigen::Matrix3d& rotation, std::vector<ChartOverlap> overlaps)
{
  for (ChartOverlap& overlap : overlaps) overlap.where = rotation * overlap.where;
  return overlaps;
}

HexStageInput HandOff(const DeformationResult& deformation)
{
  // As the VTK filters hand it on (PolycubeArrayNames.h): the boundary's vertices are the tet
  // mesh's first points, the triangles index them.
  HexStageInput hex;
  hex.tets = deformation.map.mesh;
  hex.polycubePoints = deformation.map.points;
  hex.labels = deformation.labels;
  std::vector<Triangle> triangles;
  int maxIndex = -1;
  for (int t = 0; t < deformation.surface.NumberOfTriangles(); ++t)
  {
    triangles.push_back(deformation.surface.Tri(t));
    for (int k = 0; k < 3; ++k)
    {
      maxIndex = std::max(maxIndex, triangles.back()[k]);
    }
  }
  std::vector<Vec3> points(hex.tets.points.begin(), hex.tets.points.begin() + (maxIndex + 1));
  hex.surface.SetGeometry(std::move(points), std::move(triangles));
  hex.surface.BuildAdjacency();
  hex.tets.numberOfSurfacePoints = maxIndex + 1;
  return hex;
}

void TurnResult(const Eigen::Matrix3d& rotation, PipelineResult& result)
{
  TurnPoints(rotation, result.surface.MutablePoints());
  TurnPoints(rotation, result.optimization.proxy.MutablePoints());
  TurnPoints(rotation, result.deformation.surface.MutablePoints());
  TurnPoints(rotation, result.deformation.map.mesh.points);
  TurnPoints(rotation, result.hexes.built.extraction.mesh.points);
  TurnPoints(rotation, result.hexes.built.unpaddedMesh.points);
  auto turn = [&rotation](HexSurfaceDistanceResult& distance) {
    distance.hexToSurfaceWorst = rotation * distance.hexToSurfaceWorst;
    distance.surfaceToHexWorst = rotation * distance.surfaceToHexWorst;
    distance.hausdorffPoint = rotation * distance.hausdorffPoint;
  };
  HexMeshBuilderResult& built = result.hexes.built;
  for (HexSurfaceDistanceResult* distance : { &result.hexes.distance, &built.distance, &built.unpaddedDistance,
         &built.paddedDistance, &built.selectiveDistance })
  {
    turn(*distance);
  }
  for (HexPaddingCandidate& candidate : built.paddingCandidates) turn(candidate.distance);
}

PipelineResult Pipeline::Run(const TriangleMesh& input) const
{
  PipelineResult result;
  result.options = this->options;
  StageClock clock(result, this->stageCallback);
  try
  {
    this->RunStages(input, result, clock);
  }
  catch (const std::bad_alloc&)
  {
    clock.Finish(false, "out of memory");
    result.ok = false;
  }
  catch (const std::exception& e)
  {
    clock.Finish(false, e.what());
    result.ok = false;
  }
  return result;
}

void Pipeline::RunStages(const TriangleMesh& input, PipelineResult& result, StageClock& clock) const
{
  auto report = [&](double value) { return !this->progress || this->progress(clock.Name(), value); };

  clock.Start("input");
  result.surface = input;
  result.validation = MeshValidator().CheckAndOrient(result.surface);
  clock.Warn(result.validation.warnings);
  if (!clock.Finish(result.validation.IsValid(), "invalid surface: " + result.validation.ErrorSummary()))
  {
    return;
  }

  if (this->options.remesh)
  {
    clock.Start("remesh");
    TriangleMesh remeshed;
    result.remeshing = RemeshSurface(result.surface, this->options.remeshing, remeshed);
    if (!clock.Finish(result.remeshing.ok, "remeshing failed: " + result.remeshing.message))
    {
      return;
    }
    // Checked and oriented again, as the labeling filter checks the remeshing filter's output.
    result.surface = std::move(remeshed);
    result.surfaceValidation = MeshValidator().CheckAndOrient(result.surface);
    if (!result.surfaceValidation.IsValid())
    {
      result.failedStage = "remesh";
      result.message = "the remeshed surface is invalid: " + result.surfaceValidation.ErrorSummary();
      return;
    }
  }
  else
  {
    result.surfaceValidation = result.validation;
  }

  clock.Start("label");
  result.labeling = InitialLabeling::Compute(result.surface, this->options.labeling);
  clock.Finish(true);

  clock.Start("optimize");
  // The optimiser's local graph cuts use the weights the labeling used.
  LabelOptimizer::Options optimization = this->options.optimization;
  optimization.searchSurfaceAfterProxy = !this->options.mapOnProxy;
  optimization.labelingFidelity = this->options.labeling.fidelity;
  optimization.labelingCompactness = this->options.labeling.compactness;
  LabelOptimizer optimizer(optimization);
  optimizer.SetProgressCallback(report);
  const bool givenStart = this->options.optimizationStart.size() == result.labeling.labels.size();
  result.optimization =
    optimizer.Run(result.surface, givenStart ? this->options.optimizationStart : result.labeling.labels);
  if (!clock.Finish(!result.optimization.aborted, "aborted"))
  {
    return;
  }

  clock.Start("classify");
  ValidityChecker::Options checkerOptions;
  checkerOptions.generalValence = this->options.optimization.generalValence;
  result.validity = ValidityChecker(checkerOptions).Evaluate(result.surface, result.optimization.labels);
  result.chartOverlaps = FindChartOverlaps(result.surface, result.optimization.labels,
    this->options.optimization.chartOverlapGapFraction * result.surface.BoundingBoxDiagonal());
  clock.Finish(true);

  clock.Start("deform");
  const bool onProxy = this->options.mapOnProxy && result.optimization.proxyTriangles > 0 &&
    result.optimization.proxyValid && !result.optimization.proxyLabels.empty();
  result.mapOnProxy = onProxy;
  result.deformation = onProxy
    ? RunDeformation(result.optimization.proxy, result.optimization.proxyLabels, this->options.deformation, report)
    : RunDeformation(result.surface, result.optimization.labels, this->options.deformation, report);
  clock.Warn(result.deformation.warnings);
  std::string deformationMessage = result.deformation.message;
  if (!result.deformation.ok && !result.chartOverlaps.empty())
  {
    deformationMessage += "; the labeling has charts that overlap themselves along their axis, which the map "
                          "flattens onto themselves: " +
      DescribeChartOverlaps(TurnedOverlaps(this->options.reportFrame, result.chartOverlaps), result.surface.BoundingBoxDiagonal());
  }
  if (!clock.Finish(result.deformation.ok, deformationMessage))
  {
    return;
  }

  clock.Start("extract");
  HexStageInput hexInput = HandOff(result.deformation);
  if (onProxy)
  {
    hexInput.fittingSurface = &result.surface;
    hexInput.fittingLabels = &result.optimization.labels;
  }
  result.hexes = RunHexStage(hexInput, this->options.hex, report);
  clock.Warn(result.hexes.warnings);
  if (!clock.Finish(result.hexes.ok, result.hexes.message))
  {
    return;
  }
  result.quality = ComputeHexQuality(result.hexes.built.extraction.mesh);
  result.verdict = EvaluateQualityGates(
    this->options.hex, result.quality.inverted, result.hexes.hausdorffBound, result.hexes.hausdorffBoundIsMeasured);
  result.ok = true;
  return;
}

} // namespace polycube
