#include "HexMeshBuilder.h"

#include "HexPadding.h"

#include "ParallelTasks.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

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

// The candidate kept: the unpadded mesh (index 0) and the padded ones (index 1 + their place in
// out.paddingCandidates) that the mode allows, best by quality first; the distance of the best,
// and the others' only when it misses the distance gate (a certified distance costs about a
// quarter of the stage). Fills the distances it computes into `out`.
int ChooseCandidate(PaddingMode mode, double maximumRelativeHausdorff, const std::vector<const HexMesh*>& meshes,
  const TriangleMesh& surface, HexMeshBuilderResult& out)
{
  std::vector<const HexQualityStatistics*> qualities = { &out.unpaddedQuality };
  std::vector<HexSurfaceDistanceResult*> distances = { &out.unpaddedDistance };
  for (HexPaddingCandidate& candidate : out.paddingCandidates)
  {
    qualities.push_back(&candidate.quality);
    distances.push_back(&candidate.distance);
  }
  std::vector<int> candidates;
  if (mode != PaddingMode::On)
  {
    candidates.push_back(0);
  }
  if (mode != PaddingMode::Off)
  {
    for (size_t i = 0; i < out.paddingCandidates.size(); ++i)
    {
      if (out.paddingCandidates[i].built) candidates.push_back(static_cast<int>(i) + 1);
    }
    // Selective mode keeps the unpadded mesh only when its layer could not be built.
    if (mode == PaddingMode::Selective && candidates.size() > 1) candidates.erase(candidates.begin());
  }
  // Stable: on equal quality the earlier candidate (fewer hexes added) stays first.
  std::stable_sort(candidates.begin(), candidates.end(),
    [&](int a, int b) { return HexMeshBuilder::IsBetter(*qualities[a], *qualities[b]); });
  int chosen = candidates.front();
  *distances[chosen] = ComputeHexSurfaceDistance(*meshes[chosen], surface);
  if (candidates.size() > 1 && maximumRelativeHausdorff > 0.0 &&
    HexMeshBuilder::HausdorffBound(*distances[chosen]) > maximumRelativeHausdorff)
  {
    for (size_t i = 1; i < candidates.size(); ++i)
    {
      const int other = candidates[i];
      if (qualities[other]->inverted != qualities[chosen]->inverted) continue;
      *distances[other] = ComputeHexSurfaceDistance(*meshes[other], surface);
      if (HexMeshBuilder::IsBetter(
            *qualities[other], *distances[other], *qualities[chosen], *distances[chosen], maximumRelativeHausdorff))
      {
        chosen = other;
      }
    }
  }
  return chosen;
}

std::string FormatThickness(double thickness)
{
  std::string text = std::to_string(thickness);
  text.erase(text.find_last_not_of('0') + 1);
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text;
}

