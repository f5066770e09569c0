#include "HexMeshBuilder.h"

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

bool HexMeshBuilder::Build(const TetMesh& tets, const std::vector<Eigen::Vector3d>& polycubePoints,
  const QuantizedPolycube& quantized, const TriangleMesh& surface, const std::vector<int>& labels,
  HexMeshBuilderResult& out) const
{
  const auto start = std::chrono::steady_clock::now();
  out = HexMeshBuilderResult();
  auto build = [&](double thickness, HexExtractionResult& extracted, HexQualityStatistics& quality,
                 HexSmoothingResult& smoothed) {
    HexExtraction extraction;
    extraction.SetPaddingThickness(thickness);
    if (!extraction.Extract(tets, polycubePoints, quantized, extracted))
    {
      return false;
    }
    if (this->smoothing)
    {
      this->smoother.Smooth(extracted.mesh, surface, labels, &smoothed);
    }
    quality = ComputeHexQuality(extracted.mesh);
    return true;
  };
  HexExtractionResult unpadded, padded;
  HexSmoothingResult unpaddedSmoothing, paddedSmoothing;
  std::string paddedMessage;
  // Automatic mode: the two candidates share only read-only inputs, so the padded one is built
  // on a second thread.
  std::future<bool> paddedBuild;
  if (this->paddingMode != PaddingMode::Off)
  {
    paddedBuild = std::async(this->paddingMode == PaddingMode::Automatic ? std::launch::async : std::launch::deferred,
      [&]() { return build(this->paddingThickness, padded, out.paddedQuality, paddedSmoothing); });
  }
  if (this->paddingMode != PaddingMode::On)
  {
    out.unpaddedBuilt = build(0.0, unpadded, out.unpaddedQuality, unpaddedSmoothing);
  }
  if (paddedBuild.valid())
  {
    out.paddedBuilt = paddedBuild.get();
    paddedMessage = padded.message;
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
  out.padded = out.paddedBuilt && (!out.unpaddedBuilt || IsBetter(out.paddedQuality, out.unpaddedQuality));
  out.extraction = std::move(out.padded ? padded : unpadded);
  out.smoothing = out.padded ? paddedSmoothing : unpaddedSmoothing;
  out.message = out.extraction.message;
  if (this->paddingMode == PaddingMode::Automatic)
  {
    out.message += out.padded ? "; padded (better than without)"
                              : (out.paddedBuilt ? "; not padded (padding was not better)"
                                                 : "; not padded (" + paddedMessage + ")");
  }
  out.ok = true;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

} // namespace polycube
