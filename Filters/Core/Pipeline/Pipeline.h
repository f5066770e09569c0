// The whole pipeline in the core: a closed triangle surface in, an all-hex mesh out, composed of
// the stages' own entry points -- input checks (MeshValidator), optional remeshing
// (RemeshSurface), graph-cut labeling (InitialLabeling), I-GA optimisation (LabelOptimizer),
// validity report (ValidityChecker), deformation (RunDeformation) and hex stage (RunHexStage).
// The benchmarks and the end-to-end tests run it; the VTK filters call the same entry points
// one stage at a time.
#pragma once

#include "DeformationStage.h"
#include "HexQuality.h"
#include "HexStage.h"
#include "InitialLabeling.h"
#include "LabelOptimizer.h"
#include "MeshValidator.h"
#include "SurfaceRemesher.h"
#include "TriangleMesh.h"
#include "ValidityChecker.h"

#include <functional>
#include <string>
#include <vector>

namespace polycube
{

struct PipelineOptions
{
  /// Remesh the surface first (CAD exports with long thin triangles).
  bool remesh = false;
  RemeshOptions remeshing;
  LabelingOptions labeling;
  LabelOptimizer::Options optimization;
  /// With one label per triangle of the surface the labeling runs on: the optimiser starts from
  /// these labels instead of the initial labeling's (the retries' shape-keeping attempt starts
  /// from the labeling it improves, so that only the region it names changes). Empty: the
  /// initial labeling.
  std::vector<int> optimizationStart;
  /// When the optimiser searched a large surface on a proxy and its labeling is valid there,
  /// build the map on the proxy and fit the hexes to the surface: the map's cost then follows
  /// the shape, not the tessellation. Off: the map is built on the surface itself.
  bool mapOnProxy = true;
  DeformationOptions deformation;
  HexStageOptions hex;
  /// Turns the surface given to Run into the frame of the model the user gave (the inverse of
  /// the search's AxisFrame rotation), for the points that messages name. The identity when the
  /// surface is the user's own.
  Eigen::Matrix3d reportFrame = Eigen::Matrix3d::Identity();
};

/// One stage as it ran.
struct PipelineStageRecord
{
  std::string name; ///< input, remesh, label, optimize, classify, deform, extract
  bool ok = false;
  double seconds = 0.0;
};

struct PipelineResult
{
  /// True when a hex mesh was made; otherwise `failedStage` and `message` say where and why.
  bool ok = false;
  std::string failedStage;
  std::string message;
  /// Every stage's warnings, prefixed by the stage's name.
  std::vector<std::string> warnings;
  std::vector<PipelineStageRecord> stages;
  double seconds = 0.0;
  /// The options the run used.
  PipelineOptions options;

  /// The input's checks.
  ValidationReport validation;
  /// The surface the labeling ran on (the input, oriented outward, or its remeshing) and its
  /// checks (the input's when not remeshed).
  TriangleMesh surface;
  ValidationReport surfaceValidation;
  RemeshResult remeshing;
  LabelingResult labeling;
  LabelOptimizer::Result optimization;
  ValidityReport validity;
  /// The charts of the optimised labeling that overlap themselves along their axis by at least
  /// options.optimization.chartOverlapGapFraction of the diagonal (FindChartOverlaps): the map
  /// flattens each onto itself.
  std::vector<ChartOverlap> chartOverlaps;
  /// The map was built on the optimiser's proxy (result.optimization.proxy) and the hexes fitted
  /// to `surface`.
  bool mapOnProxy = false;
  DeformationResult deformation;
  HexStageResult hexes;
  /// The core's scaled Jacobian of the final mesh (the filters report Verdict's, vtkMeshQuality).
  HexQualityStatistics quality;
  /// Whether the mesh meets the quality gates of options.hex (on the core's figures).
  QualityVerdict verdict;
};

/// Turns every position of `result` that lies in the model's space -- the surfaces (the one the
/// labeling ran on, the optimiser's proxy, the map's), the map's tets at their original
/// positions, the hexes, the distance's worst points -- by `rotation`. Positions in the polycube
/// stay, and so do the labels: they name the axes of the frame the run worked in.
void TurnResult(const Eigen::Matrix3d& rotation, PipelineResult& result);

/// The deformation's result as the hex stage reads it, exactly as it crosses from the
/// deformation filter to the hex extraction filter.
HexStageInput HandOff(const DeformationResult& deformation);

class StageClock;

class Pipeline
{
public:
  Pipeline() = default;
  explicit Pipeline(const PipelineOptions& options) : options(options) {}

  const PipelineOptions& Options() const { return this->options; }

  /// Called with the running stage's name and its progress in [0,1]; returning false stops the
  /// run (failedStage is then that stage, message "aborted").
  void SetProgressCallback(std::function<bool(const std::string&, double)> callback)
  {
    this->progress = std::move(callback);
  }

  /// Called when a stage starts (finished false, its record holding only the name) and when it
  /// ends (its record complete).
  void SetStageCallback(std::function<void(const PipelineStageRecord&, bool finished)> callback)
  {
    this->stageCallback = std::move(callback);
  }

  /// Runs every stage on `surface` (a closed, connected, manifold triangle surface; it is checked
  /// and oriented outward first). An exception of a stage (out of memory, ...) ends the run as
  /// that stage's failure.
  PipelineResult Run(const TriangleMesh& surface) const;

private:
  void RunStages(const TriangleMesh& input, PipelineResult& result, StageClock& clock) const;

  PipelineOptions options;
  std::function<bool(const std::string&, double)> progress;
  std::function<void(const PipelineStageRecord&, bool)> stageCallback;
};

} // namespace polycube
