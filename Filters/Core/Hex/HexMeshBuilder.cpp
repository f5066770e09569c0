#include "HexMeshBuilder.h"

#include "HexPadding.h"

#include <chrono>

namespace polycube
{

bool HexMeshBuilder::IsBetter(const HexQualityStatistics& a, const HexQualityStatistics& b)
{
  if (a.inverted != b.inverted)
  {
    return a.inverted < b.inverted;
  }
  return a.minimum > b.minimum;
}

double HexMeshBuilder::HausdorffBound(const HexSurfaceDistanceResult& distance)
{
  return distance.certified ? distance.relativeHausdorff
                            : distance.relativeHausdorff + distance.relativeCertifiedTolerance;
}

bool HexMeshBuilder::IsBetter(const HexQualityStatistics& a, const HexSurfaceDistanceResult& aDistance,
  const HexQualityStatistics& b, const HexSurfaceDistanceResult& bDistance, double maximumRelativeHausdorff)
{
  if (a.inverted != b.inverted)
  {
    return a.inverted < b.inverted;
  }
  if (maximumRelativeHausdorff > 0.0)
  {
    const bool aWithin = HausdorffBound(aDistance) <= maximumRelativeHausdorff;
    const bool bWithin = HausdorffBound(bDistance) <= maximumRelativeHausdorff;
    if (aWithin != bWithin)
    {
      return aWithin;
    }
  }
  return a.minimum > b.minimum;
}

bool HexMeshBuilder::Build(const TetMesh& tets, const std::vector<Eigen::Vector3d>& polycubePoints,
  const QuantizedPolycube& quantized, const TriangleMesh& surface, const std::vector<int>& labels,
  HexMeshBuilderResult& out) const
{
  const auto start = std::chrono::steady_clock::now();
  out = HexMeshBuilderResult();
  HexExtractionResult unpadded;
  HexExtraction extraction;
  extraction.SetCollapseThinLayers(this->collapseThinLayers);
  if (!extraction.Extract(tets, polycubePoints, quantized, unpadded))
  {
    out.message = unpadded.message;
    return false;
  }
  // When every hex of the grid is perfect (an exact polycube), no padded mesh can be better and
  // automatic mode builds none.
  const HexQualityStatistics raw = ComputeHexQuality(unpadded.mesh);
  const bool perfect = raw.inverted == 0 && raw.minimum >= 1.0 - 1e-9;
  const bool skipPadding = this->paddingMode == PaddingMode::Automatic && perfect;
  const bool pad = this->paddingMode == PaddingMode::On || (this->paddingMode == PaddingMode::Automatic && !perfect);
  // The padded mesh is the smoothed one plus a layer, smoothed again: about 1.6 times the hexes,
  // so its smoothing reports the last 60 % of the progress.
  const double unpaddedShare = pad && this->smoothing ? 0.4 : 1.0;
  bool stopped = false;
  auto smooth = [&](HexMesh& mesh, HexSmoothingResult& result, double from, double to) {
    if (!this->smoothing) return;
    HexSmoothing smoother = this->smoother;
    smoother.SetProgressCallback([&, from, to](double fraction) {
      if (this->progress && !stopped && !this->progress(from + (to - from) * fraction)) stopped = true;
      return !stopped;
    });
    smoother.Smooth(mesh, surface, labels, &result);
  };
  HexSmoothingResult unpaddedSmoothing, paddedSmoothing;
  smooth(unpadded.mesh, unpaddedSmoothing, 0.0, unpaddedShare);
  out.unpaddedQuality = ComputeHexQuality(unpadded.mesh);
  out.unpaddedBuilt = !stopped;
  HexExtractionResult padded;
  std::string paddedMessage;
  if (pad && !stopped)
  {
    padded = unpadded;
    HexPadding padding;
    padding.SetThickness(this->paddingThickness);
    HexPaddingResult layer;
    if (padding.Pad(padded.mesh, layer))
    {
      padded.paddingHexes = layer.paddingHexes;
      padded.message += "; padding layer: " + std::to_string(layer.paddingHexes) + " hexes";
      smooth(padded.mesh, paddedSmoothing, unpaddedShare, 1.0);
      out.paddedQuality = ComputeHexQuality(padded.mesh);
      out.paddedBuilt = !stopped;
    }
    paddedMessage = layer.message;
  }
  if (stopped)
  {
    out.aborted = true;
    out.message = "HexMeshBuilder: aborted";
    return false;
  }
  if (this->paddingMode == PaddingMode::On && !out.paddedBuilt)
  {
    out.message = paddedMessage;
    return false;
  }
  // The distance of the better candidate by quality; the other's only when that one misses the
  // distance gate (a second certified distance costs about a quarter of the stage).
  out.padded = out.paddedBuilt &&
    (this->paddingMode == PaddingMode::On || IsBetter(out.paddedQuality, out.unpaddedQuality));
  HexSurfaceDistanceResult& chosenDistance = out.padded ? out.paddedDistance : out.unpaddedDistance;
  chosenDistance = ComputeHexSurfaceDistance((out.padded ? padded : unpadded).mesh, surface);
  if (this->paddingMode == PaddingMode::Automatic && out.paddedBuilt && this->maximumRelativeHausdorff > 0.0 &&
    HausdorffBound(chosenDistance) > this->maximumRelativeHausdorff &&
    out.paddedQuality.inverted == out.unpaddedQuality.inverted)
  {
    HexSurfaceDistanceResult& otherDistance = out.padded ? out.unpaddedDistance : out.paddedDistance;
    otherDistance = ComputeHexSurfaceDistance((out.padded ? unpadded : padded).mesh, surface);
    out.padded = IsBetter(out.paddedQuality, out.paddedDistance, out.unpaddedQuality, out.unpaddedDistance,
      this->maximumRelativeHausdorff);
  }
  out.extraction = std::move(out.padded ? padded : unpadded);
  out.smoothing = out.padded ? paddedSmoothing : unpaddedSmoothing;
  out.distance = out.padded ? out.paddedDistance : out.unpaddedDistance;
  out.message = out.extraction.message;
  if (this->paddingMode == PaddingMode::Automatic)
  {
    out.message += out.padded ? "; padded (better than without)"
      : (out.paddedBuilt ? "; not padded (padding was not better)"
                         : (skipPadding ? "; not padded (every hex already perfect)" : "; not padded (" + paddedMessage + ")"));
  }
  else if (out.padded)
  {
    out.message += "; padded";
  }
  out.ok = true;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

} // namespace polycube
