// The pipeline that searches before it gives up: runs Pipeline with the user's options, and when
// the run fails (no valid labeling, no injective map) or its mesh misses a quality gate, tries
// what an expert would -- remeshing a coarse CAD triangulation, steps cut into the charts that
// overlap themselves along their axis (ChartOverlapRepair), other seeds of the optimiser, the
// grid without the quantisation's thin layers (HexLayerCollapse) and then a finer grid for a
// mesh that is too far from the surface (and, before them and the next seed, the labeling
// searched again with the shape kept where the mesh is far: no triangle there may face away from
// its label, and first none more than 75.5 degrees from it where the labels there are mostly
// nearly perpendicular to their triangles), the map on the surface itself when it
// was built on the optimiser's proxy (second when that map failed or when the surface has at
// most twice the proxy's triangles, else last) -- within a time budget, and keeps the best
// result. The attempts and their order depend only on the outcomes before them, never on
// measured seconds; the budget decides how many of them there is time for. A model lying at an
// angle to its axes is first turned into the frame a polycube fits best (AxisFrame).
#pragma once

#include "AxisFrame.h"
#include "Pipeline.h"

#include <functional>
#include <string>
#include <vector>

namespace polycube
{

struct SearchOptions
{
  /// Seconds the search may take; 0: automatic, 120 s per 20,000 triangles (at least 120 s). An
  /// attempt starts only when the longest attempt so far would still fit.
  double timeBudgetSeconds = 0.0;
  /// Attempts at most; 1 runs the user's options only.
  int maximumAttempts = 6;
  /// Before the first attempt, turn the surface into the frame in which a polycube fits it best
  /// (AxisFrame: a model lying at an angle to its axes), and the results back into the user's
  /// frame. Off: the polycube's axes are the input's.
  bool axisFrame = true;
  /// The given frame is kept when it is within this fraction of the best frame's energy
  /// (AxisFrame::Options::keepTolerance).
  double axisFrameTolerance = 0.02;
};

/// One attempt: what it changed and how it ended.
struct SearchAttempt
{
  int index = 0;               ///< 1, 2, ...
  std::string change;          ///< "the given options", "remeshed", "seed 2", "twice the hexes", ...
  PipelineOptions options;     ///< what it ran with
  bool meshed = false;         ///< a hex mesh was made
  bool passed = false;         ///< ... and it meets the quality gates
  bool mapOnProxy = false;     ///< the map was built on the optimiser's proxy
  int mapTriangles = 0;        ///< triangles of the surface the map was built on (0: none built)
  std::string failedStage;     ///< when no mesh was made
  std::string message;         ///< why it failed, or which gates the mesh misses
  double seconds = 0.0;
  int hexes = 0;
  int invertedHexes = 0;
  double minimumScaledJacobian = 0.0, meanScaledJacobian = 0.0;
  double relativeHausdorff = 0.0;
  int thinLayers = 0;          ///< layers of its quantisation thin enough to collapse (HexLayerCollapse)
  int overlappingCharts = 0;   ///< charts of its labeling that overlap themselves (PipelineResult::chartOverlaps)
  /// Its map failed or its mesh is far, and steps in those charts keep its labeling valid
  /// (ChartOverlapRepair): the retry "steps in the charts that overlap themselves" can start from it.
  bool steppable = false;
  /// Where its mesh is farther from the surface than the distance gate allows: the corners of
  /// those hexes (and the surface point farthest from the mesh, when it is that far), with the
  /// radius around them within which the retry "the shape kept where the mesh is far" bounds
  /// the labeling (LabelOptimizer::Options::shapeRegionPoints).
  std::vector<Vec3> farPoints;
  double farRadius = 0.0;
  /// Where a shape-keeping retry from it starts: its optimised labeling (on the surface the
  /// labeling ran on) with the initial labeling's labels restored within farRadius of the far
  /// points; empty when the optimiser changed no label there and none faces away from its
  /// triangle (the retry would search from the same labeling under a bound it meets).
  std::vector<int> shapeStart;
  /// Triangles within farRadius of the far points whose optimised label is nearly perpendicular
  /// to them (0 <= n . d < the strict round's bound): what the strict shape-keeping round forbids
  /// beyond the plain one, which only forbids facing away.
  int perpendicularShapeTriangles = 0;
  /// Triangles within farRadius whose label the retry restores or that face away from it.
  int departedShapeTriangles = 0;
};

struct SearchResult
{
  /// The best attempt's run (the first that passes, else the one closest to passing).
  PipelineResult best;
  int bestAttempt = 0; ///< its index (1-based; 0 when none ran)
  std::vector<SearchAttempt> attempts;
  double budgetSeconds = 0.0;
  double seconds = 0.0;
  /// Why the search stopped: "passed", "no more attempts", "time budget".
  std::string stopReason;
  /// The frame the attempts worked in. `best` is turned back into the user's frame; its labels
  /// name the axes of this frame (frame.rotation.row(i) is axis i in the user's coordinates).
  AxisFrameResult frame;
};

class PipelineSearch
{
public:
  PipelineSearch(const PipelineOptions& pipeline, const SearchOptions& search)
    : pipeline(pipeline)
    , search(search)
  {
  }

  /// Called with the attempt (1-based), the running stage and its progress in [0,1]; returning
  /// false stops the search after the running attempt.
  void SetProgressCallback(std::function<bool(int, const std::string&, double)> callback)
  {
    this->progress = std::move(callback);
  }
  /// Called when a stage of an attempt starts and ends (see Pipeline::SetStageCallback).
  void SetStageCallback(std::function<void(const PipelineStageRecord&, bool finished)> callback)
  {
    this->stageCallback = std::move(callback);
  }
  /// Called when an attempt starts (its index and change) and when it ends (its record).
  void SetAttemptCallback(std::function<void(const SearchAttempt&, bool finished)> callback)
  {
    this->attemptCallback = std::move(callback);
  }

  SearchResult Run(const TriangleMesh& surface) const;

  /// The automatic budget for a surface of `triangles` triangles.
  static double AutomaticBudget(int triangles);

private:
  PipelineOptions pipeline;
  SearchOptions search;
  std::function<bool(int, const std::string&, double)> progress;
  std::function<void(const SearchAttempt&, bool)> attemptCallback;
  std::function<void(const PipelineStageRecord&, bool)> stageCallback;
};

} // namespace polycube
