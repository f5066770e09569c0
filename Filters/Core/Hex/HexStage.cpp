#include "HexStage.h"

#include "Charts.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace polycube
{
namespace
{

bool OptionsAreFinite(const HexStageOptions& o)
{
  for (double v : { o.scale, o.targetHexSize, o.paddingThickness, o.secondPaddingThickness, o.smoothEdgeAngle, o.optimizationThreshold, o.fittingTolerance,
         o.maximumInvertedTetFraction, o.maximumRelativeHausdorff })
  {
    if (!std::isfinite(v))
    {
      return false;
    }
  }
  return true;
}

} // namespace

QualityVerdict EvaluateQualityGates(
  const HexStageOptions& options, int invertedHexes, double hausdorffBound, bool measured)
{
  QualityVerdict verdict;
  if (invertedHexes > options.maximumInvertedHexes)
  {
    verdict.failures.push_back(std::to_string(invertedHexes) + " inverted hexes (at most " +
      std::to_string(options.maximumInvertedHexes) + " allowed)");
  }
  const double bound = hausdorffBound;
  if (!(bound <= options.maximumRelativeHausdorff))
  {
    std::ostringstream text;
    text.precision(3);
    text << "Hausdorff distance to the surface " << (measured ? "" : "up to ") << 100.0 * bound
         << " % of the diagonal (at most " << 100.0 * options.maximumRelativeHausdorff << " % allowed)";
    verdict.failures.push_back(text.str());
  }
  verdict.passed = verdict.failures.empty();
  return verdict;
}

HexStageResult RunHexStage(
  const HexStageInput& input, const HexStageOptions& options, const std::function<bool(double)>& progress)
{
  HexStageResult result;
  if (!OptionsAreFinite(options))
  {
    result.message = "the hex extraction's options must be finite numbers";
    return result;
  }
  int inverted = 0;
  for (const Tet& t : input.tets.tets)
  {
    inverted += !(TetMesh::SignedVolume(input.polycubePoints, t) > 0);
  }
  result.invertedTets = inverted;
  if (inverted > options.maximumInvertedTetFraction * static_cast<double>(input.tets.tets.size()))
  {
    result.message = std::to_string(inverted) + " of " + std::to_string(input.tets.tets.size()) +
      " tetrahedra are inverted or flat in the polycube domain: the map is not injective (rerun Polycube "
      "Deformation)";
    return result;
  }
  if (inverted > 0)
  {
    result.warnings.push_back(std::to_string(inverted) +
      " tetrahedra are inverted in the polycube domain; the hexes near them rely on smoothing (check InvertedHexes)");
  }
  const ChartSet charts = ComputeCharts(input.surface, input.labels);

  PolycubeQuantization quantization;
  quantization.SetScale(options.scale);
  quantization.SetTargetHexSize(options.targetHexSize);
  quantization.SetTargetHexCount(options.targetHexCount);
  quantization.SetKeepExtents(options.keepExtents);
  const std::vector<Vec3> surfacePolycube(
    input.polycubePoints.begin(), input.polycubePoints.begin() + input.surface.NumberOfPoints());
  if (!quantization.Quantize(input.surface, charts, surfacePolycube, result.quantized))
  {
    result.message = "quantisation failed: " + result.quantized.message;
    return result;
  }
  // The collapsed sheets held hexes the count rule paid for: one finer quantisation brings the
  // count back to what the rule aims at.
  if (options.collapseThinLayers && options.scale <= 0.0 && options.targetHexSize <= 0.0)
  {
    HexExtraction probe;
    probe.SetCollapseThinLayers(true);
    HexExtractionResult probed;
    if (probe.Extract(input.tets, input.polycubePoints, result.quantized, probed) && probed.layers.removedHexes > 0)
    {
      const double kept = probed.mesh.NumberOfHexes();
      const double factor = std::cbrt((kept + probed.layers.removedHexes) / kept);
      QuantizedPolycube finer;
      quantization.SetScale(result.quantized.scale * factor);
      if (quantization.Quantize(input.surface, charts, surfacePolycube, finer)) result.quantized = finer;
    }
  }
  if (progress && !progress(0.1))
  {
    result.aborted = true;
    result.message = "hex extraction aborted";
    return result;
  }

  HexMeshBuilder builder;
  builder.SetCollapseThinLayers(options.collapseThinLayers);
  builder.SetPaddingMode(options.paddingMode);
  builder.SetPaddingThickness(options.paddingThickness);
  builder.SetSecondPaddingThickness(options.secondPaddingThickness);
  builder.SetSmoothEdgeAngle(options.smoothEdgeAngle);
  builder.SetMaximumRelativeHausdorff(options.maximumRelativeHausdorff);
  builder.SetSmoothing(options.smoothing && options.smoothingIterations > 0);
  builder.Smoother().SetIterations(options.smoothingIterations);
  builder.Smoother().SetOptimizationIterations(options.optimizationIterations);
  builder.Smoother().SetInversionRepairIterations(options.inversionRepairIterations);
  builder.Smoother().SetOptimizationThreshold(options.optimizationThreshold);
  builder.Smoother().SetFittingTolerance(options.fittingTolerance);
  builder.Smoother().SetFittingIterations(options.fittingIterations);
  builder.Smoother().SetFinalFitting(options.finalFitting);
  builder.Smoother().SetCornerOptimization(options.cornerOptimization);
  if (progress)
  {
    builder.SetProgressCallback([&progress](double p) { return progress(0.1 + 0.8 * p); });
  }
  const bool fitToOther = input.fittingSurface && input.fittingLabels;
  const TriangleMesh& fitting = fitToOther ? *input.fittingSurface : input.surface;
  const std::vector<int>& fittingLabels = fitToOther ? *input.fittingLabels : input.labels;
  const bool built =
    builder.Build(input.tets, input.polycubePoints, result.quantized, fitting, fittingLabels, result.built);
  if (result.built.aborted)
  {
    result.aborted = true;
    result.message = "hex extraction aborted";
    return result;
  }
  if (!built)
  {
    result.message = "hex extraction failed: " + result.built.message;
    return result;
  }
  const HexQualityStatistics quality = ComputeHexQuality(result.built.extraction.mesh);
  if (quality.degenerate > 0)
  {
    // Not inverted, so the gate passes them; a solver that checks corner Jacobians may not.
    result.warnings.push_back(std::to_string(quality.degenerate) +
      " hexes are degenerate (scaled Jacobian between 0 and 1e-6: two edges at a corner are collinear, as where "
      "a polycube corner lies on a straight crease of the surface)");
  }
  result.distance = result.built.distance;
  result.hausdorffBoundIsMeasured = result.distance.certified;
  result.hausdorffBound = HexMeshBuilder::HausdorffBound(result.distance);
  result.ok = true;
  return result;
}

} // namespace polycube
