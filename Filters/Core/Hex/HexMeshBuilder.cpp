#include "HexMeshBuilder.h"

#include <atomic>
#include <chrono>
#include <future>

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
  auto extract = [&](double thickness, HexExtractionResult& extracted) {
    HexExtraction extraction;
    extraction.SetPaddingThickness(thickness);
    return extraction.Extract(tets, polycubePoints, quantized, extracted);
  };
  // Stop requests reach the other thread's candidate through `stop`; only the calling thread
  // calls the user's callback.
  std::atomic<bool> stop{ false };
  double reported = 0.0;
  auto ask = [&](double fraction) {
    reported = fraction;
    if (this->progress && !stop && !this->progress(fraction)) stop = true;
    return !stop;
  };
  HexSmoothing here = this->smoother, other = this->smoother;
  here.SetProgressCallback(ask);
  other.SetProgressCallback([&](double) { return !stop; });
  auto finish = [&](HexExtractionResult& extracted, HexQualityStatistics& quality, HexSmoothingResult& smoothed,
                  const HexSmoothing& smoother) {
    if (this->smoothing)
    {
      smoother.Smooth(extracted.mesh, surface, labels, &smoothed);
    }
    quality = ComputeHexQuality(extracted.mesh);
  };
  HexExtractionResult unpadded, padded;
  HexSmoothingResult unpaddedSmoothing, paddedSmoothing;
  std::string paddedMessage;
  // The unpadded grid first (a fraction of the stage): when its hexes are all perfect (an exact
  // polycube), no padded mesh can be better, and automatic mode does not build one.
  bool unpaddedExtracted = false, perfect = false;
  if (this->paddingMode != PaddingMode::On)
  {
    unpaddedExtracted = extract(0.0, unpadded);
    if (unpaddedExtracted)
    {
      const HexQualityStatistics raw = ComputeHexQuality(unpadded.mesh);
      perfect = raw.inverted == 0 && raw.minimum >= 1.0 - 1e-9;
    }
  }
  const bool skipPadding = this->paddingMode == PaddingMode::Automatic && perfect;
  // Automatic mode: the two candidates share only read-only inputs, so the padded one is built
  // on a second thread.
  std::future<bool> paddedBuild;
  const bool paddedElsewhere = this->paddingMode == PaddingMode::Automatic;
  if (this->paddingMode != PaddingMode::Off && !skipPadding)
  {
    paddedBuild = std::async(paddedElsewhere ? std::launch::async : std::launch::deferred, [&]() {
      if (!extract(this->paddingThickness, padded)) return false;
      finish(padded, out.paddedQuality, paddedSmoothing, paddedElsewhere ? other : here);
      return true;
    });
  }
  if (unpaddedExtracted)
  {
    finish(unpadded, out.unpaddedQuality, unpaddedSmoothing, here);
    out.unpaddedBuilt = true;
  }
  if (paddedBuild.valid())
  {
    // Keep asking while the other thread finishes, so that a stop request is not held up.
    while (paddedElsewhere && paddedBuild.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready)
    {
      ask(reported);
    }
    out.paddedBuilt = paddedBuild.get();
    paddedMessage = padded.message;
  }
  if (stop)
  {
    out.aborted = true;
    out.message = "HexMeshBuilder: aborted";
    return false;
  }
  if (this->paddingMode != PaddingMode::On && !out.unpaddedBuilt)
  {
    out.message = unpadded.message;
    return false;
  }
  if (this->paddingMode == PaddingMode::On && !out.paddedBuilt)
  {
    out.message = paddedMessage;
    return false;
  }
  // The distance of the better candidate by quality; the other's only when that one misses the
  // distance gate (a second certified distance costs about a quarter of the stage).
  out.padded = out.paddedBuilt && (!out.unpaddedBuilt || IsBetter(out.paddedQuality, out.unpaddedQuality));
  HexSurfaceDistanceResult& chosenDistance = out.padded ? out.paddedDistance : out.unpaddedDistance;
  chosenDistance = ComputeHexSurfaceDistance((out.padded ? padded : unpadded).mesh, surface);
  if (out.paddedBuilt && out.unpaddedBuilt && this->maximumRelativeHausdorff > 0.0 &&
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
  out.ok = true;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

} // namespace polycube
