#include "HexMeshBuilder.h"

#include "HexPadding.h"

#include <algorithm>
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

namespace
{

enum Candidate
{
  Unpadded = 0,
  Global = 1,
  Selective = 2
};

// The candidate kept: those the mode allows, best by quality first; the distance of the best,
// and the others' only when it misses the distance gate (a certified distance costs about a
// quarter of the stage). Fills the distances it computes into `out`.
int ChooseCandidate(PaddingMode mode, double maximumRelativeHausdorff, const HexExtractionResult* const meshes[3],
  const TriangleMesh& surface, HexMeshBuilderResult& out)
{
  const HexQualityStatistics* qualities[3] = { &out.unpaddedQuality, &out.paddedQuality, &out.selectiveQuality };
  HexSurfaceDistanceResult* distances[3] = { &out.unpaddedDistance, &out.paddedDistance, &out.selectiveDistance };
  std::vector<int> candidates;
  if (mode == PaddingMode::On)
  {
    candidates = { Global };
  }
  else if (mode == PaddingMode::Selective && out.selectiveBuilt)
  {
    candidates = { Selective };
  }
  else
  {
    candidates = { Unpadded };
    if (mode == PaddingMode::Automatic && out.paddedBuilt) candidates.push_back(Global);
    if (mode == PaddingMode::Automatic && out.selectiveBuilt) candidates.push_back(Selective);
  }
  // Stable: on equal quality the earlier candidate (fewer hexes added) stays first.
  std::stable_sort(candidates.begin(), candidates.end(),
    [&](int a, int b) { return HexMeshBuilder::IsBetter(*qualities[a], *qualities[b]); });
  int chosen = candidates.front();
  *distances[chosen] = ComputeHexSurfaceDistance(meshes[chosen]->mesh, surface);
  if (candidates.size() > 1 && maximumRelativeHausdorff > 0.0 &&
    HexMeshBuilder::HausdorffBound(*distances[chosen]) > maximumRelativeHausdorff)
  {
    for (size_t i = 1; i < candidates.size(); ++i)
    {
      const int other = candidates[i];
      if (qualities[other]->inverted != qualities[chosen]->inverted) continue;
      *distances[other] = ComputeHexSurfaceDistance(meshes[other]->mesh, surface);
      if (HexMeshBuilder::IsBetter(
            *qualities[other], *distances[other], *qualities[chosen], *distances[chosen], maximumRelativeHausdorff))
      {
        chosen = other;
      }
    }
  }
  return chosen;
}

// What the message adds about the padding kept: which candidate and why.
std::string DescribeChoice(PaddingMode mode, int chosen, const HexMeshBuilderResult& out, bool skipPadding,
  const std::string& paddedMessage, const std::string& selectiveMessage)
{
  const std::string charts =
    std::to_string(out.selection.selectedCharts) + " of " + std::to_string(out.selection.charts) + " charts";
  if (mode == PaddingMode::Automatic)
  {
    if (chosen == Global)
    {
      return "; padded (better than without)";
    }
    if (chosen == Selective)
    {
      return "; padded selectively (" + charts + "; better than without and than the full layer)";
    }
    return out.paddedBuilt || out.selectiveBuilt
      ? "; not padded (padding was not better)"
      : (skipPadding ? "; not padded (every hex already perfect)" : "; not padded (" + paddedMessage + ")");
  }
  if (mode == PaddingMode::Selective)
  {
    return out.padded ? "; padded selectively (" + charts + ")" : "; not padded (" + selectiveMessage + ")";
  }
  return out.padded ? "; padded" : "";
}

} // namespace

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
  const bool automatic = this->paddingMode == PaddingMode::Automatic;
  const bool skipPadding = automatic && perfect;
  const bool padGlobally = this->paddingMode == PaddingMode::On || (automatic && !perfect);
  const bool padSelectively = this->paddingMode == PaddingMode::Selective || (automatic && !perfect);
  // The padded meshes are the smoothed one plus a layer, smoothed again: about 1.6 times the
  // hexes each, so the unpadded mesh's smoothing reports the first 40 % of the progress (25 %
  // when two padded meshes may follow).
  const double unpaddedShare = !this->smoothing ? 1.0 : (padGlobally && padSelectively ? 0.25 : (padGlobally || padSelectively ? 0.4 : 1.0));
  const double globalShare = padGlobally && padSelectively ? 0.625 : 1.0;
  bool stopped = false;
  auto smooth = [&](HexMesh& mesh, HexSmoothingResult& result, double from, double to, bool corners = true) {
    if (!this->smoothing) return;
    HexSmoothing smoother = this->smoother;
    smoother.SetCornerOptimization(corners && this->smoother.GetCornerOptimization());
    smoother.SetProgressCallback([&, from, to](double fraction) {
      if (this->progress && !stopped && !this->progress(from + (to - from) * fraction)) stopped = true;
      return !stopped;
    });
    smoother.Smooth(mesh, surface, labels, &result);
  };
  HexSmoothingResult unpaddedSmoothing, paddedSmoothing, selectiveSmoothing;
  // The padded candidates start from the unpadded mesh before its corner pass: each candidate's
  // pass then starts from the mesh it would have without one and can only raise its minimum.
  smooth(unpadded.mesh, unpaddedSmoothing, 0.0, unpaddedShare, false);
  const HexExtractionResult basis = unpadded;
  if (this->smoothing && !stopped && this->smoother.GetCornerOptimization())
  {
    this->smoother.SmoothCorners(unpadded.mesh, surface, labels, &unpaddedSmoothing);
  }
  out.unpaddedQuality = ComputeHexQuality(unpadded.mesh);
  out.unpaddedBuilt = !stopped;

  HexPadding padding;
  padding.SetThickness(this->paddingThickness);
  auto padAndSmooth = [&](HexExtractionResult& candidate, const std::vector<char>* selected, HexSmoothingResult& smoothing,
                        double from, double to, std::string& message) {
    candidate = basis;
    HexPaddingResult layer;
    const bool done = selected ? padding.Pad(candidate.mesh, layer, *selected) : padding.Pad(candidate.mesh, layer);
    message = layer.message;
    if (!done) return false;
    candidate.paddingHexes = layer.paddingHexes;
    candidate.message += (selected ? "; selective padding layer: " : "; padding layer: ") + std::to_string(layer.paddingHexes) + " hexes";
    smooth(candidate.mesh, smoothing, from, to);
    return !stopped;
  };
  HexExtractionResult padded, selective;
  std::string paddedMessage, selectiveMessage;
  if (padGlobally && !stopped && padAndSmooth(padded, nullptr, paddedSmoothing, unpaddedShare, globalShare, paddedMessage))
  {
    out.paddedQuality = ComputeHexQuality(padded.mesh);
    out.paddedBuilt = true;
  }
  if (padSelectively && !stopped)
  {
    out.selection = SelectPaddedQuads(basis.mesh, this->smoothEdgeAngle);
    // A selection of every chart is the global layer, built already in automatic mode.
    const bool same = out.selection.All() && out.paddedBuilt;
    if (out.selection.None())
    {
      selectiveMessage = "no polycube edge on a smooth part of the surface";
    }
    else if (same)
    {
      selectiveMessage = "every chart selected: the same as the full layer";
    }
    else if (padAndSmooth(selective, &out.selection.selected, selectiveSmoothing, padGlobally ? globalShare : unpaddedShare,
               1.0, selectiveMessage))
    {
      out.selectiveQuality = ComputeHexQuality(selective.mesh);
      out.selectiveBuilt = true;
    }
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

  const HexExtractionResult* const meshes[3] = { &unpadded, &padded, &selective };
  const int chosen = ChooseCandidate(this->paddingMode, this->maximumRelativeHausdorff, meshes, surface, out);
  out.padded = chosen != Unpadded;
  out.paddedSelectively = chosen == Selective;
  out.extraction = std::move(chosen == Global ? padded : (chosen == Selective ? selective : unpadded));
  out.smoothing = chosen == Global ? paddedSmoothing : (chosen == Selective ? selectiveSmoothing : unpaddedSmoothing);
  out.distance = chosen == Global ? out.paddedDistance : (chosen == Selective ? out.selectiveDistance : out.unpaddedDistance);
  out.message = out.extraction.message +
    DescribeChoice(this->paddingMode, chosen, out, skipPadding, paddedMessage, selectiveMessage);
  out.ok = true;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

} // namespace polycube
