// The hex stage's entry point: a tetrahedral polycube map and the labeled surface it was built
// on in, an all-hex mesh out, with the stage's rules inside -- the map may have only a few
// inverted tets (maps passed on flagged by the deformation), the polycube is quantised to an
// integer grid, the mesh is built with or without a padding layer, smoothed, and its certified
// distance to the surface measured.
//
// The VTK filter (vtkPolycubeHexExtraction), the pipeline, the benchmarks and the end-to-end
// tests all call RunHexStage. The filter measures the scaled Jacobian of the result with VTK's
// Verdict (vtkMeshQuality), as the product reports it; the stage's own quality figures (used to
// choose between the padded and the unpadded candidate) come from HexQuality.
#pragma once

#include "HexMeshBuilder.h"
#include "HexSurfaceDistance.h"
#include "PolycubeQuantization.h"
#include "TetMesh.h"
#include "TriangleMesh.h"

#include <functional>
#include <string>
#include <vector>

namespace polycube
{

struct HexStageOptions
{
  // Grid resolution (first that is set: scale, targetHexSize, targetHexCount).
  /// Approximate number of hexes wanted.
  int targetHexCount = 3000;
  /// Hexes per unit length of the model; 0 derives it from targetHexSize or targetHexCount.
  double scale = 0.0;
  /// Target hex edge length in model units; 0 uses targetHexCount.
  double targetHexSize = 0.0;
  /// Keep each axis' extent at round(scale x length) instead of widening it to fit every plane;
  /// fails, naming the charts, when a chart cannot be realised at the scale.
  bool keepExtents = false;

  /// Remove the sheets of hexes that the quantisation puts between chart planes closer than half
  /// a cell (HexLayerCollapse). With targetHexCount, the scale then grows so that the mesh keeps
  /// about the hexes the target asks for.
  bool collapseThinLayers = false;

  // Padding layer.
  /// Off, On (every chart), Selective (the charts with a polycube edge on a smooth part of the
  /// surface), or Automatic: build the mesh without a layer, with the full one and with the
  /// selective one, each at both thicknesses below, and keep the best (fewer inverted hexes, then
  /// within the distance gate, then the higher minimum scaled Jacobian).
  PaddingMode paddingMode = PaddingMode::Automatic;
  /// Thickness in grid cells (the integer polycube's boundary is offset inward by it); above 1/3
  /// the cell at a concave polycube corner flattens.
  double paddingThickness = 0.3;
  /// Automatic padding also builds both layers at this thickness (0: not; the same range).
  double secondPaddingThickness = 0.4;
  /// Selective padding pads the charts with a polycube edge whose two boundary quads' normals are
  /// less than this many degrees apart (0-90; HexMeshBuilder::SetSmoothEdgeAngle).
  double smoothEdgeAngle = 40.0;

  // Smoothing.
  /// Smooth vertices (boundary kept on the input surface; moves that lower the local quality are
  /// rejected).
  bool smoothing = true;
  int smoothingIterations = 10;
  /// Sweeps of the worst-hex optimisation after the smoothing (what repairs inverted hexes).
  int optimizationIterations = 30;
  /// Extra worst-hex sweeps, only while hexes are still inverted, near them (0: off).
  int inversionRepairIterations = 100;
  /// Hexes whose scaled Jacobian is below this are optimised (1: every hex).
  double optimizationThreshold = 1.0;
  /// Surface fidelity tolerance relative to the bounding-box diagonal: smoothing may not let the
  /// two-sided deviation of the boundary quads grow past max(before, tolerance), and the fitting
  /// lowers it where it is above (0: guard and fitting off).
  double fittingTolerance = 0.004;
  /// Sweeps of the surface fitting.
  int fittingIterations = 20;
  /// After the worst-hex optimisation, fit once more without letting the minimum drop.
  bool finalFitting = true;
  /// Last, the vertices of the hexes below 0.3 at a polycube corner move once more with the
  /// corner itself free to slide on the surface (HexSmoothing::SetCornerOptimization).
  bool cornerOptimization = true;

  // Acceptance.
  /// The map may have at most this fraction of its tets inverted or flat in the polycube domain
  /// (a few at tight corners only disturb point location locally; many make the map unusable).
  double maximumInvertedTetFraction = 0.01;

  // Quality gates: what a mesh must meet to be usable (EvaluateQualityGates).
  /// Inverted hexes allowed (scaled Jacobian <= 0 or invalid).
  int maximumInvertedHexes = 0;
  /// Largest certified Hausdorff distance to the input surface, as a fraction of its
  /// bounding-box diagonal.
  double maximumRelativeHausdorff = 0.01;
};

/// Whether a hex mesh meets the quality gates, and if not, one sentence per gate it misses.
struct QualityVerdict
{
  bool passed = false;
  std::vector<std::string> failures;
};

/// The gates of `options` applied to a mesh's inverted-hex count and the certain upper bound of
/// its Hausdorff distance to the surface (HexStageResult::hausdorffBound; `measured` when that
/// bound is the distance itself, certified to 0.01 % of the diagonal).
QualityVerdict EvaluateQualityGates(
  const HexStageOptions& options, int invertedHexes, double hausdorffBound, bool measured);

/// What the hex stage reads: the tets at their original positions (points
/// 0..tets.numberOfSurfacePoints-1 are the surface's vertices), their polycube coordinates, and
/// the labeled surface they were built on.
struct HexStageInput
{
  TetMesh tets;
  std::vector<Eigen::Vector3d> polycubePoints;
  /// The map's boundary (the tets' first points) and its labels.
  TriangleMesh surface;
  std::vector<int> labels;
  /// The surface the hexes are fitted to and measured against, with its labels, when it is not
  /// the map's boundary (a map built on a proxy of a large input); null: `surface`.
  const TriangleMesh* fittingSurface = nullptr;
  const std::vector<int>* fittingLabels = nullptr;
};

struct HexStageResult
{
  /// False when the stage failed; `message` says why.
  bool ok = false;
  bool aborted = false;
  std::string message;
  std::vector<std::string> warnings;
  /// Tets inverted or flat in the polycube domain (accepted up to maximumInvertedTetFraction).
  int invertedTets = 0;
  QuantizedPolycube quantized;
  /// The mesh (built.extraction.mesh), which candidate was kept, what the smoothing did.
  HexMeshBuilderResult built;
  HexSurfaceDistanceResult distance;
  /// A certain upper bound of the relative Hausdorff distance, for the gate: the distance when
  /// it is certified (to 0.01 % of the diagonal), else the distance plus its uncertainty (the
  /// certification's budget can run out where flat hex faces lie on large input triangles: the
  /// gate then cannot certify the mesh, and the search tries the surface remeshed).
  double hausdorffBound = 0.0;
  bool hausdorffBoundIsMeasured = false;
};

/// Builds the hex mesh of a polycube map. `progress` (may be empty) gets values in [0,1];
/// returning false aborts.
HexStageResult RunHexStage(const HexStageInput& input, const HexStageOptions& options,
  const std::function<bool(double)>& progress = {});

} // namespace polycube