// What the message adds about the padding kept: which candidate and why.
std::string DescribeChoice(PaddingMode mode, const HexPaddingCandidate* kept, const HexMeshBuilderResult& out,
  bool skipPadding, const std::string& paddedMessage, const std::string& selectiveMessage)
{
  const std::string charts =
    std::to_string(out.selection.selectedCharts) + " of " + std::to_string(out.selection.charts) + " charts";
  const std::string thickness = kept ? FormatThickness(kept->thickness) + " hex edges thick" : "";
  if (mode == PaddingMode::Automatic)
  {
    if (kept && !kept->selective)
    {
      return "; padded (" + thickness + "; better than without)";
    }
    if (kept)
    {
      return "; padded selectively (" + charts + ", " + thickness + "; better than without and than the full layer)";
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

// The progress of a build, reported on the calling thread only (a GUI's progress handler is not
// thread-safe): the unpadded smoothing's sweeps report directly, the parallel tasks' fractions
// are gathered and reported by the waiting thread. The unpadded smoothing has the first
// `unpaddedShare` of the progress, the padded candidates the rest.
class BuildProgress
{
public:
  BuildProgress(const std::function<bool(double)>& callback, double unpaddedShare)
    : callback(callback)
    , unpaddedShare(unpaddedShare)
    , caller(std::this_thread::get_id())
  {
  }
  void SetTasks(int count) { this->fractions.assign(count, 0.0); }
  /// A sweep of the unpadded smoothing (task < 0) or of padded candidate `task`.
  void Sweep(int task, double fraction)
  {
    if (task < 0)
    {
      this->Report(this->unpaddedShare * fraction);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(this->mutex);
      this->fractions[task] = fraction;
    }
    if (std::this_thread::get_id() == this->caller) this->ReportTasks();
  }
  /// The candidates' mean fraction, from the calling thread.
  void ReportTasks()
  {
    double sum = 0.0;
    {
      std::lock_guard<std::mutex> lock(this->mutex);
      for (double f : this->fractions) sum += f;
    }
    const double done = this->fractions.empty() ? 1.0 : sum / static_cast<double>(this->fractions.size());
    this->Report(this->unpaddedShare + (1.0 - this->unpaddedShare) * done);
  }
  bool Stopped() const { return this->stopped; }

private:
  void Report(double fraction)
  {
    if (this->callback && !this->stopped && !this->callback(fraction)) this->stopped = true;
  }

  const std::function<bool(double)>& callback;
  const double unpaddedShare;
  const std::thread::id caller;
  std::atomic<bool> stopped{ false };
  std::mutex mutex;
  std::vector<double> fractions;
};

// The padded candidates to build: the full layer and the selective one at each thickness (a
// selection of every chart is the full layer, built already when both are). Says in
// `selectiveMessage` why no selective layer is built, when none is.
void PlanPaddingCandidates(const std::vector<double>& thicknesses, bool padGlobally, bool padSelectively,
  HexMeshBuilderResult& out, std::string& selectiveMessage)
{
  if (padSelectively && out.selection.None()) selectiveMessage = "no polycube edge on a smooth part of the surface";
  if (padSelectively && padGlobally && out.selection.All())
  {
    selectiveMessage = "every chart selected: the same as the full layer";
  }
  auto add = [&](bool selective, double thickness) {
    out.paddingCandidates.emplace_back();
    out.paddingCandidates.back().selective = selective;
    out.paddingCandidates.back().thickness = thickness;
  };
  for (double thickness : thicknesses)
  {
    if (padGlobally) add(false, thickness);
    if (padSelectively && !out.selection.None() && !(out.selection.All() && padGlobally)) add(true, thickness);
  }
}

// The per-kind figures of the result (paddedBuilt, selectiveQuality, ...) from the candidates at
// `thickness`; the messages of those that failed.
void FillPerKindFigures(double thickness, HexMeshBuilderResult& out, std::string& paddedMessage, std::string& selectiveMessage)
{
  for (const HexPaddingCandidate& candidate : out.paddingCandidates)
  {
    if (candidate.thickness != thickness) continue;
    (candidate.selective ? out.selectiveBuilt : out.paddedBuilt) = candidate.built;
    (candidate.selective ? out.selectiveQuality : out.paddedQuality) = candidate.quality;
    (candidate.selective ? out.selectiveDistance : out.paddedDistance) = candidate.distance;
    if (!candidate.built) (candidate.selective ? selectiveMessage : paddedMessage) = candidate.message;
  }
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
  // The padded meshes are the smoothed one plus a layer, smoothed again, about 1.6 times the
  // hexes each, built two at a time on two cores: the unpadded mesh's smoothing reports the first
  // 40 % of the progress.
  const double unpaddedShare = !this->smoothing ? 1.0 : (padGlobally || padSelectively ? 0.4 : 1.0);

  BuildProgress progress(this->progress, unpaddedShare);
  auto smooth = [&](HexMesh& mesh, HexSmoothingResult& result, int task, bool corners) {
    if (!this->smoothing) return;
    HexSmoothing smoother = this->smoother;
    smoother.SetCornerOptimization(corners && this->smoother.GetCornerOptimization());
    smoother.SetProgressCallback([&progress, task](double fraction) {
      progress.Sweep(task, fraction);
      return !progress.Stopped();
    });
    smoother.Smooth(mesh, surface, labels, &result);
  };
  HexSmoothingResult unpaddedSmoothing;
  // The padded candidates start from the unpadded mesh before its corner pass: each candidate's
  // pass then starts from the mesh it would have without one and can only raise its minimum.
  smooth(unpadded.mesh, unpaddedSmoothing, -1, false);
  const HexExtractionResult basis = unpadded;

  std::string paddedMessage, selectiveMessage;
  if (padSelectively && !progress.Stopped()) out.selection = SelectPaddedQuads(basis.mesh, this->smoothEdgeAngle);
  std::vector<double> thicknesses = { this->paddingThickness };
  if (automatic && this->secondPaddingThickness > 0.0 && this->secondPaddingThickness != this->paddingThickness)
  {
    thicknesses.push_back(this->secondPaddingThickness);
  }
  PlanPaddingCandidates(thicknesses, padGlobally, padSelectively, out, selectiveMessage);

  // Task 0: the unpadded mesh's corner pass; then one task per padded candidate, each writing
  // only its own mesh and figures.
  const int padTasks = static_cast<int>(out.paddingCandidates.size());
  std::vector<HexExtractionResult> paddedMeshes(padTasks);
  std::vector<HexSmoothingResult> paddedSmoothings(padTasks);
  progress.SetTasks(padTasks);
  auto buildCandidate = [&](int i) {
    HexPaddingCandidate& candidate = out.paddingCandidates[i];
    HexExtractionResult& mesh = paddedMeshes[i];
    mesh = basis;
    HexPadding padding;
    padding.SetThickness(candidate.thickness);
    HexPaddingResult layer;
    const bool done = candidate.selective ? padding.Pad(mesh.mesh, layer, out.selection.selected) : padding.Pad(mesh.mesh, layer);
    candidate.message = layer.message;
    if (!done)
    {
      progress.Sweep(i, 1.0);
      return;
    }
    mesh.paddingHexes = layer.paddingHexes;
    mesh.message += (candidate.selective ? "; selective padding layer: " : "; padding layer: ") +
      std::to_string(layer.paddingHexes) + " hexes";
    smooth(mesh.mesh, paddedSmoothings[i], i, true);
    if (progress.Stopped()) return;
    candidate.paddingHexes = layer.paddingHexes;
    candidate.quality = ComputeHexQuality(mesh.mesh);
    candidate.built = true;
  };
  auto task = [&](int i, int) {
    if (progress.Stopped()) return;
    if (i > 0)
    {
      buildCandidate(i - 1);
    }
    else if (this->smoothing && this->smoother.GetCornerOptimization())
    {
      this->smoother.SmoothCorners(unpadded.mesh, surface, labels, &unpaddedSmoothing);
    }
  };
  if (!progress.Stopped())
  {
    const int tasks = 1 + padTasks;
    RunParallelTasks(tasks, ParallelTaskThreads(this->numberOfThreads, tasks), task, [&progress]() { progress.ReportTasks(); });
    // The last sweeps may end between two polls: the end, from the calling thread.
    if (!progress.Stopped()) progress.ReportTasks();
  }
  if (progress.Stopped())
  {
    out.aborted = true;
    out.message = "HexMeshBuilder: aborted";
    return false;
  }
  out.unpaddedQuality = ComputeHexQuality(unpadded.mesh);
  out.unpaddedBuilt = true;
  FillPerKindFigures(this->paddingThickness, out, paddedMessage, selectiveMessage);
  if (this->paddingMode == PaddingMode::On && !out.paddedBuilt)
  {
    out.message = paddedMessage;
    return false;
  }

  std::vector<const HexMesh*> meshes = { &unpadded.mesh };
  for (const HexExtractionResult& mesh : paddedMeshes) meshes.push_back(&mesh.mesh);
  const int chosen = ChooseCandidate(this->paddingMode, this->maximumRelativeHausdorff, meshes, surface, out);
  FillPerKindFigures(this->paddingThickness, out, paddedMessage, selectiveMessage); // and their distances
  const HexPaddingCandidate* kept = chosen > 0 ? &out.paddingCandidates[chosen - 1] : nullptr;
  out.padded = kept != nullptr;
  out.paddedSelectively = kept && kept->selective;
  out.paddingThickness = kept ? kept->thickness : 0.0;
  if (kept) out.unpaddedMesh = std::move(unpadded.mesh); // not needed here any more
  out.extraction = std::move(kept ? paddedMeshes[chosen - 1] : unpadded);
  out.smoothing = kept ? paddedSmoothings[chosen - 1] : unpaddedSmoothing;
  out.distance = kept ? kept->distance : out.unpaddedDistance;
  out.message = out.extraction.message + DescribeChoice(this->paddingMode, kept, out, skipPadding, paddedMessage, selectiveMessage);
  out.ok = true;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

} // namespace polycube
