// HexMeshBuilder: the hex stage after quantisation: extraction, smoothing, optional padding.
//
// The padding layer (HexPadding) goes into the smoothed mesh, which is then smoothed again: it
// turns a hex with two faces on a polycube edge that lies on a smooth part of the surface (flat
// there, scaled Jacobian ~0) into hexes with one face each, and gives the boundary's worst hexes
// interior vertices to move. On models whose polycube edges follow sharp features it costs
// quality. Automatic mode therefore builds both meshes and keeps the better: fewer inverted
// hexes first, then (with a distance gate set) the one within the gate, then the higher minimum
// scaled Jacobian; it builds no padded mesh when every hex of the unpadded grid is already
// perfect (scaled Jacobian 1 to 1e-9, an exact polycube), which no padded mesh can beat.
// Automatic mode also builds the selectively padded mesh (the layer under the charts that have a
// polycube edge on a smooth part of the surface, SelectPaddedQuads) when that selection is
// neither empty nor every chart: on a model with both sharp features and fillets it opens the
// fillet hexes and leaves the feature hexes as they were. It builds both layers at two
// thicknesses (the padding thickness and a second one): which thickness gives the higher minimum
// differs from model to model and from map to map, and a thicker layer that opens the hexes at
// one corner squeezes those at another. The padded candidates are independent of each other and
// are built in parallel, so the choice costs little more time than one layer on two cores.
#pragma once

#include "HexExtraction.h"
#include "HexPadding.h"
#include "HexQuality.h"
#include "HexSmoothing.h"
#include "HexSurfaceDistance.h"
#include "TriangleMesh.h"

#include <functional>
#include <string>
#include <vector>

namespace polycube
{

enum class PaddingMode
{
  Off = 0,
  On = 1,
  Automatic = 2,
  Selective = 3,
};

/// One padded mesh that the builder made or tried.
struct HexPaddingCandidate
{
  bool selective = false;  ///< the selective layer, else the full one
  double thickness = 0.0;  ///< in mean hex edge lengths
  bool built = false;      ///< false when the layer failed (message says why) or was not needed
  std::string message;
  int paddingHexes = 0;
  HexQualityStatistics quality;
  /// Computed only when needed for the choice (see HexMeshBuilderResult::distance).
  HexSurfaceDistanceResult distance;
};

struct HexMeshBuilderResult
{
  bool ok = false;
  std::string message;
  /// The chosen mesh and its extraction record (counts, located corners).
  HexExtractionResult extraction;
  /// Whether the chosen mesh has a padding layer, and whether that layer is the selective one.
  bool padded = false;
  bool paddedSelectively = false;
  /// The kept layer's thickness (zero when not padded).
  double paddingThickness = 0.0;
  /// Quality of the candidates built at the padding thickness (`unpaddedBuilt`/`paddedBuilt` say
  /// which exist: the unpadded one always, since the padded one is made from it). A padded
  /// candidate that failed (opposite labels at a boundary vertex) is not built.
  /// `paddingCandidates` lists every padded candidate, at both thicknesses.
  HexQualityStatistics unpaddedQuality, paddedQuality, selectiveQuality;
  bool unpaddedBuilt = false, paddedBuilt = false, selectiveBuilt = false;
  /// The charts selective padding chose (automatic and selective modes; empty otherwise).
  HexPaddingSelection selection;
  /// The chosen mesh's certified distance to the surface, and the candidates' (the other
  /// candidate's only when the better one by quality missed the distance gate; zero otherwise).
  HexSurfaceDistanceResult distance, unpaddedDistance, paddedDistance, selectiveDistance;
  /// Every padded candidate tried, in the order of preference on equal quality: the full layer
  /// and the selective one at the padding thickness, then at the second thickness.
  std::vector<HexPaddingCandidate> paddingCandidates;
  /// The unpadded candidate's mesh when a padded one is kept (empty otherwise): what is read off
  /// it (the pipeline's region far from the surface) does not depend on which layer was kept.
  HexMesh unpaddedMesh;
  /// What the smoothing did to the chosen mesh (all zero when smoothing is off).
  HexSmoothingResult smoothing;
  /// The progress callback asked to stop (ok is then false).
  bool aborted = false;
  double seconds = 0.0;
};

class HexMeshBuilder
{
public:
  /// Off, On (the full layer), Automatic or Selective (default Automatic).
  void SetPaddingMode(PaddingMode mode) { this->paddingMode = mode; }
  PaddingMode GetPaddingMode() const { return this->paddingMode; }
  /// Padding thickness in mean hex edge lengths (default 0.3; HexPadding).
  void SetPaddingThickness(double thickness) { this->paddingThickness = thickness; }
  double GetPaddingThickness() const { return this->paddingThickness; }
  /// Automatic mode also builds both layers at this thickness (default 0.4; 0: only at the
  /// padding thickness). The modes On and Selective use the padding thickness alone.
  void SetSecondPaddingThickness(double thickness) { this->secondPaddingThickness = thickness; }
  double GetSecondPaddingThickness() const { return this->secondPaddingThickness; }
  /// Threads for the padded candidates (default 0: every core). The result does not depend on it.
  void SetNumberOfThreads(int threads) { this->numberOfThreads = threads; }
  int GetNumberOfThreads() const { return this->numberOfThreads; }
  /// Selective padding pads the charts with a polycube edge whose two boundary quads' normals are
  /// less than this many degrees apart (default 40: a hex with a face on each has a scaled
  /// Jacobian of about sin 40 = 0.64 there).
  void SetSmoothEdgeAngle(double degrees) { this->smoothEdgeAngle = degrees; }
  double GetSmoothEdgeAngle() const { return this->smoothEdgeAngle; }
  /// The distance gate of automatic padding: a candidate whose certain Hausdorff bound (of the
  /// diagonal) is within it beats one that is not, when they have as many inverted hexes
  /// (default 0: off, the choice by quality alone).
  void SetMaximumRelativeHausdorff(double fraction) { this->maximumRelativeHausdorff = fraction; }
  double GetMaximumRelativeHausdorff() const { return this->maximumRelativeHausdorff; }
  /// Collapse the thin layers of the extracted grid (default off; HexLayerCollapse).
  void SetCollapseThinLayers(bool collapse) { this->collapseThinLayers = collapse; }
  bool GetCollapseThinLayers() const { return this->collapseThinLayers; }
  /// Smoothing after extraction (default on) and its settings.
  void SetSmoothing(bool on) { this->smoothing = on; }
  bool GetSmoothing() const { return this->smoothing; }
  HexSmoothing& Smoother() { return this->smoother; }
  const HexSmoothing& Smoother() const { return this->smoother; }
  /// Called on the calling thread with the progress in [0,1] after every smoothing sweep of the
  /// unpadded mesh (up to 0.4 when padded meshes follow), then about ten times a second while the
  /// padded ones are built; returning false stops every smoothing after its current sweep and
  /// Build returns false with result.aborted. Replaces the smoother's own callback during Build.
  void SetProgressCallback(std::function<bool(double)> callback) { this->progress = std::move(callback); }

  /// Builds the hex mesh from the tets (original positions), their polycube positions and the
  /// quantisation; `surface` and `labels` (one per triangle) are the input surface, the smoothing
  /// keeps the boundary on it. Returns out.ok.
  bool Build(const TetMesh& tets, const std::vector<Eigen::Vector3d>& polycubePoints,
    const QuantizedPolycube& quantized, const TriangleMesh& surface, const std::vector<int>& labels,
    HexMeshBuilderResult& out) const;

  /// Whether quality a is better than b: fewer inverted hexes, then a higher minimum.
  static bool IsBetter(const HexQualityStatistics& a, const HexQualityStatistics& b);
  /// The same with distances: fewer inverted hexes, then within the distance gate (when
  /// maximumRelativeHausdorff > 0) against not, then a higher minimum.
  static bool IsBetter(const HexQualityStatistics& a, const HexSurfaceDistanceResult& aDistance,
    const HexQualityStatistics& b, const HexSurfaceDistanceResult& bDistance, double maximumRelativeHausdorff);
  /// The certain upper bound of a distance result's relative Hausdorff distance: the distance
  /// when certified, else plus its uncertainty.
  static double HausdorffBound(const HexSurfaceDistanceResult& distance);

private:
  PaddingMode paddingMode = PaddingMode::Automatic;
  double paddingThickness = 0.3;
  double secondPaddingThickness = 0.4;
  int numberOfThreads = 0;
  double smoothEdgeAngle = 40.0;
  double maximumRelativeHausdorff = 0.0;
  bool collapseThinLayers = false;
  bool smoothing = true;
  HexSmoothing smoother;
  std::function<bool(double)> progress;
};

} // namespace polycube
